"""Progress on rank 0: done, failed and remaining meshes, meshes per minute and an estimated time
left; a bar redrawn in place on a terminal, one line per finished mesh otherwise (logs, Slurm)."""
import sys
import time

BAR_WIDTH = 24
# The bar is redrawn at most this often; lines for failures are printed at once.
REDRAW_SECONDS = 0.2


def clock(seconds):
    seconds = int(round(seconds))
    return f"{seconds // 3600}:{seconds // 60 % 60:02d}:{seconds % 60:02d}"


class Progress:
    """`total` meshes, of which `previous` were complete before this run (--resume)."""

    def __init__(self, total, previous, stream=sys.stdout):
        self.total = total
        self.previous = previous
        self.done = 0
        self.failed = 0
        self.stream = stream
        self.terminal = stream.isatty()
        self.start = time.monotonic()
        self.last_draw = 0.0

    def remaining(self):
        return self.total - self.previous - self.done - self.failed

    def rate(self):
        """Meshes finished in this run per minute of its wall time."""
        minutes = (time.monotonic() - self.start) / 60.0
        finished = self.done + self.failed
        return finished / minutes if minutes > 0 and finished else 0.0

    def status_text(self):
        rate = self.rate()
        eta = clock(60.0 * self.remaining() / rate) if rate > 0 else "-"
        earlier = f" (+{self.previous} earlier)" if self.previous else ""
        return (f"done {self.done}{earlier}, failed {self.failed}, remaining {self.remaining()}"
                f" | {rate:.1f} meshes/min | ETA {eta}")

    def finished(self, record):
        """A mesh's end; an interrupted one stays among the remaining (the next run does it)."""
        ok = record["status"] == "done"
        if record["status"] != "interrupted":
            self.done += 1 if ok else 0
            self.failed += 0 if ok else 1
        count = self.previous + self.done + self.failed
        width = len(str(self.total))
        head = f"[{count:>{width}}/{self.total}] {record['status']:<11} {record['name']}"
        if ok:
            detail = f" ({record['wall_seconds']:.2f} s, rank {record['rank']})"
        else:
            detail = f" (rank {record['rank']}): {record['reason']}"
        if not self.terminal:
            self.stream.write(f"{head}{detail} | {self.status_text()}\n")
        else:
            if not ok:
                self.stream.write(f"\r\x1b[K{head}{detail}\n")
            now = time.monotonic()
            if not ok or now - self.last_draw > REDRAW_SECONDS or self.remaining() == 0:
                self.last_draw = now
                filled = BAR_WIDTH * count // max(1, self.total)
                bar = "#" * filled + "-" * (BAR_WIDTH - filled)
                self.stream.write(f"\r\x1b[K[{bar}] {count}/{self.total} {self.status_text()}")
        self.stream.flush()

    def close(self):
        if self.terminal:
            self.stream.write("\n")
            self.stream.flush()
