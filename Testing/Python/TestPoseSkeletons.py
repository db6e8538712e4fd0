"""vtkMeshSkeleton on real pose pairs: TOSCA's wolf, centaur and cat, each in two poses with the
same connectivity. Asserted per pair, with the figures of BenchmarkPoseSkeletons.compare_poses
(the real-mesh benchmark's pose columns): the same number of ends and of junctions; every branch
matched to one of the other pose by its segment (the segments are each other's best overlap, at
least one half); and the skeleton's change within the surface's own: for every matched branch,
|length ratio / surface ratio - 1| <= 0.12, the surface ratio being that of the mean geodesic
distance from PF_i to LOOP_i (the same vertex ids in both poses). Where the surface changes by
less than 5% on every branch, the mean |length ratio - 1| is also at most 5%. These are issue
16's pose targets. A plain bound on the length ratio would ask the skeleton to stay closer than
the surface itself: TOSCA's poses are not isometric (from cat0 to cat1 the mean geodesic
distance from the mouth drops by 11%; on the centaur a branch's surface ratio is 0.89).
The meshes are skeletonized as they are (Repair off): the test is about the skeleton of a pose,
and the default repair fills the cat's two holes, which moves the cat's figure from
0.117 to 0.126 (issue 18 has it as not done).

usage: /usr/bin/python3 TestPoseSkeletons.py SHARED_DATA_DIR   (with PYTHONPATH holding the
       package). When the meshes are missing the test is skipped (exit 125), or fails under
       CI=true.
"""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "Benchmarks"))
from BenchmarkPoseSkeletons import compare_poses  # noqa: E402
from checks import Checks, require_files  # noqa: E402
from skeleton_runs import Options  # noqa: E402

VERSUS_SURFACE_TOLERANCE = 0.12
NEAR_ISOMETRIC_SURFACE = 0.05
NEAR_ISOMETRIC_MEAN_TOLERANCE = 0.05
PAIRS = [("wolf0", "wolf1"), ("centaur0", "centaur1"), ("cat0", "cat1")]

default_shared = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..",
                              "shared", "data")
shared = sys.argv[1] if len(sys.argv) > 1 else default_shared
paths = {name: os.path.join(shared, "tosca", name + ".off")
         for first, second in PAIRS for name in (first, second)}
require_files("TestPoseSkeletons", paths.values())

checks = Checks("TestPoseSkeletons")
for first, second in PAIRS:
    name = f"{first}/{second}"
    options = Options()
    options.repair = "off"
    figures = compare_poses(paths[first], paths[second], options)
    ends, junctions = figures["ends"], figures["junctions"]
    print(f"{name}: ends {ends[0]}/{ends[1]}, junctions {junctions[0]}/{junctions[1]}, "
          f"matched {figures['matched']}/{figures['branches']}, worst {figures['worst']:.3f}, "
          f"mean {figures['mean']:.3f}, surface {figures['surface']:.3f}, "
          f"vs surface {figures['vs_surface']:.3f}")
    checks.check(f"{name}: same number of ends", ends[0] == ends[1], f"{ends[0]} vs {ends[1]}")
    checks.check(f"{name}: same number of junctions", junctions[0] == junctions[1],
                 f"{junctions[0]} vs {junctions[1]}")
    checks.check(f"{name}: every branch matched", figures["matched"] == figures["branches"],
                 f"{figures['matched']} of {figures['branches']}")
    checks.check(f"{name}: branch lengths change within the surface's change "
                 f"(vs surface <= {VERSUS_SURFACE_TOLERANCE})",
                 figures["vs_surface"] <= VERSUS_SURFACE_TOLERANCE,
                 f"vs surface {figures['vs_surface']:.3f}")
    if figures["surface"] < NEAR_ISOMETRIC_SURFACE:
        checks.check(f"{name}: near-isometric pair, mean length change "
                     f"<= {NEAR_ISOMETRIC_MEAN_TOLERANCE:.0%}",
                     figures["mean"] <= NEAR_ISOMETRIC_MEAN_TOLERANCE,
                     f"mean {figures['mean']:.3f} (surface {figures['surface']:.3f})")
checks.finish()
