"""The convenience layer: the doctests of meshskeleton.convenience, and skeletonize on a mesh file
(CGAL's dino): arrays that match the skeleton vtkPolyData, to_networkx with one node per skeleton
point and the tree's edges, save by extension, and clear errors for bad input and parameters.

usage: /usr/bin/python3 TestConvenience.py MESH_FILE TEMP_DIR   (PYTHONPATH: the package)
"""
import doctest
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402

import numpy  # noqa: E402

import meshskeleton  # noqa: E402
import meshskeleton.convenience  # noqa: E402

mesh_file, temp_dir = sys.argv[1], sys.argv[2]
checks = Checks("TestConvenience")
check = checks.check

failures, tried = doctest.testmod(meshskeleton.convenience, optionflags=doctest.ELLIPSIS)
check("the module's doctests pass", failures == 0 and tried > 0, f"{tried} tried, {failures} failed")

result = meshskeleton.skeletonize(mesh_file)
skeleton = result.skeleton
n = skeleton.GetNumberOfPoints()
print(" ", result)
check("nodes: one row per skeleton point, the points", result.nodes.shape == (n, 3)
      and all(tuple(result.nodes[i]) == skeleton.GetPoint(i) for i in range(n)))
radius = skeleton.GetPointData().GetArray("Radius")
check("radius is the point array Radius",
      result.radius.shape == (n,) and all(result.radius[i] == radius.GetValue(i) for i in range(n)))
check("node_type counts the skeleton's ends and junctions",
      int(numpy.sum(result.node_type == 1)) >= 2 and set(numpy.unique(result.node_type)) <= {0, 1, 2},
      f"{int(numpy.sum(result.node_type == 1))} ends, {int(numpy.sum(result.node_type == 2))} junctions")
# The polylines' own point pairs, counted here from the cells.
pairs = set()
for line in range(skeleton.GetNumberOfLines()):
    cell = skeleton.GetCell(skeleton.GetNumberOfVerts() + line)
    ids = [cell.GetPointId(k) for k in range(cell.GetNumberOfPoints())]
    pairs.update(frozenset(pair) for pair in zip(ids[:-1], ids[1:]))
check("edges are the polylines' consecutive points, once each",
      {frozenset(map(int, edge)) for edge in result.edges} == pairs
      and len(result.edges) == len(pairs), f"{len(result.edges)} edges")
check("branch_id and edge_length: one per edge", result.branch_id.shape == (len(result.edges),)
      and result.edge_length.shape == (len(result.edges),) and numpy.all(result.edge_length > 0))
check("segmented mesh and feature points come along",
      result.segmented_mesh.GetNumberOfPolys() > 0 and result.number_of_feature_points > 0
      and result.segmented_mesh.GetPointData().GetArray("SegmentId") is not None)

try:
    import networkx
except ImportError:
    networkx = None
    print("  (networkx not importable: to_networkx not checked)")
if networkx is not None:
    graph = result.to_networkx()
    check("to_networkx: one node per skeleton point", graph.number_of_nodes() == n,
          f"{graph.number_of_nodes()} nodes, {n} points")
    check("to_networkx: the tree's edges", {frozenset(edge) for edge in graph.edges} == pairs
          and networkx.is_tree(graph), f"{graph.number_of_edges()} edges")
    check("to_networkx: attributes", graph.nodes[0]["radius"] == result.radius[0]
          and "branch" in next(iter(graph.edges(data=True)))[2])

for extension in ("vtp", "swc", "tgf", "json", "csv"):
    path = os.path.join(temp_dir, "convenience." + extension)
    if os.path.exists(path):
        os.remove(path)
    result.save(path)
    check(f"save('{os.path.basename(path)}') writes it", os.path.getsize(path) > 0)
with open(os.path.join(temp_dir, "convenience.swc")) as stream:
    check("save('.swc') wrote SWC", stream.readline().startswith("#"))


def raises(kind, call):
    try:
        call()
    except kind as error:
        return str(error)
    return None


message = raises(TypeError, lambda: meshskeleton.skeletonize(mesh_file, NumberOfRings=3))
check("an unknown parameter is a TypeError listing the parameters",
      message is not None and "NumberOfNodeRings" in message, message)
message = raises(ValueError, lambda: meshskeleton.skeletonize(mesh_file, GeodesicMethod="fast"))
check("an unknown enumeration value is a ValueError naming the choices",
      message is not None and "fastmarching" in message, message)
message = raises(ValueError, lambda: meshskeleton.skeletonize(mesh_file, NumberOfLandmarks=1))
check("an out-of-range value is a ValueError", message is not None and "clamped" in message, message)
message = raises(meshskeleton.MeshSkeletonError,
                 lambda: meshskeleton.skeletonize(os.path.join(temp_dir, "no-such-mesh.off")))
check("a missing file is a MeshSkeletonError naming it",
      message is not None and "no-such-mesh.off" in message, message)
message = raises(meshskeleton.MeshSkeletonError, lambda: result.save(temp_dir + "/x.docx"))
check("save to an unknown extension is a MeshSkeletonError", message is not None, message)
fast = meshskeleton.skeletonize(mesh_file, GeodesicMethod="FastMarching", NumberOfNodeRings=15)
check("string and number parameters reach the filter", len(fast.nodes) > 0, repr(fast))

checks.finish()
