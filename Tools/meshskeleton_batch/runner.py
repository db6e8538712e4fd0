"""One mesh in a child process: `mesh-skeleton INPUT --json` writing into temporary files, with a
time limit, the outputs renamed into place only when the run succeeded, and a result record that
says what happened. A crash, a hang or an allocation failure ends the child, never the rank."""
import ctypes
import json
import os
import resource
import select
import signal
import subprocess
import time

from .collection import output_paths

# mesh-skeleton's documented exit statuses (mesh-skeleton --help).
EXIT_BAD_INPUT = 1
EXIT_USAGE = 2
EXIT_OUTPUT_FAILED = 4
PARTIAL_FOLDER = ".partial"
# Ctrl-C, a job killed by its scheduler, or another rank that died (MPI then ends the job).
STOPPED_REASON = "the batch stopped while it ran on rank {}"
# Options the driver gives mesh-skeleton itself; passing them through would break the batch.
RESERVED_OPTIONS = ("-o", "--output", "--segmentation", "--png", "--prepared", "--json",
                    "--force", "--report-only", "-h", "--help", "--version")

_PR_SET_PDEATHSIG = 1


_wake_reader = None


def wake_on_signals():
    """Makes a signal end MeshRun.pause at once (Python's handler runs, then the wait ends).
    Call it once, from the main thread, before handlers are set."""
    global _wake_reader
    if _wake_reader is None:
        _wake_reader, writer = os.pipe()
        os.set_blocking(_wake_reader, False)
        os.set_blocking(writer, False)
        signal.set_wakeup_fd(writer)


class UsageError(Exception):
    """mesh-skeleton rejected the options the batch passes to every mesh."""


def _child_setup(memory_limit_bytes):
    """Runs in the child before mesh-skeleton starts: it dies with its rank (a killed job leaves
    no orphan writing files), and its address space is bounded when asked."""
    rank = os.getpid()

    def setup():
        try:
            ctypes.CDLL(None, use_errno=True).prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)
        except (OSError, AttributeError):
            pass  # not Linux: the rank's own signal handler still ends the child
        # A rank killed between the fork and the prctl sends no signal: the child, already
        # reparented, must not go on (TestBatchResume saw such an orphan run its mesh for 30 s).
        if os.getppid() != rank:
            os._exit(1)
        if memory_limit_bytes:
            resource.setrlimit(resource.RLIMIT_AS, (memory_limit_bytes, memory_limit_bytes))
    return setup


def _last_line(path, prefix="mesh-skeleton: "):
    try:
        with open(path, encoding="utf-8", errors="replace") as stream:
            lines = [line.strip() for line in stream if line.strip()]
    except OSError:
        return ""
    errors = [line for line in lines if not line.startswith(prefix + "warning:")]
    line = (errors or lines or [""])[-1]
    return line[len(prefix):] if line.startswith(prefix) else line


def _remove(*paths):
    for path in paths:
        try:
            os.remove(path)
        except FileNotFoundError:
            pass


def _signal_name(number):
    try:
        return signal.Signals(number).name
    except ValueError:
        return f"signal {number}"


class Settings:
    """What every mesh of the batch runs with."""

    def __init__(self, tool, tool_options, output_dir, timeout=None, threads=None,
                 memory_limit_mb=None, rank_timeout=None):
        self.tool = tool
        self.tool_options = list(tool_options)
        self.output_dir = output_dir
        self.timeout = timeout
        self.threads = threads
        self.memory_limit_mb = memory_limit_mb
        self.rank_timeout = rank_timeout


class MeshRun:
    """A mesh-skeleton child for one task ({"index", "path", "name"}) on `rank`. `poll()` returns
    None while it runs, then its result record (see `result()`)."""

    def __init__(self, task, settings, rank):
        self.task = task
        self.settings = settings
        self.rank = rank
        partial = os.path.join(settings.output_dir, PARTIAL_FOLDER)
        os.makedirs(partial, exist_ok=True)
        # Unique per rank and process: two ranks, or an orphan of a killed job, never share one.
        base = os.path.join(partial, f"{task['index']}-r{rank}-p{os.getpid()}")
        self.temporary = {"skeleton": base + ".skeleton.vtp",
                          "segmentation": base + ".segmentation.vtp",
                          "report": base + ".json", "stdout": base + ".stdout",
                          "stderr": base + ".stderr"}
        command = [settings.tool, task["path"], "--json", "--force",
                   "-o", self.temporary["skeleton"],
                   "--segmentation", self.temporary["segmentation"]] + settings.tool_options
        environment = dict(os.environ)
        if settings.threads:
            environment["VTK_SMP_MAX_THREADS"] = str(settings.threads)
        # Old outputs of this mesh (an incomplete earlier run, or one redone by --force) go first,
        # report first: a mesh's outputs are complete or absent.
        old = output_paths(settings.output_dir, task["name"])
        _remove(old["report"], old["skeleton"], old["segmentation"])
        memory = settings.memory_limit_mb * (1 << 20) if settings.memory_limit_mb else 0
        self.start = time.monotonic()
        with open(self.temporary["stdout"], "wb") as stdout, \
             open(self.temporary["stderr"], "wb") as stderr:
            # Its own session: a Ctrl-C on the terminal reaches the driver, which ends the child
            # and records the mesh as interrupted, instead of the child dying as a crash.
            self.process = subprocess.Popen(command, stdin=subprocess.DEVNULL, stdout=stdout,
                                            stderr=stderr, env=environment,
                                            start_new_session=True,
                                            preexec_fn=_child_setup(memory))
        self.record = None
        # Readable once the child has ended (Linux 5.3 on); without it, waits poll.
        try:
            self.exit_watch = os.pidfd_open(self.process.pid)
        except (AttributeError, OSError):
            self.exit_watch = None

    def elapsed(self):
        return time.monotonic() - self.start

    def poll(self):
        """The result once the child has ended (killing it past the time limit), else None."""
        if self.record is None:
            status = self.process.poll()
            if status is not None:
                self.record = self._finish(status)
            elif self.settings.timeout and self.elapsed() > self.settings.timeout:
                self.kill()
                self.record = self._failed(
                    "timeout", f"no result within the time limit of {self.settings.timeout:g} s")
            if self.record is not None:
                self.close_watch()
        return self.record

    def pause(self, seconds=None):
        """Waits until the child ends, a signal arrives (see `wake_on_signals`) or `seconds`
        (None: no limit) pass, without polling: a finished mesh is seen at once."""
        if self.exit_watch is None:
            try:
                self.process.wait(timeout=seconds if seconds is not None else 0.05)
            except subprocess.TimeoutExpired:
                pass
            return
        watched = [self.exit_watch] + ([_wake_reader] if _wake_reader is not None else [])
        readable, _, _ = select.select(watched, [], [], seconds)
        if _wake_reader in readable:
            try:
                os.read(_wake_reader, 512)
            except BlockingIOError:
                pass

    def time_left(self):
        """Seconds to its time limit (a little past it, so that poll sees it passed), or None."""
        if not self.settings.timeout:
            return None
        return max(0.0, self.settings.timeout - self.elapsed()) + 0.01

    def close_watch(self):
        if self.exit_watch is not None:
            os.close(self.exit_watch)
            self.exit_watch = None

    def kill(self):
        """Ends the child and everything it started, and removes its temporary files."""
        if self.process.poll() is None:
            try:
                os.killpg(self.process.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            self.process.wait()
        _remove(*self.temporary.values())

    def interrupted(self):
        self.kill()
        self.record = self._failed("interrupted", STOPPED_REASON.format(self.rank))
        self.close_watch()
        return self.record

    def _base_record(self, status, reason):
        return {"index": self.task["index"], "input": self.task["path"],
                "name": self.task["name"], "status": status, "reason": reason,
                "rank": self.rank, "wall_seconds": round(self.elapsed(), 3), "report": None}

    def _failed(self, status, reason):
        _remove(*self.temporary.values())
        return self._base_record(status, reason)

    def _finish(self, status):
        message = _last_line(self.temporary["stderr"])
        if status < 0:
            return self._failed("crashed", f"mesh-skeleton was killed by {_signal_name(-status)}"
                                + (f" after: {message}" if message else ""))
        if status == EXIT_USAGE:
            _remove(*self.temporary.values())
            raise UsageError(message or "mesh-skeleton rejected the options")
        if status != 0:
            what = {EXIT_BAD_INPUT: "", EXIT_OUTPUT_FAILED: "output failed: "}.get(
                status, f"exit status {status}: ")
            return self._failed("failed", what + (message or "no message"))
        try:
            with open(self.temporary["stdout"], encoding="utf-8") as stream:
                line = stream.read().strip().splitlines()[-1]
            report = json.loads(line)
        except (OSError, ValueError, IndexError):
            return self._failed("failed", "mesh-skeleton printed no JSON report")
        outputs = output_paths(self.settings.output_dir, self.task["name"])
        try:
            for kind in ("skeleton", "segmentation"):
                os.makedirs(os.path.dirname(outputs[kind]), exist_ok=True)
                os.replace(self.temporary[kind], outputs[kind])
            # The report last: its presence says the mesh's outputs are complete.
            with open(self.temporary["report"], "w", encoding="utf-8") as stream:
                stream.write(line + "\n")
            os.replace(self.temporary["report"], outputs["report"])
        except OSError as error:
            return self._failed("failed", f"output failed: {error}")
        _remove(*self.temporary.values())
        record = self._base_record("done", "")
        record["report"] = report
        return record
