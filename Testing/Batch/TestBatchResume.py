"""mesh-skeleton-batch killed, interrupted and resumed (on /usr/bin/python3, without MPI): a killed
job (SIGKILL) keeps every mesh it finished and leaves no partial output; --resume redoes none of
them; an interrupted one (SIGINT, as Ctrl-C) exits 3 with a summary that names the mesh it
stopped; the next --resume finishes the batch. A run that would overwrite outputs without
--resume or --force refuses."""
import os
import signal
import subprocess
import time

import batch_testing as bt

# The smallest mesh, so it runs last (largest first); the faulty tool delays it.
SLOW = ("slow.off", "star3.off")
WAIT_SECONDS = 120


def wait_for(condition, seconds=WAIT_SECONDS):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        if condition():
            return True
        time.sleep(0.05)
    return False


def runs_on(output_dir):
    """Whether a process has `output_dir` on its command line (Linux /proc)."""
    for pid in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{pid}/cmdline", "rb") as stream:
                if output_dir.encode() in stream.read():
                    return True
        except OSError:
            pass
    return False


def start(arguments, inputs, output_dir, *options):
    command = bt.driver_command(arguments, 0, inputs, output_dir, *options)
    print("$ " + " ".join(command), flush=True)
    environment = bt.driver_environment(arguments)
    environment["MESHSKELETON_SLOW_SECONDS"] = "30"
    driver = subprocess.Popen(command, env=environment, text=True, stdout=subprocess.PIPE,
                              stderr=subprocess.STDOUT)
    # Its first line comes once it has cleared .partial and handles signals.
    print(driver.stdout.readline(), end="", flush=True)
    return driver


def main():
    arguments = bt.parse_arguments()
    checks = bt.Checks("BatchResume")
    folder = bt.make_collection(arguments, os.path.join(arguments.work, "meshes"))
    # The slow mesh: a smaller copy, so that largest-first hands it out last.
    subprocess.run([os.path.join(arguments.bin, "WriteArticulatedShape"), "3", "joint", "45",
                    "800", os.path.join(folder, SLOW[0])], check=True, stdout=subprocess.DEVNULL)
    output_dir = os.path.join(arguments.work, "out")
    good = ["meshes/" + name[:-len(".off")] for name, *_ in bt.SHAPES]
    slow = "meshes/slow"
    partial = os.path.join(output_dir, ".partial")

    def complete(name):
        return all(os.path.isfile(path) for path in bt.outputs_of(output_dir, name))

    def slow_running():
        """Once the others are complete, a file in .partial is the slow mesh's run."""
        return os.path.isdir(partial) and bool(os.listdir(partial))

    # 1. Killed (SIGKILL, as a job killed by its scheduler) while the slow mesh runs.
    driver = start(arguments, [folder], output_dir)
    checks.check("first run: the four other meshes finish first",
                 wait_for(lambda: all(complete(name) for name in good)))
    checks.check("first run: the slow mesh started", wait_for(slow_running))
    driver.kill()
    print(driver.communicate()[0])
    checks.check("after the kill: its mesh-skeleton run ended with it (no orphan)",
                 wait_for(lambda: not runs_on(output_dir), 10))
    stamps = {path: os.stat(path).st_mtime_ns for name in good
              for path in bt.outputs_of(output_dir, name)}
    checks.check("after the kill: the slow mesh has no output (complete or absent)",
                 not any(os.path.exists(path) for path in bt.outputs_of(output_dir, slow)))

    # 2. Resumed, then interrupted (SIGINT) while the slow mesh runs again.
    driver = start(arguments, [folder], output_dir, "--resume")
    checks.check("second run: the slow mesh started again", wait_for(slow_running))
    driver.send_signal(signal.SIGINT)
    output = driver.communicate(timeout=WAIT_SECONDS)[0]
    print(output)
    checks.check("second run: exit status 3 (interrupted)", driver.returncode == 3,
                 f"status {driver.returncode}")
    rows, document = bt.read_summary(output_dir)
    checks.check("second run: the four kept meshes are 'previous'",
                 all(rows[name]["status"] == "previous" for name in good),
                 str({name: rows[name]["status"] for name in good}))
    checks.check("second run: the slow mesh is 'interrupted'",
                 rows[slow]["status"] == "interrupted", rows[slow]["status"])
    checks.check("second run: the summary names the stopped mesh on the console",
                 "meshes/slow" in output and "interrupted" in output)

    # 3. Resumed to the end.
    status, output = bt.run_driver(arguments, 0, [folder], output_dir, "--resume")
    checks.check("third run: exit status 0", status == 0, f"status {status}")
    rows, document = bt.read_summary(output_dir)
    checks.check("third run: the slow mesh done", rows[slow]["status"] == "done" and
                 complete(slow), rows[slow]["status"])
    checks.check("third run: the four kept meshes not redone",
                 all(os.stat(path).st_mtime_ns == stamp for path, stamp in stamps.items()) and
                 document["counts"] == {"previous": 4, "done": 1}, str(document["counts"]))
    checks.check("third run: no temporary files left", not os.path.exists(partial))

    # 4. The same folder again without --resume or --force: refused, nothing touched.
    status, output = bt.run_driver(arguments, 0, [folder], output_dir)
    checks.check("without --resume or --force: usage error naming --resume",
                 status == 2 and "--resume" in output, f"status {status}")
    checks.check("without --resume or --force: no output changed",
                 all(os.stat(path).st_mtime_ns == stamp for path, stamp in stamps.items()))

    # 5. Options after -- that mesh-skeleton rejects: the batch stops at the first mesh (they
    # would fail every one) with a usage error.
    status, output = bt.run_driver(arguments, 0, [folder], os.path.join(arguments.work, "bad"),
                                   "--", "--geodesic", "bogus")
    rows, _ = bt.read_summary(os.path.join(arguments.work, "bad"))
    checks.check("options mesh-skeleton rejects: usage error, one mesh tried",
                 status == 2 and "rejected the options" in output and
                 sorted(row["status"] for row in rows.values()) == ["failed"] + ["pending"] * 4,
                 f"status {status}")
    checks.finish()


if __name__ == "__main__":
    main()
