"""The batch driver's collection (Tools/meshskeleton_batch/collection.py) on small files this test
writes: folders searched recursively, list files, names that would clash, the vertex counts read
from each format's header for the largest-first order, and the check --resume makes."""
import os
import shutil
import struct
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "..", "Tools"))
sys.path.insert(0, os.path.join(HERE, "..", "Python"))
from checks import Checks  # noqa: E402
from meshskeleton_batch import collection  # noqa: E402


def write(path, content):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb") as stream:
        stream.write(content if isinstance(content, bytes) else content.encode())
    return path


def main():
    work = sys.argv[1]
    shutil.rmtree(work, ignore_errors=True)
    checks = Checks("BatchCollection")
    top = os.path.join(work, "shapes")
    files = {
        "a.off": "# a comment\nOFF\n\n# counts next\n12 20 0\n",
        "b.off": "OFF 7 10 0\n",
        "sub/c.ply": "ply\nformat ascii 1.0\nelement vertex 30\nproperty float x\nend_header\n",
        "sub/d.obj": "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\n",
        "sub/e.stl": "solid e\n" + "facet normal 0 0 1\nouter loop\nendloop\nendfacet\n" * 10 +
                     "endsolid e\n",
        "sub/f.vtp": '<VTKFile><PolyData><Piece NumberOfPoints="44" NumberOfPolys="1">',
        "notes.txt.bak": "not a mesh",
        ".hidden/g.off": "OFF\n1000 1 0\n",
    }
    for name, content in files.items():
        write(os.path.join(top, name), content)
    write(os.path.join(top, "sub/h.stl"),
          b"\0" * 80 + struct.pack("<I", 16) + b"\0" * 50 * 16)

    meshes = collection.gather([top])
    names = [mesh.name for mesh in meshes]
    checks.check("folder: every mesh format, recursively, hidden folders and other files left out",
                 names == ["shapes/a", "shapes/b", "shapes/sub/c", "shapes/sub/d", "shapes/sub/e",
                           "shapes/sub/f", "shapes/sub/h"], str(names))
    counts = {mesh.name: mesh.estimated_vertices for mesh in meshes}
    checks.check("vertex counts: OFF (comments, counts on the OFF line), PLY, OBJ, ASCII and "
                 "binary STL (triangles / 2), VTP", counts == {
                     "shapes/a": 12, "shapes/b": 7, "shapes/sub/c": 30, "shapes/sub/d": 4,
                     "shapes/sub/e": 5, "shapes/sub/f": 44, "shapes/sub/h": 8}, str(counts))
    order = [mesh.name for mesh in collection.largest_first(meshes)]
    checks.check("largest first", order[:3] == ["shapes/sub/f", "shapes/sub/c", "shapes/a"],
                 str(order))
    checks.check("a file that is not a mesh: 0 vertices (it goes last, its run says why)",
                 collection.estimate_vertices(write(os.path.join(work, "x.off"), "garbage")) == 0)

    list_file = write(os.path.join(work, "lists", "some.txt"),
                      "# two meshes\n../shapes/a.off\n\n../shapes/sub/c.ply  # a PLY\n")
    listed = collection.gather([list_file])
    checks.check("list file: paths relative to it, comments and blank lines skipped",
                 [(m.name, os.path.basename(m.path)) for m in listed] ==
                 [("a", "a.off"), ("c", "c.ply")], str([(m.name, m.path) for m in listed]))

    clash = write(os.path.join(work, "other", "a.off"), "OFF\n3 1 0\n")
    try:
        collection.gather([os.path.join(top, "a.off"), clash])
        checks.check("two files that would write the same outputs: refused", False)
    except collection.CollectionError as error:
        checks.check("two files that would write the same outputs: refused, naming both",
                     "a.off" in str(error) and "other" in str(error), str(error))
    try:
        collection.gather([os.path.join(work, "missing.off")])
        checks.check("a missing input: refused", False)
    except collection.CollectionError as error:
        checks.check("a missing input: refused", "does not exist" in str(error), str(error))

    output_dir = os.path.join(work, "out")
    mesh = meshes[0]
    outputs = mesh.outputs(output_dir)
    checks.check("resume: no outputs, not complete",
                 collection.completed_report(mesh, output_dir) is None)
    for kind, path in outputs.items():
        write(path, '{"vertices": 12}\n' if kind == "report" else "<VTKFile/>")
    checks.check("resume: all three outputs newer than the input, complete",
                 collection.completed_report(mesh, output_dir) == {"vertices": 12})
    input_time = os.stat(mesh.path).st_mtime
    os.utime(outputs["skeleton"], (input_time - 10, input_time - 10))
    checks.check("resume: an output older than the input, not complete",
                 collection.completed_report(mesh, output_dir) is None)
    os.utime(outputs["skeleton"], (input_time + 10, input_time + 10))
    os.remove(outputs["segmentation"])
    checks.check("resume: an output missing, not complete",
                 collection.completed_report(mesh, output_dir) is None)
    checks.finish()


if __name__ == "__main__":
    main()
