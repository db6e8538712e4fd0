"""What the preparation's repair (issue 18) does, and at what cost: Auto's choice and seconds on
generated meshes (WriteRepairShape: the box animal, two of them, the box insect with thin legs,
the holed and low-poly stars, a soup of fine ellipsoids of N vertices) and on every mesh given, and the preparation's seconds
with Repair Off and Auto on the meshes Auto leaves alone (the check must cost nothing there).

usage: /usr/bin/python3 BenchmarkRepair.py BUILD [--soup-vertices N] [MESH|DIR ...]
       (BUILD: a build tree; its bin/WriteRepairShape makes the generated meshes and its
       lib/python3.11/dist-packages holds meshskeleton.) Prints one line per mesh; asserts
       nothing.
"""
import argparse
import os
import subprocess
import sys
import tempfile
import time

from CompareBuilds import meshes  # noqa: E402  (the same listing of files and folders)


def prepare(meshskeleton, path, repair):
    """(seconds of the reader and the preparation, the preparation) with `repair`."""
    reader = meshskeleton.vtkMeshFileReader()
    reader.SetFileName(path)
    reader.Update()
    preparation = meshskeleton.vtkMeshPreparation()
    preparation.SetInputConnection(reader.GetOutputPort())
    preparation.SetRepair(repair)
    start = time.perf_counter()
    preparation.Update()
    return time.perf_counter() - start, preparation


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("build")
    parser.add_argument("--soup-vertices", type=int, default=100000)
    parser.add_argument("meshes", nargs="*")
    options = parser.parse_args()
    sys.path.insert(0, os.path.join(options.build, "lib", "python3.11", "dist-packages"))
    import meshskeleton
    from vtkmodules.vtkCommonCore import vtkObject
    vtkObject.GlobalWarningDisplayOff()
    off = meshskeleton.vtkMeshPreparation.REPAIR_OFF
    auto = meshskeleton.vtkMeshPreparation.REPAIR_AUTO
    with tempfile.TemporaryDirectory() as folder:
        generated = []
        for shape, count in (("box-animal", None), ("box-herd", None), ("box-insect", None),
                             ("holed", None),
                             ("low-poly", 150), ("ellipsoid-soup", options.soup_vertices)):
            path = os.path.join(folder, shape + ".off")
            command = [os.path.join(options.build, "bin", "WriteRepairShape"), shape, path]
            subprocess.run(command + ([str(count)] if count else []), check=True)
            generated.append(path)
        print(f"{'mesh':>28} {'vertices':>8} {'parts':>5} {'loops':>5} {'repair':>17} "
              f"{'filled':>6} {'open':>4} {'proxy':>6} {'repair s':>8} {'Off s':>7} {'Auto s':>7}")
        for path in generated + list(meshes(options.meshes)):
            seconds_off, plain = prepare(meshskeleton, path, off)
            seconds_auto, repaired = prepare(meshskeleton, path, auto)
            if plain.GetOutput().GetNumberOfPolys() == 0:
                print(f"{os.path.basename(path):>28} not a surface")
                continue
            print(f"{os.path.basename(path):>28} {plain.GetOutput().GetNumberOfPoints():>8} "
                  f"{repaired.GetNumberOfComponents():>5} {repaired.GetNumberOfBoundaryLoops():>5} "
                  f"{repaired.GetRepairDescription():>17} {repaired.GetNumberOfFilledHoles():>6} "
                  f"{repaired.GetNumberOfOpenBoundaryLoops():>4} "
                  f"{repaired.GetOutput().GetNumberOfPoints():>6} {repaired.GetRepairSeconds():>8.3f} "
                  f"{seconds_off:>7.3f} {seconds_auto:>7.3f}", flush=True)


if __name__ == "__main__":
    main()
