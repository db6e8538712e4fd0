"""The meshes handed out over MPI ranks through VTK's own controller (vtkMultiProcessController,
the vtkMPIController pvbatch --symmetric sets up), or run on one process without MPI.

Rank 0 keeps the queue (largest first) and runs meshes too; every other rank asks for a mesh,
runs it, sends the result back with its next request, and stops when told. A rank that is free
gets the next mesh at once (dynamic distribution), so one huge mesh does not leave the others
idle. Messages are small JSON objects in a vtkUnsignedCharArray.

A worker sends a heartbeat every HEARTBEAT_SECONDS while its mesh runs; a busy rank rank 0 has
heard nothing from for the rank timeout died or hung: its mesh is recorded as lost, the rank gets
no more work (and is killed when it runs on rank 0's machine, so that the job can end), and the
batch ends without MPI's finalization, which a lost rank cannot take part in. That needs an MPI
that outlives a dead rank (Open MPI: mpirun --mca orte_enable_recovery 1). By default Open MPI
ends the whole job instead: rank 0 then gets SIGTERM, records the mesh of a rank on its machine
that has died as lost and the other running ones as interrupted, and writes the summary (--resume
goes on from there)."""
import collections
import json
import os
import signal
import socket
import sys
import time
import zlib

from .runner import STOPPED_REASON, MeshRun, UsageError

TAG_REQUEST = 7301  # worker -> rank 0: {"rank": r, "result": record or None}
TAG_TASK = 7302  # rank 0 -> worker: {"task": {...}} or {"stop": true}
TAG_HEARTBEAT = 7303  # worker -> rank 0 while its mesh runs: {"rank": r}
TAG_END = 7304  # rank 0 -> worker at the end: {"status": s, "finalize": bool}
POLL_SECONDS = 0.005
HEARTBEAT_SECONDS = 1.0
USAGE_REASON = "mesh-skeleton rejected the options: {}"
DIED_REASON = "rank {} died while it ran the mesh (MPI then ended the batch)"


class RanksError(Exception):
    pass


class Ranks:
    """The processes of this batch: the global controller of pvbatch --symmetric, or this one
    process alone (plain pvbatch, /usr/bin/python3)."""

    def __init__(self):
        self.controller = None
        self.rank = 0
        self.size = 1
        # (host, process id) of every rank, to tell which ones rank 0 can watch and end itself.
        self.processes = [(_host_key(), os.getpid())]
        try:
            import vtkmodules.vtkParallelMPI  # noqa: F401 (gives the controller its MPI methods)
            from vtkmodules.vtkParallelCore import vtkMultiProcessController
        except ImportError:
            return
        controller = vtkMultiProcessController.GetGlobalController()
        if controller is None or controller.GetNumberOfProcesses() < 2:
            return
        if not _symmetric():
            raise RanksError("under MPI, pvbatch needs --symmetric so that every rank runs the "
                             "driver (mpirun -np N pvbatch --symmetric mesh-skeleton-batch.py ...)")
        self.controller = controller
        self.communicator = controller.GetCommunicator()
        self.rank = controller.GetLocalProcessId()
        self.size = controller.GetNumberOfProcesses()
        self.processes = self._gather_processes()

    def send(self, message, destination, tag):
        from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
        data = json.dumps(message).encode("utf-8")
        array = vtkUnsignedCharArray()
        array.SetNumberOfValues(len(data))
        for i, byte in enumerate(data):
            array.SetValue(i, byte)
        self.controller.Send(array, destination, tag)

    def receive(self, source, tag):
        from vtkmodules.vtkCommonCore import vtkUnsignedCharArray
        array = vtkUnsignedCharArray()
        self.controller.Receive(array, source, tag)
        data = bytes(array.GetValue(i) for i in range(array.GetNumberOfValues()))
        return json.loads(data.decode("utf-8"))

    def waiting_sender(self, tag):
        """The rank of a message with `tag` waiting for us, or None (does not block)."""
        flag, source = [0], [0]
        self.communicator.Iprobe(-1, tag, flag, source)  # -1: any source
        return source[0] if flag[0] else None

    def _gather_processes(self):
        """Every rank's (host, process id); every rank must call it."""
        from vtkmodules.vtkCommonCore import vtkIntArray
        mine = vtkIntArray()
        mine.SetNumberOfValues(2)
        mine.SetValue(0, _host_key())
        mine.SetValue(1, os.getpid())
        everyone = vtkIntArray()
        self.controller.AllGather(mine, everyone)
        return [(everyone.GetValue(2 * r), everyone.GetValue(2 * r + 1))
                for r in range(self.size)]

    def ranks_on_this_host(self):
        """How many ranks of the batch share this machine."""
        return sum(1 for host, _ in self.processes if host == self.processes[self.rank][0])

    def local_process(self, rank):
        """The process id of `rank` when it runs on this machine, else None."""
        host, pid = self.processes[rank]
        return pid if host == self.processes[self.rank][0] else None

    def stop_workers(self):
        """Tells every other rank to stop; rank 0 calls it when the batch ends before it began."""
        for rank in range(1, self.size):
            self.send({"stop": True}, rank, TAG_TASK)


def _host_key():
    # crc32 fits a signed int after the shift; equal names give equal values.
    return zlib.crc32(socket.gethostname().encode()) >> 1


def _process_ended(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    except PermissionError:
        pass
    return False


def _symmetric():
    try:
        from paraview.modules.vtkRemotingCore import vtkProcessModule
    except ImportError:
        return True  # not pvbatch: whoever set up the controller runs this script on every rank
    module = vtkProcessModule.GetProcessModule()
    return module is None or bool(module.GetSymmetricMPIMode())


class Outcome:
    """How the distribution ended: `usage_error` (mesh-skeleton rejected the options: the batch
    stopped), `interrupted`, and the ranks that were `lost`."""

    def __init__(self):
        self.usage_error = None
        self.interrupted = False
        self.lost = []


def coordinate(tasks, settings, ranks, journal, interrupted):
    """Rank 0: runs `tasks` (in order) on every rank; `journal.finished(record)` gets each result
    as it arrives and `journal.started(task, rank)` each start. `interrupted()` says when to
    stop: the running meshes are then ended and reported as interrupted. Returns an Outcome."""
    outcome = Outcome()
    queue = collections.deque(tasks)
    local = None
    busy = {}  # rank -> task
    heard = {}  # rank -> when rank 0 last heard from it
    stopped = set()

    def next_task(rank):
        if queue and outcome.usage_error is None and not outcome.interrupted:
            task = queue.popleft()
            journal.started(task, rank)
            return task
        return None

    while True:
        if interrupted() and not outcome.interrupted:
            outcome.interrupted = True
            if local is not None:
                journal.finished(local.interrupted())
                local = None
            for rank, task in sorted(busy.items()):
                # MPI ends the whole job when a rank dies: the dead one's mesh is lost.
                pid = ranks.local_process(rank)
                if pid is not None and _process_ended(pid):
                    outcome.lost.append(rank)
                    journal.finished(
                        unfinished_record(task, rank, DIED_REASON.format(rank), "lost"))
                else:
                    journal.finished(unfinished_record(task, rank, STOPPED_REASON.format(rank)))
            busy.clear()
            return outcome  # the other ranks are ended with the job; no message is waited for
        if local is None:
            task = next_task(0)
            if task is not None:
                local = MeshRun(task, settings, 0)
        source = ranks.waiting_sender(TAG_HEARTBEAT) if ranks.size > 1 else None
        while source is not None:
            ranks.receive(source, TAG_HEARTBEAT)
            heard[source] = time.monotonic()
            source = ranks.waiting_sender(TAG_HEARTBEAT)
        source = ranks.waiting_sender(TAG_REQUEST) if ranks.size > 1 else None
        while source is not None:
            message = ranks.receive(source, TAG_REQUEST)
            heard[source] = time.monotonic()
            if source in outcome.lost:
                # Judged lost, then heard from again (it was only stalled): its mesh stays lost
                # (a later run redoes it) and it gets no more work.
                ranks.send({"stop": True}, source, TAG_TASK)
                source = ranks.waiting_sender(TAG_REQUEST)
                continue
            busy.pop(source, None)
            if message.get("usage_error"):
                outcome.usage_error = message["usage_error"]
            if message.get("result"):
                journal.finished(message["result"])
            task = next_task(source)
            if task is not None:
                ranks.send({"task": task}, source, TAG_TASK)
                busy[source] = task
            else:
                ranks.send({"stop": True}, source, TAG_TASK)
                stopped.add(source)
            source = ranks.waiting_sender(TAG_REQUEST)
        if local is not None:
            try:
                record = local.poll()
            except UsageError as error:
                outcome.usage_error = str(error)
                record = unfinished_record(local.task, 0, USAGE_REASON.format(error), "failed")
            if record is not None:
                journal.finished(record)
                local = None
        _detect_lost(busy, heard, settings, ranks, outcome, stopped, journal)
        if local is None and not busy and len(stopped) == ranks.size - 1 and (
                not queue or outcome.usage_error is not None):
            return outcome
        if local is not None:
            # Alone, only its own child or a signal can need rank 0; with other ranks it looks
            # for their requests every POLL_SECONDS.
            local.pause(POLL_SECONDS if ranks.size > 1 else local.time_left())
        else:
            time.sleep(POLL_SECONDS)


def _detect_lost(busy, heard, settings, ranks, outcome, stopped, journal):
    """A busy rank that sent nothing for the rank timeout has died or hung: its mesh is reported
    and the rank gets no more work. One on this machine is killed (its mesh-skeleton child dies
    with it), so that the job can end; one elsewhere is left to the launcher."""
    now = time.monotonic()
    for rank, task in list(busy.items()):
        silent = now - heard.get(rank, now)
        if silent <= settings.rank_timeout:
            continue
        del busy[rank]
        outcome.lost.append(rank)
        stopped.add(rank)
        reason = (f"rank {rank} sent nothing for {silent:.0f} s (--rank-timeout "
                  f"{settings.rank_timeout:g}): it died or hung; the mesh was not finished")
        pid = ranks.local_process(rank)
        if pid is not None and not _process_ended(pid):
            try:
                os.kill(pid, signal.SIGKILL)
                reason += "; the rank was killed"
            except OSError:
                pass
        journal.finished(unfinished_record(task, rank, reason, "lost"))


def unfinished_record(task, rank, reason, status="interrupted"):
    return {"index": task["index"], "input": task["path"], "name": task["name"],
            "status": status, "reason": reason, "rank": rank, "wall_seconds": None,
            "report": None}


def work(settings, ranks, current):
    """A rank other than 0: asks for meshes and runs them until told to stop. `current` is a
    one-element list holding the running MeshRun, for the signal handler to end it."""
    message = {"rank": ranks.rank, "result": None}
    while True:
        ranks.send(message, 0, TAG_REQUEST)
        answer = ranks.receive(0, TAG_TASK)
        if answer.get("stop"):
            return
        task = answer["task"]
        message = {"rank": ranks.rank, "result": None}
        try:
            current[0] = MeshRun(task, settings, ranks.rank)
            message["result"] = _run_with_heartbeats(current[0], ranks)
        except UsageError as error:
            message["usage_error"] = str(error)
            message["result"] = unfinished_record(
                task, ranks.rank, USAGE_REASON.format(error), "failed")
        except Exception as error:  # a fault of this rank, not of the mesh: report it, go on
            message["result"] = unfinished_record(
                task, ranks.rank, f"driver error on rank {ranks.rank}: {error}", "failed")
        current[0] = None


def _run_with_heartbeats(run, ranks):
    """Waits for `run`'s result, telling rank 0 every HEARTBEAT_SECONDS that this rank lives."""
    last = time.monotonic()
    while run.poll() is None:
        left = run.time_left()
        run.pause(HEARTBEAT_SECONDS if left is None else min(left, HEARTBEAT_SECONDS))
        if time.monotonic() - last >= HEARTBEAT_SECONDS:
            ranks.send({"rank": ranks.rank}, 0, TAG_HEARTBEAT)
            last = time.monotonic()
    return run.record


def end(ranks, status, lost):
    """Every rank leaves with rank 0's status (MPI reports a job whose ranks differ as failed):
    rank 0 sends it to each rank still there. With a lost rank MPI cannot finalize, so every
    rank then leaves at once. Returns the status when the job may finalize."""
    if ranks.controller is None:
        return status
    finalize = not lost
    if ranks.rank == 0:
        for rank in range(1, ranks.size):
            if rank not in lost:
                ranks.send({"status": status, "finalize": finalize}, rank, TAG_END)
    else:
        message = ranks.receive(0, TAG_END)
        status, finalize = message["status"], message["finalize"]
    if not finalize:
        sys.stdout.flush()
        sys.stderr.flush()
        os._exit(status)
    return status
