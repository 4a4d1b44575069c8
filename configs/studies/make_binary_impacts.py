#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes binary_impacts_particles.csv: 500 identical head-on impacts.

Pairs of the paper's pellets (r = 2.1 mm) on a 20 x 25 grid in the plane z = 0,
10 mm apart (far beyond any contact range, so the pairs never meet each
other), each pair's spheres 20 um apart along x and approaching at 1 m/s each
(2 m/s relative). Every pair is the same impact, so the run's kinetic energy
before and after gives the restitution of one (e = sqrt(KE_end / KE_start)),
and 1000 spheres make the time-step study's wall time measurable.

    python3 configs/studies/make_binary_impacts.py
"""
import os

RADIUS = 2.1e-3
GAP = 20e-6
SPEED = 1.0  # of each sphere; 2 m/s relative
SPACING = 0.01
NX, NY = 20, 25


def main():
    path = os.path.join(os.path.dirname(os.path.abspath(__file__)), "binary_impacts_particles.csv")
    rows = ["x,y,z,vx,vy,vz,radius"]
    half = RADIUS + GAP / 2
    for a in range(NX):
        for b in range(NY):
            cx, cy = (a - (NX - 1) / 2) * SPACING, (b - (NY - 1) / 2) * SPACING
            rows.append(f"{cx - half:.9g},{cy:.9g},0,{SPEED:g},0,0,{RADIUS:g}")
            rows.append(f"{cx + half:.9g},{cy:.9g},0,{-SPEED:g},0,0,{RADIUS:g}")
    with open(path, "w") as f:
        f.write("\n".join(rows) + "\n")


if __name__ == "__main__":
    main()
