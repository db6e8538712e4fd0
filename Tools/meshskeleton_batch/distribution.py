"""The meshes handed out over MPI ranks through VTK's own controller (vtkMultiProcessController,
the vtkMPIController pvbatch --symmetric sets up), or run on one process without MPI.

Rank 0 keeps the queue (largest first) and runs meshes too; every other rank asks for a mesh,
runs it, sends the result back with its next request, and stops when told. A rank that is free
gets the next mesh at once (dynamic distribution), so one huge mesh does not leave the others
idle. Messages are small JSON objects in a vtkUnsignedCharArray."""
import collections
import json
import socket
import time
import zlib

from .runner import STOPPED_REASON, MeshRun, UsageError

TAG_REQUEST = 7301  # worker -> rank 0: {"rank": r, "result": record or None}
TAG_TASK = 7302  # rank 0 -> worker: {"task": {...}} or {"stop": true}
POLL_SECONDS = 0.005
# With a time limit per mesh, a rank that gives no result this long after it is lost.
LOST_GRACE_SECONDS = 120.0
USAGE_REASON = "mesh-skeleton rejected the options: {}"


class RanksError(Exception):
    pass


class Ranks:
    """The processes of this batch: the global controller of pvbatch --symmetric, or this one
    process alone (plain pvbatch, /usr/bin/python3)."""

    def __init__(self):
        self.controller = None
        self.rank = 0
        self.size = 1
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

    def ranks_on_this_host(self):
        """How many ranks of the batch share this machine (every rank must call it)."""
        if self.controller is None:
            return 1
        from vtkmodules.vtkCommonCore import vtkIntArray
        mine = vtkIntArray()
        mine.SetNumberOfValues(1)
        # crc32 fits a signed int after the shift; equal names give equal values.
        mine.SetValue(0, zlib.crc32(socket.gethostname().encode()) >> 1)
        everyone = vtkIntArray()
        self.controller.AllGather(mine, everyone)
        values = [everyone.GetValue(i) for i in range(everyone.GetNumberOfValues())]
        return values.count(mine.GetValue(0))

    def stop_workers(self):
        """Tells every other rank to stop; rank 0 calls it when the batch ends before it began."""
        for rank in range(1, self.size):
            self.send({"stop": True}, rank, TAG_TASK)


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
    busy = {}  # rank -> (task, start time)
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
            for rank, (task, _) in sorted(busy.items()):
                journal.finished(unfinished_record(task, rank, STOPPED_REASON.format(rank)))
            busy.clear()
            return outcome  # the other ranks are ended with the job; no message is waited for
        if local is None:
            task = next_task(0)
            if task is not None:
                local = MeshRun(task, settings, 0)
        source = ranks.waiting_sender(TAG_REQUEST) if ranks.size > 1 else None
        while source is not None:
            message = ranks.receive(source, TAG_REQUEST)
            busy.pop(source, None)
            if message.get("usage_error"):
                outcome.usage_error = message["usage_error"]
            if message.get("result"):
                journal.finished(message["result"])
            task = next_task(source) if source not in outcome.lost else None
            if task is not None:
                ranks.send({"task": task}, source, TAG_TASK)
                busy[source] = (task, time.monotonic())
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
        _detect_lost(busy, settings, outcome, stopped, journal)
        if local is None and not busy and len(stopped) == ranks.size - 1 and (
                not queue or outcome.usage_error is not None):
            return outcome
        if local is not None:
            # Alone, only its own child or a signal can need rank 0; with other ranks it looks
            # for their requests every POLL_SECONDS.
            local.pause(POLL_SECONDS if ranks.size > 1 else local.time_left())
        else:
            time.sleep(POLL_SECONDS)


def _detect_lost(busy, settings, outcome, stopped, journal):
    """A rank whose mesh is far past its time limit has hung or died: its mesh is reported and
    the rank gets no more work. Without a time limit nothing is judged lost."""
    if not settings.timeout:
        return
    limit = settings.timeout + LOST_GRACE_SECONDS
    for rank, (task, since) in list(busy.items()):
        if time.monotonic() - since > limit:
            del busy[rank]
            outcome.lost.append(rank)
            stopped.add(rank)
            reason = (f"rank {rank} gave no result within {limit:g} s (the rank hung or died); "
                      "the mesh was not finished")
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
            message["result"] = current[0].wait()
        except UsageError as error:
            message["usage_error"] = str(error)
            message["result"] = unfinished_record(
                task, ranks.rank, USAGE_REASON.format(error), "failed")
        except Exception as error:  # a fault of this rank, not of the mesh: report it, go on
            message["result"] = unfinished_record(
                task, ranks.rank, f"driver error on rank {ranks.rank}: {error}", "failed")
        current[0] = None
