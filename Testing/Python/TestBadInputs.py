"""Bad and awkward inputs through mesh-skeleton (issue 17): every one must give its exit status and
one clear line on standard error (no crash, hang, ANSI dump or unbounded memory), and nothing the
user gave may be overwritten or left half-written.

The files are made here, in WORK_DIR, so that a plain clone runs this without ../shared.

usage: TestBadInputs.py TOOL WORK_DIR STAR_MESH
       TestBadInputs.py --table BASE_TOOL TOOL WORK_DIR STAR_MESH   (before/after table, no checks)
"""
import json
import math
import os
import random
import re
import resource
import shutil
import signal
import struct
import subprocess
import sys
import time

TV = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
T = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"
TET_OFF = "OFF\n4 4 0\n" + TV + T
TIMEOUT = 120
# A refused file may cost this much memory above a tiny valid run, plus a small multiple of its size.
MEMORY_ALLOWANCE_KB = 64 * 1024
MEMORY_PER_FILE_BYTE = 4


def limit_file_size():
    """In the child: files cannot grow past 4 kB, and writing more fails instead of killing."""
    resource.setrlimit(resource.RLIMIT_FSIZE, (4096, 4096))
    signal.signal(signal.SIGXFSZ, signal.SIG_IGN)


def run(tool, arguments, cwd, small_files=False):
    """Exit status (negative: the signal; None: timed out), stdout, stderr, peak RSS (kB) and
    seconds of one run. GNU time measures the memory: a child forked from this process would
    count this process's own memory in its peak (Linux keeps it across exec)."""
    start = time.monotonic()
    measure = os.path.abspath(os.path.join(cwd, ".time"))
    process = subprocess.Popen(["/usr/bin/time", "-o", measure, "-f", "%M", tool] + arguments,
                               cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                               preexec_fn=limit_file_size if small_files else None,
                               start_new_session=True)
    try:
        stdout, stderr = process.communicate(timeout=TIMEOUT)
        code = process.returncode
    except subprocess.TimeoutExpired:
        os.killpg(process.pid, signal.SIGKILL)  # GNU time and the tool under it
        stdout, stderr = process.communicate()
        code = None
    rss = 0
    if os.path.exists(measure):
        for line in open(measure).read().split("\n"):
            signal_match = re.match(r"Command terminated by signal (\d+)", line)
            if signal_match:
                code = -int(signal_match.group(1))
            elif line.strip().isdigit():
                rss = int(line)
        os.remove(measure)
    return (code, stdout.decode(errors="replace"), stderr.decode(errors="replace"), rss,
            time.monotonic() - start)


def icosphere(subdivisions, scale=1.0):
    """Vertices and triangles of a unit icosphere (outward), coordinates multiplied by scale."""
    t = (1 + 5 ** 0.5) / 2
    vertices = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t),
                (0, 1, -t), (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    faces = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
             (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
             (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1)]
    vertices = [tuple(c / math.sqrt(sum(x * x for x in v)) for c in v) for v in vertices]
    for _ in range(subdivisions):
        middle = {}

        def midpoint(a, b):
            key = (min(a, b), max(a, b))
            if key not in middle:
                p = [(x + y) / 2 for x, y in zip(vertices[a], vertices[b])]
                n = math.sqrt(sum(x * x for x in p))
                vertices.append(tuple(x / n for x in p))
                middle[key] = len(vertices) - 1
            return middle[key]
        refined = []
        for a, b, c in faces:
            ab, bc, ca = midpoint(a, b), midpoint(b, c), midpoint(c, a)
            refined += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = refined
    return [tuple(scale * x for x in v) for v in vertices], faces


def off_text(vertices, faces):
    lines = ["OFF", "%d %d 0" % (len(vertices), len(faces))]
    lines += ["%r %r %r" % v for v in vertices]
    lines += ["%d %s" % (len(f), " ".join(str(i) for i in f)) for f in faces]
    return "\n".join(lines) + "\n"


def ply_header(form, vertices, faces):
    return ("ply\nformat %s 1.0\nelement vertex %d\nproperty float x\nproperty float y\n"
            "property float z\nelement face %d\nproperty list uchar int vertex_indices\n"
            "end_header\n" % (form, vertices, faces)).encode()


def binary_stl(triangles):
    data = b"\0" * 80 + struct.pack("<I", len(triangles))
    for triangle in triangles:
        data += struct.pack("<12fH", 0, 0, 0, *[c for p in triangle for c in p], 0)
    return data


TET_POINTS = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TET_FACES = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]
CUBE_OBJ = ("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
            "f 1 4 3\nf 1 3 2\nf 5 6 7\nf 5 7 8\nf 1 2 6\nf 1 6 5\nf 2 3 7\nf 2 7 6\n"
            "f 3 4 8\nf 3 8 7\nf 4 1 5\nf 4 5 8\n")
LEGACY_TET = ("# vtk DataFile Version 3.0\ntet\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n" + TV +
              "POLYGONS 4 16\n")


def cases(star):
    """(name, issue item, file name, content or None, arguments, exit, stderr pattern, extra)."""
    random.seed(17)
    sphere = icosphere(3, 1e-80)
    prism = [(math.cos(2 * math.pi * i / 100), math.sin(2 * math.pi * i / 100), z)
             for z in (0.0, 1.0) for i in range(100)]
    prism_faces = [tuple(range(99, -1, -1)), tuple(range(100, 200))]
    prism_faces += [(i, (i + 1) % 100, 100 + (i + 1) % 100, 100 + i) for i in range(100)]
    many = []
    for k in range(300):
        many += [(x + 3 * k, y, z) for x, y, z in TET_POINTS]
    many_faces = [tuple(i + 4 * k for i in f) for k in range(300) for f in TET_FACES]
    open_sphere = icosphere(2)
    open_sphere = (open_sphere[0], open_sphere[1][1:])
    star_text = open(star).read() if star else None
    return [
        ("directory", 1, "d.off", "DIR", [], 1, r"d\.off: a directory, not a mesh file", None),
        ("huge coordinate", 2, "far.off", "OFF\n5 4 0\n" + TV + "1e200 0 0\n" + T,
         ["--report-only"], 0, None, r"vertices +4\n"),
        ("OBJ index 0", 3, "zero.obj", CUBE_OBJ.replace("f 1 4 3", "f 0 5 8"), [], 1,
         r"zero\.obj, line 9: vertex index 0 is out of range", None),
        ("OBJ index past the end", 3, "far.obj", CUBE_OBJ.replace("f 1 4 3", "f 1 100000000 3"),
         [], 1, r"far\.obj, line 9: vertex index 100000000 is out of range", None),
        ("legacy VTK index past the end", 3, "far.vtk",
         LEGACY_TET + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 1000000\n", [], 1,
         r"far\.vtk: The input is not a valid mesh: a cell of the polygons refers to point 1000000",
         None),
        ("PLY index 99", 3, "i99.ply", ply_header("ascii", 4, 4).decode() + TV +
         "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 99\n", [], 1,
         r"i99\.ply, line 17: face 3: vertex index 99 is out of range", None),
        ("PLY index -5", 3, "im5.ply", ply_header("ascii", 4, 4).decode() + TV +
         "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 -5\n", [], 1, r"vertex index -5 is out of range", None),
        ("PLY one vertex too many", 4, "more.ply", ply_header("ascii", 5, 4).decode() + TV + T,
         [], 1, r"more\.ply, line 14: vertex 4: the line has 4 values, more than", None),
        ("PLY binary 4000000000 vertices", 4, "huge.ply",
         ply_header("binary_little_endian", 4000000000, 0) + b"\0" * 200, [], 1,
         r"huge\.ply: the vertex count 4000000000 exceeds the supported maximum", None),
        ("PLY binary 100000 vertices in 200 bytes", 4, "short.ply",
         ply_header("binary_little_endian", 100000, 0) + b"\0" * 200, [], 1,
         r"short\.ply: the header declares 100000 vertex, 0 face elements, more than the 200 "
         r"bytes", None),
        ("PLY 50000000 vertices", 4, "many.ply",
         ply_header("binary_little_endian", 50000000, 0) + b"\0" * 200, [], 1,
         r"many\.ply: the header declares 50000000 vertex", None),
        ("STL count 2^31-1", 5, "count.stl", b"\0" * 80 + struct.pack("<I", 2 ** 31 - 1) +
         b"\0" * 100, [], 1, r"count\.stl: not a valid STL file: as binary its header counts "
         r"2147483647 triangles", None),
        ("STL random bytes", 5, "random.stl", bytes(random.randrange(256) for _ in range(4096)),
         [], 1, r"random\.stl: not a valid STL file", None),
        ("legacy VTK 400000000 points", 6, "points.vtk",
         b"# vtk DataFile Version 3.0\nx\nBINARY\nDATASET POLYDATA\nPOINTS 400000000 float\n" +
         b"\0" * 48, [], 1, r"points\.vtk: POINTS declares 1200000000 values \(4800000000 bytes\)",
         None),
        ("write to a device", 7, "tet.off", TET_OFF, ["-o", "/dev/full", "--force"], 4,
         r"cannot write '/dev/full': it exists and is not a regular file", None),
        ("tetrahedron", 8, "tet.off", TET_OFF, ["--repair", "off"], 1, r"tet\.off: no skeleton: ", None),
        ("cube", 8, "cube.obj", CUBE_OBJ, ["--repair", "off"], 1, r"cube\.obj: no skeleton: ", None),
        ("one triangle", 8, "one.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
         ["--repair", "off"], 1,
         r"one\.off: no skeleton: ", None),
        ("300 tetrahedra", 8, "many.off", off_text(many, many_faces), ["--repair", "off"], 1,
         r"many\.off: no skeleton: ", None),
        ("100-gon prism", 8, "prism.off", off_text(prism, prism_faces), [], 0, None,
         r"skeleton points +[1-9]"),
        ("OBJ bad number", 9, "abc.obj", CUBE_OBJ.replace("v 1 0 0", "v 1 abc 5"), [], 1,
         r"abc\.obj, line 2: vertex coordinate 'abc' is not a finite number", None),
        ("STL cut short", 9, "cut.stl", binary_stl([[TET_POINTS[i] for i in f]
                                                    for f in TET_FACES])[:-20], [], 1,
         r"cut\.stl: not a valid STL file: as binary its header counts 4 triangles", None),
        ("OFF face count too small", 9, "fewer.off", "OFF\n4 3 0\n" + TV + T, [], 1,
         r"fewer\.off, line 10: content after the last of the 3 faces", None),
        ("PLY face count too small", 9, "fewer.ply", ply_header("ascii", 4, 3).decode() + TV + T,
         [], 1, r"fewer\.ply, line 17: content after the last element", None),
        ("OFF trailing garbage", 9, "garbage.off", TET_OFF + "garbage\n", [], 1,
         r"garbage\.off, line 11: content after the last of the 4 faces", None),
        ("tiny icosphere", 10, "tiny.off", off_text(*sphere), ["--report-only"], 0, None,
         r"faces +1280\n.*boundary loops +0\n.*dropped cells +0\n"),
        ("output is the input", 11, "in.off", TET_OFF, ["-o", "./in.off", "--force"], 2,
         r"the output './in.off' is the input file", None),
        ("two outputs, one file", 11, "tet.off", TET_OFF, ["-o", "X.vtp", "--segmentation",
                                                          "./X.vtp"], 2,
         r"--output and --segmentation name the same file", None),
        ("late output failure", 12, "tet.off", TET_OFF, ["--prepared", "p.vtp", "-o",
                                                        "no/dir/s.vtp"], 4,
         r"cannot write 'no/dir/s.vtp': the folder 'no/dir' does not exist", "absent:p.vtp"),
        ("OFF face of size 2", 13, "two.off", "OFF\n4 4 0\n" + TV + "2 1 2\n" + T[8:], [], 1,
         r"two\.off, line 7: a face needs at least 3 vertices, this one has 2", None),
        ("OFF vertex of 2 coordinates", 13, "xy.off", "OFF\n4 4 0\n0 0\n" + TV[6:] + T, [], 1,
         r"xy\.off, line 3: vertex 0 has 2 values", None),
        ("OFF with CR line ends", 13, "cr.off", TET_OFF.replace("\n", "\r"), ["--report-only"], 0,
         None, r"vertices +4\n"),
        ("OFF vertex count one too small", 14, "small.off", "OFF\n3 4 0\n" + TV + T, [], 1,
         r"small\.off, line 6: .*is the header's vertex count \(3\) too small\?", None),
        ("OFF vertices on one line", 14, "oneline.off",
         "OFF\n4 4 0\n" + TV.replace("\n", " ") + "\n" + T, [], 1,
         r"oneline\.off, line 3: vertex 0 has 12 values.*several vertices on one line", None),
        ("scale 1e-60", 15, "star-small.off", star_text, ["--json"], 0, None, "STAR"),
        ("scale 1e120", 15, "star-large.off", star_text, ["--json"], 0, None, "STAR"),
        ("not a PLY file", 16, "text.ply", "hello\n", [], 1,
         r"text\.ply: not a PLY file", None),
        ("write failure (file size limit)", 16, "star.off", star_text,
         ["--segmentation", "seg.vtp", "--force"], 4, r"cannot write 'seg\.vtp': ", "SMALL"),
        ("FIFO", 17, "fifo.off", "FIFO", [], 1, r"fifo\.off: a FIFO, not a mesh file", None),
        ("vertex count past int", 0, "oom.off", "OFF\n3000000000 1 0\n", [], 1,
         r"oom\.off, line 2: the vertex count 3000000000 exceeds the supported maximum", None),
        ("open surface", 0, "open.off", off_text(*open_sphere), ["--report-only"], 0, None,
         r"boundary loops +1\n"),
    ]


def scaled_off(text, scale):
    """The OFF `text` with every vertex coordinate multiplied by `scale`."""
    lines = text.split("\n")
    counts = lines[1].split()
    vertices = int(counts[0])
    for i in range(2, 2 + vertices):
        lines[i] = " ".join(repr(float(x) * scale) for x in lines[i].split())
    return "\n".join(lines)


def make_file(work, name, content, star_text):
    path = os.path.join(work, name)
    if os.path.isdir(path) and not os.path.islink(path):
        shutil.rmtree(path)
    elif os.path.lexists(path):
        os.remove(path)
    if content == "DIR":
        os.mkdir(path)
    elif content == "FIFO":
        os.mkfifo(path)
    elif name.startswith("star-"):
        with open(path, "w") as stream:
            stream.write(scaled_off(star_text, 1e-60 if "small" in name else 1e120))
    elif isinstance(content, bytes):
        with open(path, "wb") as stream:
            stream.write(content)
    else:
        with open(path, "w", newline="") as stream:
            stream.write(content)
    return path


def skeleton_figures(stdout):
    report = json.loads(stdout)
    return {key: report[key] for key in ("feature_points", "branches", "skeleton_points",
                                         "skeleton_lines", "ends", "junctions")}


def main():
    table = sys.argv[1] == "--table"
    arguments = sys.argv[2:] if table else sys.argv[1:]
    tools = arguments[:2] if table else arguments[:1]
    work, star = arguments[-2], arguments[-1]
    os.makedirs(work, exist_ok=True)
    star_text = open(star).read()
    # The memory of a tiny valid run: what every refused file is measured against.
    make_file(work, "base.off", TET_OFF, star_text)
    baseline = run(tools[-1], ["base.off", "--report-only"], work)[3]
    reference = None
    failures = []
    rows = []
    for name, item, file_name, content, extra, status, pattern, check in cases(star):
        results = []
        for tool in tools:
            for output in ("p.vtp", "X.vtp", "s.vtp", "seg.vtp"):
                if os.path.exists(os.path.join(work, output)):
                    os.remove(os.path.join(work, output))
            path = make_file(work, file_name, content, star_text)
            size = os.path.getsize(path) if os.path.isfile(path) else 0
            results.append(run(tool, [file_name] + extra, work, check == "SMALL") + (size,))
        if table:
            row = [str(item), name]
            for code, stdout, stderr, rss, seconds, size in results:
                first = stderr.strip().split("\n")[0] if stderr.strip() else "(none)"
                first = first.replace("\x1b", "ESC")[:90]
                row += ["timeout" if code is None else str(code), first, "%d" % (rss // 1024)]
            rows.append(row)
            continue
        code, stdout, stderr, rss, seconds, size = results[0]
        problems = []
        if code != status:
            problems.append("exit %s, expected %d" % (code, status))
        if "\x1b" in stderr:
            problems.append("ANSI escapes on stderr")
        if status != 0:
            if stderr.count("\n") != 1:
                problems.append("%d lines on stderr, expected 1" % stderr.count("\n"))
        if status in (1, 2):  # refused, or stopped before computing: bounded by the file
            limit = baseline + MEMORY_ALLOWANCE_KB + MEMORY_PER_FILE_BYTE * size // 1024
            if rss > limit:
                problems.append("peak RSS %d kB, more than %d kB" % (rss, limit))
        if pattern and not re.search(pattern, stderr):
            problems.append("stderr does not match '%s'" % pattern)
        if check == "STAR":
            if reference is None:
                reference = skeleton_figures(run(tools[0], [star, "--json"], work)[1])
            if code == 0 and skeleton_figures(stdout) != reference:
                problems.append("skeleton %s, unscaled %s" % (skeleton_figures(stdout), reference))
        elif check == "SMALL":
            if [name for name in os.listdir(work) if name.startswith(("seg.vtp", ".seg.vtp"))]:
                problems.append("seg.vtp or its temporary file was left behind")
        elif check and check.startswith("absent:"):
            if os.path.exists(os.path.join(work, check[7:])):
                problems.append("%s was left behind" % check[7:])
        elif check and not re.search(check, stdout, re.S):
            problems.append("stdout does not match '%s'" % check)
        print("%-40s exit %-4s %6.2f s %7d kB  %s" % (name, code, seconds, rss,
                                                    stderr.strip().split("\n")[0][:100]))
        if problems:
            failures.append("%s: %s\n  stderr: %s" % (name, "; ".join(problems), stderr[:500]))
    if table:
        print("| item | input | before: exit | before: first stderr line | before: MB | after: exit "
              "| after: first stderr line | after: MB |")
        print("|---|---|---|---|---|---|---|---|")
        for row in rows:
            print("| " + " | ".join(cell.replace("|", "\\|") for cell in row) + " |")
        return 0
    for failure in failures:
        print("FAILED " + failure)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
