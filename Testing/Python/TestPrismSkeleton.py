"""A 100-gon prism (issue 17, item 8: it once reported 50 branches and wrote 0 lines): made here,
squat (height 1, diameter 2) and tall (height 10). Whatever the repair, every branch reported has
skeleton lines and the skeleton lies inside the prism. With the default repair (its 200 rim
vertices are refined), the squat prism is round: its skeleton is one node at the center, as a
sphere's; the tall one is a line along the axis from near one cap to near the other.

usage: TestPrismSkeleton.py TOOL WORK_DIR
"""
import json
import math
import os
import subprocess
import sys

SIDES = 100


def write_prism(path, height):
    points = [(math.cos(2 * math.pi * i / SIDES), math.sin(2 * math.pi * i / SIDES), z)
              for z in (0.0, height) for i in range(SIDES)]
    faces = [tuple(range(SIDES - 1, -1, -1)), tuple(range(SIDES, 2 * SIDES))]
    faces += [(i, (i + 1) % SIDES, SIDES + (i + 1) % SIDES, SIDES + i) for i in range(SIDES)]
    with open(path, "w") as stream:
        stream.write("OFF\n%d %d 0\n" % (len(points), len(faces)))
        stream.writelines("%r %r %r\n" % p for p in points)
        stream.writelines("%d %s\n" % (len(f), " ".join(map(str, f))) for f in faces)


def skeleton_points(path):
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    return [data.GetPoint(i) for i in range(data.GetNumberOfPoints())]


def main():
    tool, work = sys.argv[1], sys.argv[2]
    os.makedirs(work, exist_ok=True)
    failures = []

    def check(name, condition, detail=""):
        print(("ok     " if condition else "FAILED ") + name + (f" ({detail})" if detail else ""))
        if not condition:
            failures.append(name)

    for height in (1.0, 10.0):
        mesh = os.path.join(work, "prism-%g.off" % height)
        write_prism(mesh, height)
        for repair in ("auto", "off"):
            name = "height %g, --repair %s" % (height, repair)
            output = os.path.join(work, "prism-%g-%s.vtp" % (height, repair))
            run = subprocess.run([tool, mesh, "--json", "--force", "--repair", repair,
                                  "-o", output], capture_output=True, text=True, timeout=300)
            check(name + ": exit 0", run.returncode == 0, run.stderr.strip()[:300])
            if run.returncode != 0:
                continue
            report = json.loads(run.stdout)
            check(name + ": every branch has lines",
                  report["branches"] == 0 or report["skeleton_lines"] > 0,
                  "%d branches, %d lines" % (report["branches"], report["skeleton_lines"]))
            # VTK 9.2's reader fails on some appended-data files with Debian 12's current expat
            # (its reparse deferral): the tool writes the arrays inline.
            with open(output, "rb") as stream:
                check(name + ": the arrays are inline (no AppendedData section)",
                      b"<AppendedData" not in stream.read())
            points = skeleton_points(output)
            # Inside: within the inscribed circle of the 100-gon and between the caps.
            inscribed = math.cos(math.pi / SIDES)
            outside = [p for p in points if math.hypot(p[0], p[1]) >= inscribed or
                       not 0.0 < p[2] < height]
            check(name + ": inside the prism", points and not outside,
                  "%d of %d points outside" % (len(outside), len(points)))
            if repair != "auto":
                continue
            if height < 2.0:
                center = (0.0, 0.0, 0.5 * height)
                check(name + ": one node at the center",
                      len(points) == 1 and math.dist(points[0], center) <= 0.05 * height,
                      str(points[:3]))
            else:
                off_axis = max(math.hypot(p[0], p[1]) for p in points)
                span = max(p[2] for p in points) - min(p[2] for p in points)
                check(name + ": a line along the axis (within a tenth of the radius)",
                      report["ends"] == 2 and off_axis <= 0.1, "%d ends, %.3f off the axis"
                      % (report["ends"], off_axis))
                check(name + ": from cap to cap (at least 80% of the height)",
                      span >= 0.8 * height, "span %.3f" % span)
    print("TestPrismSkeleton: %s" % ("FAILED " + ", ".join(failures) if failures else "passed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
