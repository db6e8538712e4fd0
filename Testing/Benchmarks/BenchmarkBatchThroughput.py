"""Throughput of mesh-skeleton-batch: mesh-skeleton alone on every mesh of a folder (a shell loop's
cost: one process per mesh, one after the other), then the driver on 1 rank (pvbatch) and on
N ranks (mpirun -np N pvbatch --symmetric). Prints meshes per minute, wall times, the speed-up of
N ranks over 1 and the driver's overhead per mesh over mesh-skeleton alone, with the machine's
load average (the figures are only as quiet as the machine), and the driver's own share read from
summary.json: rank 0's CPU seconds and, on 1 rank, its seconds between one child's end and
the next one's start. Asserts nothing.

  /usr/bin/python3 Testing/Benchmarks/BenchmarkBatchThroughput.py build/bin \\
      ../shared/data/seg_benchmark/off [--ranks 2] [--work /tmp/batch-benchmark]

Wall times are taken two ways: the batch's own (summary.json, from its first mesh to its
summary, which is what a long batch sees) and the whole command's (with pvbatch's and MPI's
start-up, a few seconds once per batch)."""
import argparse
import json
import os
import resource
import shutil
import subprocess
import sys
import time

EXTENSIONS = (".off", ".obj", ".ply", ".stl", ".vtp", ".vtk")


def children_cpu():
    """CPU seconds (user + system) of every finished child process and its descendants."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def load():
    return " ".join(f"{value:.2f}" for value in os.getloadavg())


def alone(tool, meshes, work):
    """(seconds, CPU seconds, failures) of mesh-skeleton run once per mesh, writing what the
    driver writes."""
    os.makedirs(work, exist_ok=True)
    cpu = children_cpu()
    start = time.monotonic()
    failed = 0
    for index, mesh in enumerate(meshes):
        base = os.path.join(work, str(index))
        completed = subprocess.run([tool, mesh, "--json", "--force", "-o", base + ".skeleton.vtp",
                                    "--segmentation", base + ".segmentation.vtp"],
                                   stdout=subprocess.PIPE, stderr=subprocess.DEVNULL)
        with open(base + ".json", "wb") as stream:
            stream.write(completed.stdout)
        failed += completed.returncode != 0
    return time.monotonic() - start, children_cpu() - cpu, failed


def driver(command, output_dir, environment):
    """(whole command's seconds, its CPU seconds, the batch's own seconds, counts per status)."""
    shutil.rmtree(output_dir, ignore_errors=True)
    cpu = children_cpu()
    start = time.monotonic()
    subprocess.run(command, env=environment, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    whole = time.monotonic() - start
    cpu = children_cpu() - cpu
    with open(os.path.join(output_dir, "summary.json"), encoding="utf-8") as stream:
        document = json.load(stream)
    batch = document["batch"]
    # The driver's own share: rank 0's time outside its children (the batch's wall time less the
    # children's wall times, one rank) and its own CPU time (pvbatch's start-up included).
    gaps = batch["wall_seconds"] - sum(mesh["wall_seconds"] or 0 for mesh in document["meshes"])
    counts = dict(document["counts"], rank0_cpu_seconds=batch.get("rank0_cpu_seconds"),
                  seconds_between_meshes=round(gaps, 2) if batch["ranks"] == 1 else None)
    return whole, cpu, batch["wall_seconds"], counts


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("bin", help="build/bin (mesh-skeleton, mesh-skeleton-batch.py)")
    parser.add_argument("folder", help="the meshes (e.g. ../shared/data/seg_benchmark/off)")
    parser.add_argument("--ranks", type=int, default=2)
    parser.add_argument("--repeat", type=int, default=1,
                        help="rounds of the three runs, interleaved; the best of each is kept")
    parser.add_argument("--work", default="/tmp/meshskeleton-batch-benchmark")
    arguments = parser.parse_args()
    tool = os.path.join(arguments.bin, "mesh-skeleton")
    batch = os.path.join(arguments.bin, "mesh-skeleton-batch.py")
    meshes = sorted(os.path.join(arguments.folder, name) for name in os.listdir(arguments.folder)
                    if name.lower().endswith(EXTENSIONS))
    if not meshes:
        sys.exit(f"no meshes in {arguments.folder}")
    environment = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    count = len(meshes)
    print(f"{count} meshes in {arguments.folder}; {os.cpu_count()} cores; load {load()}")

    best = {}  # run -> (batch's own seconds, whole command's seconds, CPU seconds or None)

    def keep(run, own, whole, cpu):
        if run not in best or own < best[run][0]:
            best[run] = (own, whole, cpu)

    for round_number in range(1, arguments.repeat + 1):
        seconds, cpu, failed = alone(tool, meshes, os.path.join(arguments.work, "alone"))
        keep("alone", seconds, seconds, cpu)
        print(f"round {round_number}: mesh-skeleton alone {seconds:7.1f} s "
              f"{60 * count / seconds:6.1f} meshes/min  (CPU {cpu:.1f} s; {failed} failed)  "
              f"load {load()}", flush=True)
        for ranks in (1, arguments.ranks):
            output_dir = os.path.join(arguments.work, f"ranks{ranks}")
            command = ["pvbatch", batch, arguments.folder, "--output-dir", output_dir]
            if ranks > 1:
                command = ["mpirun", "-np", str(ranks), "pvbatch", "--symmetric"] + command[1:]
            whole, cpu, own, counts = driver(command, output_dir, environment)
            # Open MPI's launcher does not pass every rank's CPU time on: only 1 rank's is kept.
            keep(ranks, own, whole, cpu if ranks == 1 else None)
            cpu_text = f"CPU {cpu:.1f} s; " if ranks == 1 else ""
            print(f"round {round_number}: driver, {ranks} rank(s) {own:7.1f} s "
                  f"{60 * count / own:6.1f} meshes/min  (whole command {whole:.1f} s; "
                  f"{cpu_text}{counts})  load {load()}", flush=True)

    alone_seconds, _, alone_cpu = best["alone"]
    print(f"best of {arguments.repeat} round(s):")
    for run in ("alone", 1, arguments.ranks):
        own, whole, _ = best[run]
        name = "mesh-skeleton alone" if run == "alone" else f"driver, {run} rank(s)"
        print(f"  {name:<22} {own:7.1f} s  {60 * count / own:6.1f} meshes/min  "
              f"(whole command {whole:.1f} s, {60 * count / whole:.1f} meshes/min)")
    own, whole, cpu = best[1]
    print(f"overhead per mesh of 1 rank over mesh-skeleton alone: "
          f"{100 * (own / alone_seconds - 1):+.1f}% wall (batch), "
          f"{100 * (whole / alone_seconds - 1):+.1f}% wall (whole command), "
          f"{100 * (cpu / alone_cpu - 1):+.1f}% CPU (whole command, pvbatch's start included)")
    print(f"speed-up of {arguments.ranks} ranks over 1: "
          f"{best[1][0] / best[arguments.ranks][0]:.2f}x (batch), "
          f"{best[1][1] / best[arguments.ranks][1]:.2f}x (whole command)")


if __name__ == "__main__":
    main()
