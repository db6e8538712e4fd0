"""Are the skeletons of two poses of one shape the same tree with the same branch lengths?

usage: /usr/bin/python3 BenchmarkPoseSkeletons.py [--inversion] [--refine-boundaries] [TOSCA_DIR]
       (PYTHONPATH holding the meshskeleton package; default ../shared/data/tosca beside the
       checkout). Pairs: wolf0/wolf1, centaur0/centaur1, cat0/cat1 (same connectivity, so a vertex
       id names the same surface point in both poses).

For each pose, vtkMeshSkeleton (defaults; --inversion for the paper's core, --refine-boundaries
for the minimum-cut rings) gives the skeleton's ends and junctions (point NodeType), per branch
its length (the lines of cell BranchId i), its end (the NodeType 1 point of those lines), its
feature point (output 2, PointId) and its segment (output 1, SegmentId). Branches of the two
poses correspond when their segments are each other's best match by overlap (intersection over
union of the vertex ids) and overlap by at least half. Printed: ends and junctions of both
poses, the corresponding branches, the ratio of their lengths (pose 1 / pose 0: worst and mean
|ratio - 1|, the issue's target is within 10%) and the core's length ratio. A branch's length
runs from its first ring to the junction with the core, its link to the core included.
"end" is the worst distance between corresponding branch ends, both placed on pose 0's surface
(an end by its nearest vertex), over pose 0's bounding-box diagonal: whether the skeletons end
at the same place of the body. "PF" counts the corresponding branches whose feature points,
placed the same way, lie within RADIUS diagonals of each other: a branch can end in several tips
of near-equal prominence (a head's snout and ears), and the segmentation may pick another in the
other pose.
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
from skeleton_runs import Options, skeleton_pipeline, take_options

PAIRS = [("wolf0", "wolf1"), ("centaur0", "centaur1"), ("cat0", "cat1")]
RADIUS = 0.05


class PoseSkeleton:
    """What the benchmark reads from the skeleton of one pose (`options`: skeleton_runs's)."""

    def __init__(self, path, options=Options()):
        reader, skeleton = skeleton_pipeline(path, options)
        skeleton.Update()
        lines = skeleton.GetOutput(0)
        points = vtk_to_numpy(lines.GetPoints().GetData())
        node_types = vtk_to_numpy(lines.GetPointData().GetArray("NodeType"))
        branch_ids = vtk_to_numpy(lines.GetCellData().GetArray("BranchId"))
        self.mesh = vtk_to_numpy(reader.GetOutput().GetPoints().GetData())
        self.diagonal = float(np.linalg.norm(self.mesh.max(axis=0) - self.mesh.min(axis=0)))
        self.ends = int((node_types == 1).sum())
        self.junctions = int((node_types == 2).sum())
        # {branch id: length}, {branch id: nearest mesh vertex of its end}
        self.lengths = {}
        self.end_vertices = {}
        ids = vtkIdList()
        for cell in range(lines.GetNumberOfCells()):
            lines.GetCellPoints(cell, ids)
            chain = [ids.GetId(k) for k in range(ids.GetNumberOfIds())]
            branch = int(branch_ids[cell])
            for a, b in zip(chain[:-1], chain[1:]):
                step = float(np.linalg.norm(points[b] - points[a]))
                self.lengths[branch] = self.lengths.get(branch, 0.0) + step
            for p in chain:
                if node_types[p] == 1:
                    nearest = np.argmin(np.linalg.norm(self.mesh - points[p], axis=1))
                    self.end_vertices[branch] = int(nearest)
        features = skeleton.GetOutput(2).GetPointData()
        # {branch id: feature vertex}
        self.features = dict(zip(
            vtk_to_numpy(features.GetArray("SegmentId")).astype(int).tolist(),
            vtk_to_numpy(features.GetArray("PointId")).astype(int).tolist()))
        segmented = skeleton.GetOutput(1).GetPointData()
        self.segments = vtk_to_numpy(segmented.GetArray("SegmentId")).astype(int)
        rings = vtk_to_numpy(segmented.GetArray("ConnectingRing"))
        # {branch id: LOOP_i vertices}
        self.loops = {branch: np.flatnonzero(rings == branch) for branch in self.features}


class SurfaceDistances:
    """Geodesic distances (fast marching) on the mesh file `path`, read and set up once."""

    def __init__(self, path):
        self.reader = vtkMeshFileReader()
        self.reader.SetFileName(path)
        self.geodesic = vtkMeshGeodesicDistance()
        self.geodesic.SetInputConnection(self.reader.GetOutputPort())
        self.geodesic.SetGeodesicMethod(vtkMeshGeodesicDistance.FASTMARCHING)

    def mean(self, feature, loop):
        """Mean distance from vertex `feature` to the vertices `loop`."""
        self.geodesic.RemoveAllSeedIds()
        self.geodesic.AddSeedId(int(feature))
        self.geodesic.Update()
        output = self.geodesic.GetOutput()
        distances = vtk_to_numpy(output.GetPointData().GetArray("GeodesicDistance"))
        return float(np.mean(distances[loop]))


def correspond(pose0, pose1):
    """Branches whose segments are each other's best match by overlap, at least one half:
    [(branch in 0, branch in 1)]."""
    branches0, branches1 = sorted(pose0.features), sorted(pose1.features)
    if not branches0 or not branches1:
        return []
    overlap = np.zeros((len(branches0), len(branches1)))
    for i, b0 in enumerate(branches0):
        in0 = pose0.segments == b0
        for j, b1 in enumerate(branches1):
            in1 = pose1.segments == b1
            union = np.count_nonzero(in0 | in1)
            overlap[i, j] = np.count_nonzero(in0 & in1) / union if union else 0.0
    pairs = []
    for i, b0 in enumerate(branches0):
        j = int(np.argmax(overlap[i]))
        if int(np.argmax(overlap[:, j])) == i and overlap[i, j] >= 0.5:
            pairs.append((b0, branches1[j]))
    return pairs


def apart(pose0, vertex0, vertex1):
    """Distance between two vertex ids, both placed on pose 0, over pose 0's diagonal."""
    return float(np.linalg.norm(pose0.mesh[vertex0] - pose0.mesh[vertex1])) / pose0.diagonal


def compare_poses(path0, path1, options):
    """The figures of one pose pair (meshes `path0`, `path1`): a dict, NaN where undefined."""
    pose0, pose1 = PoseSkeleton(path0, options), PoseSkeleton(path1, options)
    pairs = [(b0, b1) for b0, b1 in correspond(pose0, pose1)
             if pose0.lengths.get(b0) and len(pose0.loops[b0])]
    ratios = [pose1.lengths.get(b1, 0.0) / pose0.lengths[b0] for b0, b1 in pairs]
    deviations = [abs(r - 1.0) for r in ratios]
    same_feature = sum(apart(pose0, pose0.features[b0], pose1.features[b1]) <= RADIUS
                       for b0, b1 in pairs)
    ends_apart = [apart(pose0, pose0.end_vertices[b0], pose1.end_vertices[b1])
                  for b0, b1 in pairs
                  if b0 in pose0.end_vertices and b1 in pose1.end_vertices]
    surfaces = [SurfaceDistances(p) for p in (path0, path1)]
    surface_ratios = [surfaces[1].mean(pose0.features[b0], pose0.loops[b0]) /
                      surfaces[0].mean(pose0.features[b0], pose0.loops[b0])
                      for b0, _ in pairs]
    surface = [abs(r - 1.0) for r in surface_ratios]
    beyond = [abs(r / q - 1.0) for r, q in zip(ratios, surface_ratios) if q > 0.0]
    core = (pose1.lengths.get(0, 0.0) / pose0.lengths[0] if pose0.lengths.get(0)
            else float("nan"))
    nan = float("nan")
    return {"ends": [pose0.ends, pose1.ends], "junctions": [pose0.junctions, pose1.junctions],
            "matched": len(pairs), "branches": max(len(pose0.features), len(pose1.features)),
            "same_feature": same_feature, "end_apart": max(ends_apart, default=nan),
            "worst": max(deviations, default=nan),
            "mean": float(np.mean(deviations)) if deviations else nan, "core": core,
            "surface": max(surface, default=nan), "vs_surface": max(beyond, default=nan),
            "ratios": ratios}


PAIR_HEADER = (f"{'pair':>18} {'ends':>7} {'junct':>7} {'matched':>8} {'PF':>3} {'end':>6} "
               f"{'worst':>7} {'mean':>7} {'core':>6} {'surface':>7} {'vs surface':>10}  "
               "branch length ratios (pose 1 / pose 0)")


def pair_row(name, figures):
    """One printed line of `figures` (from compare_poses) under PAIR_HEADER."""
    return (f"{name:>18} {figures['ends'][0]:>3}/{figures['ends'][1]:<3} "
            f"{figures['junctions'][0]:>3}/{figures['junctions'][1]:<3} "
            f"{figures['matched']:>3}/{figures['branches']:<4} "
            f"{figures['same_feature']:>3} {figures['end_apart']:>6.3f} "
            f"{figures['worst']:>7.3f} {figures['mean']:>7.3f} {figures['core']:>6.3f} "
            f"{figures['surface']:>7.3f} {figures['vs_surface']:>10.3f}  "
            + " ".join(f"{r:.3f}" for r in figures["ratios"]))


def main():
    options = take_options()
    default = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared",
                           "data", "tosca")
    directory = sys.argv[1] if len(sys.argv) > 1 else default
    print(PAIR_HEADER)
    for first, second in PAIRS:
        paths = [os.path.join(directory, name + ".off") for name in (first, second)]
        if not all(os.path.exists(p) for p in paths):
            print(f"{first + '/' + second:>18} missing, skipped")
            continue
        print(pair_row(first + "/" + second, compare_poses(paths[0], paths[1], options)))


if __name__ == "__main__":
    main()
