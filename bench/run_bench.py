#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""granula against LIGGGHTS 3.8.0 on the peer scenes of shared/bench, side by side.

Usage: bench/run_bench.py [--scenes rot,box8139,box32556,box130224] [--threads 1,2]
                          [--repeats 3] [--variants peer,default] [--tag bench]

For each scene and thread count it alternates granula and LIGGGHTS runs (several
repetitions, medians), checks that both did the same physics (particle count,
kinetic energy, contacts per particle at the end of the timed window), and
prints and writes a table of particle-steps per second, the ratio
granula/LIGGGHTS and peak memory to bench/results/ (CSV and Markdown).
Scene files come from shared/bench/scenes/gen_scene.py, the LIGGGHTS decks from
shared/bench/liggghts/ (read in place, never copied here).
"""
import argparse, csv, json, os, re, shutil, statistics, subprocess, sys, tempfile, time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "bench")
GRANULA = os.path.join(ROOT, "build", "bin", "granula")
SCENES = os.path.join(HERE, "scenes")
RESULTS = os.path.join(HERE, "results")

BOX_M = {8139: 30, 32556: 60, 130224: 120}
D = 4.2e-3


def sh(cmd, **kw):
    return subprocess.run(cmd, check=True, text=True, capture_output=True, **kw)


def ensure_tools():
    if not os.path.exists(GRANULA):
        print("building granula ...", flush=True)
        subprocess.run([os.path.join(ROOT, "scripts", "build.sh")], check=True)
    if shutil.which("liggghts") is None:
        print("installing LIGGGHTS (Debian package liggghts) ...", flush=True)
        prefix = [] if os.geteuid() == 0 else ["sudo"]
        subprocess.run(prefix + ["apt-get", "update", "-qq"], check=True)
        subprocess.run(prefix + ["apt-get", "install", "-y", "-qq", "--no-install-recommends", "liggghts"], check=True,
                       env=dict(os.environ, DEBIAN_FRONTEND="noninteractive"))
    if not os.path.exists(os.path.join(SCENES, "rot_8139.data")):
        sh([sys.executable, os.path.join(SHARED, "scenes", "gen_scene.py"), SCENES])


def peak_rss_mib(usage_file):
    with open(usage_file) as f:
        for line in f:
            if "Maximum resident set size" in line:
                return int(line.split(":")[1]) / 1024.0
    return float("nan")


def granula_config(scene, variant, work):
    """Writes the granula config of a scene; returns its path."""
    if scene == "rot":
        cfg = json.load(open(os.path.join(HERE, "rotating_plate.json")))
    else:
        n = int(scene[3:])
        cfg = json.load(open(os.path.join(HERE, "box.json")))
        L = float(open(os.path.join(SCENES, f"box_{n}.L")).read())
        cfg["domain"] = {"min": [-0.001, -0.001, -0.001], "max": [L + 0.001, L + 0.001, 0.101]}
        for w in cfg["walls"]:
            if w["name"] == "x1":
                w["point"] = [L, 0, 0]
            if w["name"] == "y1":
                w["point"] = [0, L, 0]
        cfg["particles"][0]["file"] = f"scenes/box_{n}.data"
    for w in cfg["walls"]:
        if "file" in w:
            w["file"] = os.path.join(HERE, w["file"])
    for p in cfg["particles"]:
        p["file"] = os.path.join(HERE, p["file"])
    if variant == "default":
        # granula's own defaults: exact-restitution Tsuji damping, length-preserving spring rotation.
        for e in cfg["pipeline"]:
            if e["plugin"] == "contact.hertz_mindlin":
                e["params"].pop("damping", None)
                e["params"].pop("tangential_spring", None)
    if variant == "analytic_disc" and scene == "rot":
        for w in cfg["walls"]:
            if w["name"] == "plate":
                w.clear()
                w.update({"name": "plate", "type": "disc", "center": [0, 0, 0], "normal": [0, 0, 1], "radius": 0.155,
                          "material": "pellet",
                          "motion": {"rotation": {"axis_point": [0, 0, 0], "axis": [0, 0, 1], "rpm": 300}}})
    if variant in ("liquid_idle", "wet"):
        # The peer physics plus the liquid plugins: with no liquid anywhere
        # (liquid_idle: what a dry scene pays for having them in its pipeline)
        # or with the paper's water film on every particle (wet).
        liquid = 1e-10 if variant == "wet" else 0.0  # m^3 per pellet: a film of ~1.8 um
        cfg["pipeline"] += [
            {"plugin": "liquid.bridges", "params": {"contact_angle": 28.65, "initial_liquid_volume": liquid}},
            {"plugin": "liquid.capillary_israelachvili", "params": {"surface_tension": 0.07575, "contact_angle": 28.65}},
            {"plugin": "liquid.viscous_lubrication", "params": {"viscosity": 1.01e-3}},
        ]
    if variant == "spray":
        # The wet pipeline on a dry bed, plus the paper's spray: 400,000 droplets/s
        # of 0.2 mm water at 35 m/s in a 60-degree cone from a horizontal nozzle at
        # r = 0.10 m, z = 0.03 m, pointing in the plate's sense of rotation, with
        # gravity and drag in still air (shared/PHYSICS.md, Droplets). The row's
        # "spray share" is the droplet phase's share of the wall time.
        water = {"name": "water", "density": 1000, "surface_tension": 0.07575, "viscosity": 1.01e-3,
                 "contact_angle": 28.65}
        cfg["liquids"] = [water]
        cfg["pipeline"] += [
            {"plugin": "gas.uniform", "params": {"velocity": [0, 0, 0], "pressure_gradient": [0, 0, 0],
                                                 "density": 1.18, "viscosity": 1.7894e-5}},
            {"plugin": "liquid.bridges", "params": {"contact_angle": 28.65}},
            {"plugin": "liquid.capillary_israelachvili", "params": {"surface_tension": 0.07575, "contact_angle": 28.65}},
            {"plugin": "liquid.viscous_lubrication", "params": {"viscosity": 1.01e-3}},
            {"plugin": "source.droplet_nozzle",
             "params": {"position": [0.10, 0, 0.03], "axis": [0, 1, 0], "cone_angle": 60, "droplet_diameter": 2e-4,
                        "speed": 35, "droplet_rate": 400000, "liquid": "water", "gas": "gas.uniform"}},
        ]
    path = os.path.join(work, f"{scene}_{variant}.json")
    json.dump(cfg, open(path, "w"), indent=1)
    return path


def run_granula(scene, variant, threads, work):
    cfg = granula_config(scene, variant, work)
    out = os.path.join(work, f"g_{scene}_{variant}_{threads}")
    shutil.rmtree(out, ignore_errors=True)
    usage = out + ".usage"
    sh(["/usr/bin/time", "-v", "-o", usage, GRANULA, "run", cfg, "--out", out, "--threads", str(threads), "--quiet"])
    s = json.load(open(os.path.join(out, "summary.json")))
    rows = list(csv.DictReader(open(os.path.join(out, "timeseries.csv"))))
    last = rows[-1]
    n = float(last["n_particles"])
    return {"rate": s["particle_steps_per_s"] / 1e6, "rss": peak_rss_mib(usage), "n": int(n),
            "ke": float(last["kinetic_energy"]), "cpp": 2.0 * float(last["n_contacts"]) / n,
            "rebuilds": s["neighbor_rebuilds"], "wall_rebuilds": s["wall_candidate_rebuilds"],
            # liquid bridges per particle at the end (wet variants), beside contacts
            "bpp": float(last["n_bridges"]) / n if "n_bridges" in last else 0.0,
            # the droplet phase's share of the wall time (spray variant)
            "spray_share": s["plugins"].get("source.droplet_nozzle", {}).get("wall_time_share", ""),
            "droplets": float(last["n_droplets"]) if "n_droplets" in last else ""}


def run_liggghts(scene, ranks, work):
    deck = os.path.join(SHARED, "liggghts", "in.rotplate" if scene == "rot" else "in.box")
    args = ["liggghts", "-in", deck, "-var", "scn", SCENES, "-log", "none"]
    if scene != "rot":
        args += ["-var", "N", scene[3:]]
    if ranks > 1:
        args = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks)] + args
    usage = os.path.join(work, f"l_{scene}_{ranks}.usage")
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_btl_vader_single_copy_mechanism="none")
    p = sh(["/usr/bin/time", "-v", "-o", usage] + args, cwd=os.path.join(SHARED), env=env)
    text = p.stdout
    timed = text.split("BENCH_START", 1)[1]
    m = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", timed)
    loop, steps, atoms = float(m.group(1)), int(m.group(3)), int(m.group(4))
    # last thermo row of the timed run: step atoms ke ... c_cn
    thermo = [l.split() for l in timed.splitlines() if re.match(r"^\s*\d+\s+\d+\s", l)]
    last = thermo[-1]
    return {"rate": steps * atoms / loop / 1e6, "rss": peak_rss_mib(usage), "n": int(last[1]),
            "ke": float(last[2]), "cpp": float(last[-1])}


# Same physics: the particle count exactly, and at the end of the timed window
# kinetic energy within 10 % and contacts per particle within 15 % of the peer's.
# Two chaotic granular runs never agree particle by particle; these bulk
# measures differ by a few percent between repeats of one code (different
# summation orders with 2 ranks), and by far more if a force law or a wall were
# different.
KE_TOLERANCE, CONTACTS_TOLERANCE = 0.10, 0.15


def same_physics(peer, ours):
    if peer["n"] != ours["n"]:
        return f"NO (particles {ours['n']} vs {peer['n']})"
    dke = abs(ours["ke"] - peer["ke"]) / abs(peer["ke"])
    dcpp = abs(ours["cpp"] - peer["cpp"]) / max(peer["cpp"], 1e-12)
    if dke > KE_TOLERANCE or dcpp > CONTACTS_TOLERANCE:
        return f"NO (KE {dke:.1%}, contacts {dcpp:.1%} off)"
    return f"yes (KE {dke:.1%}, contacts {dcpp:.1%})"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--scenes", default="rot,box8139,box32556,box130224")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--tag", default="bench", help="results go to bench/results/<tag>.csv and <tag>.md")
    ap.add_argument("--variants", default="peer,default",
                    help="granula variants: peer, default, analytic_disc, liquid_idle (peer + liquid plugins, no liquid), "
                         "wet (peer + liquid plugins, a water film on every particle), "
                         "spray (peer + liquid plugins on a dry bed + the paper's droplet nozzle in still air)")
    args = ap.parse_args()
    ensure_tools()
    os.makedirs(RESULTS, exist_ok=True)
    work = tempfile.mkdtemp(prefix="granula_bench_")
    rows = []
    for scene in args.scenes.split(","):
        for threads in [int(t) for t in args.threads.split(",")]:
            samples = {"liggghts": []}
            variants = args.variants.split(",")
            if scene != "rot":
                variants = [v for v in variants if v != "analytic_disc"]
            for v in variants:
                samples[v] = []
            for rep in range(args.repeats):
                # alternate the codes so that drift of the shared machine hits both alike
                for code in (["liggghts"] + variants) if rep % 2 == 0 else (variants + ["liggghts"]):
                    t0 = time.time()
                    r = run_liggghts(scene, threads, work) if code == "liggghts" else run_granula(scene, code, threads, work)
                    samples[code].append(r)
                    print(f"  {scene} {threads}t {code:14s} rep {rep}: {r['rate']:.2f} M particle-steps/s, "
                          f"{r['rss']:.0f} MiB, KE {r['ke']:.6g} J, contacts/particle {r['cpp']:.3f} "
                          f"({time.time() - t0:.0f} s)", flush=True)
            ref = statistics.median(s["rate"] for s in samples["liggghts"])
            dry = statistics.median(s["rate"] for s in samples["peer"]) if samples.get("peer") else None
            peer_end = samples["liggghts"][-1]
            for code, ss in samples.items():
                med = statistics.median(s["rate"] for s in ss)
                # Only the peer-physics variants must match LIGGGHTS; `default` is
                # granula's own damping and spring rule, the liquid ones are wet.
                same = same_physics(peer_end, ss[-1]) if code in ("peer", "analytic_disc") else "n/a"
                rows.append({"scene": scene, "threads": threads, "code": code,
                             "median_Mps": round(med, 3), "best_Mps": round(max(s["rate"] for s in ss), 3),
                             "ratio_vs_liggghts": round(med / ref, 3),
                             "peak_rss_MiB": round(max(s["rss"] for s in ss), 1),
                             "n_end": ss[-1]["n"], "ke_end_J": ss[-1]["ke"], "contacts_per_particle": round(ss[-1]["cpp"], 3),
                             "neighbor_rebuilds": ss[-1].get("rebuilds", ""), "wall_rebuilds": ss[-1].get("wall_rebuilds", ""),
                             "bridges_per_particle": round(ss[-1].get("bpp", 0.0), 3),
                             # cost per particle-step relative to the dry peer-physics run (liquid variants)
                             "cost_vs_dry": round(dry / med, 3) if dry and code in ("liquid_idle", "wet", "spray") else "",
                             "spray_share": round(ss[-1]["spray_share"], 4) if ss[-1].get("spray_share") != "" and "spray_share" in ss[-1] else "",
                             "droplets_in_flight": ss[-1].get("droplets", ""),
                             "same_physics": same})
    stamp = time.strftime("%Y-%m-%d")
    csv_path = os.path.join(RESULTS, f"{args.tag}.csv")
    with open(csv_path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    md = [f"# granula vs LIGGGHTS 3.8.0 ({stamp}, {args.repeats} interleaved repeats, medians)", "",
          "| scene | threads/ranks | code | M particle-steps/s (median) | best | ratio vs LIGGGHTS | peak RSS MiB | particles at end | KE at end (J) | contacts/particle | bridges/particle | cost vs dry | spray share (droplets in flight) | rebuilds (list / wall) | same physics |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        md.append(f"| {r['scene']} | {r['threads']} | {r['code']} | {r['median_Mps']} | {r['best_Mps']} | {r['ratio_vs_liggghts']} | "
                  f"{r['peak_rss_MiB']} | {r['n_end']} | {r['ke_end_J']:.6g} | {r['contacts_per_particle']} | "
                  f"{r['bridges_per_particle'] or ''} | {r['cost_vs_dry']} | "
                  f"{(str(r['spray_share']) + ' (' + str(int(r['droplets_in_flight'])) + ')') if r['spray_share'] != '' else ''} | "
                  f"{r['neighbor_rebuilds']} / {r['wall_rebuilds']} | {r['same_physics']} |")
    open(os.path.join(RESULTS, f"{args.tag}.md"), "w").write("\n".join(md) + "\n")
    print("\n".join(md))
    print(f"\nwritten: {csv_path} and {args.tag}.md")


if __name__ == "__main__":
    main()
