"""mesh-skeleton restarts itself in transparent huge pages for a large input (Tools/HugePageRestart.h):
on a mesh of over 2 MB the restarted run (seen in /proc while it runs, where the kernel gives huge
pages only on request) reports and writes the same skeleton, point for point, as a run with the
restart turned off (GLIBC_TUNABLES=glibc.malloc.hugetlb=0).

usage: TestHugePageRestart.py TOOL MESH WORK_DIR
"""
import json
import os
import subprocess
import sys
import time

from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkIOXML import vtkXMLPolyDataReader

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402


def without_seconds(value):
    if isinstance(value, dict):
        return {k: without_seconds(v) for k, v in value.items() if "seconds" not in k}
    return value


def skeleton_points(path):
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    return vtk_to_numpy(reader.GetOutput().GetPoints().GetData()).tolist()


def run(tool, mesh, output, environment):
    """The report of one run and whether /proc showed it with the huge-page tunable."""
    process = subprocess.Popen([tool, mesh, "--json", "--force", "-o", output],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                               env=environment)
    restarted = False
    while process.poll() is None and not restarted:
        try:
            with open("/proc/%d/environ" % process.pid, "rb") as stream:
                restarted = b"glibc.malloc.hugetlb=1" in stream.read()
        except OSError:
            break
        time.sleep(0.01)
    out, err = process.communicate(timeout=600)
    return process.returncode, out, err, restarted


def main():
    tool, mesh, work = sys.argv[1:4]
    os.makedirs(work, exist_ok=True)
    checks = Checks("TestHugePageRestart")
    check = checks.check

    check("the mesh has over 2 MB", os.path.getsize(mesh) >= 2 << 20, str(os.path.getsize(mesh)))
    environment = {k: v for k, v in os.environ.items() if k != "GLIBC_TUNABLES"}
    plain = os.path.join(work, "plain.vtp")
    huge = os.path.join(work, "huge.vtp")
    status, out, err, restarted = run(tool, mesh, plain,
                                      dict(environment, GLIBC_TUNABLES="glibc.malloc.hugetlb=0"))
    check("restart off: exit 0", status == 0, err.strip()[:300])
    check("restart off: no restart", not restarted)
    plainReport = json.loads(out) if status == 0 else {}
    status, out, err, restarted = run(tool, mesh, huge, environment)
    check("restart on: exit 0", status == 0, err.strip()[:300])
    try:
        with open("/sys/kernel/mm/transparent_hugepage/enabled") as stream:
            onRequest = "[madvise]" in stream.read()
    except OSError:
        onRequest = False
    if onRequest:
        check("restart on: restarted with glibc.malloc.hugetlb=1", restarted)
    else:
        print("skipped: the kernel's transparent huge pages are not set to madvise here")
    hugeReport = json.loads(out) if status == 0 else {}
    check("the same report but its seconds", without_seconds(plainReport) == without_seconds(hugeReport))
    if not checks.failures:
        check("the same skeleton points", skeleton_points(plain) == skeleton_points(huge))
    checks.finish()


if __name__ == "__main__":
    main()
