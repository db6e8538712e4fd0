# SPDX-License-Identifier: BSD-3-Clause
"""Side-by-side geodesic distances: MeshSkeleton's heat method and fast marching vs ParaView's
fast marching.

Run with ParaView's pvbatch (5.11 ships the GeodesicMeasurement plugin):

    pvbatch Testing/Benchmarks/CompareParaViewGeodesics.py \
        [--benchmark build/bin/BenchmarkGeodesics] [--work-dir /tmp/pvgeo] [ico5 ico6 ico7]

For each icosphere the script
  1. runs BenchmarkGeodesics --write-vtp (the mesh as .vtp with a "Seed" point array set at the
     benchmark's first source) and reads its machine-readable RESULT lines for our methods
     (--methods, default heat and fastmarching: set-up seconds, seconds per source after set-up,
     mean/max relative error, same seed);
  2. reads the .vtp, runs ParaView's FastMarchingGeodesicDistanceField from the same seed and
     times it (the filter has no reusable set-up: every run includes it);
  3. computes ParaView's mean/max relative error against the great-circle distance acos(p.q),
     excluding vertices within 3 mean edge lengths of the seed, exactly as the benchmark does;
and prints a table with the ratios (one row per mesh and method).
"""
import argparse
import csv
import io
import math
import os
import subprocess
import sys
import time

import numpy as np
from paraview.simple import LoadDistributedPlugin, LoadPlugin, XMLPolyDataReader
from paraview import servermanager
from vtkmodules.util.numpy_support import vtk_to_numpy

PLUGIN = "/usr/lib/x86_64-linux-gnu/paraview-5.11/plugins/GeodesicMeasurement/GeodesicMeasurement.so"


def load_plugin():
    """Loads ParaView's GeodesicMeasurement plugin (by name, else from its Debian path); its
    filters, e.g. FastMarchingGeodesicDistanceField, then appear in this module's globals."""
    try:
        LoadDistributedPlugin("GeodesicMeasurement", remote=False, ns=globals())
    except Exception:  # not in the plugin list of this installation
        LoadPlugin(PLUGIN, remote=False, ns=globals())
    # paraview.simple names the proxy FastMarchingGeodesicDistanceField after its label:
    # FastMarchingGeodesicDistanceFieldFromBinaryField in 5.11.
    names = sorted(k for k in globals() if k.startswith("FastMarchingGeodesicDistanceField"))
    if not names:
        sys.exit("ParaView's GeodesicMeasurement plugin did not load")
    return globals()[names[0]]


def run_benchmark(benchmark, mesh, work_dir, methods):
    """Writes the mesh and returns {method: RESULT fields} of BenchmarkGeodesics."""
    command = [benchmark, "--methods", methods, "--sources", "1", "--no-parallel", "--csv",
               "--write-vtp", work_dir, mesh]
    output = subprocess.run(command, check=True, capture_output=True, text=True).stdout
    results = {}
    for row in csv.reader(io.StringIO(output)):
        if row and row[0] == "RESULT":
            results[row[2]] = {"setup": float(row[4]), "per_source": float(row[5]),
                               "mean": float(row[7]), "max": float(row[8]),
                               "seed": int(row[10]), "vertices": int(row[3])}
    if not results:
        sys.exit("no RESULT line from: " + " ".join(command) + "\n" + output)
    return results


def relative_errors(points, triangles, distances, seed):
    """Mean and max |d - acos(p.q)| / acos(p.q) over vertices at least 3 mean edges away."""
    edges = np.concatenate([triangles[:, [0, 1]], triangles[:, [1, 2]], triangles[:, [2, 0]]])
    edges = np.unique(np.sort(edges, axis=1), axis=0)
    mean_edge = np.linalg.norm(points[edges[:, 0]] - points[edges[:, 1]], axis=1).mean()
    exact = np.arccos(np.clip(points @ points[seed], -1.0, 1.0))
    kept = exact >= 3.0 * mean_edge
    error = np.abs(distances[kept] - exact[kept]) / exact[kept]
    return error.mean(), error.max()


def run_paraview(fast_marching, vtp_file, seed):
    """Times ParaView's fast marching (reader excluded) and returns (seconds, mean, max)."""
    reader = XMLPolyDataReader(FileName=[vtp_file])
    reader.UpdatePipeline()
    marching = fast_marching(Input=reader)
    marching.SeedsNonZeroField = ["POINTS", "Seed"]
    # The metric array would otherwise default to the first point array (Seed): none, i.e. the
    # plain surface metric. The output array keeps its default name, DistanceField.
    marching.IsotropicMetricTensorLength = ["POINTS", "None"]
    start = time.perf_counter()
    marching.UpdatePipeline()
    seconds = time.perf_counter() - start
    output = servermanager.Fetch(marching)
    points = vtk_to_numpy(output.GetPoints().GetData()).astype(np.float64)
    connectivity = vtk_to_numpy(output.GetPolys().GetConnectivityArray())
    triangles = connectivity.reshape(-1, 3)
    distances = vtk_to_numpy(output.GetPointData().GetArray("DistanceField")).astype(np.float64)
    # Same great-circle reference and exclusion as BenchmarkGeodesics.
    mean, maximum = relative_errors(points, triangles, distances, seed)
    return seconds, mean, maximum


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    here = os.path.dirname(os.path.abspath(__file__))
    default_benchmark = os.path.join(here, "..", "..", "build", "bin", "BenchmarkGeodesics")
    parser.add_argument("--benchmark", default=default_benchmark,
                        help="BenchmarkGeodesics executable (default: build/bin/...)")
    parser.add_argument("--work-dir", default="/tmp/meshskeleton-pv-geodesics",
                        help="where the .vtp meshes are written")
    parser.add_argument("--methods", default="heat,fastmarching",
                        help="our methods to compare (BenchmarkGeodesics --methods)")
    parser.add_argument("meshes", nargs="*", default=["ico5", "ico6", "ico7"])
    arguments = parser.parse_args()
    os.makedirs(arguments.work_dir, exist_ok=True)
    fast_marching = load_plugin()

    rows = []
    for mesh in arguments.meshes:
        results = run_benchmark(arguments.benchmark, mesh, arguments.work_dir, arguments.methods)
        seed = next(iter(results.values()))["seed"]
        pv_seconds, pv_mean, pv_max = run_paraview(
            fast_marching, os.path.join(arguments.work_dir, mesh + ".vtp"), seed)
        for method, ours in results.items():
            rows.append((mesh, method, ours, pv_seconds, pv_mean, pv_max))
        print("%s done" % mesh, flush=True)

    header = ("mesh", "vertices", "method", "PV FMM s", "setup s", "solve s",
              "total s", "speed-up total", "speed-up solve",
              "PV mean %", "our mean %", "PV/our mean", "PV max %", "our max %")
    print("| " + " | ".join(header) + " |")
    print("|" + "---|" * len(header))
    for mesh, method, ours, pv_seconds, pv_mean, pv_max in rows:
        total = ours["setup"] + ours["per_source"]
        print("| %s | %d | %s | %.3f | %.3f | %.4f | %.3f | %.1fx | %.0fx | %.3f | %.3f | %.1fx "
              "| %.2f | %.2f |" % (
                  mesh, ours["vertices"], method, pv_seconds, ours["setup"], ours["per_source"],
                  total, pv_seconds / total, pv_seconds / ours["per_source"], 100 * pv_mean,
                  100 * ours["mean"], pv_mean / max(ours["mean"], 1e-300), 100 * pv_max,
                  100 * ours["max"]))


if __name__ == "__main__":
    main()
