"""Are the skeletons of two poses of one shape the same tree with the same branch lengths?

usage: /usr/bin/python3 BenchmarkPoseSkeletons.py [--inversion] [--refine-boundaries] [TOSCA_DIR]
       (PYTHONPATH holding the meshskeleton package; default ../shared/data/tosca beside the
       checkout). Pairs: wolf0/wolf1, centaur0/centaur1, cat0/cat1 (same connectivity, so a vertex
       id names the same surface point in both poses).

For each pose, vtkMeshSkeleton (defaults; --inversion for the paper's core, --refine-boundaries
for the minimum-cut rings) gives the skeleton's
ends and junctions (point NodeType) and, per branch, its length (the lines of cell BranchId i)
and its feature point (output 2, PointId). Branches of the two poses correspond when their
feature points, both placed on pose 0's surface by vertex id, are mutual nearest neighbours
within RADIUS times pose 0's bounding-box diagonal. Printed: ends and junctions of both poses,
the corresponding branches, and the ratio of their lengths (pose 1 / pose 0: worst and mean
|ratio - 1|, the issue's target is within 10%) and the core's length ratio. A branch's length
runs from its first ring to the junction with the core, its link to the core included.
"surface" tells how much the shape itself changes: per matched branch, the geodesic distance
(fast marching) from PF_i to the vertices of LOOP_i in pose 1 over the same in pose 0, the same
vertex ids in both (worst |ratio - 1|). A pose pair that is not isometric cannot give branch
lengths closer than that. "vs surface" is the worst |(length ratio) / (surface ratio) - 1| over
the matched branches: how far the skeleton's change goes beyond the surface's own. Asserts
nothing.
"""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdList

from meshskeleton import vtkMeshFileReader, vtkMeshGeodesicDistance
from skeleton_runs import skeleton_pipeline, take_options

OPTIONS = take_options()

PAIRS = [("wolf0", "wolf1"), ("centaur0", "centaur1"), ("cat0", "cat1")]
RADIUS = 0.05


def skeletonize(path):
    """Mesh points, ends, junctions, {branch id: length}, {branch id: feature vertex} and
    {branch id: LOOP_i vertices}."""
    reader, skeleton = skeleton_pipeline(path, OPTIONS)
    skeleton.Update()
    lines = skeleton.GetOutput(0)
    points = vtk_to_numpy(lines.GetPoints().GetData())
    node_types = vtk_to_numpy(lines.GetPointData().GetArray("NodeType"))
    branch_ids = vtk_to_numpy(lines.GetCellData().GetArray("BranchId"))
    lengths = {}
    ids = vtkIdList()
    for cell in range(lines.GetNumberOfCells()):
        lines.GetCellPoints(cell, ids)
        chain = [ids.GetId(k) for k in range(ids.GetNumberOfIds())]
        branch = int(branch_ids[cell])
        for a, b in zip(chain[:-1], chain[1:]):
            step = float(np.linalg.norm(points[b] - points[a]))
            lengths[branch] = lengths.get(branch, 0.0) + step
    features = skeleton.GetOutput(2).GetPointData()
    feature_of = dict(zip(vtk_to_numpy(features.GetArray("SegmentId")).astype(int).tolist(),
                          vtk_to_numpy(features.GetArray("PointId")).astype(int).tolist()))
    mesh = vtk_to_numpy(reader.GetOutput().GetPoints().GetData())
    rings = vtk_to_numpy(skeleton.GetOutput(1).GetPointData().GetArray("ConnectingRing"))
    loops = {branch: np.flatnonzero(rings == branch) for branch in feature_of}
    return (mesh, int((node_types == 1).sum()), int((node_types == 2).sum()), lengths, feature_of,
            loops)


class SurfaceDistances:
    """Geodesic distances (fast marching) on the mesh file `path`, read and set up once."""

    def __init__(self, path):
        self.reader = vtkMeshFileReader()
        self.reader.SetFileName(path)
        self.geodesic = vtkMeshGeodesicDistance()
        self.geodesic.SetInputConnection(self.reader.GetOutputPort())
        self.geodesic.SetMethod(vtkMeshGeodesicDistance.FASTMARCHING)

    def mean(self, feature, loop):
        """Mean distance from vertex `feature` to the vertices `loop`."""
        self.geodesic.RemoveAllSeedIds()
        self.geodesic.AddSeedId(int(feature))
        self.geodesic.Update()
        output = self.geodesic.GetOutput()
        distances = vtk_to_numpy(output.GetPointData().GetArray("GeodesicDistance"))
        return float(np.mean(distances[loop]))


def correspond(mesh0, features0, features1, limit):
    """Mutual nearest feature points (positions on pose 0): [(branch in 0, branch in 1)]."""
    branches0, branches1 = list(features0), list(features1)
    if not branches0 or not branches1:
        return []
    p0 = mesh0[[features0[b] for b in branches0]]
    p1 = mesh0[[features1[b] for b in branches1]]
    distances = np.linalg.norm(p0[:, None, :] - p1[None, :, :], axis=2)
    pairs = []
    for i, b0 in enumerate(branches0):
        j = int(np.argmin(distances[i]))
        if int(np.argmin(distances[:, j])) == i and distances[i, j] <= limit:
            pairs.append((b0, branches1[j]))
    return pairs


def main():
    default = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared",
                           "data", "tosca")
    directory = sys.argv[1] if len(sys.argv) > 1 else default
    print(f"{'pair':>18} {'ends':>7} {'junct':>7} {'matched':>8} {'worst':>7} {'mean':>7} "
          f"{'core':>6} {'surface':>7} {'vs surface':>10}  "
          "branch length ratios (pose 1 / pose 0)")
    for first, second in PAIRS:
        paths = [os.path.join(directory, name + ".off") for name in (first, second)]
        if not all(os.path.exists(p) for p in paths):
            print(f"{first + '/' + second:>18} missing, skipped")
            continue
        mesh0, ends0, junctions0, lengths0, features0, loops0 = skeletonize(paths[0])
        _, ends1, junctions1, lengths1, features1, _ = skeletonize(paths[1])
        diagonal = float(np.linalg.norm(mesh0.max(axis=0) - mesh0.min(axis=0)))
        pairs = correspond(mesh0, features0, features1, RADIUS * diagonal)
        pairs = [(b0, b1) for b0, b1 in pairs if lengths0.get(b0) and len(loops0[b0])]
        ratios = [lengths1.get(b1, 0.0) / lengths0[b0] for b0, b1 in pairs]
        deviations = [abs(r - 1.0) for r in ratios]
        surfaces = [SurfaceDistances(p) for p in paths]
        surface_ratios = [surfaces[1].mean(features0[b0], loops0[b0]) /
                          surfaces[0].mean(features0[b0], loops0[b0]) for b0, _ in pairs]
        surface = [abs(r - 1.0) for r in surface_ratios]
        beyond = [abs(r / q - 1.0) for r, q in zip(ratios, surface_ratios) if q > 0.0]
        core = lengths1.get(0, 0.0) / lengths0[0] if lengths0.get(0) else float("nan")
        print(f"{first + '/' + second:>18} {ends0:>3}/{ends1:<3} {junctions0:>3}/{junctions1:<3} "
              f"{len(pairs):>3}/{max(len(features0), len(features1)):<4} "
              f"{max(deviations, default=float('nan')):>7.3f} "
              f"{np.mean(deviations) if deviations else float('nan'):>7.3f} {core:>6.3f} "
              f"{max(surface, default=float('nan')):>7.3f} "
              f"{max(beyond, default=float('nan')):>10.3f}  "
              + " ".join(f"{r:.3f}" for r in ratios))


if __name__ == "__main__":
    main()
