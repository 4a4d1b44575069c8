#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Draws a granula (r, z) gas-field file: u_z, u_theta, and the in-plane speed
with streamlines of (u_r, u_z).

  /usr/bin/python3 plot_field.py [FIELD_CSV] [OUT_PNG]

Defaults: rotor_gas_field.csv beside this script, and
docs/images/rotor_gas_field.png in the repository. Uses Debian's
python3-matplotlib (apt-get install python3-matplotlib).
"""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))


def read_field(path):
    comments, rows, header = [], [], None
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            if line.startswith("#"):
                comments.append(line[1:].strip())
            elif header is None:
                header = line.split(",")
            else:
                rows.append([float(v) for v in line.split(",")])
    data = np.array(rows)
    r, z = np.unique(data[:, 0]), np.unique(data[:, 1])
    if len(r) * len(z) != len(data):
        sys.exit(f"{path}: not a full tensor grid ({len(data)} rows, {len(r)} r x {len(z)} z)")
    fields = {name: data[:, k].reshape(len(z), len(r)) for k, name in enumerate(header)}
    return r, z, fields, comments


def to_uniform(r, z, f, n_r=70, n_z=200):
    """Bilinear resampling onto a uniform grid (streamplot needs one)."""
    ru, zu = np.linspace(r[0], r[-1], n_r), np.linspace(z[0], z[-1], n_z)
    along_r = np.array([np.interp(ru, r, row) for row in f])
    return ru, zu, np.array([np.interp(zu, z, col) for col in along_r.T]).T


def main():
    field = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "rotor_gas_field.csv")
    out = sys.argv[2] if len(sys.argv) > 2 else os.path.normpath(os.path.join(HERE, "..", "..", "..", "docs", "images",
                                                                               "rotor_gas_field.png"))
    r, z, f, comments = read_field(field)
    mm_r, mm_z = 1e3 * r, 1e3 * z
    speed = np.hypot(f["u_r"], f["u_z"])

    fig, axes = plt.subplots(1, 4, figsize=(15, 7.8), constrained_layout=True,
                             gridspec_kw={"width_ratios": [1, 1, 1, 1.25]})
    panels = [
        (f["u_z"], "RdBu_r", "axial velocity $u_z$ (m/s)", True),
        (f["u_theta"], "viridis", r"swirl $u_\theta$ (m/s)", False),
        (speed, "magma", r"in-plane speed $\sqrt{u_r^2 + u_z^2}$ (m/s), streamlines", False),
    ]
    for ax, (values, cmap, title, centred) in zip(axes, panels):
        kw = {}
        if centred:
            lim = np.abs(values).max()
            kw = {"vmin": -lim, "vmax": lim}
        mesh = ax.pcolormesh(mm_r, mm_z, values, cmap=cmap, shading="gouraud", **kw)
        fig.colorbar(mesh, ax=ax, shrink=0.8)
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("r (mm)")
        ax.set_aspect("equal")
        ax.axvline(134, color="0.6", lw=0.6, ls=":")
    ru, zu, ur = to_uniform(r, z, f["u_r"])
    _, _, uz = to_uniform(r, z, f["u_z"])
    axes[2].streamplot(1e3 * ru, 1e3 * zu, ur, uz, color="w", density=1.4, linewidth=0.6, arrowsize=0.7)
    axes[2].set_xlim(mm_r[0], mm_r[-1])
    axes[2].set_ylim(mm_z[0], mm_z[-1])
    axes[0].set_ylabel("z (mm) above the rotor")

    # Zoom on the gap and the rotor's rim: swirl colours, (u_r, u_z) arrows.
    ax = axes[3]
    sel_r, sel_z = r >= 0.112, z <= 0.02
    mesh = ax.pcolormesh(mm_r[sel_r], mm_z[sel_z], f["u_theta"][np.ix_(sel_z, sel_r)], cmap="viridis",
                         shading="gouraud")
    fig.colorbar(mesh, ax=ax, shrink=0.8)
    step_r = max(1, sel_r.sum() // 18)
    qr = np.where(sel_r)[0][::step_r]
    qz = np.where(sel_z)[0]
    ax.quiver(mm_r[qr][None, :].repeat(len(qz), 0), mm_z[qz][:, None].repeat(len(qr), 1),
              f["u_r"][np.ix_(qz, qr)], f["u_z"][np.ix_(qz, qr)], color="w", scale=250, width=0.005)
    ax.set_title(r"near the gap: $u_\theta$ (m/s), arrows $(u_r, u_z)$", fontsize=10)
    ax.set_xlabel("r (mm)")
    ax.set_aspect("equal")
    ax.axvline(134, color="0.8", lw=0.6, ls=":")
    source = next((c for c in comments if c.startswith("flux:")), "")
    fig.suptitle("Rotor granulator gas field, wedge mid-plane (rotor r < 134 mm at z = 0, 300 rpm; "
                 "gap 134 to 137 mm)\n" + source, fontsize=9)
    os.makedirs(os.path.dirname(os.path.abspath(out)), exist_ok=True)
    fig.savefig(out, dpi=80)
    print(f"plot_field.py: wrote {out}")


if __name__ == "__main__":
    main()
