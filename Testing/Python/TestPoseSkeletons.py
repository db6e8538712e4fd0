"""vtkMeshSkeleton on real pose pairs: TOSCA's wolf, centaur and cat, each in two poses with the
same connectivity. Asserted, per pair: the same number of ends and of junctions, every branch
matched to one of the other pose by its segment (as BenchmarkPoseSkeletons matches them: the
segments are each other's best overlap, at least one half), and every matched branch's length
within 10% of its length in the other pose (the issue's pose target).

The cat's head is the hard case: its feature point is the mouth in cat0 and an ear in cat1 (the
two meshes are not isometric: from cat0 to cat1 the mean geodesic distance from the mouth drops
by 11%, from the ear it rises by 2%). Its rings start at the top of the head's largest part in
cat0, where the mouth is a small appendage (RingsFromMainTip); from the feature points, the
head's lengths differ by 30%.

usage: /usr/bin/python3 TestPoseSkeletons.py SHARED_DATA_DIR   (with PYTHONPATH holding the
       package). When the meshes are missing the test is skipped (exit 125), or fails under
       CI=true.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Benchmarks"))
from BenchmarkPoseSkeletons import PoseSkeleton, correspond  # noqa: E402
from checks import Checks, require_files  # noqa: E402

# Measured with the defaults (worst |length ratio - 1| over the matched branches): wolf 0.022,
# centaur 0.086, cat 0.059, all branches matched.
LENGTH_TOLERANCE = 0.10
PAIRS = [("wolf0", "wolf1"), ("centaur0", "centaur1"), ("cat0", "cat1")]

default_shared = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                              "shared", "data")
shared = sys.argv[1] if len(sys.argv) > 1 else default_shared
paths = {name: os.path.join(shared, "tosca", name + ".off")
         for first, second in PAIRS for name in (first, second)}
require_files("TestPoseSkeletons", paths.values())

checks = Checks("TestPoseSkeletons")
for first, second in PAIRS:
    pose0, pose1 = PoseSkeleton(paths[first]), PoseSkeleton(paths[second])
    pairs = correspond(pose0, pose1)
    deviations = [abs(pose1.lengths.get(b1, 0.0) / pose0.lengths[b0] - 1.0)
                  for b0, b1 in pairs if pose0.lengths.get(b0)]
    worst = max(deviations, default=float("inf"))
    branches = max(len(pose0.features), len(pose1.features))
    print(f"{first}/{second}: ends {pose0.ends}/{pose1.ends}, "
          f"junctions {pose0.junctions}/{pose1.junctions}, matched {len(pairs)}/{branches}, "
          f"worst length deviation {worst:.3f}")
    checks.check(f"{first}/{second}: same number of ends", pose0.ends == pose1.ends,
                 f"{pose0.ends} vs {pose1.ends}")
    checks.check(f"{first}/{second}: same number of junctions",
                 pose0.junctions == pose1.junctions, f"{pose0.junctions} vs {pose1.junctions}")
    checks.check(f"{first}/{second}: every branch matched",
                 len(pairs) == branches and len(pose0.features) == len(pose1.features),
                 f"{len(pairs)} of {branches}")
    checks.check(f"{first}/{second}: matched branch lengths within {LENGTH_TOLERANCE:.0%}",
                 worst <= LENGTH_TOLERANCE, f"worst {worst:.3f}")
checks.finish()
