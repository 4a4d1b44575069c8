#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Reads writer.vtk's files with VTK's own XML reader (what ParaView uses).

Runs the round-trip and speed cases of writer_vtk_test (which write the files
and check them against the input with the test's own parser), then loads every
.vtp with vtkXMLPolyDataReader: it must read without error, the binary and the
ascii file of a frame must give identical arrays and cells, and the counts must
be those the synthetic scene has. Usage: vtk_reader_check.py <writer_vtk_test> <an output folder of its own>
"""
import os
import subprocess
import sys

import vtk


def read(path):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode() != 0:
        sys.exit(f"{path}: VTK reader error code {reader.GetErrorCode()}")
    return reader.GetOutput()


def content(pd):
    """Every array (point and cell data, points, cells) as a flat list."""
    out = {}
    for kind, data in (("point", pd.GetPointData()), ("cell", pd.GetCellData())):
        for k in range(data.GetNumberOfArrays()):
            a = data.GetArray(k)
            out[f"{kind}/{a.GetName()}"] = [a.GetComponent(t, c) for t in range(a.GetNumberOfTuples())
                                            for c in range(a.GetNumberOfComponents())]
    out["points"] = [pd.GetPoint(t)[c] for t in range(pd.GetNumberOfPoints()) for c in range(3)]
    out["cells"] = [[pd.GetCell(c).GetPointId(k) for k in range(pd.GetCell(c).GetNumberOfPoints())]
                    for c in range(pd.GetNumberOfCells())]
    return out


def same(a, b):
    # -0.0 == 0.0 in Python; compare the text of the repr to keep the sign.
    return len(a) == len(b) and all(repr(x) == repr(y) for x, y in zip(a, b))


def main():
    test, out = sys.argv[1], sys.argv[2]
    env = dict(os.environ, GRANULA_WRITER_TEST_OUT=out)
    subprocess.run([test, "--gtest_filter=Encodings/*:*130k*"], check=True, stdout=subprocess.DEVNULL, env=env)
    expected = {"particles": (5, 5, 0), "walls": (7, 0, 3)}
    checked = 0
    for name in sorted(os.listdir(os.path.join(out, "vtk_round_trip_binary", "vtk"))):
        if not name.endswith(".vtp"):
            continue
        binary = read(os.path.join(out, "vtk_round_trip_binary", "vtk", name))
        ascii_ = read(os.path.join(out, "vtk_round_trip_ascii", "vtk", name))
        counts = (binary.GetNumberOfPoints(), binary.GetNumberOfVerts(), binary.GetNumberOfPolys())
        if counts != expected[name.split("_")[0]]:
            sys.exit(f"{name}: points, verts, polys = {counts}, expected {expected[name.split('_')[0]]}")
        b, a = content(binary), content(ascii_)
        if b.keys() != a.keys():
            sys.exit(f"{name}: arrays differ between encodings: {sorted(b)} vs {sorted(a)}")
        for key in b:
            if not same(b[key], a[key]):
                sys.exit(f"{name}: {key} differs between encodings: {b[key]} vs {a[key]}")
        checked += 1
    big = read(os.path.join(out, "vtk_speed", "vtk", "particles_000000.vtp"))
    ids = big.GetPointData().GetArray("id")
    if big.GetNumberOfPoints() != 130000 or big.GetNumberOfVerts() != 130000 or ids.GetValue(129999) != 129999:
        sys.exit("130k-particle file: wrong counts or ids")
    if checked != 4:
        sys.exit(f"expected 4 frame files, checked {checked}")
    print(f"VTK {vtk.vtkVersion.GetVTKVersion()} read {checked} frames in both encodings and the 130k file")


if __name__ == "__main__":
    main()
