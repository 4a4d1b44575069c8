#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Stability map of liquid.viscous_lubrication's damper schemes.

Runs `granula run configs/lubrication_approach.json` over a grid of time steps
and viscosities for each scheme ("explicit", "implicit", "exponential"),
classifies every run, and writes stability_map.csv and stability_map.png into
the output folder:

    python3 tools/stability_map.py OUT_DIR [--granula build/bin/granula] [--quick]

The scene: one pellet bridged to a wall, sitting below the minimum gap h_min
(so the normal damper c = 6 pi eta r^2 / h_min of Eq. 17 is constant) and
moving into the wall at v0, no contact law. Its exact motion is
v(t) = v0 exp(-c (t - dt/2) / m): liquid.bridges forms the bridge in the set-up
pass, so the force acts from the first step on, i.e. from the half step on for
the half-step velocities the kernel's velocity Verlet damps.

Classes:
  blown_up    the run failed, the sphere left, a speed was not finite, or a
              speed rose above v0 (a damper never accelerates);
  accurate    the speed stayed within 5 % of v0 of the exact solution at every
              output (every step), the final one included;
  inaccurate  bounded but not accurate.
The explicit scheme is expected to blow up exactly where dt > 2 m / c.

The PNG needs matplotlib: on Debian `apt-get install python3-matplotlib`
(elsewhere `python3 -m pip install matplotlib`; Debian's package is seen by
/usr/bin/python3, not by a pyenv or venv python). Without it the CSV is still
written and the script exits with status 1 after saying so.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
CONFIG = os.path.join(ROOT, "configs", "lubrication_approach.json")
SCHEMES = ("explicit", "implicit", "exponential")
VISCOUS = "liquid.viscous_lubrication"


def log_grid(lo, hi, per_decade):
    n = int(round(math.log10(hi / lo) * per_decade))
    return [lo * 10 ** (k / per_decade) for k in range(n + 1)]


def scene_constants(config):
    """Mass, radius, h_min fraction and initial speed of the config's pellet."""
    with open(config) as f:
        doc = json.load(f)
    species = doc["species"][0]
    material = next(m for m in doc["materials"] if m["name"] == species["material"])
    r = species["radius"]
    mass = material["density"] * 4.0 / 3.0 * math.pi * r ** 3
    index = next(k for k, p in enumerate(doc["pipeline"]) if p["plugin"] == VISCOUS)
    fraction = doc["pipeline"][index]["params"].get("min_gap_fraction", 0.01)
    particle_file = os.path.join(os.path.dirname(config), doc["particles"][0]["file"])
    with open(particle_file) as f:
        row = next(csv.DictReader(f))
    v0 = math.sqrt(sum(float(row[k]) ** 2 for k in ("vx", "vy", "vz")))
    return {"mass": mass, "radius": r, "fraction": fraction, "v0": v0, "pipeline_index": index}


def damping(eta, s):
    """Eq. 17 at h_min for a sphere at a wall (R = r): 6 pi eta r^2 / h_min."""
    h_min = s["fraction"] * s["radius"]
    return 6.0 * math.pi * eta * s["radius"] ** 2 / h_min


def run_one(granula, dt, eta, scheme, s, work):
    out = os.path.join(work, f"{scheme}_{dt:.3e}_{eta:.3e}")
    k = s["pipeline_index"]
    cmd = [granula, "run", CONFIG, "--out", out, "--quiet",
           "--set", f"/time/dt={dt!r}",
           "--set", f"/pipeline/{k}/params/viscosity={eta!r}",
           "--set", f"/pipeline/{k}/params/scheme={scheme}"]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        return None, done.stderr.strip()
    with open(os.path.join(out, "timeseries.csv")) as f:
        rows = list(csv.DictReader(f))
    return rows, ""


def classify(rows, dt, eta, s):
    v0, m = s["v0"], s["mass"]
    c = damping(eta, s)
    if rows is None:
        return "blown_up", math.nan, math.nan
    worst = 0.0
    final = math.nan
    for row in rows:
        speed = float(row["mean_speed"])
        if not math.isfinite(speed) or float(row["n_particles"]) < 1 or speed > v0 * (1.0 + 1e-9):
            return "blown_up", speed, math.nan
        t = float(row["time"])
        exact = v0 * math.exp(-c * max(t - 0.5 * dt, 0.0) / m)
        worst = max(worst, abs(speed - exact) / v0)
        final = speed
    return ("accurate" if worst <= 0.05 else "inaccurate"), final, worst


def plot(results, s, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    colours = {"blown_up": "tab:red", "inaccurate": "tab:orange", "accurate": "tab:green"}
    fig, axes = plt.subplots(1, len(SCHEMES), figsize=(5 * len(SCHEMES), 4.5), sharey=True)
    etas = sorted({r["viscosity"] for r in results})
    line = [2.0 * s["mass"] / damping(eta, s) for eta in etas]
    for ax, scheme in zip(axes, SCHEMES):
        for cls, colour in colours.items():
            pts = [r for r in results if r["scheme"] == scheme and r["class"] == cls]
            ax.scatter([p["viscosity"] for p in pts], [p["dt"] for p in pts], c=colour, s=28, label=cls.replace("_", " "))
        ax.plot(etas, line, "k--", lw=1, label="dt = 2 m / c_n(h_min)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("viscosity (Pa s)")
        ax.set_title(scheme)
    axes[0].set_ylabel("dt (s)")
    axes[0].legend(loc="lower left", fontsize=8)
    fig.suptitle("liquid.viscous_lubrication: sphere bridged to a wall below h_min (configs/lubrication_approach.json)")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    return True


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("out_dir", help="folder for stability_map.csv and stability_map.png")
    ap.add_argument("--granula", default=os.path.join(ROOT, "build", "bin", "granula"), help="the granula executable")
    ap.add_argument("--quick", action="store_true", help="a coarse grid (2 points per decade)")
    args = ap.parse_args()
    os.makedirs(args.out_dir, exist_ok=True)
    s = scene_constants(CONFIG)
    per_decade = 2 if args.quick else 4
    viscosities = log_grid(1e-2, 1e2, per_decade)
    steps = log_grid(1e-7, 1e-2, per_decade)
    results = []
    with tempfile.TemporaryDirectory(prefix="stability_map_") as work:
        for scheme in SCHEMES:
            for eta in viscosities:
                for dt in steps:
                    rows, error = run_one(args.granula, dt, eta, scheme, s, work)
                    cls, final, worst = classify(rows, dt, eta, s)
                    limit = 2.0 * s["mass"] / damping(eta, s)
                    results.append({"scheme": scheme, "viscosity": eta, "dt": dt, "dt_over_limit": dt / limit,
                                    "class": cls, "final_speed": final, "max_error_over_v0": worst,
                                    "error": error.splitlines()[-1] if error else ""})
    csv_path = os.path.join(args.out_dir, "stability_map.csv")
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(results[0].keys()))
        w.writeheader()
        w.writerows(results)
    # The explicit scheme's boundary against the theory.
    wrong = [r for r in results if r["scheme"] == "explicit" and (r["class"] == "blown_up") != (r["dt_over_limit"] > 1.0)]
    stable_blown = [r for r in results if r["scheme"] != "explicit" and r["class"] == "blown_up"]
    print(f"{len(results)} runs -> {csv_path}")
    print(f"explicit: {len(wrong)} cells disagree with dt > 2 m/c_n" +
          "".join(f"\n  eta {r['viscosity']:.3g} dt {r['dt']:.3g} (dt/limit {r['dt_over_limit']:.3f}): {r['class']}" for r in wrong))
    print(f"implicit and exponential: {len(stable_blown)} blown-up cells")
    png_path = os.path.join(args.out_dir, "stability_map.png")
    if not plot(results, s, png_path):
        print("stability_map.png not written: matplotlib is missing. Install it with\n"
              "  apt-get install python3-matplotlib     (Debian, Ubuntu)\n"
              "  python3 -m pip install matplotlib      (elsewhere)\n"
              "Debian's package serves /usr/bin/python3: a pyenv or venv python does not see it.", file=sys.stderr)
        return 1
    print(f"-> {png_path}")
    return 0 if not wrong and not stable_blown else 2


if __name__ == "__main__":
    sys.exit(main())
