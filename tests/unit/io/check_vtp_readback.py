#!/usr/bin/python3
"""Exact read-back test for sphase's .vtp/.pvd writer.

Runs sphase_vtp_fixture into a scratch directory, reads its files with VTK's own
vtkXMLPolyDataReader and compares every point coordinate, point array, vertex cell and the
TimeValue field bit for bit against values recomputed here (keep in sync with vtp_fixture.cpp).
Also parses the .pvd with xml.etree. Exits non-zero on any difference.

Usage: /usr/bin/python3 check_vtp_readback.py PATH_TO_sphase_vtp_fixture [OUTPUT_DIR]
"""
import math
import os
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import numpy as np

try:
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
except ImportError as error:  # an environment problem, but never a silent pass
    sys.exit(f"check_vtp_readback: VTK python module not available ({error}); "
             "run with /usr/bin/python3 (python3-vtk9)")

POINTS_2D, POINTS_3D = 11, 5
TIME_2D, TIME_3D, TIME_EMPTY = 0.1, 1.0 / 3.0, 1e-300
INT64_MIN, INT64_MAX = -(2**63), 2**63 - 1


def coordinate(i, axis):
    x = float(i)
    return [x * 0.25 - 1.0, -(x * x) * 0.125, x * 1e10 + 0.5][axis]


def scalar(i):
    special = [1e-300, -3.5, 0.0, -0.0, 5e-324, 1.7976931348623157e308, 1.0 / 3.0]
    return special[i] if i < len(special) else float(i) * 0.1


def special_value(i):
    values = [math.nan, math.inf, -math.inf, -0.0, 2.2250738585072014e-308]
    return values[i % len(values)]


def vector_component(i, component):
    return float(i + 1) / float(component + 3)


def int32_value(i):
    special = [-2147483648, 2147483647, 0, -1, 42]
    return special[i] if i < len(special) else i * 1000 - 7


def int64_value(i):
    special = [123456789012, INT64_MIN, INT64_MAX, -1, 0]
    return special[i] if i < len(special) else i * 123456789012


def expected_file(n, dim):
    """(points as n x 3, {array name: (dtype, n x components array)})"""
    points = np.array([[coordinate(i, d) if d < dim else 0.0 for d in range(3)] for i in range(n)],
                      dtype=np.float64).reshape(n, 3)
    planar = np.array([[vector_component(i, 0), vector_component(i, 1), 0.0] for i in range(n)],
                      dtype=np.float64).reshape(n, 3)
    spatial = np.array([[vector_component(i, c) for c in range(3)] for i in range(n)],
                       dtype=np.float64).reshape(n, 3)
    arrays = {
        "density": np.array([scalar(i) for i in range(n)], dtype=np.float64),
        "phase": np.array([int32_value(i) for i in range(n)], dtype=np.int32),
        "id": np.array([int64_value(i) for i in range(n)], dtype=np.int64),
    }
    if dim == 2:
        arrays["velocity"] = planar
    else:
        arrays["velocity"] = spatial
        arrays["planar velocity"] = planar
        arrays["weird <&\"'> name"] = np.array([special_value(i) for i in range(n)], dtype=np.float64)
    return points, arrays


class Checker:
    def __init__(self):
        self.failures = []
        self.checks = 0

    def require(self, condition, message):
        self.checks += 1
        if not condition:
            self.failures.append(message)
            print("FAIL:", message)

    def same_bits(self, actual, expected, what):
        """Bit-for-bit equality (distinguishes -0.0 from 0.0, matches NaN with NaN)."""
        actual = np.asarray(actual)
        expected = np.asarray(expected)
        if actual.shape != expected.shape:
            self.require(False, f"{what}: shape {actual.shape} != expected {expected.shape}")
            return
        if actual.dtype != expected.dtype:
            self.require(False, f"{what}: dtype {actual.dtype} != expected {expected.dtype}")
            return
        view = np.uint64 if expected.dtype.itemsize == 8 else np.uint32
        equal = actual.view(view) == expected.view(view)
        bad = np.argwhere(~equal)
        self.require(bool(np.all(equal)),
                     f"{what}: {len(bad)} value(s) differ, first at {bad[0].tolist() if len(bad) else None}: "
                     f"got {actual.reshape(-1)[:8]} expected {expected.reshape(-1)[:8]}")


def read_polydata(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    if reader.GetErrorCode() != 0:
        raise RuntimeError(f"VTK reader error {reader.GetErrorCode()} on {path}")
    return reader.GetOutput()


def check_vtp(checker, path, n, dim, time):
    name = os.path.basename(path)
    checker.require(os.path.isfile(path), f"{name}: missing")
    poly = read_polydata(path)
    checker.require(poly.GetNumberOfPoints() == n, f"{name}: {poly.GetNumberOfPoints()} points, expected {n}")
    checker.require(poly.GetNumberOfVerts() == n, f"{name}: {poly.GetNumberOfVerts()} verts, expected {n}")
    checker.require(poly.GetNumberOfCells() == n, f"{name}: {poly.GetNumberOfCells()} cells, expected {n}")
    expected_points, expected_arrays = expected_file(n, dim)

    if n > 0:
        checker.same_bits(vtk_to_numpy(poly.GetPoints().GetData()), expected_points, f"{name}: points")
        verts = poly.GetVerts()
        checker.same_bits(vtk_to_numpy(verts.GetConnectivityArray()).astype(np.int64),
                          np.arange(n, dtype=np.int64), f"{name}: vertex connectivity")
        checker.same_bits(vtk_to_numpy(verts.GetOffsetsArray()).astype(np.int64),
                          np.arange(n + 1, dtype=np.int64), f"{name}: vertex offsets")

    point_data = poly.GetPointData()
    names = sorted(point_data.GetArrayName(k) for k in range(point_data.GetNumberOfArrays()))
    if n == 0:  # the empty fixture declares density (1 component) and velocity (2, padded to 3)
        checker.require(names == ["density", "velocity"], f"{name}: point arrays {names}")
        for array_name, components in (("density", 1), ("velocity", 3)):
            array = point_data.GetArray(array_name)
            if array is not None:
                checker.require(array.GetNumberOfTuples() == 0 and array.GetNumberOfComponents() == components,
                                f"{name}: '{array_name}' has {array.GetNumberOfTuples()} tuples of "
                                f"{array.GetNumberOfComponents()} components")
    else:
        checker.require(names == sorted(expected_arrays), f"{name}: point arrays {names}, expected {sorted(expected_arrays)}")
        for array_name, expected in expected_arrays.items():
            array = point_data.GetArray(array_name)
            checker.require(array is not None, f"{name}: array '{array_name}' missing")
            if array is None:
                continue
            components = 1 if expected.ndim == 1 else expected.shape[1]
            checker.require(array.GetNumberOfComponents() == components,
                            f"{name}: '{array_name}' has {array.GetNumberOfComponents()} components, expected {components}")
            checker.same_bits(vtk_to_numpy(array), expected, f"{name}: array '{array_name}'")

    field = poly.GetFieldData().GetArray("TimeValue")
    checker.require(field is not None, f"{name}: no TimeValue field data")
    if field is not None:
        checker.require(field.GetNumberOfTuples() == 1, f"{name}: TimeValue has {field.GetNumberOfTuples()} tuples")
        checker.same_bits(vtk_to_numpy(field).astype(np.float64).reshape(-1), np.array([time]),
                          f"{name}: TimeValue")
        checker.require(vtk_to_numpy(field).dtype == np.float64, f"{name}: TimeValue is not Float64")


def check_pvd(checker, directory):
    path = os.path.join(directory, "series.pvd")
    root = ET.parse(path).getroot()
    checker.require(root.tag == "VTKFile" and root.get("type") == "Collection", "series.pvd: not a VTK collection")
    datasets = root.findall("./Collection/DataSet")
    listed = [(float(d.get("timestep")), d.get("file")) for d in datasets]
    expected = [(TIME_EMPTY, "empty.vtp"), (TIME_2D, "fixture_2d.vtp"), (TIME_3D, "fixture_3d.vtp")]
    checker.require(listed == expected, f"series.pvd lists {listed}, expected {expected}")
    for _, file in listed:
        checker.require(os.path.isfile(os.path.join(directory, file)), f"series.pvd: listed file {file} missing")


def main():
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    fixture = sys.argv[1]
    with tempfile.TemporaryDirectory(prefix="sphase_vtp_readback_") as scratch:
        directory = sys.argv[2] if len(sys.argv) == 3 else scratch
        subprocess.run([fixture, directory], check=True)
        leftovers = [f for f in os.listdir(directory) if ".tmp." in f]
        checker = Checker()
        checker.require(not leftovers, f"temporary files left behind: {leftovers}")
        check_vtp(checker, os.path.join(directory, "fixture_2d.vtp"), POINTS_2D, 2, TIME_2D)
        check_vtp(checker, os.path.join(directory, "fixture_3d.vtp"), POINTS_3D, 3, TIME_3D)
        check_vtp(checker, os.path.join(directory, "empty.vtp"), 0, 3, TIME_EMPTY)
        check_pvd(checker, directory)
    if checker.failures:
        print(f"check_vtp_readback: {len(checker.failures)} of {checker.checks} checks FAILED")
        return 1
    print(f"check_vtp_readback: all {checker.checks} checks passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
