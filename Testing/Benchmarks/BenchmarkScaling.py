"""How mesh-skeleton's cost grows with the mesh (issue 19): one generated shape (a walking quadruped
by default, build/bin/WriteArticulatedShape) at several sizes, each run as a whole process. Prints,
per size, the best of N runs' seconds (whole process; the tool's own --json seconds, i.e. reading
to skeleton; and the rest, which is start-up, writing and exit), the peak RSS, the --json stage
and proxy seconds, the skeleton's quality against the generator's true axes, and beside it CGAL 5.5's
mean-curvature-flow skeleton with its defaults (Testing/Benchmarks/CGALPeer, configured and built
here in a scratch folder when libcgal-dev is installed). Then the growth exponents (log-log least
squares of seconds and peak RSS against vertices, from --fit-from up) and `mesh-skeleton --help`
alone (the start-up). Asserts nothing; the machine's load average is printed with every row,
since the seconds are only as quiet as the machine.

  /usr/bin/python3 Testing/Benchmarks/BenchmarkScaling.py [--build build] [--tool PATH]
      [--sizes 3k,30k,120k,480k,1.92M] [--repeat 3] [--shape "quadruped joint 30"]
      [--cgal-time-limit 300] [--no-cgal] [--work /tmp/meshskeleton-scaling] [--json FILE]
      [--tool-args "--geodesic fastmarching"]

Generated meshes, skeletons and the CGAL build go to --work (kept there, so that a second run
generates nothing), never into the repository. The generator is asked again with a corrected
target when its mesh misses the size by more than 2%.

Quality, the same measure for both skeletons: ends (ours: NodeType 1; CGAL: nodes of degree 1),
"inside" (the fraction of the skeleton's samples, every 0.002 of the mesh's bounding-box diagonal,
that vtkSelectEnclosedPoints finds inside the mesh) and "axisdist" (the mean symmetric distance
between those samples and the true axes, as a fraction of the diagonal, as
Testing/Support/SkeletonMetrics.cxx measures it; CGAL's edges are sampled one by one).
A CGAL run that exceeds --cgal-time-limit is stopped, and larger sizes are skipped, as are sizes
whose time, extrapolated linearly from the last one run, would exceed the limit.
"""
import argparse
import json
import math
import os
import shlex
import subprocess
import sys
import tempfile
import threading
import time

import numpy
from vtkmodules.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray, vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdList, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData
from vtkmodules.vtkFiltersModeling import vtkSelectEnclosedPoints
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

HERE = os.path.dirname(os.path.abspath(__file__))
STAGES = ("preparation", "geodesic", "mds", "segmentation", "skeleton")


def load():
    return " ".join(f"{value:.2f}" for value in os.getloadavg())


def parse_size(text):
    """'3k' -> 3000, '1.92M' -> 1920000, '120000' -> 120000."""
    factor = {"k": 1e3, "m": 1e6}.get(text[-1:].lower(), 1)
    return int(round(float(text[:-1] if factor != 1 else text) * factor))


def run(command, time_limit=None):
    """Runs `command` as a whole process: (exit status or None when stopped at `time_limit`,
    wall seconds, CPU seconds, peak RSS in MB, standard output, standard error)."""
    with tempfile.TemporaryFile() as out, tempfile.TemporaryFile() as err:
        start = time.monotonic()
        process = subprocess.Popen(command, stdout=out, stderr=err)
        stopped = []
        timer = None
        if time_limit:
            timer = threading.Timer(time_limit, lambda: (stopped.append(True), process.kill()))
            timer.start()
        # wait4 gives this child's own resource usage (getrusage(RUSAGE_CHILDREN) sums all).
        _, status, usage = os.wait4(process.pid, 0)
        wall = time.monotonic() - start
        if timer:
            timer.cancel()
        process.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0)
        err.seek(0)
        return (None if stopped else process.returncode, wall, usage.ru_utime + usage.ru_stime,
                usage.ru_maxrss / 1024.0, out.read().decode(errors="replace"),
                err.read().decode(errors="replace"))


def off_vertex_count(path):
    with open(path, encoding="ascii") as stream:
        stream.readline()
        return int(stream.readline().split()[0])


def generate(generator, shape, size, work):
    """The shape's OFF file and true axes at about `size` vertices, made once and kept in `work`."""
    words = shape.split()
    stem = os.path.join(work, "-".join(words) + f"-{size}")
    mesh, axes = stem + ".off", stem + "-axes.txt"
    if os.path.exists(mesh) and os.path.exists(axes):
        return mesh, axes
    target = size
    for _ in range(3):
        completed = subprocess.run([generator] + words + [str(target), mesh + ".tmp", "0", axes],
                                   capture_output=True, text=True)
        if completed.returncode != 0:
            sys.exit(f"{generator} failed: {completed.stderr.strip()}")
        vertices = off_vertex_count(mesh + ".tmp")
        if abs(vertices / size - 1.0) <= 0.02:
            break
        target = int(round(target * size / vertices))
    os.replace(mesh + ".tmp", mesh)
    return mesh, axes


def read_off(path):
    """(points N x 3, triangles M x 3) of an OFF file of triangles."""
    with open(path, encoding="ascii") as stream:
        stream.readline()
        vertices, faces = (int(word) for word in stream.readline().split()[:2])
        points = numpy.loadtxt(stream, max_rows=vertices, ndmin=2)
        cells = numpy.loadtxt(stream, max_rows=faces, dtype=numpy.int64, ndmin=2)
    return points, cells[:, 1:4]


def read_axes(path):
    """The generator's true axes: polylines, one point a line, an empty line after each."""
    axes, axis = [], []
    with open(path, encoding="ascii") as stream:
        for line in stream:
            if line.strip():
                axis.append([float(word) for word in line.split()])
            elif axis:
                axes.append(numpy.array(axis))
                axis = []
    if axis:
        axes.append(numpy.array(axis))
    return axes


def sample(polylines, spacing):
    """Points along the polylines at most `spacing` apart (SkeletonMetrics.cxx's Sample)."""
    samples = []
    for line in polylines:
        for a, b in zip(line[:-1], line[1:]):
            steps = max(1, math.ceil(numpy.linalg.norm(b - a) / spacing))
            t = numpy.arange(steps)[:, None] / steps
            samples.append(a + t * (b - a))
        if len(line):
            samples.append(line[-1:])
    return numpy.concatenate(samples) if samples else numpy.zeros((0, 3))


def distances_to_segments(points, polylines):
    """Each point's distance to the nearest segment of the polylines."""
    starts = numpy.concatenate([line[:-1] for line in polylines if len(line) > 1])
    ends = numpy.concatenate([line[1:] for line in polylines if len(line) > 1])
    direction = ends - starts
    squared = numpy.maximum((direction * direction).sum(axis=1), 1e-300)
    best = numpy.full(len(points), numpy.inf)
    for first in range(0, len(points), 512):
        block = points[first:first + 512]
        t = numpy.clip(((block[:, None, :] - starts[None]) * direction[None]).sum(axis=2) / squared,
                       0.0, 1.0)
        nearest = starts[None] + t[:, :, None] * direction[None]
        best[first:first + 512] = numpy.sqrt(((nearest - block[:, None, :]) ** 2).sum(axis=2)).min(
            axis=1)
    return best


class MeshFigures:
    """The mesh's diagonal, its true axes and an inside test, for measuring skeletons."""

    def __init__(self, mesh_path, axes_path):
        points, triangles = read_off(mesh_path)
        self.diagonal = float(numpy.linalg.norm(points.max(axis=0) - points.min(axis=0)))
        self.axes = read_axes(axes_path)
        vtk_points = vtkPoints()
        vtk_points.SetData(numpy_to_vtk(points, deep=True))
        cells = vtkCellArray()
        offsets = numpy.arange(0, 3 * len(triangles) + 1, 3, dtype=numpy.int64)
        cells.SetData(numpy_to_vtkIdTypeArray(offsets, deep=True),
                      numpy_to_vtkIdTypeArray(triangles.ravel().astype(numpy.int64), deep=True))
        self.surface = vtkPolyData()
        self.surface.SetPoints(vtk_points)
        self.surface.SetPolys(cells)

    def measure(self, polylines):
        """(inside fraction, mean symmetric distance to the axes / diagonal) of a skeleton."""
        polylines = [line for line in polylines if len(line) > 1]
        if not polylines:
            return 0.0, 1.0
        samples = sample(polylines, 0.002 * self.diagonal)
        axis_samples = sample(self.axes, 0.002 * self.diagonal)
        distance = 0.5 * (distances_to_segments(samples, self.axes).mean() +
                          distances_to_segments(axis_samples, polylines).mean()) / self.diagonal
        query = vtkPolyData()
        query_points = vtkPoints()
        query_points.SetData(numpy_to_vtk(samples, deep=True))
        query.SetPoints(query_points)
        enclosed = vtkSelectEnclosedPoints()
        enclosed.SetInputData(query)
        enclosed.SetSurfaceData(self.surface)
        enclosed.CheckSurfaceOff()  # The generator's surfaces are closed.
        enclosed.Update()
        inside = sum(enclosed.IsInside(i) for i in range(len(samples))) / len(samples)
        return inside, float(distance)


def our_skeleton(path):
    """(polylines, ends) of mesh-skeleton's skeleton .vtp."""
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    points = vtk_to_numpy(data.GetPoints().GetData()).astype(float)
    node_types = data.GetPointData().GetArray("NodeType")
    ends = sum(node_types.GetTuple1(i) == 1 for i in range(node_types.GetNumberOfTuples())) \
        if node_types else 0
    polylines = []
    lines = data.GetLines()
    lines.InitTraversal()
    ids = vtkIdList()
    while lines.GetNextCell(ids):
        polylines.append(points[[ids.GetId(k) for k in range(ids.GetNumberOfIds())]])
    return polylines, ends


def cgal_skeleton(path):
    """CGAL's skeleton edges ("2 x y z x y z" lines) as two-point polylines."""
    polylines = []
    with open(path, encoding="ascii") as stream:
        for line in stream:
            words = [float(word) for word in line.split()]
            if len(words) == 7:
                polylines.append(numpy.array([words[1:4], words[4:7]]))
    return polylines


def build_cgal_peer(work):
    """The CGAL peer's executable, configured and built in `work`; None (after saying why) when it
    cannot be built, e.g. without libcgal-dev."""
    build = os.path.join(work, "cgal-peer")
    for command in (["cmake", "-S", os.path.join(HERE, "CGALPeer"), "-B", build,
                     "-DCMAKE_BUILD_TYPE=Release"], ["cmake", "--build", build]):
        completed = subprocess.run(command, capture_output=True, text=True)
        if completed.returncode != 0:
            tail = (completed.stdout + completed.stderr).strip().splitlines()[-3:]
            print(f"CGAL peer not built ({' '.join(command[:2])}): {' / '.join(tail)}")
            return None
    return os.path.join(build, "CGALSkeleton")


def exponent(rows, key):
    """Least-squares slope of log(value) against log(vertices)."""
    points = [(math.log(row["vertices"]), math.log(row[key])) for row in rows
              if row.get(key) and row[key] > 0]
    if len(points) < 2:
        return None
    x = numpy.array([p[0] for p in points])
    y = numpy.array([p[1] for p in points])
    return float(numpy.polyfit(x, y, 1)[0])


def ours(tool, tool_args, mesh, work, size, repeat):
    """Best of `repeat` runs of mesh-skeleton: the figures of the fastest run, the largest RSS."""
    skeleton = os.path.join(work, f"ours-{size}.vtp")
    best = None
    peak = 0.0
    for _ in range(repeat):
        status, wall, cpu, rss, out, err = run(
            [tool, mesh, "--json", "--force", "-o", skeleton] + tool_args)
        if status != 0:
            return {"error": f"exit {status}: {err.strip()}"}
        peak = max(peak, rss)
        if best is None or wall < best["seconds"]:
            report = json.loads(out)
            best = {"seconds": wall, "cpu_seconds": cpu, "tool_seconds": report["seconds"],
                    "stage_seconds": report["stage_seconds"],
                    "proxy_seconds": report.get("proxy", {}).get("seconds", 0.0),
                    "ends": report["ends"], "reported_inside": report["inside_fraction"],
                    "load": load()}
    best["rss_mb"] = peak
    best["rest_seconds"] = best["seconds"] - best["tool_seconds"]
    best["polylines"], _ = our_skeleton(skeleton)
    return best


def cgal(peer, mesh, work, size, repeat, time_limit):
    """Best of `repeat` runs of the CGAL peer, or the reason it was not finished."""
    skeleton = os.path.join(work, f"cgal-{size}.polylines.txt")
    best = None
    peak = 0.0
    for _ in range(repeat):
        status, wall, cpu, rss, out, err = run([peer, mesh, skeleton], time_limit)
        if status is None:
            return {"error": f"stopped at the {time_limit:g} s limit", "over_limit": True}
        if status != 0:
            return {"error": f"exit {status}: {err.strip()}"}
        peak = max(peak, rss)
        if best is None or wall < best["seconds"]:
            report = json.loads(out)
            best = {"seconds": wall, "cpu_seconds": cpu, "tool_seconds": report["skeleton_seconds"],
                    "read_seconds": report["read_seconds"], "ends": report["ends"],
                    "load": load()}
    best["rss_mb"] = peak
    best["polylines"] = cgal_skeleton(skeleton)
    return best


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--build", default="build", help="the build folder (bin/mesh-skeleton, "
                        "bin/WriteArticulatedShape); default: build")
    parser.add_argument("--tool", help="the mesh-skeleton to measure (default: BUILD/bin/...)")
    parser.add_argument("--generator", help="default: BUILD/bin/WriteArticulatedShape")
    parser.add_argument("--tool-args", default="", help="more options for mesh-skeleton")
    parser.add_argument("--sizes", default="3k,30k,120k,480k,1.92M",
                        help="vertex counts, comma-separated (k and M suffixes)")
    parser.add_argument("--shape", default="quadruped joint 30",
                        help="WriteArticulatedShape's LIMBS POSE ANGLE")
    parser.add_argument("--repeat", type=int, default=3, help="runs per size (best kept)")
    parser.add_argument("--fit-from", default="120k", help="smallest size of the exponent's fit")
    parser.add_argument("--no-cgal", action="store_true", help="do not run CGAL's skeleton")
    parser.add_argument("--cgal-repeat", type=int, default=1, help="CGAL runs per size")
    parser.add_argument("--cgal-time-limit", type=float, default=300.0,
                        help="seconds a CGAL run may take before it is stopped (default 300)")
    parser.add_argument("--work", default=os.path.join(tempfile.gettempdir(),
                                                       "meshskeleton-scaling"))
    parser.add_argument("--json", help="write every figure to this file")
    args = parser.parse_args()
    tool = args.tool or os.path.join(args.build, "bin", "mesh-skeleton")
    generator = args.generator or os.path.join(args.build, "bin", "WriteArticulatedShape")
    for program in (tool, generator):
        if not os.access(program, os.X_OK):
            sys.exit(f"BenchmarkScaling: cannot run '{program}' (see --build, --tool, --generator)")
    sizes = [parse_size(word) for word in args.sizes.split(",") if word]
    fit_from = parse_size(args.fit_from)
    os.makedirs(args.work, exist_ok=True)
    peer = None if args.no_cgal else build_cgal_peer(args.work)
    tool_args = shlex.split(args.tool_args)

    print(f"mesh-skeleton: {tool} {' '.join(tool_args)}; shape: {args.shape}; best of "
          f"{args.repeat}; CGAL: {peer or 'not run'} (best of {args.cgal_repeat}, "
          f"limit {args.cgal_time_limit:g} s); load average {load()}")
    startup = min(run([tool, "--help"])[1] for _ in range(max(5, args.repeat)))
    print(f"mesh-skeleton --help alone (start-up and exit): {startup:.3f} s, best of "
          f"{max(5, args.repeat)}")
    print()
    print("whole s: the whole process, best of the runs (cpu s: its user + system seconds); "
          "tool s: its --json seconds (reading to skeleton), of which the stages, proxy (the "
          "simplification and the transfer of its segmentation) and other (reading, and what "
          "neither counts); rest: start-up, writing, exit")
    header = (f"{'vertices':>9} | {'whole s':>7} {'cpu s':>7} {'tool s':>7} {'rest s':>6} "
              f"{'RSS MB':>7} | "
              f"{'prep':>6} {'geod':>6} {'mds':>6} {'segm':>6} {'skel':>6} {'proxy':>6} "
              f"{'other':>6} | "
              f"{'CGAL s':>7} {'RSS MB':>7} | {'ours/CGAL':>9} | load")
    print(header)
    print("-" * len(header))
    rows = []
    cgal_stopped_at = None
    for size in sizes:
        mesh, axes = generate(generator, args.shape, size, args.work)
        row = {"vertices": off_vertex_count(mesh), "size": size, "mesh": mesh}
        row["ours"] = ours(tool, tool_args, mesh, args.work, size, args.repeat)
        if peer:
            last = next((r for r in reversed(rows) if "seconds" in r.get("cgal", {})), None)
            if cgal_stopped_at:
                row["cgal"] = {"error": f"skipped (the {cgal_stopped_at} run hit the limit)"}
            elif last and last["cgal"]["seconds"] * row["vertices"] / last["vertices"] > \
                    args.cgal_time_limit:
                row["cgal"] = {"error": "skipped (over the time limit, extrapolated linearly)"}
            else:
                row["cgal"] = cgal(peer, mesh, args.work, size, args.cgal_repeat,
                                   args.cgal_time_limit)
                if row["cgal"].get("over_limit"):
                    cgal_stopped_at = size
        figures = MeshFigures(mesh, axes)
        for who in ("ours", "cgal"):
            result = row.get(who, {})
            if "polylines" in result:
                result["inside"], result["axis_distance"] = figures.measure(
                    result.pop("polylines"))
        o, c = row["ours"], row.get("cgal", {})
        if "error" in o:
            print(f"{row['vertices']:>9} | mesh-skeleton failed: {o['error']}")
        else:
            other = o["tool_seconds"] - o["proxy_seconds"] - sum(
                o["stage_seconds"][stage] for stage in STAGES)
            stages = " ".join(f"{o['stage_seconds'][stage]:6.2f}" for stage in STAGES)
            stages += f" {o['proxy_seconds']:6.2f} {other:6.2f}"
            cgal_text = (f"{c['seconds']:7.2f} {c['rss_mb']:7.0f} | "
                         f"{o['seconds'] / c['seconds']:9.3f}" if "seconds" in c
                         else f"{c.get('error', 'not run'):>27}")
            print(f"{row['vertices']:>9} | {o['seconds']:7.3f} {o['cpu_seconds']:7.3f} "
                  f"{o['tool_seconds']:7.3f} "
                  f"{o['rest_seconds']:6.3f} {o['rss_mb']:7.0f} | {stages} | {cgal_text} | "
                  f"{o['load']}")
        rows.append(row)

    print()
    print(f"{'vertices':>9} | {'ours ends':>9} {'inside':>7} {'axisdist':>8} "
          f"{'(own inside)':>12} | {'CGAL ends':>9} {'inside':>7} {'axisdist':>8}")
    for row in rows:
        o, c = row["ours"], row.get("cgal", {})
        ours_text = (f"{o['ends']:>9} {o['inside']:7.3f} {o['axis_distance']:8.4f} "
                     f"{o['reported_inside']:12.3f}" if "inside" in o else f"{'-':>39}")
        cgal_text = (f"{c['ends']:>9} {c['inside']:7.3f} {c['axis_distance']:8.4f}"
                     if "inside" in c else f"{'-':>26}")
        print(f"{row['vertices']:>9} | {ours_text} | {cgal_text}")

    print()
    fitted = [row for row in rows if row["vertices"] >= 0.98 * fit_from]
    for who, label in (("ours", "mesh-skeleton"), ("cgal", "CGAL")):
        figures = [dict(vertices=row["vertices"], **row[who]) for row in fitted
                   if "seconds" in row.get(who, {})]
        if len(figures) < 2:
            print(f"{label}: fewer than two sizes from {fit_from} up; no exponent")
            continue
        parts = [f"whole process {exponent(figures, 'seconds'):.2f}",
                 f"its own seconds {exponent(figures, 'tool_seconds'):.2f}",
                 f"peak RSS {exponent(figures, 'rss_mb'):.2f}"]
        for stage in STAGES if who == "ours" else ():
            stage_figures = [{"vertices": f["vertices"], "seconds": f["stage_seconds"][stage]}
                             for f in figures]
            parts.append(f"{stage} {exponent(stage_figures, 'seconds'):.2f}")
        print(f"{label} growth exponent from {figures[0]['vertices']} to {figures[-1]['vertices']} "
              f"vertices ({len(figures)} sizes): " + ", ".join(parts))
    print(f"load average at the end: {load()}")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as stream:
            json.dump({"tool": tool, "shape": args.shape, "startup_seconds": startup,
                       "rows": rows}, stream, indent=1)


if __name__ == "__main__":
    main()
