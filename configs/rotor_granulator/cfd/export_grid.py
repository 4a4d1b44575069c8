#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Helpers of run_case.sh (python3 standard library only).

  export_grid.py hash CASE_DIR
      The case hash: FNV-1a 64 over the files under system/, constant/ and 0/
      (README.md, "Case hash"); the gas.openfoam plugin computes the same.
  export_grid.py points WORK_DIR
      Writes WORK_DIR/system/samplePoints from WORK_DIR/system/sampleGrid.
  export_grid.py convert WORK_DIR OUT_FILE --hash HEX --case DIR [--resolution F]
      Checks the run (converged, inflow = outflow), reads the sampled CSV,
      checks that every grid point came back in order, and writes granula's
      (r, z) grid file.
"""
import argparse
import glob
import math
import os
import re
import sys

HEADER = "r,z,u_r,u_theta,u_z,dp_dr,dp_dz"
FNV_OFFSET = 0xCBF29CE484222325
FNV_PRIME = 0x100000001B3
HASHED_DIRS = ("0", "constant", "system")
WEDGE_HALF_ANGLE = math.radians(2.5)


class ExportError(Exception):
    pass


# --- case hash -----------------------------------------------------------------

def fnv1a64(data, h):
    for byte in data:
        h = ((h ^ byte) * FNV_PRIME) & 0xFFFFFFFFFFFFFFFF
    return h


def case_files(case_dir):
    """Regular files under the hashed folders, as sorted '/'-separated relative paths."""
    files = []
    for top in HASHED_DIRS:
        root = os.path.join(case_dir, top)
        for dirpath, _dirs, names in os.walk(root):
            for name in names:
                full = os.path.join(dirpath, name)
                if os.path.isfile(full):
                    files.append(os.path.relpath(full, case_dir).replace(os.sep, "/"))
    return sorted(files, key=lambda p: p.encode("utf-8"))


def case_hash(case_dir):
    """FNV-1a 64 of, per file in byte order of its path: path, NUL, size in decimal, NUL, contents."""
    files = case_files(case_dir)
    if not files:
        raise ExportError(f"{case_dir}: no files under system/, constant/ or 0/: not an OpenFOAM case")
    h = FNV_OFFSET
    for rel in files:
        with open(os.path.join(case_dir, rel), "rb") as f:
            data = f.read()
        h = fnv1a64(rel.encode("utf-8") + b"\0" + str(len(data)).encode("ascii") + b"\0", h)
        h = fnv1a64(data, h)
    return f"{h:016x}"


# --- the sample grid --------------------------------------------------------------

def strip_comments(text):
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    return re.sub(r"//[^\n]*", " ", text)


def read_axis(text, key, path):
    m = re.search(r"(?m)^\s*" + key + r"\s*\((.*?)\)\s*;", text, flags=re.S)
    if not m:
        raise ExportError(f"{path}: no '{key} ( (first last step) ... );' entry")
    values = []
    for seg in re.findall(r"\(([^()]*)\)", m.group(1)):
        first, last, step = (float(v) for v in seg.split())
        if step <= 0 or last < first:
            raise ExportError(f"{path}: {key} segment ({seg.strip()}) needs step > 0 and last >= first")
        n = int(round((last - first) / step))
        if abs(first + n * step - last) > 1e-9:
            raise ExportError(f"{path}: {key} segment ({seg.strip()}): (last - first) is not a multiple of step")
        values += [round(first + i * step, 9) for i in range(n + 1)]
    if any(b <= a for a, b in zip(values, values[1:])):
        raise ExportError(f"{path}: the {key} values are not strictly increasing")
    if len(values) < 2:
        raise ExportError(f"{path}: {key} needs at least two values")
    return values


def read_grid(work_dir):
    path = os.path.join(work_dir, "system", "sampleGrid")
    text = strip_comments(open(path).read())
    r, z = read_axis(text, "r", path), read_axis(text, "z", path)
    m = re.search(r"(?m)^\s*nudge\s+([^;\s]+)\s*;", text)
    nudge = float(m.group(1)) if m else 1e-6
    return r, z, nudge


def sample_points(r, z, nudge):
    """Points in file order (r fastest), nudged inside the boundary of the grid's box."""
    pts = []
    for zj in z:
        zs = min(max(zj, z[0] + nudge), z[-1] - nudge)
        for ri in r:
            pts.append((min(max(ri, r[0] + nudge), r[-1] - nudge), zs))
    return pts


def write_points(work_dir):
    r, z, nudge = read_grid(work_dir)
    lines = [f"    ({x!r} 0 {zz!r})" for x, zz in sample_points(r, z, nudge)]
    with open(os.path.join(work_dir, "system", "samplePoints"), "w") as f:
        f.write("// Written by export_grid.py from sampleGrid: %d x %d points.\n" % (len(r), len(z)))
        f.write("samplePoints\n(\n" + "\n".join(lines) + "\n);\n")


# --- reading the run --------------------------------------------------------------

def read_scalar(path, key):
    text = strip_comments(open(path).read())
    m = re.search(r"(?m)^\s*" + key + r"\s+([0-9.eE+-]+)\s*;", text)
    if not m:
        raise ExportError(f"{path}: no numeric '{key}' entry")
    return float(m.group(1))


def solver_summary(work_dir):
    log = os.path.join(work_dir, "log.simpleFoam")
    text = open(log).read()
    m = re.search(r"SIMPLE solution converged in (\d+) iterations", text)
    if not m:
        last = re.findall(r"(?m)^Time = (\S+)", text)
        raise ExportError(f"simpleFoam did not converge (residualControl not met after "
                          f"{last[-1] if last else 0} iterations); see {log}")
    clock = re.findall(r"ClockTime = ([0-9.eE+-]+) s", text)
    return int(m.group(1)), float(clock[-1]) if clock else float("nan")


def patch_flux(work_dir, name):
    """(sum of phi, patch area) from exportDict's surfaceFieldValue object `name` (per wedge)."""
    files = glob.glob(os.path.join(work_dir, "postProcessing", name, "*", "surfaceFieldValue.dat"))
    if not files:
        raise ExportError(f"{work_dir}/postProcessing/{name}: no surfaceFieldValue.dat (see log.export)")
    text = open(max(files, key=lambda p: float(os.path.basename(os.path.dirname(p))))).read()
    area = re.search(r"(?m)^# Area\s*:\s*(\S+)", text)
    values = [line.split() for line in text.splitlines() if line.strip() and not line.startswith("#")]
    if not area or not values:
        raise ExportError(f"postProcessing/{name}: no area or flux in surfaceFieldValue.dat")
    return float(values[-1][1]), float(area.group(1))


def read_samples(work_dir):
    files = glob.glob(os.path.join(work_dir, "postProcessing", "grid", "*", "rz_*.csv"))
    if not files:
        raise ExportError(f"{work_dir}/postProcessing/grid: no sampled CSV (see log.export)")
    path = max(files, key=lambda p: float(os.path.basename(os.path.dirname(p))))
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = [line.strip().split(",") for line in f if line.strip()]
    need = ["x", "y", "z", "Ux", "Uy", "Uz", "grad(p)x", "grad(p)z"]
    missing = [c for c in need if c not in header]
    if missing:
        raise ExportError(f"{path}: columns {missing} missing (found {header})")
    col = {c: header.index(c) for c in need}
    return path, [[float(row[col[c]]) for c in need] for row in rows]


# --- convert ---------------------------------------------------------------------

def gap_mean_uz(r, z0_rows, r_lo, r_hi):
    """Area-weighted mean of u_z over r_lo <= r <= r_hi (trapezoid rule in r dr)."""
    pts = [(ri, row[4]) for ri, row in zip(r, z0_rows) if r_lo - 1e-12 <= ri <= r_hi + 1e-12]
    num = sum(0.5 * (a[1] * a[0] + b[1] * b[0]) * (b[0] - a[0]) for a, b in zip(pts, pts[1:]))
    den = sum(0.5 * (a[0] + b[0]) * (b[0] - a[0]) for a, b in zip(pts, pts[1:]))
    return num / den


def display_path(path):
    """A path relative to its git checkout's root, else absolute (for the metadata)."""
    path = os.path.abspath(path)
    root = path
    while not os.path.exists(os.path.join(root, ".git")):
        parent = os.path.dirname(root)
        if parent == root:
            return path
        root = parent
    return os.path.relpath(path, root)


def fmt(v):
    return "0" if v == 0 else f"{v:.7g}"


def convert(work_dir, out_file, hash_hex, case_dir, resolution):
    iterations, clock = solver_summary(work_dir)
    phi_in, inlet_area = patch_flux(work_dir, "inletFlux")
    phi_out, _ = patch_flux(work_dir, "outletFlux")
    if phi_in >= 0 or abs(phi_in + phi_out) > 1e-5 * abs(phi_in):
        raise ExportError(f"inflow {-phi_in:.8g} and outflow {phi_out:.8g} m^3/s (per wedge) do not balance")

    transport = os.path.join(work_dir, "constant", "transportProperties")
    rho, mu = read_scalar(transport, "rho"), read_scalar(transport, "mu")
    geometry = os.path.join(work_dir, "system", "geometry")
    r_rotor, r_wall = read_scalar(geometry, "rRotor"), read_scalar(geometry, "rWall")

    r, z, nudge = read_grid(work_dir)
    expected = sample_points(r, z, nudge)
    csv_path, samples = read_samples(work_dir)
    if len(samples) != len(expected):
        got = {(round(s[0], 9), round(s[2], 9)) for s in samples}
        lost = [p for p in expected if (round(p[0], 9), round(p[1], 9)) not in got]
        raise ExportError(f"{csv_path}: {len(samples)} of {len(expected)} grid points came back "
                          f"(the cloud set drops points outside the mesh); first missing (x, z): "
                          f"{lost[:5]}")
    for k, (s, p) in enumerate(zip(samples, expected)):
        if abs(s[0] - p[0]) > 1e-9 or abs(s[1]) > 1e-12 or abs(s[2] - p[1]) > 1e-9:
            raise ExportError(f"{csv_path}: row {k + 1} is at ({s[0]}, {s[1]}, {s[2]}), "
                              f"expected ({p[0]}, 0, {p[1]}): points out of order")
        if not all(math.isfinite(v) for v in s):
            raise ExportError(f"{csv_path}: row {k + 1} has a non-finite value")

    nr = len(r)
    rows = []
    for k, s in enumerate(samples):
        ri, zj = r[k % nr], z[k // nr]
        u_r, u_t, u_z, dp_dr, dp_dz = s[3], s[4], s[5], rho * s[6], rho * s[7]
        if ri == 0.0:  # on the axis: zero by symmetry (OpenFOAM's value there is interpolation)
            u_r = u_t = dp_dr = 0.0
        rows.append((ri, zj, u_r, u_t, u_z, dp_dr, dp_dz))
    gap = gap_mean_uz(r, rows[:nr], r_rotor, r_wall)
    # Wedge -> full circle: 360/5 wedges, each of whose faces is tan(a)/a larger
    # than the true sector (blockMeshDict): pi/tan(a).
    full = math.pi / math.tan(WEDGE_HALF_ANGLE)

    rel_case = display_path(case_dir)
    lines = [
        "# granula gas field (r, z grid): rotor granulator, steady RANS, OpenFOAM v1912 simpleFoam k-epsilon",
        f"# case_hash: {hash_hex}",
        f"# made_by: run_case.sh (export_grid.py) from case {rel_case}, resolution {resolution}",
        f"# density: {rho:g} kg/m^3; viscosity: {mu:g} Pa s (constant/transportProperties); dp = rho grad(p/rho)",
        f"# converged: {iterations} iterations, {clock:g} s wall (serial)",
        f"# flux: in {-phi_in * full:.7g} m^3/s, out {phi_out * full:.7g} m^3/s (full circle); "
        f"mean u_z in the gap channel {-phi_in / inlet_area:.4g} m/s, at z = 0 on this grid {gap:.4g} m/s",
        f"# grid: {nr} x {len(z)} points, r in [{fmt(r[0])}, {fmt(r[-1])}] m, z in [{fmt(z[0])}, {fmt(z[-1])}] m "
        f"(system/sampleGrid), cellPoint-interpolated; boundary points sampled {nudge:g} m inside; "
        "on r = 0, u_r = u_theta = dp_dr = 0 by symmetry",
        HEADER,
    ]
    lines += [",".join(fmt(v) for v in row) for row in rows]
    tmp = out_file + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, out_file)
    print(f"export_grid.py: {out_file}: {nr} x {len(z)} points; {iterations} iterations, "
          f"{clock:g} s; inflow {-phi_in * full:.6g} m^3/s, outflow {phi_out * full:.6g} m^3/s; "
          f"gap u_z {-phi_in / inlet_area:.4g} m/s (channel), {gap:.4g} m/s (grid, z = 0)")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="cmd", required=True)
    sub.add_parser("hash").add_argument("case_dir")
    sub.add_parser("points").add_argument("work_dir")
    c = sub.add_parser("convert")
    c.add_argument("work_dir")
    c.add_argument("out_file")
    c.add_argument("--hash", required=True)
    c.add_argument("--case", required=True)
    c.add_argument("--resolution", default="1")
    a = ap.parse_args()
    try:
        if a.cmd == "hash":
            print(case_hash(a.case_dir))
        elif a.cmd == "points":
            write_points(a.work_dir)
        else:
            convert(a.work_dir, a.out_file, a.hash, a.case, a.resolution)
    except (ExportError, OSError, ValueError) as e:
        print(f"export_grid.py: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
