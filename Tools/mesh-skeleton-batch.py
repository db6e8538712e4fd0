#!/usr/bin/python3
"""mesh-skeleton-batch: curve skeletons of a whole collection of meshes, on one process or on many
MPI ranks through ParaView's pvbatch.

  mpirun -np N pvbatch --symmetric mesh-skeleton-batch.py INPUTS... --output-dir DIR [options]
  pvbatch mesh-skeleton-batch.py INPUTS... --output-dir DIR [options]       (one process)
  /usr/bin/python3 mesh-skeleton-batch.py INPUTS... --output-dir DIR [options]

Each mesh runs in a child process, `mesh-skeleton MESH --json`, so that a crash or a hang ends
the child and not the rank; its skeleton, segmented mesh and JSON report are renamed into DIR
only when they are complete. Options after `--` go to every mesh-skeleton run."""
import argparse
import os
import resource
import shutil
import signal
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.realpath(__file__)))

from meshskeleton_batch import (  # noqa: E402 (after the path is set)
    collection, contact_sheet, distribution, runner, summary)
from meshskeleton_batch.progress import Progress, clock  # noqa: E402

EXIT_ALL_DONE = 0
EXIT_SOME_FAILED = 1
EXIT_USAGE = 2
EXIT_INTERRUPTED = 3
EXIT_OUTPUT_FAILED = 4
CONTACT_SHEET_MESHES = 36
# How often the summary files are rewritten while the batch runs, so that a killed job leaves
# one that is at most this old (the per-mesh reports are written as each mesh finishes).
SUMMARY_SECONDS = 30.0
# Silence, in seconds, after which a busy rank is judged lost: many heartbeats, so that a loaded
# machine or network does not lose a live rank.
RANK_TIMEOUT_SECONDS = 60.0
EPILOG = """exit status: 0 every mesh done, 1 some meshes failed (see summary.csv), 2 usage error
(also when mesh-skeleton rejects the options after --), 3 interrupted (run again with --resume),
4 the summary or the contact sheet could not be written."""


class Parser(argparse.ArgumentParser):
    """Every rank parses the same command line; only rank 0 prints."""

    def __init__(self, quiet, **arguments):
        super().__init__(**arguments)
        self.quiet = quiet

    def _print_message(self, message, file=None):
        if not self.quiet:
            super()._print_message(message, file)


def parse_arguments(argv, quiet):
    tool_options = []
    if "--" in argv:
        at = argv.index("--")
        argv, tool_options = argv[:at], argv[at + 1:]
    parser = Parser(quiet, prog="mesh-skeleton-batch", epilog=EPILOG,
                    description="Curve skeletons of every mesh of a collection (files, folders "
                    "searched recursively, list files of paths), on every MPI rank of pvbatch "
                    "--symmetric or on one process. Options after -- go to mesh-skeleton.",
                    formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("inputs", nargs="+", metavar="INPUT")
    parser.add_argument("--output-dir", required=True, metavar="DIR",
                        help="where the outputs, summary.csv and summary.json go")
    parser.add_argument("--timeout", type=float, metavar="S",
                        help="end a mesh's run after S seconds and record it as timed out")
    parser.add_argument("--resume", action="store_true",
                        help="keep meshes whose outputs are complete and newer than the input")
    parser.add_argument("--force", action="store_true",
                        help="redo meshes whose outputs exist (without it, or --resume, the "
                        "batch refuses an output folder that holds them)")
    parser.add_argument("--contact-sheet", nargs="?", type=int, const=CONTACT_SHEET_MESHES,
                        metavar="N", help="render the first N skeletons (default "
                        f"{CONTACT_SHEET_MESHES}) into DIR/contact-sheet.png (needs a display "
                        "with a GLX-only VTK: xvfb-run)")
    parser.add_argument("--mesh-skeleton", metavar="PATH",
                        help="the mesh-skeleton program (default: the one beside this driver, "
                        "else on PATH)")
    parser.add_argument("--threads", type=int, metavar="N",
                        help="threads of each mesh-skeleton run (default: this machine's cores "
                        "shared among the ranks on it)")
    parser.add_argument("--memory-limit", type=int, metavar="MB",
                        help="address space limit of each mesh-skeleton run; a mesh over it "
                        "fails alone")
    parser.add_argument("--rank-timeout", type=float, default=RANK_TIMEOUT_SECONDS,
                        metavar="S", help="a rank that sends nothing (a heartbeat every "
                        f"{distribution.HEARTBEAT_SECONDS:g} s) for S seconds while its mesh "
                        "runs died or hung: its mesh is recorded as lost (default "
                        f"{RANK_TIMEOUT_SECONDS:g}; needs an MPI that outlives a dead rank, "
                        "such as mpirun --mca orte_enable_recovery 1)")
    arguments = parser.parse_args(argv)
    if arguments.timeout is not None and arguments.timeout <= 0:
        parser.error("--timeout needs a positive number of seconds")
    if arguments.rank_timeout <= 0:
        parser.error("--rank-timeout needs a positive number of seconds")
    if arguments.resume and arguments.force:
        parser.error("--resume keeps complete outputs and --force redoes them: give one")
    for option in tool_options:
        if option in runner.RESERVED_OPTIONS:
            parser.error(f"the batch sets {option} of mesh-skeleton itself; it cannot be passed")
    arguments.tool_options = tool_options
    return arguments


def find_tool(given):
    candidates = [given] if given else [
        os.path.join(os.path.dirname(os.path.realpath(__file__)), "mesh-skeleton"),
        shutil.which("mesh-skeleton")]
    for candidate in candidates:
        if candidate and os.path.isfile(candidate) and os.access(candidate, os.X_OK):
            return os.path.abspath(candidate)
    return None


def available_cores():
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:
        return os.cpu_count() or 1


class Journal:
    """Rank 0's record of the batch: the row of every mesh, the progress display, and the summary
    files rewritten now and then and at the end."""

    def __init__(self, meshes, previous, output_dir, batch):
        self.meshes = {mesh.index: mesh for mesh in meshes}
        self.rows = {mesh.index: summary.row(mesh, "pending") for mesh in meshes}
        for mesh, report in previous:
            self.rows[mesh.index] = summary.row(mesh, "previous", report=report)
        self.output_dir = output_dir
        self.batch = batch
        self.progress = Progress(len(meshes), len(previous))
        self.last_write = time.monotonic()

    def started(self, task, rank):
        self.rows[task["index"]].update(status="running", rank=rank)

    def finished(self, record):
        self.rows[record["index"]] = summary.row(self.meshes[record["index"]], None, record)
        self.progress.finished(record)
        if time.monotonic() - self.last_write > SUMMARY_SECONDS:
            self.write()

    def write(self):
        self.last_write = time.monotonic()
        wall = time.monotonic() - self.progress.start
        own, meshes = (resource.getrusage(who) for who in
                       (resource.RUSAGE_SELF, resource.RUSAGE_CHILDREN))
        self.batch.update(wall_seconds=round(wall, 3),
                          meshes_per_minute=round(self.progress.rate(), 3),
                          rank0_cpu_seconds=round(own.ru_utime + own.ru_stime, 3),
                          rank0_mesh_cpu_seconds=round(meshes.ru_utime + meshes.ru_stime, 3))
        summary.write(self.output_dir, list(self.rows.values()), self.batch)

    def count(self, *statuses):
        return sum(1 for values in self.rows.values() if values["status"] in statuses)


def earlier_outputs(meshes, output_dir):
    return [mesh for mesh in meshes
            if any(os.path.exists(path) for path in mesh.outputs(output_dir).values())]


def print_end(journal, stream=sys.stdout):
    counts = summary.totals(journal.rows.values())
    failures = [values for values in sorted(journal.rows.values(), key=lambda v: v["index"])
                if values["status"] in summary.FAILED_STATUSES + ("interrupted",)]
    if failures:
        stream.write("not done:\n")
        width = max(len(values["name"]) for values in failures)
        for values in failures:
            stream.write(f"  {values['name']:<{width}}  {values['status']:<11} "
                         f"{values['reason']}\n")
    stream.write("mesh-skeleton-batch: " + ", ".join(
        f"{count} {status}" for status, count in sorted(counts.items())) +
        f" in {clock(journal.batch['wall_seconds'])} on {journal.batch['ranks']} rank(s), "
        f"{journal.batch['meshes_per_minute']:.1f} meshes/min; summary in "
        f"{os.path.join(journal.output_dir, 'summary.csv')}\n")


def write_contact_sheet(journal, count):
    entries = []
    for values in sorted(journal.rows.values(), key=lambda v: v["index"]):
        if values["status"] in ("done", "previous") and len(entries) < count:
            outputs = collection.output_paths(journal.output_dir, values["name"])
            entries.append((outputs["segmentation"], outputs["skeleton"], values["name"]))
    if not entries:
        return "no skeleton to show"
    return contact_sheet.write(entries, os.path.join(journal.output_dir, "contact-sheet.png"))


def run_rank0(arguments, settings, ranks):
    """Rank 0: the collection, the distribution, the progress and the summary. The exit status
    and the ranks that were lost."""
    def fail(message):
        sys.stderr.write(f"mesh-skeleton-batch: {message}\n")
        ranks.stop_workers()
        return EXIT_USAGE, []

    stop = []
    runner.wake_on_signals()
    for number in (signal.SIGINT, signal.SIGTERM):
        signal.signal(number, lambda *_: stop.append(True))
    if settings.tool is None:
        return fail("no mesh-skeleton program beside the driver or on PATH; give --mesh-skeleton")
    try:
        meshes = collection.gather(arguments.inputs)
    except collection.CollectionError as error:
        return fail(str(error))
    if not meshes:
        return fail("no mesh files in the inputs (" + " ".join(collection.MESH_EXTENSIONS) + ")")
    output_dir = settings.output_dir
    previous = []
    if arguments.resume:
        for mesh in meshes:
            report = collection.completed_report(mesh, output_dir)
            if report is not None:
                previous.append((mesh, report))
    elif not arguments.force:
        existing = earlier_outputs(meshes, output_dir)
        if existing:
            return fail(f"'{output_dir}' holds outputs of {len(existing)} of these meshes (e.g. "
                        f"{existing[0].name}); pass --resume to keep the complete ones or "
                        "--force to redo them")
    partial = os.path.join(output_dir, runner.PARTIAL_FOLDER)
    try:
        os.makedirs(partial, exist_ok=True)
        # Files an earlier, killed run left behind; this run's go into the same folder.
        for name in os.listdir(partial):
            os.remove(os.path.join(partial, name))
    except OSError as error:
        return fail(f"cannot prepare the output folder '{output_dir}': {error}")
    kept = {mesh.index for mesh, _ in previous}
    tasks = [mesh.as_task() for mesh in collection.largest_first(meshes)
             if mesh.index not in kept]
    batch = {"ranks": ranks.size, "threads_per_mesh": settings.threads,
             "timeout": settings.timeout, "tool": settings.tool,
             "tool_options": settings.tool_options, "started": time.strftime("%Y-%m-%dT%H:%M:%S")}
    journal = Journal(meshes, previous, output_dir, batch)
    print(f"mesh-skeleton-batch: {len(meshes)} meshes, {len(previous)} complete from an earlier "
          f"run, {len(tasks)} to run on {ranks.size} rank(s), {settings.threads} thread(s) each",
          flush=True)

    outcome = distribution.coordinate(tasks, settings, ranks, journal, lambda: bool(stop))
    journal.progress.close()
    status = EXIT_ALL_DONE
    if outcome.usage_error is not None:
        sys.stderr.write(f"mesh-skeleton-batch: mesh-skeleton rejected the options: "
                         f"{outcome.usage_error}\n")
        status = EXIT_USAGE
    elif outcome.interrupted:
        status = EXIT_INTERRUPTED
    elif journal.count(*summary.FAILED_STATUSES):
        status = EXIT_SOME_FAILED
    try:
        journal.write()
    except OSError as error:
        sys.stderr.write(f"mesh-skeleton-batch: cannot write the summary: {error}\n")
        status = max(status, EXIT_OUTPUT_FAILED)
    print_end(journal)
    if arguments.contact_sheet and not outcome.interrupted and outcome.usage_error is None:
        why = write_contact_sheet(journal, arguments.contact_sheet)
        if why:
            sys.stderr.write(f"mesh-skeleton-batch: no contact sheet: {why}\n")
            status = max(status, EXIT_OUTPUT_FAILED)
        else:
            print(f"mesh-skeleton-batch: wrote {os.path.join(output_dir, 'contact-sheet.png')}")
    try:
        os.rmdir(partial)
    except OSError:
        pass  # not empty: the next run clears it
    sys.stdout.flush()
    if outcome.interrupted:
        # The job is ending (a signal): leave without MPI's finalization.
        os._exit(status)
    return status, outcome.lost


def run_worker(settings, ranks):
    current = [None]

    def end(*_):
        if current[0] is not None:
            current[0].kill()
        os._exit(EXIT_INTERRUPTED)

    for number in (signal.SIGINT, signal.SIGTERM):
        signal.signal(number, end)
    distribution.work(settings, ranks, current)


def main():
    try:
        ranks = distribution.Ranks()
    except distribution.RanksError as error:
        sys.stderr.write(f"mesh-skeleton-batch: {error}\n")
        os._exit(EXIT_USAGE)
    try:
        arguments = parse_arguments(sys.argv[1:], quiet=ranks.rank != 0)
    except SystemExit as exit:
        return exit.code
    threads = arguments.threads or max(1, available_cores() // ranks.ranks_on_this_host())
    settings = runner.Settings(find_tool(arguments.mesh_skeleton), arguments.tool_options,
                               os.path.abspath(arguments.output_dir), arguments.timeout, threads,
                               arguments.memory_limit, arguments.rank_timeout)
    status, lost = EXIT_ALL_DONE, []
    if ranks.rank == 0:
        status, lost = run_rank0(arguments, settings, ranks)
    else:
        run_worker(settings, ranks)
    return distribution.end(ranks, status, lost)


if __name__ == "__main__":
    exit_status = main()
    # Success ends the script normally: pvbatch then finalizes MPI, which sys.exit(0) would skip
    # (and Open MPI would report the job as failed).
    if exit_status:
        sys.exit(exit_status)
