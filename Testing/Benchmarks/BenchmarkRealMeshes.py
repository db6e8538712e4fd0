"""vtkMeshSkeleton with default parameters on real meshes: feature points, branches, skeleton
ends (NodeType == 1 in output 0), inside fraction and total seconds (field data).

usage: /usr/bin/python3 BenchmarkRealMeshes.py [--inversion] [MESH.off ...]
       (PYTHONPATH holding the meshskeleton package). Without arguments: the CGAL demo meshes in
       $CGAL_MESHES (default /tmp/cgal/data/meshes, extracted from libcgal-demo's data.tar.gz) and
       the TOSCA meshes in ../shared/data/tosca beside the checkout; missing files are skipped.
--inversion finds the core by the paper's spherical inversion instead of the default flipping.
It prints figures and asserts nothing.
"""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

from skeleton_runs import skeleton_pipeline, take_options

CGAL = ["hand", "man", "dino", "armadillo", "camel", "cactus"]
TOSCA = ["wolf0", "wolf1", "centaur0", "centaur1", "cat0", "cat1"]


def default_paths():
    cgal = os.environ.get("CGAL_MESHES", "/tmp/cgal/data/meshes")
    tosca = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared",
                         "data", "tosca")
    return [os.path.join(cgal, n + ".off") for n in CGAL] + \
        [os.path.join(tosca, n + ".off") for n in TOSCA]


def field(data, name):
    array = data.GetFieldData().GetArray(name)
    return array.GetValue(0) if array else float("nan")


def main():
    options = take_options()
    arguments = sys.argv[1:]
    paths = arguments or default_paths()
    print(f"{'mesh':>10} {'vertices':>8} {'features':>8} {'branches':>8} {'ends':>5} "
          f"{'inside':>7} {'seconds':>7}")
    for path in paths:
        if not os.path.isfile(path):
            print(f"{os.path.basename(path):>10} missing, skipped")
            continue
        _, skeleton = skeleton_pipeline(path, options)
        skeleton.Update()
        tree = skeleton.GetOutput(0)
        node_type = tree.GetPointData().GetArray("NodeType")
        ends = int((vtk_to_numpy(node_type) == 1).sum()) if node_type else -1
        print(f"{os.path.splitext(os.path.basename(path))[0]:>10} "
              f"{skeleton.GetOutput(1).GetNumberOfPoints():>8} "
              f"{skeleton.GetNumberOfFeaturePoints():>8} {skeleton.GetNumberOfBranches():>8} "
              f"{ends:>5} {field(tree, 'InsideFraction'):>7.3f} {field(tree, 'TotalSeconds'):>7.2f}",
              flush=True)


if __name__ == "__main__":
    main()
