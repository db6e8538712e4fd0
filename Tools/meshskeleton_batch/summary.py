"""summary.csv and summary.json in the output folder: one row per mesh of the collection (status,
reason, the report's figures, seconds, rank) and the batch's totals, written atomically."""
import csv
import json
import os

FIELDS = ("index", "name", "input", "status", "reason", "vertices", "faces", "ends", "branches",
          "inside_fraction", "seconds", "wall_seconds", "rank")
# Figures taken from the mesh's JSON report (mesh-skeleton --json).
REPORT_FIELDS = ("vertices", "faces", "ends", "branches", "inside_fraction", "seconds")
# Statuses: done (this run), previous (complete from an earlier run, kept by --resume), failed
# (bad input, no skeleton, an output that could not be written), timeout, crashed, lost (its rank
# stopped answering), interrupted (the batch was stopped while it ran), running (at the time the
# summary was written), pending (not started yet).
FAILED_STATUSES = ("failed", "timeout", "crashed", "lost")


def row(mesh, status, record=None, report=None):
    """The summary row of `mesh` (collection.Mesh) from a run record or a kept report."""
    values = {"index": mesh.index, "name": mesh.name, "input": mesh.path, "status": status,
              "reason": "", "wall_seconds": None, "rank": None}
    if record is not None:
        values.update({key: record[key] for key in ("status", "reason", "wall_seconds", "rank")})
        report = record.get("report")
    report = report or {}
    values.update({key: report.get(key) for key in REPORT_FIELDS})
    return values


def totals(rows):
    counts = {}
    for values in rows:
        counts[values["status"]] = counts.get(values["status"], 0) + 1
    return counts


def _write_atomically(path, write):
    temporary = f"{path}.tmp-{os.getpid()}"
    with open(temporary, "w", encoding="utf-8", newline="") as stream:
        write(stream)
    os.replace(temporary, path)


def write(output_dir, rows, batch):
    """Writes both files; `batch` (a dict: ranks, wall time, meshes per minute, ...) goes into the
    JSON beside the rows and the counts per status."""
    rows = sorted(rows, key=lambda values: values["index"])

    def write_csv(stream):
        writer = csv.DictWriter(stream, fieldnames=FIELDS)
        writer.writeheader()
        for values in rows:
            writer.writerow({key: "" if values[key] is None else values[key] for key in FIELDS})

    def write_json(stream):
        json.dump({"batch": batch, "counts": totals(rows), "meshes": rows}, stream, indent=1)
        stream.write("\n")

    _write_atomically(os.path.join(output_dir, "summary.csv"), write_csv)
    _write_atomically(os.path.join(output_dir, "summary.json"), write_json)
