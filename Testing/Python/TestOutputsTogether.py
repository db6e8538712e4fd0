"""mesh-skeleton's outputs of one run are complete or absent together: a write that fails late in
the run (the segmented mesh, written after the skeleton, past a file size limit) leaves none of
the run's new outputs behind, whatever the skeleton's format (VTK XML, SWC, the two files of
CSV), and files that existed before are left exactly as they were, also with --force.

usage: TestOutputsTogether.py TOOL WORK_DIR MESH
"""
import os
import resource
import shutil
import signal
import subprocess
import sys

KEEP = b"keep me\n"
FORMATS = ("vtp", "swc", "csv")


def skeleton_files(extension):
    """The files a skeleton -o s.EXTENSION writes (CSV: the edges beside the nodes)."""
    return ["s." + extension] + (["s-edges.csv"] if extension == "csv" else [])


def run(tool, mesh, folder, extension, size_limit=None):
    def limit():
        # Past the limit a write fails (EFBIG) instead of killing the process (SIGXFSZ).
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (size_limit, size_limit))

    command = [tool, mesh, "--force", "-o", "s." + extension, "--segmentation", "seg.vtp"]
    return subprocess.run(command, cwd=folder, capture_output=True, text=True, timeout=300,
                          preexec_fn=limit if size_limit else None)


def main():
    tool, work, mesh = sys.argv[1], sys.argv[2], os.path.abspath(sys.argv[3])
    failures = []

    def check(name, condition, detail=""):
        print(("ok     " if condition else "FAILED ") + name + (f" ({detail})" if detail else ""))
        if not condition:
            failures.append(name)

    for extension in FORMATS:
        folder = os.path.join(work, extension)
        shutil.rmtree(folder, ignore_errors=True)
        os.makedirs(folder)
        # Unlimited: every output written; their sizes set the limit of the failing run.
        done = run(tool, mesh, folder, extension)
        check(f"{extension}: unlimited run succeeds", done.returncode == 0, done.stderr.strip())
        if done.returncode != 0:
            continue
        sizes = {name: os.path.getsize(os.path.join(folder, name))
                 for name in skeleton_files(extension) + ["seg.vtp"]}
        largest_skeleton = max(sizes[name] for name in skeleton_files(extension))
        check(f"{extension}: the segmented mesh is the larger output",
              sizes["seg.vtp"] > 2 * largest_skeleton, str(sizes))
        limit = 2 * largest_skeleton

        for existing in (False, True):
            case = f"{extension}, {'over existing files' if existing else 'into an empty folder'}"
            for name in os.listdir(folder):
                os.remove(os.path.join(folder, name))
            before = {}
            if existing:
                for name in skeleton_files(extension):
                    with open(os.path.join(folder, name), "wb") as stream:
                        stream.write(KEEP)
                    status = os.stat(os.path.join(folder, name))
                    before[name] = (status.st_ino, status.st_mtime_ns)
            failed = run(tool, mesh, folder, extension, size_limit=limit)
            check(f"{case}: exit 4 (an output could not be written)", failed.returncode == 4,
                  f"exit {failed.returncode}")
            lines = failed.stderr.strip().split("\n")
            check(f"{case}: one line naming seg.vtp", len(lines) == 1 and "seg.vtp" in lines[0],
                  failed.stderr.strip())
            left = sorted(os.listdir(folder))
            check(f"{case}: no new output or temporary file left", left == sorted(before),
                  str(left))
            for name, (inode, mtime) in before.items():
                path = os.path.join(folder, name)
                with open(path, "rb") as stream:
                    content = stream.read()
                status = os.stat(path)
                check(f"{case}: {name} untouched", content == KEEP and status.st_ino == inode and
                      status.st_mtime_ns == mtime, repr(content[:40]))
    print("TestOutputsTogether: %s" % ("FAILED " + ", ".join(failures) if failures else "passed"))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
