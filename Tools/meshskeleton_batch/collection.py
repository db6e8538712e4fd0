"""The meshes of a batch: gathered from files, folders and list files, named after their place in
the input, ordered largest first, and checked for outputs a previous run completed."""
import json
import os
import re
import struct

# The formats mesh-skeleton reads (vtkMeshFileReader); folders are searched for these.
MESH_EXTENSIONS = (".off", ".obj", ".ply", ".stl", ".vtp", ".vtk")
# An input file with one of these extensions lists mesh paths, one a line ('#' starts a comment),
# relative to the list file's folder.
LIST_EXTENSIONS = (".txt", ".list", ".lst")
OUTPUT_SUFFIXES = {"skeleton": ".skeleton.vtp", "segmentation": ".segmentation.vtp",
                   "report": ".json"}
# How far into a file the header counts are looked for.
HEADER_BYTES = 1 << 16
READ_CHUNK_BYTES = 1 << 22


def output_paths(output_dir, name):
    """{"skeleton": ..., "segmentation": ..., "report": ...}: the outputs of the mesh `name`."""
    base = os.path.join(output_dir, name)
    return {kind: base + suffix for kind, suffix in OUTPUT_SUFFIXES.items()}


class Mesh:
    """One input mesh: `path` (absolute), `name` (its outputs' path under the output folder,
    without suffix), `index` (its place in the collection) and `estimated_vertices`."""

    def __init__(self, index, path, name):
        self.index = index
        self.path = path
        self.name = name
        self.estimated_vertices = estimate_vertices(path)

    def outputs(self, output_dir):
        return output_paths(output_dir, self.name)

    def as_task(self):
        return {"index": self.index, "path": self.path, "name": self.name}


class CollectionError(Exception):
    """An input that cannot make a collection (missing, unreadable list, clashing names)."""


def _list_entries(list_file):
    folder = os.path.dirname(os.path.abspath(list_file))
    try:
        with open(list_file, encoding="utf-8") as stream:
            lines = stream.read().splitlines()
    except (OSError, UnicodeDecodeError) as error:
        raise CollectionError(f"cannot read the list file '{list_file}': {error}") from error
    for line in lines:
        entry = line.split("#", 1)[0].strip()
        if entry:
            path = os.path.normpath(os.path.join(folder, entry))
            relative = os.path.relpath(path, folder)
            yield path, relative if not relative.startswith("..") else os.path.basename(path)


def _folder_entries(folder):
    folder = os.path.abspath(folder)
    top = os.path.basename(os.path.normpath(folder))
    for root, directories, files in os.walk(folder):
        directories[:] = sorted(d for d in directories if not d.startswith("."))
        for file_name in sorted(files):
            if file_name.lower().endswith(MESH_EXTENSIONS):
                path = os.path.join(root, file_name)
                yield path, os.path.join(top, os.path.relpath(path, folder))


def _strip_extension(relative):
    stem, extension = os.path.splitext(relative)
    return stem if extension else relative


def gather(inputs):
    """The meshes named by `inputs` (files, folders searched recursively, list files), in a stable
    order by name. Raises CollectionError for a missing input or two meshes whose outputs would
    have the same name. A mesh file that is broken is kept: its run reports why."""
    entries = []
    for given in inputs:
        if os.path.isdir(given):
            entries.extend(_folder_entries(given))
        elif os.path.isfile(given) and given.lower().endswith(LIST_EXTENSIONS):
            entries.extend(_list_entries(given))
        elif os.path.exists(given):
            entries.append((os.path.abspath(given), os.path.basename(given)))
        else:
            raise CollectionError(f"'{given}' does not exist")
    by_name = {}
    for path, relative in entries:
        name = _strip_extension(relative).replace(os.sep, "/")
        if name in by_name and by_name[name] != path:
            raise CollectionError(f"'{by_name[name]}' and '{path}' would both write '{name}.*'; "
                                  "give their folders instead, or rename one")
        by_name[name] = path
    return [Mesh(index, by_name[name], name) for index, name in enumerate(sorted(by_name))]


def largest_first(meshes):
    """The order meshes are handed out in: the largest first, so that a huge mesh does not start
    last and keep one rank busy after the others have finished."""
    return sorted(meshes, key=lambda mesh: (-mesh.estimated_vertices, mesh.index))


def _first_integers(text, count):
    numbers = re.findall(rb"[-+]?\d+", text)
    return [int(n) for n in numbers[:count]] if len(numbers) >= count else None


def _count_in_file(path, pattern):
    """Occurrences of the bytes `pattern` in the file, read in chunks."""
    total = 0
    tail = b""
    with open(path, "rb") as stream:
        while True:
            chunk = stream.read(READ_CHUNK_BYTES)
            if not chunk:
                return total
            block = tail + chunk
            total += block.count(pattern)
            # The last bytes, too short to hold the pattern, start the next block: a pattern split
            # across two chunks is counted there, and none is counted twice.
            tail = block[len(block) - len(pattern) + 1:]


def estimate_vertices(path):
    """The vertex count from the file's header (OFF, PLY, VTP, legacy VTK) or a cheap count (OBJ
    vertex lines, STL triangles / 2); 0 when unknown (the mesh then goes last; its run will say
    what is wrong with it). Only used to order the work."""
    extension = os.path.splitext(path)[1].lower()
    try:
        with open(path, "rb") as stream:
            head = stream.read(HEADER_BYTES)
        if extension == ".off":
            lines = [line.split(b"#", 1)[0].strip() for line in head.splitlines()]
            lines = [line for line in lines if line]
            if lines and lines[0].endswith(b"OFF"):
                counts = _first_integers(b" ".join(lines[1:3]), 1)
            else:
                counts = _first_integers(lines[0][lines[0].find(b"OFF") + 3:], 1) if lines else None
            return max(0, counts[0]) if counts else 0
        if extension == ".ply":
            match = re.search(rb"element\s+vertex\s+(\d+)", head)
            return int(match.group(1)) if match else 0
        if extension == ".vtp":
            return sum(int(n) for n in re.findall(rb'NumberOfPoints="(\d+)"', head))
        if extension == ".vtk":
            match = re.search(rb"POINTS\s+(\d+)", head)
            return int(match.group(1)) if match else 0
        if extension == ".stl":
            size = os.path.getsize(path)
            if len(head) >= 84:
                (triangles,) = struct.unpack("<I", head[80:84])
                if size == 84 + 50 * triangles:
                    return triangles // 2
            return _count_in_file(path, b"endfacet") // 2
        if extension == ".obj":
            return _count_in_file(path, b"\nv ") + (1 if head.startswith(b"v ") else 0)
    except (OSError, ValueError, struct.error):
        return 0
    return 0


def completed_report(mesh, output_dir):
    """The JSON report of `mesh` when a previous run completed it: every output present and none
    older than the input. None otherwise (the mesh is run again)."""
    outputs = mesh.outputs(output_dir)
    try:
        input_time = os.stat(mesh.path).st_mtime_ns
        if any(os.stat(path).st_mtime_ns < input_time for path in outputs.values()):
            return None
        with open(outputs["report"], encoding="utf-8") as stream:
            report = json.load(stream)
    except (OSError, ValueError):
        return None
    return report if isinstance(report, dict) else None
