"""How good are the skeletons of real meshes the code was never tuned on (issue 16)?

usage: /usr/bin/python3 BenchmarkRealMeshQuality.py [--inversion] [--refine-boundaries]
           [--band-width W] [--rings-from-feature] [--repair MODE] [--subset] [--jobs N] [--json FILE]
           [--timeout SECONDS] [DATA_DIR]
       /usr/bin/python3 BenchmarkRealMeshQuality.py --self-test
       (PYTHONPATH holding the meshskeleton package, e.g. <build>/lib/python3.11/dist-packages.
       DATA_DIR defaults to ../shared/data beside the checkout.)

Meshes, everything in DATA_DIR and the CGAL demo meshes:
- Princeton segmentation benchmark (seg_benchmark/off/<id>.off, human segmentations in
  seg_benchmark/seg/<id>/*.seg): the class of model <id> is block (id - 1) // 20 of the
  benchmark's 20 blocks of 20 ids (README_benchmark_data.txt; 261-280, spring, is not in it).
  Articulated classes (the ones a curve skeleton suits): human, ant, octopus, teddy, hand,
  plier, fish, bird, armadillo, fourleg.
- TOSCA (tosca/*.off), the class by the name without its digits (cat0 -> cat).
- CGAL demo meshes: every file with a supported extension in $CGAL_MESHES, or else in
  data/meshes of /usr/share/doc/libcgal-demo/data.tar.gz, extracted to a temporary folder.
  Those with a clear limb structure (dino, man, armadillo, camel, hand) form class "limbs",
  the others class "other".
--subset runs a quick selection: Princeton 1, 81, 181, 281, 381, TOSCA cat, wolf and centaur,
and the five CGAL limb meshes.

Per mesh, vtkMeshSkeleton with default parameters (the shared options of skeleton_runs.py
change them): the input's vertices, the skeleton's ends (NodeType 1) and junctions (NodeType 2),
kinks, the inside fraction (field InsideFraction), the Rand index error against the human
segmentations (Princeton only: mean over the humans, as BenchmarkPrincetonSegmentation.py) and
the seconds of the skeleton's update (reading included; with --jobs > 1 the runs share the
cores, so the seconds are larger than alone).
Kinks (issue 16): the skeleton's lines form a graph; every chain between nodes of degree != 2
(and every closed loop without such a node) is resampled by arc length in n = max(1,
round(L / h)) equal steps, h = 1.5% of the mesh's bounding-box diagonal, both ends kept; a kink
is a turn of more than 45 degrees between two successive steps. Turns at the nodes themselves
(between chains) are not counted.
Per class a summary (sums of ends, junctions, kinks; means of vertices, inside fraction, Rand
index error; sum of seconds), then totals per data set, the CGAL limb meshes listed again.
Then every pair of TOSCA meshes of one class (poses share vertex ids) through the pose
comparison of BenchmarkPoseSkeletons.py (columns explained there: ends and junctions of both
poses, matched branches by segment, worst / mean |length ratio - 1|, surface ratio, "vs
surface").

Each mesh and each pair runs in a subprocess of this script (--jobs N at once, default 1), so a
mesh that fails (an error, a crash, longer than --timeout seconds, default 600) is reported as
failed with its reason and the run goes on. Progress goes to stderr, the figures to stdout;
--json FILE also writes every figure (NaN as null) for before/after comparisons.
--self-test checks the kink counter on synthetic polylines and exits.
It prints figures and asserts nothing.
"""
import argparse
import concurrent.futures
import itertools
import json
import math
import os
import re
import subprocess
import sys
import tarfile
import tempfile
import time

import numpy as np

from skeleton_runs import take_options

RESULT = "RESULT "
STEP = 0.015  # of the bounding-box diagonal
KINK_DEGREES = 45.0
PRINCETON_CLASSES = ["human", "cup", "glasses", "airplane", "ant", "chair", "octopus", "table",
                     "teddy", "hand", "plier", "fish", "bird", "spring", "armadillo", "bust",
                     "mech", "bearing", "vase", "fourleg"]
ARTICULATED = {"human", "ant", "octopus", "teddy", "hand", "plier", "fish", "bird", "armadillo",
               "fourleg"}
CGAL_LIMBS = ["dino", "man", "armadillo", "camel", "hand"]
SUBSET_PRINCETON = {1, 81, 181, 281, 381}
SUBSET_TOSCA = {"cat", "wolf", "centaur"}
CGAL_ARCHIVE = "/usr/share/doc/libcgal-demo/data.tar.gz"


# --- kinks -------------------------------------------------------------------------------------

def graph_chains(lines):
    """The chains of the graph whose edges are the consecutive point ids of the polylines
    `lines` ([[id, ...], ...]): lists of point ids between nodes of degree != 2, and closed
    loops of degree-2 points (first id repeated at the end)."""
    neighbors = {}
    for line in lines:
        for a, b in zip(line[:-1], line[1:]):
            if a != b:
                neighbors.setdefault(a, set()).add(b)
                neighbors.setdefault(b, set()).add(a)
    used = set()

    def walk(start, toward):
        chain = [start, toward]
        used.add(frozenset((start, toward)))
        while len(neighbors[chain[-1]]) == 2 and chain[-1] != start:
            following = [n for n in neighbors[chain[-1]]
                         if frozenset((chain[-1], n)) not in used]
            if not following:
                break
            used.add(frozenset((chain[-1], following[0])))
            chain.append(following[0])
        return chain

    chains = []
    nodes = sorted(p for p in neighbors if len(neighbors[p]) != 2)
    for start in nodes + sorted(neighbors):  # then the loops without nodes
        for toward in sorted(neighbors[start]):
            if frozenset((start, toward)) not in used:
                chains.append(walk(start, toward))
    return chains


def resample(polyline, step):
    """Points along `polyline` (k x 3) at n = max(1, round(length / step)) equal arc-length
    steps, both ends included."""
    polyline = np.asarray(polyline, dtype=np.float64)
    arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(polyline, axis=0), axis=1))])
    count = max(1, int(round(arc[-1] / step)))
    at = np.linspace(0.0, arc[-1], count + 1)
    return np.column_stack([np.interp(at, arc, polyline[:, axis]) for axis in range(3)])


def count_turns(samples, degrees=KINK_DEGREES):
    """Turns of more than `degrees` between successive steps of the points `samples`."""
    steps = np.diff(samples, axis=0)
    lengths = np.linalg.norm(steps, axis=1)
    steps = steps[lengths > 0.0] / lengths[lengths > 0.0, None]
    cosines = np.einsum("ij,ij->i", steps[:-1], steps[1:])
    return int((cosines < math.cos(math.radians(degrees))).sum())


def count_kinks(points, lines, step):
    """Kinks of the skeleton whose point coordinates are `points` and polylines `lines`."""
    return sum(count_turns(resample(points[chain], step)) for chain in graph_chains(lines))


def self_test():
    """Checks the kink counter on polylines with known turns; exits 0 when all agree."""
    def zigzag(corners, degrees, side):
        # corners + 1 segments of 4 steps each, heading +-degrees/2 off x: every corner on a sample
        heading = math.radians(degrees / 2.0)
        points, at = [np.zeros(3)], np.zeros(3)
        for segment in range(corners + 1):
            sign = 1.0 if segment % 2 == 0 else -1.0
            direction = np.array([math.cos(heading), sign * math.sin(heading), 0.0])
            for _ in range(4):
                at = at + side * direction
                points.append(at)
        return np.array(points)

    step = 1.0
    arc = np.linspace(0.0, 1.5 * math.pi, 2000)
    circle = np.column_stack([20.0 * np.cos(arc), 20.0 * np.sin(arc), np.zeros_like(arc)])
    straight = np.column_stack([np.linspace(0.0, 30.0, 7), np.zeros(7), np.zeros(7)])
    # A Y: three straight arms meeting at point 0 at 120 degrees, one arm bent by 90 degrees.
    y_points = np.array([[0, 0, 0], [10, 0, 0], [-5, 8.66, 0], [-5, -8.66, 0], [20, 0, 0],
                         [20, 10, 0]], dtype=np.float64)
    y_lines = [[0, 1, 4, 5], [0, 2], [3, 0]]
    around = np.linspace(0.0, 2.0 * math.pi, 40, endpoint=False)
    loop_points = np.column_stack([20.0 * np.cos(around), 20.0 * np.sin(around), 0.0 * around])
    loop_lines = [list(range(len(loop_points))) + [0]]
    checks = [
        ("straight line", count_turns(resample(straight, step)), 0),
        ("zigzag, 5 turns of 60 degrees", count_turns(resample(zigzag(5, 60.0, step), step)), 5),
        ("zigzag, 7 turns of 90 degrees", count_turns(resample(zigzag(7, 90.0, step), step)), 7),
        ("zigzag, 6 turns of 30 degrees", count_turns(resample(zigzag(6, 30.0, step), step)), 0),
        ("circle arc, radius 20 steps", count_turns(resample(circle, step)), 0),
        ("circle arc, radius 20 steps, resampled coarse", count_turns(resample(circle, 10.0)), 0),
        ("Y, turns at the node not counted, one bent arm", count_kinks(y_points, y_lines, step), 1),
        ("Y chains", sorted(map(len, graph_chains(y_lines))), [2, 2, 4]),
        ("closed circle without nodes", count_kinks(loop_points, loop_lines, step), 0),
    ]
    failed = 0
    for name, got, expected in checks:
        ok = got == expected
        failed += not ok
        print(f"{'ok  ' if ok else 'FAIL'} {name}: {got} (expected {expected})")
    print(f"{len(checks) - failed} of {len(checks)} checks passed")
    return 1 if failed else 0


# --- one mesh, one pair (subprocesses) ---------------------------------------------------------

def measure_mesh(path, seg_dir, options):
    """The figures of one mesh: a dict."""
    from vtkmodules.util.numpy_support import vtk_to_numpy
    from vtkmodules.vtkCommonCore import vtkIdList

    from BenchmarkPrincetonSegmentation import (face_areas, human_scores,
                                                labels_per_original_face, read_off_faces)
    from skeleton_runs import skeleton_pipeline

    reader, skeleton = skeleton_pipeline(path, options)
    start = time.time()
    skeleton.Update()
    seconds = time.time() - start
    tree = skeleton.GetOutput(0)
    node_types = tree.GetPointData().GetArray("NodeType")
    if tree.GetNumberOfPoints() == 0 or node_types is None:
        raise RuntimeError("empty skeleton")
    node_types = vtk_to_numpy(node_types)
    points = vtk_to_numpy(tree.GetPoints().GetData()).astype(np.float64)
    lines, ids = [], vtkIdList()
    for cell in range(tree.GetNumberOfCells()):
        tree.GetCellPoints(cell, ids)
        lines.append([ids.GetId(k) for k in range(ids.GetNumberOfIds())])
    diagonal = reader.GetOutput().GetLength()
    inside = tree.GetFieldData().GetArray("InsideFraction")
    figures = {"vertices": reader.GetOutput().GetNumberOfPoints(),
               "ends": int((node_types == 1).sum()), "junctions": int((node_types == 2).sum()),
               "kinks": count_kinks(points, lines, STEP * diagonal),
               "inside": inside.GetValue(0) if inside else float("nan"),
               "rand_error": float("nan"), "humans": 0, "seconds": seconds}
    if seg_dir:
        mesh_points, faces = read_off_faces(path)
        ours, _ = labels_per_original_face(skeleton.GetOutput(1), mesh_points, faces)
        scores, _ = human_scores(seg_dir, ours, face_areas(mesh_points, faces))
        if scores:
            figures["rand_error"] = float(np.mean([s[0] for s in scores]))
            figures["humans"] = len(scores)
    return figures


def worker(arguments, options):
    """--one PATH [SEG_DIR] or --pair PATH0 PATH1: prints RESULT and the figures as JSON."""
    try:
        if arguments.one:
            figures = measure_mesh(arguments.one[0], arguments.seg, options)
        else:
            from BenchmarkPoseSkeletons import compare_poses
            figures = compare_poses(arguments.pair[0], arguments.pair[1], options)
    except Exception as error:  # reported as this mesh's failure, the run goes on
        figures = {"error": f"{type(error).__name__}: {error}"}
    print(RESULT + json.dumps(figures), flush=True)


def option_arguments(options):
    """The command-line form of the shared skeleton_runs options, for the subprocesses."""
    arguments = [flag for flag, on in (("--inversion", options.inversion),
                                       ("--refine-boundaries", options.refine),
                                       ("--rings-from-feature", options.rings_from_feature)) if on]
    if options.band_width is not None:
        arguments += ["--band-width", repr(options.band_width)]
    if options.repair is not None:
        arguments += ["--repair", options.repair]
    return arguments


def why(stderr):
    """The first error message of the VTK log `stderr`, or else its last warning: " | text"."""
    messages = {"ERR": [], "WARN": []}
    for line in re.sub(r"\x1b\[[0-9;]*m", "", stderr).splitlines():
        # loguru lines: "date time (uptime) [thread] file:line LEVEL| vtkClass (0x...): text"
        found = re.search(r"\b(ERR|WARN)\|\s*(?:\w+ \(0x[0-9a-f]+\): )?(.*)", line)
        if found:
            messages[found.group(1)].append(found.group(2).strip())
    message = messages["ERR"][:1] or messages["WARN"][-1:]
    return " | " + message[0][:200] if message else ""


def run_worker(arguments, timeout):
    """Runs this script on `arguments`: the figures, or {"error": reason}."""
    command = [sys.executable, os.path.abspath(__file__)] + arguments
    start = time.time()
    try:
        done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"error": f"timeout after {timeout:g} s"}
    results = [line[len(RESULT):] for line in done.stdout.splitlines() if line.startswith(RESULT)]
    figures = json.loads(results[-1]) if results else {
        "error": f"exit code {done.returncode}" if done.returncode >= 0
        else f"killed by signal {-done.returncode}"}
    if "error" in figures:
        figures["error"] += why(done.stderr)
    figures["wall_seconds"] = time.time() - start
    return figures


# --- the meshes --------------------------------------------------------------------------------

class Mesh:
    def __init__(self, dataset, name, group, path, seg_dir=None):
        self.dataset, self.name, self.group, self.path, self.seg_dir = \
            dataset, name, group, path, seg_dir
        self.figures = {}

    def arguments(self):
        return ["--one", self.path] + (["--seg", self.seg_dir] if self.seg_dir else [])


def princeton_meshes(directory, subset):
    folder = os.path.join(directory, "seg_benchmark")
    if not os.path.isdir(os.path.join(folder, "off")):
        return []
    ids = sorted(int(n[:-4]) for n in os.listdir(os.path.join(folder, "off"))
                 if n.endswith(".off") and n[:-4].isdigit())
    return [Mesh("Princeton", str(i), PRINCETON_CLASSES[(i - 1) // 20],
                 os.path.join(folder, "off", f"{i}.off"), os.path.join(folder, "seg", str(i)))
            for i in ids if not subset or i in SUBSET_PRINCETON]


def natural_key(name):
    return [int(part) if part.isdigit() else part for part in re.split(r"(\d+)", name)]


def tosca_meshes(directory, subset):
    folder = os.path.join(directory, "tosca")
    names = sorted((n[:-4] for n in os.listdir(folder) if n.endswith(".off")), key=natural_key) \
        if os.path.isdir(folder) else []
    meshes = [Mesh("TOSCA", n, n.rstrip("0123456789"), os.path.join(folder, n + ".off"))
              for n in names]
    return [m for m in meshes if not subset or m.group in SUBSET_TOSCA]


def cgal_meshes(folder, subset):
    from meshskeleton import vtkMeshFileReader

    names = sorted((n for n in os.listdir(folder) if vtkMeshFileReader.IsSupportedExtension(n)),
                   key=natural_key)
    meshes = [Mesh("CGAL", n, "limbs" if os.path.splitext(n)[0] in CGAL_LIMBS else "other",
                   os.path.join(folder, n)) for n in names]
    meshes.sort(key=lambda m: m.group != "limbs")  # limbs first, each group by name
    return [m for m in meshes if not subset or m.group == "limbs"]


def cgal_folder(scratch):
    """$CGAL_MESHES, or data/meshes of the libcgal-demo archive extracted into `scratch`."""
    folder = os.environ.get("CGAL_MESHES")
    if folder and os.path.isdir(folder):
        return folder
    if not os.path.isfile(CGAL_ARCHIVE):
        return None
    with tarfile.open(CGAL_ARCHIVE) as archive:
        members = [m for m in archive.getmembers()
                   if m.name.startswith("data/meshes/") and m.isfile()]
        archive.extractall(scratch, members=members)
    return os.path.join(scratch, "data", "meshes")


# --- printing ----------------------------------------------------------------------------------

MESH_HEADER = (f"{'mesh':>24} {'class':>9} {'vertices':>8} {'ends':>5} {'junct':>5} "
               f"{'kinks':>5} {'inside':>7} {'RandErr':>7} {'seconds':>7}")


def mesh_row(mesh):
    f = mesh.figures
    if "error" in f:
        return f"{mesh.name:>24} {mesh.group:>9} FAILED: {f['error']}"
    return (f"{mesh.name:>24} {mesh.group:>9} {f['vertices']:>8} {f['ends']:>5} "
            f"{f['junctions']:>5} {f['kinks']:>5} {f['inside']:>7.3f} {f['rand_error']:>7.3f} "
            f"{f['seconds']:>7.2f}")


def summarize(meshes):
    """Sums and means over the meshes that did not fail: a dict."""
    good = [m.figures for m in meshes if "error" not in m.figures]
    nan = float("nan")

    def mean(key):
        values = [f[key] for f in good if not math.isnan(f[key])]
        return float(np.mean(values)) if values else nan

    return {"meshes": len(meshes), "failed": len(meshes) - len(good),
            "vertices": mean("vertices"), "ends": sum(f["ends"] for f in good),
            "junctions": sum(f["junctions"] for f in good),
            "kinks": sum(f["kinks"] for f in good), "inside": mean("inside"),
            "min_inside": min((f["inside"] for f in good), default=nan),
            "rand_error": mean("rand_error"), "seconds": sum(f["seconds"] for f in good)}


def summary_row(label, s):
    failed = f"  ({s['failed']} of {s['meshes']} failed)" if s["failed"] else ""
    return (f"{label:>34} {s['vertices']:>8.0f} {s['ends']:>5} {s['junctions']:>5} "
            f"{s['kinks']:>5} {s['inside']:>7.3f} {s['rand_error']:>7.3f} "
            f"{s['seconds']:>7.2f}  min inside {s['min_inside']:.3f}{failed}")


def print_dataset(dataset, meshes, totals):
    print(f"\n== {dataset}: {len(meshes)} meshes (class summaries: sums of ends, junctions, "
          "kinks; means of vertices, inside, RandErr; sum of seconds)")
    print(MESH_HEADER)
    groups = {}
    for mesh in meshes:
        groups.setdefault(mesh.group, []).append(mesh)
    classes = {}
    for group, members in groups.items():
        for mesh in members:
            print(mesh_row(mesh))
        classes[group] = summarize(members)
        print(summary_row(f"= {group} ({len(members)})", classes[group]))
    total = summarize(meshes)
    print(summary_row(f"== {dataset} total ({len(meshes)})", total))
    totals[dataset] = {"total": total, "classes": classes}
    if dataset == "Princeton":
        articulated = [m for m in meshes if m.group in ARTICULATED]
        totals[dataset]["articulated"] = summarize(articulated)
        print(summary_row(f"== articulated ({len(articulated)})", totals[dataset]["articulated"]))
    if dataset == "CGAL":
        limbs = [m for m in meshes if m.group == "limbs"]
        print("CGAL meshes with a clear limb structure: "
              + ", ".join(f"{m.name} {m.figures.get('kinks', 'failed')}" for m in limbs)
              + f" kinks, {summarize(limbs)['kinks']} in all")


def print_pairs(pairs):
    from BenchmarkPoseSkeletons import PAIR_HEADER, pair_row

    print(f"\n== TOSCA pairs within a class: {len(pairs)} (columns: BenchmarkPoseSkeletons.py)")
    print(PAIR_HEADER)
    for name, figures in pairs:
        print(pair_row(name, figures) if "error" not in figures
              else f"{name:>18} FAILED: {figures['error']}")
    good = [f for _, f in pairs if "error" not in f]
    same = sum(f["ends"][0] == f["ends"][1] and f["junctions"][0] == f["junctions"][1]
               for f in good)
    matched = sum(f["matched"] == f["branches"] for f in good)
    worst = max((f["vs_surface"] for f in good if not math.isnan(f["vs_surface"])),
                default=float("nan"))
    print(f"pairs: {same} of {len(pairs)} with the same ends and junctions, {matched} with every "
          f"branch matched, worst vs surface {worst:.3f}")


def without_nan(value):
    """`value` with every NaN replaced by None (JSON null)."""
    if isinstance(value, float) and math.isnan(value):
        return None
    if isinstance(value, dict):
        return {k: without_nan(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [without_nan(v) for v in value]
    return value


def main():
    options = take_options()
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("data", nargs="?", default=os.path.join(
        os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared", "data"))
    parser.add_argument("--subset", action="store_true")
    parser.add_argument("--jobs", type=int, default=1)
    parser.add_argument("--json")
    parser.add_argument("--timeout", type=float, default=600.0)
    parser.add_argument("--self-test", action="store_true")
    parser.add_argument("--one", nargs=1, help=argparse.SUPPRESS)
    parser.add_argument("--seg", help=argparse.SUPPRESS)
    parser.add_argument("--pair", nargs=2, help=argparse.SUPPRESS)
    arguments = parser.parse_args()
    if arguments.self_test:
        return self_test()
    if arguments.one or arguments.pair:
        return worker(arguments, options)

    start = time.time()
    with tempfile.TemporaryDirectory() as scratch:
        cgal = cgal_folder(scratch)
        datasets = [("Princeton", princeton_meshes(arguments.data, arguments.subset)),
                    ("TOSCA", tosca_meshes(arguments.data, arguments.subset)),
                    ("CGAL", cgal_meshes(cgal, arguments.subset) if cgal else [])]
        tosca = datasets[1][1]
        pairs = [(a, b) for a, b in itertools.combinations(tosca, 2) if a.group == b.group]
        shared = option_arguments(options)
        jobs = [(m.dataset + " " + m.name, m.arguments() + shared, m)
                for _, meshes in datasets for m in meshes]
        jobs += [(f"pair {a.name}/{b.name}", ["--pair", a.path, b.path] + shared, (a, b))
                 for a, b in pairs]
        pair_figures = {}
        with concurrent.futures.ThreadPoolExecutor(max(1, arguments.jobs)) as pool:
            futures = {pool.submit(run_worker, job[1], arguments.timeout): job for job in jobs}
            for done, future in enumerate(concurrent.futures.as_completed(futures), 1):
                label, _, target = futures[future]
                figures = future.result()
                if isinstance(target, Mesh):
                    target.figures = figures
                else:
                    pair_figures[target] = figures
                print(f"[{done}/{len(jobs)}] {label}: "
                      + (f"FAILED {figures['error']}" if "error" in figures
                         else f"{figures['wall_seconds']:.1f} s"), file=sys.stderr, flush=True)

    print(f"Real-mesh skeleton quality (issue 16), data {os.path.normpath(arguments.data)}, "
          f"CGAL meshes {'from ' + CGAL_ARCHIVE if cgal and cgal.startswith(scratch) else cgal}"
          f"{', subset' if arguments.subset else ''}"
          f"{', options ' + ' '.join(shared) if shared else ''}")
    print(f"kinks: turns > {KINK_DEGREES:g} degrees between successive steps of "
          f"{100 * STEP:g}% of the diagonal along every chain between nodes of degree != 2")
    totals = {}
    for dataset, meshes in datasets:
        if meshes:
            print_dataset(dataset, meshes, totals)
    pair_list = [(f"{a.name}/{b.name}", pair_figures[(a, b)]) for a, b in pairs]
    if pair_list:
        print_pairs(pair_list)
    wall = time.time() - start
    print(f"\n{len(jobs)} runs with --jobs {arguments.jobs} in {wall:.0f} s")
    if arguments.json:
        archived = CGAL_ARCHIVE + ":"  # the temporary folder's name says nothing
        record = {"data": os.path.normpath(arguments.data), "subset": arguments.subset,
                  "options": shared, "wall_seconds": wall, "totals": totals,
                  "meshes": [dict(dataset=m.dataset, name=m.name, group=m.group,
                                  path=m.path.replace(scratch + os.sep, archived), **m.figures)
                             for _, meshes in datasets for m in meshes],
                  "pairs": [dict(pair=name, **figures) for name, figures in pair_list]}
        with open(arguments.json, "w") as stream:
            json.dump(without_nan(record), stream, indent=1)
    return 0


if __name__ == "__main__":
    sys.exit(main())
