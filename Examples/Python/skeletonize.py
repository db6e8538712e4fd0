"""The curve skeleton of a mesh in one call, as numpy arrays, a networkx graph and files for other
tools: the convenience layer of the meshskeleton package.

usage: PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 skeletonize.py MESH_FILE \
           [OUTPUT_STEM]
Writes OUTPUT_STEM.swc, .tgf, .json and .csv (+ -edges.csv) when OUTPUT_STEM is given.
"""
import sys

import numpy

import meshskeleton

if len(sys.argv) not in (2, 3):
    sys.exit(__doc__)

# Parameters are the filter's settings, by the same names as in ParaView.
result = meshskeleton.skeletonize(sys.argv[1], NumberOfNodeRings=25)
print(result)
print(f"nodes {result.nodes.shape}, edges {result.edges.shape}, "
      f"radius {result.radius.min():.3g}..{result.radius.max():.3g}")
print(f"{int(numpy.sum(result.node_type == 1))} ends, {int(numpy.sum(result.node_type == 2))} "
      f"junctions, {len(set(result.branch_id.tolist()) - {0})} branches, "
      f"total length {result.edge_length.sum():.4g}")

try:
    import networkx
except ImportError:
    networkx = None
if networkx is not None:
    graph = result.to_networkx()
    tips = [node for node, degree in graph.degree() if degree == 1]
    # The longest tip-to-tip path along the skeleton (by edge length), e.g. head to tail.
    lengths = {tip: networkx.single_source_dijkstra_path_length(graph, tip, weight="length")
               for tip in tips}
    a, b = max(((a, b) for a in tips for b in tips if a < b), key=lambda p: lengths[p[0]][p[1]])
    print(f"networkx: {graph.number_of_nodes()} nodes, {graph.number_of_edges()} edges, "
          f"tree {networkx.is_tree(graph)}; longest tip-to-tip path {lengths[a][b]:.4g} "
          f"(nodes {a} and {b})")

if len(sys.argv) == 3:
    for extension in ("swc", "tgf", "json", "csv"):
        result.save(f"{sys.argv[2]}.{extension}")
        print(f"wrote {sys.argv[2]}.{extension}")
