"""Runs the mesh-skeleton of two builds on the same meshes and compares what they write: the JSON
report (every field but the seconds), the skeleton and the segmented mesh (points and every
point and cell array). A refactoring that must not change behavior shows "same" on every mesh.

usage: /usr/bin/python3 CompareBuilds.py BUILD_A BUILD_B [--jobs N] MESH|DIR ... [-- ARG ...]
       BUILD_* are build trees (their bin/mesh-skeleton is run); a DIR stands for the meshes in
       it (.off .obj .ply .stl); the ARGs after "--" go to both mesh-skeletons (for example
       "-- --refine-boundaries"). Prints one line per mesh and a summary; asserts nothing, exits 0.
"""
import argparse
import concurrent.futures
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkObject
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

MESH_ENDINGS = (".off", ".obj", ".ply", ".stl")


def meshes(arguments):
    for argument in arguments:
        if os.path.isdir(argument):
            for name in sorted(os.listdir(argument)):
                if name.lower().endswith(MESH_ENDINGS):
                    yield os.path.join(argument, name)
        else:
            yield argument


def run(build, mesh, folder, extra):
    skeleton = os.path.join(folder, "skeleton.vtp")
    segmentation = os.path.join(folder, "segmentation.vtp")
    command = [os.path.join(build, "bin", "mesh-skeleton"), mesh, "--json", "--force", "-o",
               skeleton, "--segmentation", segmentation] + extra
    process = subprocess.run(command, capture_output=True, text=True, timeout=900)
    try:
        report = json.loads(process.stdout)
    except ValueError:
        report = {"unparsed": process.stdout}
    return process.returncode, report, skeleton, segmentation


def without_seconds(value):
    if isinstance(value, dict):
        return {k: without_seconds(v) for k, v in value.items() if "econds" not in k}
    if isinstance(value, list):
        return [without_seconds(v) for v in value]
    return value


def read(path):
    if not os.path.isfile(path):
        return None
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def arrays(data):
    """Every point and cell array and the points and connectivity, as numpy arrays by name."""
    result = {}
    if data.GetNumberOfPoints() > 0:
        result["points"] = vtk_to_numpy(data.GetPoints().GetData())
    for kind, attributes in (("point", data.GetPointData()), ("cell", data.GetCellData())):
        for i in range(attributes.GetNumberOfArrays()):
            array = attributes.GetArray(i)
            if array is not None:
                result[f"{kind} {array.GetName()}"] = vtk_to_numpy(array)
    for kind, cells in (("lines", data.GetLines()), ("polys", data.GetPolys())):
        if cells.GetNumberOfCells() > 0:
            result[kind] = vtk_to_numpy(cells.GetConnectivityArray())
    return result


def difference(a, b):
    """'' when equal, else what differs (largest absolute difference of a numeric array)."""
    if (a is None) != (b is None):
        return "only one written"
    if a is None:
        return ""
    first, second = arrays(a), arrays(b)
    if first.keys() != second.keys():
        return f"arrays {sorted(set(first) ^ set(second))}"
    differences = []
    for name in sorted(first):
        x, y = first[name], second[name]
        if x.shape != y.shape:
            differences.append(f"{name} shape {x.shape} vs {y.shape}")
        elif not np.array_equal(x, y, equal_nan=True):
            largest = np.nanmax(np.abs(x.astype(float) - y.astype(float)))
            differences.append(f"{name} max |diff| {largest:.3g}")
    return "; ".join(differences)


def compare(mesh, builds, extra):
    with tempfile.TemporaryDirectory() as folder_a, tempfile.TemporaryDirectory() as folder_b:
        status_a, report_a, skeleton_a, segmentation_a = run(builds[0], mesh, folder_a, extra)
        status_b, report_b, skeleton_b, segmentation_b = run(builds[1], mesh, folder_b, extra)
        notes = []
        if status_a != status_b:
            notes.append(f"exit {status_a} vs {status_b}")
        if without_seconds(report_a) != without_seconds(report_b):
            notes.append("report differs")
        for label, a, b in (("skeleton", skeleton_a, skeleton_b),
                            ("segmentation", segmentation_a, segmentation_b)):
            if status_a == 0 and status_b == 0:
                note = difference(read(a), read(b))
                if note:
                    notes.append(f"{label}: {note}")
        return mesh, status_a, notes


def main():
    # An empty skeleton (a mesh without one) is a file without points: the reader's complaint about
    # it is not a difference.
    vtkObject.GlobalWarningDisplayOff()
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build_a")
    parser.add_argument("build_b")
    parser.add_argument("meshes", nargs="+")
    parser.add_argument("--jobs", type=int, default=1)
    arguments = sys.argv[1:]
    split = arguments.index("--") if "--" in arguments else len(arguments)
    options = parser.parse_args(arguments[:split])
    options.extra = arguments[split + 1:]
    paths = list(meshes(options.meshes))
    same = 0
    with concurrent.futures.ThreadPoolExecutor(options.jobs) as pool:
        futures = [pool.submit(compare, p, (options.build_a, options.build_b), options.extra)
                   for p in paths]
        for future in futures:
            mesh, status, notes = future.result()
            same += not notes
            print(f"{os.path.basename(mesh):>28} exit {status}  "
                  f"{'same' if not notes else ' | '.join(notes)}", flush=True)
    print(f"{same} of {len(paths)} meshes the same")
    return 0


if __name__ == "__main__":
    sys.exit(main())
