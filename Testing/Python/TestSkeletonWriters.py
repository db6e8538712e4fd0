"""The skeleton writers read back by parsers of this test's own (Python's csv and json modules, a
few lines each for SWC and TGF): the same points, radii to the bit, the same edges; one SWC/TGF
tree per connected piece, rooted at the center of its core; failures leave no file.

usage: /usr/bin/python3 TestSkeletonWriters.py MESH.off TEMP_DIR   (PYTHONPATH: the package)
"""
import csv
import json
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402

from vtkmodules.vtkCommonCore import vtkPoints  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData  # noqa: E402
from vtkmodules.vtkCommonTransforms import vtkTransform  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkAppendPolyData  # noqa: E402
from vtkmodules.vtkFiltersGeneral import vtkTransformPolyDataFilter  # noqa: E402

from meshskeleton import (vtkMeshFileReader, vtkMeshSkeleton, vtkSkeletonGraphWriter,  # noqa: E402
                          vtkSkeletonSWCWriter, vtkSkeletonTGFWriter, vtkSkeletonWriter)

mesh_file, temp_dir = sys.argv[1], sys.argv[2]
checks = Checks("TestSkeletonWriters")
check = checks.check


# ---- The skeletons: one tree, and two pieces (the tree and a shifted copy) ---------------------
reader = vtkMeshFileReader()
reader.SetFileName(mesh_file)
skeleton_filter = vtkMeshSkeleton()
skeleton_filter.SetInputConnection(reader.GetOutputPort())
skeleton_filter.Update()
one_tree = skeleton_filter.GetOutput(0)
shift = vtkTransform()
shift.Translate(10.0, 0.0, 0.0)
shifted = vtkTransformPolyDataFilter()
shifted.SetInputData(one_tree)
shifted.SetTransform(shift)
append = vtkAppendPolyData()
append.AddInputData(one_tree)
append.AddInputConnection(shifted.GetOutputPort())
append.Update()
two_trees = append.GetOutput()


class Reference:
    """What the files must hold, read from the vtkPolyData directly."""

    def __init__(self, data):
        self.points = [tuple(data.GetPoint(i)) for i in range(data.GetNumberOfPoints())]
        self.index = {point: i for i, point in enumerate(self.points)}
        arrays = data.GetPointData()
        self.radius = [arrays.GetArray("Radius").GetValue(i) for i in range(len(self.points))]
        self.segment = [arrays.GetArray("SegmentId").GetValue(i) for i in range(len(self.points))]
        self.node_type = [arrays.GetArray("NodeType").GetValue(i) for i in range(len(self.points))]
        self.component = [arrays.GetArray("ComponentId").GetValue(i)
                          for i in range(len(self.points))]
        branch_ids = data.GetCellData().GetArray("BranchId")
        self.edges = {}
        for line in range(data.GetNumberOfLines()):
            cell = data.GetCell(data.GetNumberOfVerts() + line)
            ids = [cell.GetPointId(k) for k in range(cell.GetNumberOfPoints())]
            for a, b in zip(ids[:-1], ids[1:]):
                self.edges.setdefault(frozenset((a, b)), branch_ids.GetValue(line))
        # Connected pieces, by a flood fill over the edges.
        neighbors = {i: [] for i in range(len(self.points))}
        for edge in self.edges:
            a, b = tuple(edge)
            neighbors[a].append(b)
            neighbors[b].append(a)
        self.piece = [-1] * len(self.points)
        self.pieces = 0
        for start in range(len(self.points)):
            if self.piece[start] < 0:
                stack = [start]
                self.piece[start] = self.pieces
                while stack:
                    for nxt in neighbors[stack.pop()]:
                        if self.piece[nxt] < 0:
                            self.piece[nxt] = self.pieces
                            stack.append(nxt)
                self.pieces += 1

    def core_center(self, piece):
        """The core point of `piece` nearest the mean of its core points."""
        core = [i for i in range(len(self.points)) if self.piece[i] == piece and self.segment[i] == 0]
        mean = [sum(self.points[i][k] for i in core) / len(core) for k in range(3)]
        return min(core, key=lambda i: math.dist(self.points[i], mean))


def write(writer_class, data, path):
    writer = writer_class()
    writer.SetFileName(path)
    writer.SetInputData(data)
    return writer.Write()


def check_swc(label, reference, path):
    rows = [line.split() for line in open(path) if line.strip() and not line.startswith("#")]
    check(f"{label}: SWC has one line per point", len(rows) == len(reference.points),
          f"{len(rows)} lines, {len(reference.points)} points")
    check(f"{label}: SWC lines have 7 columns", all(len(row) == 7 for row in rows))
    ids = [int(row[0]) for row in rows]
    check(f"{label}: SWC ids are 1..N in order", ids == list(range(1, len(rows) + 1)))
    parents = {int(row[0]): int(row[6]) for row in rows}
    check(f"{label}: SWC parents come before their children",
          all(parent == -1 or 0 < parent < child for child, parent in parents.items()))
    point_of = {}
    for row in rows:
        position = (float(row[2]), float(row[3]), float(row[4]))
        point_of[int(row[0])] = reference.index.get(position, -1)
    check(f"{label}: SWC positions are the skeleton's points, exactly",
          sorted(point_of.values()) == list(range(len(reference.points))))
    check(f"{label}: SWC radii are Radius, exactly",
          all(float(row[5]) == reference.radius[point_of[int(row[0])]] for row in rows))
    edges = {frozenset((point_of[child], point_of[parent]))
             for child, parent in parents.items() if parent != -1}
    check(f"{label}: SWC edges (child, parent) are the skeleton's edges",
          edges == set(reference.edges), f"{len(edges)} SWC edges, {len(reference.edges)} edges")
    roots = [int(row[0]) for row in rows if int(row[6]) == -1]
    check(f"{label}: SWC has one root per connected piece", len(roots) == reference.pieces,
          f"{len(roots)} roots, {reference.pieces} pieces")
    check(f"{label}: SWC types are 1 at the roots, 3 elsewhere",
          all(int(row[1]) == (1 if int(row[6]) == -1 else 3) for row in rows))
    check(f"{label}: each SWC root is the center of its piece's core",
          all(point_of[root] == reference.core_center(reference.piece[point_of[root]])
              for root in roots))


def check_tgf(label, reference, path):
    lines = [line.split() for line in open(path) if line.strip()]
    separator = [i for i, line in enumerate(lines) if line == ["#"]]
    check(f"{label}: TGF has one '#' line", len(separator) == 1)
    if len(separator) != 1:
        return
    nodes, bones = lines[:separator[0]], lines[separator[0] + 1:]
    check(f"{label}: TGF joints are the points, in order, exactly",
          [int(row[0]) for row in nodes] == list(range(1, len(reference.points) + 1))
          and all((float(row[1]), float(row[2]), float(row[3])) == reference.points[int(row[0]) - 1]
                  for row in nodes))
    edges = {frozenset((int(row[0]) - 1, int(row[1]) - 1)) for row in bones}
    check(f"{label}: TGF bones are the skeleton's edges", edges == set(reference.edges)
          and len(bones) == len(reference.edges), f"{len(bones)} bones")
    check(f"{label}: TGF bones are flagged as bones", all(row[2:5] == ["1", "0", "0"] for row in bones))
    children = [int(row[1]) for row in bones]
    check(f"{label}: TGF bones point away from one root per piece (each joint has one parent)",
          len(set(children)) == len(children)
          and len(reference.points) - len(children) == reference.pieces)


def check_json(label, reference, path):
    with open(path) as stream:
        graph = json.load(stream)
    nodes, links = graph["nodes"], graph["links"]
    check(f"{label}: JSON nodes are the points (id, position, radius exactly)",
          [node["id"] for node in nodes] == list(range(len(reference.points)))
          and all(tuple(node["position"]) == reference.points[node["id"]]
                  and node["radius"] == reference.radius[node["id"]] for node in nodes))
    check(f"{label}: JSON node_type, segment, component are the arrays",
          all(node["node_type"] == reference.node_type[node["id"]]
              and node["segment"] == reference.segment[node["id"]]
              and node["component"] == reference.component[node["id"]] for node in nodes))
    edges = {frozenset((link["source"], link["target"])): link for link in links}
    check(f"{label}: JSON links are the edges with their BranchId",
          set(edges) == set(reference.edges) and len(links) == len(reference.edges)
          and all(link["branch"] == reference.edges[key] for key, link in edges.items()))
    check(f"{label}: JSON lengths are the Euclidean edge lengths",
          all(math.isclose(link["length"], math.dist(reference.points[link["source"]],
                                                     reference.points[link["target"]]),
                           rel_tol=1e-12) for link in links))
    try:
        from networkx.readwrite import json_graph
    except ImportError:
        print("  (networkx not importable: node_link_graph not tried)")
        return
    import networkx
    nx_graph = json_graph.node_link_graph(graph)
    check(f"{label}: networkx reads the JSON: a forest with one tree per piece",
          nx_graph.number_of_nodes() == len(reference.points) and networkx.is_forest(nx_graph)
          and networkx.number_connected_components(nx_graph) == reference.pieces)


def check_csv(label, reference, path):
    edges_path = path[:-len(".csv")] + "-edges.csv"
    with open(path, newline="") as stream:
        nodes = list(csv.DictReader(stream))
    with open(edges_path, newline="") as stream:
        rows = list(csv.DictReader(stream))
    check(f"{label}: CSV nodes are the points (position, radius exactly)",
          [int(node["id"]) for node in nodes] == list(range(len(reference.points)))
          and all((float(n["x"]), float(n["y"]), float(n["z"])) == reference.points[int(n["id"])]
                  and float(n["radius"]) == reference.radius[int(n["id"])] for n in nodes))
    check(f"{label}: CSV node_type and segment are the arrays",
          all(int(n["node_type"]) == reference.node_type[int(n["id"])]
              and int(n["segment"]) == reference.segment[int(n["id"])] for n in nodes))
    edges = {frozenset((int(row["source"]), int(row["target"]))): row for row in rows}
    check(f"{label}: CSV edges are the edges with their BranchId",
          set(edges) == set(reference.edges) and len(rows) == len(reference.edges)
          and all(int(row["branch"]) == reference.edges[key] for key, row in edges.items()))


for label, data in (("one tree", one_tree), ("two pieces", two_trees)):
    reference = Reference(data)
    check(f"{label}: the skeleton has edges", len(reference.edges) > 0,
          f"{len(reference.points)} points, {len(reference.edges)} edges, {reference.pieces} pieces")
    stem = os.path.join(temp_dir, "writers-" + label.replace(" ", "-"))
    for writer_class, extension, checker in ((vtkSkeletonSWCWriter, "swc", check_swc),
                                             (vtkSkeletonTGFWriter, "tgf", check_tgf),
                                             (vtkSkeletonGraphWriter, "json", check_json),
                                             (vtkSkeletonGraphWriter, "csv", check_csv)):
        path = f"{stem}.{extension}"
        for stale in (path, path[:-4] + "-edges.csv"):
            if os.path.exists(stale):
                os.remove(stale)
        if check(f"{label}: {writer_class.__name__} writes {os.path.basename(path)}",
                 write(writer_class, data, path) == 1 and os.path.isfile(path)):
            checker(label, reference, path)

# ---- The factory by extension and by name -------------------------------------------------------
for name, expected in (("a.swc", "vtkSkeletonSWCWriter"), ("b.TGF", "vtkSkeletonTGFWriter"),
                       ("c.json", "vtkSkeletonGraphWriter"), ("d.csv", "vtkSkeletonGraphWriter")):
    writer = vtkSkeletonWriter.NewForFileName(name)
    check(f"NewForFileName('{name}') is a {expected}",
          writer is not None and writer.GetClassName() == expected)
check("NewForFileName('e.vtp') is None (VTK's XML writer's)",
      vtkSkeletonWriter.NewForFileName("e.vtp") is None)
forced = vtkSkeletonWriter.NewForFileName(os.path.join(temp_dir, "forced.txt"), "csv")
check("NewForFileName(..., 'csv') writes CSV to any name",
      forced.GetFileFormat() == vtkSkeletonWriter.CSV)

# ---- Lines without the skeleton's arrays, closing a cycle ------------------------------------
square = vtkPolyData()
square_points = vtkPoints()
for x, y in ((0, 0), (1, 0), (1, 1), (0, 1)):
    square_points.InsertNextPoint(x, y, 0)
square.SetPoints(square_points)
square_lines = vtkCellArray()
square_lines.InsertNextCell(5, [0, 1, 2, 3, 0])
square.SetLines(square_lines)
warnings = []
square_writer = vtkSkeletonSWCWriter()
square_writer.AddObserver("WarningEvent", lambda caller, event: warnings.append(event))
square_path = os.path.join(temp_dir, "writers-square.swc")
square_writer.SetFileName(square_path)
square_writer.SetInputData(square)
written = square_writer.Write() == 1
rows = [line.split() for line in open(square_path) if not line.startswith("#")] if written else []
check("a cycle is written as a tree (one edge left out, with a warning), radius 0 where there is "
      "no Radius", written and len(rows) == 4 and [row[6] for row in rows].count("-1") == 1
      and len(warnings) == 1 and all(float(row[5]) == 0.0 for row in rows),
      f"{len(rows)} nodes, {len(warnings)} warning(s)")
graph_path = os.path.join(temp_dir, "writers-square.json")
write(vtkSkeletonGraphWriter, square, graph_path)
with open(graph_path) as stream:
    square_graph = json.load(stream)
check("without NodeType, node types come from the degree (a cycle: all interior)",
      [node["node_type"] for node in square_graph["nodes"]] == [0, 0, 0, 0]
      and len(square_graph["links"]) == 4)

# ---- Failures: clear errors, no file ---------------------------------------------------------
messages = []


def keep(caller, event):
    messages.append(event)


mesh_path = os.path.join(temp_dir, "writers-mesh.swc")
if os.path.exists(mesh_path):
    os.remove(mesh_path)
mesh_writer = vtkSkeletonSWCWriter()
mesh_writer.AddObserver("ErrorEvent", keep)
mesh_writer.SetFileName(mesh_path)
mesh_writer.SetInputData(skeleton_filter.GetOutput(1))
check("a mesh (polygons) is refused, and no file is written",
      mesh_writer.Write() == 0 and messages and not os.path.exists(mesh_path))
# CSV writes two files: when the second cannot be written (its name is a directory), the first
# is not left behind either.
nodes_path = os.path.join(temp_dir, "writers-blocked.csv")
os.makedirs(os.path.join(temp_dir, "writers-blocked-edges.csv"), exist_ok=True)
if os.path.exists(nodes_path):
    os.remove(nodes_path)
blocked_writer = vtkSkeletonGraphWriter()
blocked_writer.AddObserver("ErrorEvent", keep)
blocked_writer.SetFileName(nodes_path)
blocked_writer.SetInputData(one_tree)
check("CSV whose edges file cannot be written fails, and leaves neither file",
      blocked_writer.Write() == 0 and not os.path.exists(nodes_path)
      and not [name for name in os.listdir(temp_dir) if name.endswith(".part")])

checks.finish()
