#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Writes chamber_wall.stl, the rotor granulator's chamber wall as a mesh.

The wall is a vertical cylinder of radius 0.137 m from z = -0.005 to 0.4 m
(shared/PHYSICS.md, "Apparatus geometry"), divided into cells that hold the
liquid droplets bring (the paper's wall grid cells, Eqs. 14, 21, 29): 96
segments around (9 mm wide) and rings 1 cm high up to z = 0.1 m,
where the spray and the bed are, then 5 cm rings to the top. Vertices lie on
the radius; the flat facets sit R (1 - cos(pi/96)) = 0.07 mm inside it.

Usage: make_chamber_wall.py [OUT.stl]   (binary STL; default beside this file)
"""
import math
import os
import struct
import sys

RADIUS = 0.137
SEGMENTS = 96
Z_BOTTOM, Z_FINE, Z_TOP = -0.005, 0.1, 0.4


def rings():
    z = [Z_BOTTOM]
    while z[-1] < Z_FINE - 1e-12:
        z.append(min(Z_FINE, round(z[-1] + 0.01, 6)))
    while z[-1] < Z_TOP - 1e-12:
        z.append(min(Z_TOP, round(z[-1] + 0.05, 6)))
    return z


def triangles():
    zs = rings()
    pts = [(RADIUS * math.cos(2 * math.pi * k / SEGMENTS), RADIUS * math.sin(2 * math.pi * k / SEGMENTS))
           for k in range(SEGMENTS)]
    for a, b in zip(zs[:-1], zs[1:]):
        for k in range(SEGMENTS):
            (x0, y0), (x1, y1) = pts[k], pts[(k + 1) % SEGMENTS]
            # Inward-facing normals (the particles are inside).
            yield (x0, y0, a), (x1, y1, b), (x1, y1, a)
            yield (x0, y0, a), (x0, y0, b), (x1, y1, b)


def normal(p, q, r):
    u = [q[i] - p[i] for i in range(3)]
    v = [r[i] - p[i] for i in range(3)]
    n = [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]]
    length = math.sqrt(sum(c * c for c in n))
    return [c / length for c in n]


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "chamber_wall.stl")
    tris = list(triangles())
    with open(out, "wb") as f:
        f.write(b"granula rotor granulator chamber wall, r = 0.137 m".ljust(80, b" "))
        f.write(struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<3f", *normal(*t)))
            for p in t:
                f.write(struct.pack("<3f", *p))
            f.write(struct.pack("<H", 0))
    print(f"{out}: {len(tris)} triangles")


if __name__ == "__main__":
    main()
