"""vtkMeshSkeleton on real pose pairs: TOSCA's wolf, centaur and cat, each in two poses with the
same connectivity. Asserted, per pair: the same number of ends and of junctions, the branches
matched by their feature points (as BenchmarkPoseSkeletons matches them), and every matched
branch's length within 10% of its length in the other pose (the issue's pose target). All
branches must match, except on the cat, whose head's feature point is the mouth in one pose and
an ear in the other: the two cat meshes are not isometric (from cat0 to cat1 the mean geodesic
distance from the mouth drops by 11%, from the ear it rises by 2%), and the larger one wins.

usage: /usr/bin/python3 TestPoseSkeletons.py SHARED_DATA_DIR   (with PYTHONPATH holding the
       package). When the meshes are missing the test is skipped (exit 125), or fails under
       CI=true.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Benchmarks"))
from BenchmarkPoseSkeletons import RADIUS, correspond, skeletonize  # noqa: E402
from checks import Checks, require_files  # noqa: E402

# Measured with the defaults (worst |length ratio - 1| over the matched branches): wolf 0.022,
# centaur 0.086, cat 0.059 (5 of 6 branches matched).
LENGTH_TOLERANCE = 0.10
# (pose 0, pose 1, branches that may go unmatched)
PAIRS = [("wolf0", "wolf1", 0), ("centaur0", "centaur1", 0), ("cat0", "cat1", 1)]

default_shared = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                              "shared", "data")
shared = sys.argv[1] if len(sys.argv) > 1 else default_shared
paths = {name: os.path.join(shared, "tosca", name + ".off")
         for first, second, _ in PAIRS for name in (first, second)}
require_files("TestPoseSkeletons", paths.values())

checks = Checks("TestPoseSkeletons")
for first, second, unmatched in PAIRS:
    mesh0, ends0, junctions0, lengths0, features0, _ = skeletonize(paths[first])
    _, ends1, junctions1, lengths1, features1, _ = skeletonize(paths[second])
    diagonal = float(np.linalg.norm(mesh0.max(axis=0) - mesh0.min(axis=0)))
    pairs = correspond(mesh0, features0, features1, RADIUS * diagonal)
    deviations = [abs(lengths1.get(b1, 0.0) / lengths0[b0] - 1.0)
                  for b0, b1 in pairs if lengths0.get(b0)]
    worst = max(deviations, default=float("inf"))
    branches = max(len(features0), len(features1))
    print(f"{first}/{second}: ends {ends0}/{ends1}, junctions {junctions0}/{junctions1}, "
          f"matched {len(pairs)}/{branches}, worst length deviation {worst:.3f}")
    checks.check(f"{first}/{second}: same number of ends", ends0 == ends1, f"{ends0} vs {ends1}")
    checks.check(f"{first}/{second}: same number of junctions", junctions0 == junctions1,
                 f"{junctions0} vs {junctions1}")
    checks.check(f"{first}/{second}: branches matched (at most {unmatched} not)",
                 len(pairs) >= branches - unmatched and len(features0) == len(features1),
                 f"{len(pairs)} of {branches}")
    checks.check(f"{first}/{second}: matched branch lengths within {LENGTH_TOLERANCE:.0%}",
                 worst <= LENGTH_TOLERANCE, f"worst {worst:.3f}")
checks.finish()
