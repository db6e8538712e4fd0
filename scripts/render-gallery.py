"""Renders the README's gallery: the skeleton over its mesh (mesh-skeleton --png: tubes by
Radius colored by branch over the translucent mesh colored by segment, feature points as balls)
for CGAL demo meshes (the libcgal-demo package) and a generated shape, as small PNGs.

usage: /usr/bin/python3 scripts/render-gallery.py BUILD_DIR OUTPUT_DIR
       (needs an X display with Debian's VTK: run it under xvfb-run)

BUILD_DIR holds bin/mesh-skeleton and bin/WriteArticulatedShape; the README's pictures are
OUTPUT_DIR = Documentation/images. Exits 125 (skipped) when no picture can be rendered here.
"""
import json
import os
import subprocess
import sys
import tarfile
import tempfile

from vtkmodules.vtkIOImage import vtkPNGReader, vtkPNGWriter
from vtkmodules.vtkImagingCore import vtkImageResize

CGAL_DATA = "/usr/share/doc/libcgal-demo/data.tar.gz"
CGAL_MESHES = ("dino", "man", "elephant", "triceratops", "cow")
# The generated shape: five limbs bent at a joint by 60 degrees, 3000 vertices.
STAR = ("star", ["5", "joint", "60", "3000"])
PICTURE_SIZE = (400, 320)  # mesh-skeleton renders 1000 x 800; the README shows them small


def shrink(source, target):
    reader = vtkPNGReader()
    reader.SetFileName(source)
    resize = vtkImageResize()
    resize.SetInputConnection(reader.GetOutputPort())
    resize.SetOutputDimensions(PICTURE_SIZE[0], PICTURE_SIZE[1], 1)
    writer = vtkPNGWriter()
    writer.SetFileName(target)
    writer.SetInputConnection(resize.GetOutputPort())
    writer.Write()
    return writer.GetErrorCode() == 0


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    build_dir, output_dir = sys.argv[1], sys.argv[2]
    tool = os.path.join(build_dir, "bin", "mesh-skeleton")
    shape_writer = os.path.join(build_dir, "bin", "WriteArticulatedShape")
    os.makedirs(output_dir, exist_ok=True)
    with tempfile.TemporaryDirectory() as work:
        meshes = []
        with tarfile.open(CGAL_DATA) as archive:
            for name in CGAL_MESHES:
                member = f"data/meshes/{name}.off"
                archive.extract(member, work)
                meshes.append((name, os.path.join(work, member)))
        star_file = os.path.join(work, "star.off")
        subprocess.run([shape_writer] + STAR[1] + [star_file], check=True,
                       stdout=subprocess.DEVNULL)
        meshes.append((STAR[0], star_file))
        for name, mesh in meshes:
            picture = os.path.join(work, name + ".png")
            run = subprocess.run([tool, mesh, "--json", "--png", picture], capture_output=True,
                                 text=True)
            if run.returncode == 4 and "X display" in run.stderr:
                print("SKIPPED:", run.stderr.strip())
                return 125
            if run.returncode != 0:
                print(f"{name}: mesh-skeleton failed ({run.returncode}): {run.stderr.strip()}")
                return 1
            report = json.loads(run.stdout)
            target = os.path.join(output_dir, f"skeleton-{name}.png")
            if not shrink(picture, target):
                print(f"{name}: cannot write {target}")
                return 1
            print(f"{target}: {report['vertices']} vertices, {report['feature_points']} feature "
                  f"points, {report['ends']} ends, {report['junctions']} junctions, "
                  f"{100 * report['inside_fraction']:.1f}% inside")
    return 0


if __name__ == "__main__":
    sys.exit(main())
