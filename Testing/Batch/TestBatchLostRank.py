"""mesh-skeleton-batch on 2 MPI ranks when a rank's own pvbatch dies (SIGKILL) or hangs (SIGSTOP)
while it runs a mesh: rank 0 never waits forever, the batch ends with that mesh reported, and
what was finished is kept.

- Open MPI as launched by default ends the whole job when a rank dies: rank 0 records the dead
  rank's mesh as lost and its own as interrupted, writes the summary, and --resume finishes.
- With mpirun --mca orte_enable_recovery 1 the job outlives the rank: a hung rank is judged lost
  after --rank-timeout (and killed, as it runs on rank 0's machine), its mesh recorded as lost,
  and the batch ends on the other rank.
"""
import os
import signal
import subprocess
import time

import batch_testing as bt

SLOW = ("slow-a.off", "slow-b.off")
SLOW_SECONDS = 25
RANK_TIMEOUT = 5
WAIT_SECONDS = 180


def processes():
    """{pid: (parent pid, command line)} of this machine (Linux /proc)."""
    table = {}
    for name in filter(str.isdigit, os.listdir("/proc")):
        try:
            with open(f"/proc/{name}/cmdline", "rb") as stream:
                command = stream.read().split(b"\0")
            with open(f"/proc/{name}/stat") as stream:
                parent = int(stream.read().rsplit(")", 1)[1].split()[1])
        except (OSError, ValueError, IndexError):
            continue
        table[int(name)] = (parent, [part.decode(errors="replace") for part in command])
    return table


def mpi_rank(pid):
    try:
        with open(f"/proc/{pid}/environ", "rb") as stream:
            for entry in stream.read().split(b"\0"):
                if entry.startswith(b"OMPI_COMM_WORLD_RANK="):
                    return int(entry.split(b"=", 1)[1])
    except (OSError, ValueError):
        pass
    return None


def slow_runs(output_dir):
    """{rank: (rank's pid, mesh name)} of the slow meshes running for `output_dir`."""
    runs = {}
    for pid, (parent, command) in processes().items():
        if any(part.endswith(SLOW) for part in command) and \
                any(output_dir in part for part in command):
            rank = mpi_rank(parent)
            if rank is not None:
                mesh = next(part for part in command if part.endswith(SLOW))
                runs[rank] = (parent, "meshes/" + os.path.basename(mesh)[:-len(".off")])
    return runs


def wait_for(condition, seconds=WAIT_SECONDS):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        value = condition()
        if value:
            return value
        time.sleep(0.1)
    return None


def start(arguments, mpi_options, folder, output_dir, *options):
    command = [arguments.mpiexec, *mpi_options, "-np", "2", arguments.pvbatch, "--symmetric",
               arguments.driver, folder, "--output-dir", output_dir,
               "--mesh-skeleton", arguments.faulty_tool, *options]
    print("$ " + " ".join(command), flush=True)
    environment = bt.driver_environment(arguments)
    environment["MESHSKELETON_SLOW_SECONDS"] = str(SLOW_SECONDS)
    return subprocess.Popen(command, env=environment, text=True, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT)


def finish(driver):
    """The driver's exit status and output, or None if it is still running after WAIT_SECONDS."""
    try:
        output = driver.communicate(timeout=WAIT_SECONDS)[0]
    except subprocess.TimeoutExpired:
        driver.kill()
        print(driver.communicate()[0])
        return None, ""
    print(output, flush=True)
    return driver.returncode, output


def main():
    arguments = bt.parse_arguments()
    checks = bt.Checks("BatchLostRank")
    folder = bt.make_collection(arguments, os.path.join(arguments.work, "meshes"))
    # The slow meshes: smaller copies, so that largest-first hands them out last, one per rank.
    for name in SLOW:
        subprocess.run([os.path.join(arguments.bin, "WriteArticulatedShape"), "3", "joint", "45",
                        "800", os.path.join(folder, name)], check=True, stdout=subprocess.DEVNULL)
    good = ["meshes/" + name[:-len(".off")] for name, *_ in bt.SHAPES]
    slow = ["meshes/" + name[:-len(".off")] for name in SLOW]

    def complete(output_dir, name):
        return all(os.path.isfile(path) for path in bt.outputs_of(output_dir, name))

    # 1. Open MPI as launched by default: rank 1's pvbatch killed while it runs a slow mesh.
    output_dir = os.path.join(arguments.work, "killed")
    driver = start(arguments, [], folder, output_dir)
    runs = wait_for(lambda: (lambda r: r if len(r) == 2 else None)(slow_runs(output_dir)))
    checks.check("killed: both ranks run a slow mesh", runs is not None, str(runs))
    if runs is None:
        driver.kill()
        checks.finish()
    os.kill(runs[1][0], signal.SIGKILL)
    status, output = finish(driver)
    checks.check("killed: the batch ends (rank 0 does not wait forever)", status is not None)
    checks.check("killed: a failed exit status", status not in (None, 0), f"status {status}")
    rows, document = bt.read_summary(output_dir)
    lost, stopped = rows[runs[1][1]], rows[runs[0][1]]
    checks.check("killed: the dead rank's mesh is lost, with the reason",
                 lost["status"] == "lost" and "rank 1 died" in lost["reason"],
                 f"{lost['status']}: {lost['reason']}")
    checks.check("killed: rank 0's running mesh is interrupted",
                 stopped["status"] == "interrupted", stopped["status"])
    checks.check("killed: the other meshes done and complete",
                 all(rows[name]["status"] == "done" and complete(output_dir, name)
                     for name in good), str({name: rows[name]["status"] for name in good}))
    checks.check("killed: no output of the slow meshes",
                 not any(os.path.exists(path) for name in slow
                         for path in bt.outputs_of(output_dir, name)))
    checks.check("killed: the console names the lost mesh",
                 runs[1][1] in output and "lost" in output)
    # --resume (one process, no delay) finishes the two, keeps the rest.
    environment = bt.driver_environment(arguments)
    environment["MESHSKELETON_SLOW_SECONDS"] = "0"
    command = bt.driver_command(arguments, 0, [folder], output_dir, "--resume")
    resumed = subprocess.run(command, env=environment, text=True, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, timeout=WAIT_SECONDS)
    print(resumed.stdout)
    rows, document = bt.read_summary(output_dir)
    checks.check("killed, resumed: exit 0, the slow meshes done, the others kept",
                 resumed.returncode == 0 and document["counts"] == {"previous": 4, "done": 2},
                 f"status {resumed.returncode}, {document['counts']}")

    # 2. The job outlives a rank (Open MPI's recovery): rank 1's pvbatch hangs (SIGSTOP).
    output_dir = os.path.join(arguments.work, "hung")
    driver = start(arguments, ["--mca", "orte_enable_recovery", "1"], folder, output_dir,
                   "--rank-timeout", str(RANK_TIMEOUT))
    runs = wait_for(lambda: (lambda r: r if len(r) == 2 else None)(slow_runs(output_dir)))
    checks.check("hung: both ranks run a slow mesh", runs is not None, str(runs))
    if runs is None:
        driver.kill()
        checks.finish()
    os.kill(runs[1][0], signal.SIGSTOP)
    status, output = finish(driver)
    # Rank 0 leaves with status 1 (a mesh failed); Open MPI 4.1's mpirun in recovery mode
    # reports 0 for the job whatever its ranks' statuses, so the summary is what tells.
    checks.check("hung: the batch ends (rank 0 does not wait forever)", status is not None,
                 f"mpirun's status {status}")
    rows, document = bt.read_summary(output_dir)
    lost, own = rows[runs[1][1]], rows[runs[0][1]]
    checks.check("hung: the hung rank's mesh is lost, with the reason",
                 lost["status"] == "lost" and "rank 1 sent nothing" in lost["reason"] and
                 "killed" in lost["reason"], f"{lost['status']}: {lost['reason']}")
    checks.check("hung: rank 0 finished its own slow mesh", own["status"] == "done" and
                 complete(output_dir, runs[0][1]), own["status"])
    checks.check("hung: the lost mesh has no output",
                 not any(os.path.exists(path) for path in bt.outputs_of(output_dir, runs[1][1])))
    checks.check("hung: summary counts", document["counts"] == {"done": 5, "lost": 1},
                 str(document["counts"]))
    checks.check("hung: the rank is gone (killed by rank 0)",
                 wait_for(lambda: runs[1][0] not in processes(), 10) is not None)
    checks.finish()


if __name__ == "__main__":
    main()
