"""Do the feature points of vtkMeshSkeleton correspond between two poses of one shape?

usage: /usr/bin/python3 BenchmarkPoseFeatures.py [TOSCA_DIR]
       (PYTHONPATH holding the meshskeleton package; default ../shared/data/tosca beside the
       checkout). Pairs: centaur0/centaur1 and wolf0/wolf1 (same connectivity, so a vertex id
       names the same surface point in both poses).

For each feature point of pose 0 the nearest feature point of pose 1 is found by the geodesic
distance on pose 0 between the two vertices (heat method, vtkMeshGeodesicDistance); they
correspond when it is at most RADIUS times the largest geodesic distance met (the diameter,
estimated from the rows of the feature points). The same is done from pose 1 to pose 0.
It prints figures and asserts nothing.
"""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonCore import vtkIdList

from meshskeleton import vtkMeshGeodesicDistance
from skeleton_runs import skeleton_pipeline, take_options

# --inversion, --refine-boundaries: see skeleton_runs.py.
OPTIONS = take_options()

PAIRS = [("centaur0", "centaur1"), ("wolf0", "wolf1")]
RADIUS = 0.05


def features_of(path):
    reader, skeleton = skeleton_pipeline(path, OPTIONS)
    skeleton.Update()
    ids = vtk_to_numpy(skeleton.GetOutput(2).GetPointData().GetArray("PointId")).astype(np.int64)
    return reader, ids


def geodesic_rows(reader, seeds):
    """Rows of geodesic distances on the mesh of `reader` from each seed vertex."""
    geodesic = vtkMeshGeodesicDistance()
    geodesic.SetInputConnection(reader.GetOutputPort())
    geodesic.SetGeodesicMethodToHeat()
    rows = []
    for seed in seeds:
        ids = vtkIdList()
        ids.InsertNextId(int(seed))
        geodesic.SetSeedIds(ids)
        geodesic.Update()
        rows.append(vtk_to_numpy(geodesic.GetOutput().GetPointData().GetArray("GeodesicDistance")))
    return np.array(rows)


def matched(rows, targets, limit):
    """For each row (a source feature), the distance to the nearest target; count within limit."""
    nearest = rows[:, targets].min(axis=1) if len(targets) else np.full(len(rows), np.inf)
    return int((nearest <= limit).sum()), nearest


def main():
    default = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared",
                           "data", "tosca")
    directory = sys.argv[1] if len(sys.argv) > 1 else default
    print(f"{'pair':>18} {'F0':>3} {'F1':>3} {'0->1':>5} {'1->0':>5} {'radius':>8}  "
          "nearest distances 0->1 / diameter")
    for first, second in PAIRS:
        reader0, ids0 = features_of(os.path.join(directory, first + ".off"))
        reader1, ids1 = features_of(os.path.join(directory, second + ".off"))
        rows0 = geodesic_rows(reader0, ids0)
        rows1 = geodesic_rows(reader0, ids1)  # pose 1's features, measured on pose 0
        diameter = np.nanmax(np.concatenate([rows0.ravel(), rows1.ravel()]))
        limit = RADIUS * diameter
        forward, nearest = matched(rows0, ids1, limit)
        backward, _ = matched(rows1, ids0, limit)
        print(f"{first + '/' + second:>18} {len(ids0):>3} {len(ids1):>3} {forward:>2}/{len(ids0):<2} "
              f"{backward:>2}/{len(ids1):<2} {limit:>8.2f}  "
              + " ".join(f"{d / diameter:.3f}" for d in nearest))


if __name__ == "__main__":
    main()
