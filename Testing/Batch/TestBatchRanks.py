"""mesh-skeleton-batch on one collection with 1 rank (plain pvbatch) and 2 MPI ranks (pvbatch
--symmetric): the same outputs, every good mesh done, and the broken file, the one that hangs
past --timeout and the one whose run crashes each recorded with its reason while the batch goes
on. With a display, the 2-rank run also renders the contact sheet."""
import os

import batch_testing as bt

# Far above a good mesh's run: the sanitized build on a loaded 2-core machine took more than 8 s
# for the 6-limb star on one of two ranks (recorded as a timeout, the test failed).
TIMEOUT_SECONDS = 30
# (file name, what) added to the generated shapes: see batch_testing.make_collection.
FAULTS = (("bad-index.off", "bad"), ("hang.off", "star3.off"), ("crash.off", "star4.off"))
EXPECTED_FAILURES = {"bad-index": ("failed", "vertex index 4 is out of range"),
                     "hang": ("timeout", f"time limit of {TIMEOUT_SECONDS} s"),
                     "crash": ("crashed", "SIGSEGV")}


def main():
    arguments = bt.parse_arguments()
    checks = bt.Checks("BatchRanks")
    collection = bt.make_collection(arguments, os.path.join(arguments.work, "meshes"), FAULTS)
    good = ["meshes/" + name[:-len(".off")] for name, *_ in bt.SHAPES]
    failures = {"meshes/" + name: expected for name, expected in EXPECTED_FAILURES.items()}
    display = bool(os.environ.get("DISPLAY"))
    runs = {}
    for ranks in (1, 2):
        output_dir = os.path.join(arguments.work, f"ranks{ranks}")
        options = ["--timeout", str(TIMEOUT_SECONDS)] + (["--contact-sheet"] if ranks == 2 else [])
        status, output = bt.run_driver(arguments, ranks, [collection], output_dir, *options)
        # Some meshes failed: 1; a contact sheet that cannot be rendered without a display: 4.
        checks.check(f"{ranks} rank(s): exit status 1 (some failed)", status == (1 if display or
                     ranks == 1 else 4), f"status {status}")
        rows, document = bt.read_summary(output_dir)
        runs[ranks] = (output_dir, rows)
        checks.check(f"{ranks} rank(s): a summary row per mesh",
                     sorted(rows) == sorted(good + list(failures)), str(sorted(rows)))
        for name in good:
            row = rows.get(name, {})
            complete = all(os.path.isfile(path) for path in bt.outputs_of(output_dir, name))
            checks.check(f"{ranks} rank(s): {name} done, its outputs complete",
                         row.get("status") == "done" and complete and int(row["ends"]) > 0,
                         f"{row.get('status')}: {row.get('reason')}")
        for name, (status_expected, reason) in failures.items():
            row = rows.get(name, {})
            absent = not any(os.path.exists(path) for path in bt.outputs_of(output_dir, name))
            checks.check(f"{ranks} rank(s): {name} {status_expected} ({reason}), no outputs",
                         row.get("status") == status_expected and reason in row.get("reason", "")
                         and absent, f"{row.get('status')}: {row.get('reason')}")
        checks.check(f"{ranks} rank(s): summary.json counts", document["counts"] == {
            "done": len(good), "failed": 1, "timeout": 1, "crashed": 1}, str(document["counts"]))
        checks.check(f"{ranks} rank(s): no temporary files left",
                     not os.path.exists(os.path.join(output_dir, ".partial")))
        used = {row["rank"] for row in rows.values()}
        checks.check(f"{ranks} rank(s): meshes ran on ranks {list(range(ranks))}",
                     used == {str(r) for r in range(ranks)}, str(sorted(used)))
        checks.check(f"{ranks} rank(s): progress lines with the rate and ETA",
                     "meshes/min | ETA" in output)

    (one, _), (two, _) = runs[1], runs[2]
    for name in good:
        base1, base2 = (os.path.join(d, name) for d in (one, two))
        for suffix in (".skeleton.vtp", ".segmentation.vtp"):
            checks.check(f"{name}{suffix}: same with 1 and 2 ranks",
                         bt.polydata_content(base1 + suffix) == bt.polydata_content(base2 + suffix))
        checks.check(f"{name}.json: same report with 1 and 2 ranks (but times)",
                     bt.report_without_timing(base1 + ".json") ==
                     bt.report_without_timing(base2 + ".json"))
    # The per-mesh report is mesh-skeleton's own --json report.
    report = bt.report_without_timing(os.path.join(one, good[0] + ".json"))
    checks.check("the report has mesh-skeleton's fields", {"input", "vertices", "faces", "ends",
                 "branches", "inside_fraction", "warnings"} <= set(report), str(sorted(report)))

    # Only good meshes, from a list file: exit status 0 from every rank (a job whose ranks leave
    # differently, or without finalizing MPI, is failed by the launcher).
    list_file = os.path.join(arguments.work, "good.txt")
    with open(list_file, "w", encoding="utf-8") as stream:
        stream.write("".join(f"meshes/{name}\n" for name, *_ in bt.SHAPES))
    status, _ = bt.run_driver(arguments, 2, [list_file], os.path.join(arguments.work, "good"))
    checks.check("2 ranks, good meshes of a list file: exit status 0", status == 0,
                 f"status {status}")

    sheet = os.path.join(two, "contact-sheet.png")
    if display:
        from vtkmodules.vtkIOImage import vtkPNGReader
        reader = vtkPNGReader()
        reader.SetFileName(sheet)
        reader.Update()
        image = reader.GetOutput()
        scalars = image.GetPointData().GetScalars()
        spread = [scalars.GetRange(c) for c in range(3)]
        # Four skeletons: a 2 x 2 grid of tiles, not one flat color.
        checks.check("contact sheet: 2 x 2 tiles with content",
                     image.GetDimensions()[:2] == (512, 512) and
                     any(high - low > 100 for low, high in spread),
                     f"{image.GetDimensions()}, ranges {spread}")
    else:
        print("  (no display: the contact sheet is not rendered, and the run says why)")
        checks.check("no contact sheet without a display", not os.path.exists(sheet))
    checks.finish()


if __name__ == "__main__":
    main()
