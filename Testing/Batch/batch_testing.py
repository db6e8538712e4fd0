"""What the batch driver's tests share: the command line they take, a collection of generated
shapes (with broken and faulty files) made at test time, running the driver, and reading its
summary and outputs."""
import argparse
import csv
import json
import os
import shutil
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "Python"))
from checks import Checks  # noqa: E402,F401 (re-exported for the tests)

# Generated articulated shapes: (file name, limbs, kind, angle, vertices). Different sizes, so
# that largest-first ordering is exercised; all small enough to take well under a second.
SHAPES = (("star3.off", 3, "joint", 45, 1500), ("star4.off", 4, "arc", 60, 2400),
          ("star5.off", 5, "straight", 0, 3000), ("sub/star6.off", 6, "joint", 30, 3600))
# Timing fields of mesh-skeleton's report, which differ between any two runs.
TIMING_KEYS = ("seconds", "stage_seconds")


def parse_arguments():
    parser = argparse.ArgumentParser()
    parser.add_argument("--bin", required=True, help="build/bin: mesh-skeleton, the driver, "
                        "WriteArticulatedShape")
    parser.add_argument("--data", required=True, help="Testing/Data")
    parser.add_argument("--work", required=True, help="a scratch folder, emptied first")
    parser.add_argument("--pvbatch")
    parser.add_argument("--mpiexec")
    arguments = parser.parse_args()
    shutil.rmtree(arguments.work, ignore_errors=True)
    os.makedirs(arguments.work)
    arguments.driver = os.path.join(arguments.bin, "mesh-skeleton-batch.py")
    arguments.tool = os.path.join(arguments.bin, "mesh-skeleton")
    arguments.faulty_tool = os.path.join(HERE, "FaultyMeshSkeleton.py")
    return arguments


def make_collection(arguments, folder, extra=()):
    """The generated shapes in `folder`, plus `extra`: (file name, what) with what 'bad' (a broken
    OFF file of Testing/Data) or the name of a shape to copy (for the faulty tool's hang, crash
    and slow names)."""
    for name, limbs, kind, angle, vertices in SHAPES:
        path = os.path.join(folder, name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        subprocess.run([os.path.join(arguments.bin, "WriteArticulatedShape"), str(limbs), kind,
                        str(angle), str(vertices), path], check=True, stdout=subprocess.DEVNULL)
    for name, what in extra:
        source = (os.path.join(arguments.data, "bad-index.off") if what == "bad"
                  else os.path.join(folder, what))
        shutil.copyfile(source, os.path.join(folder, name))
    return folder


def driver_command(arguments, ranks, inputs, output_dir, *options):
    """The driver on `ranks` MPI ranks of pvbatch --symmetric, or with ranks=0 on /usr/bin/python3
    without MPI, with the faulty stand-in for mesh-skeleton."""
    common = [arguments.driver, *inputs, "--output-dir", output_dir,
              "--mesh-skeleton", arguments.faulty_tool, *options]
    if ranks == 0:
        return [sys.executable, *common]
    if ranks == 1:
        return [arguments.pvbatch, *common]
    return [arguments.mpiexec, "-np", str(ranks), arguments.pvbatch, "--symmetric", *common]


def driver_environment(arguments):
    environment = dict(os.environ)
    environment["MESHSKELETON_TOOL"] = arguments.tool
    # Open MPI refuses root unless told; CI runs as root. Other MPIs ignore these.
    environment["OMPI_ALLOW_RUN_AS_ROOT"] = "1"
    environment["OMPI_ALLOW_RUN_AS_ROOT_CONFIRM"] = "1"
    return environment


def run_driver(arguments, ranks, inputs, output_dir, *options):
    """(exit status, output) of a whole driver run."""
    command = driver_command(arguments, ranks, inputs, output_dir, *options)
    print("$ " + " ".join(command), flush=True)
    completed = subprocess.run(command, env=driver_environment(arguments), text=True,
                               stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=600)
    print(completed.stdout, flush=True)
    return completed.returncode, completed.stdout


def read_summary(output_dir):
    """{name: row} of summary.csv, and summary.json's content."""
    with open(os.path.join(output_dir, "summary.csv"), newline="", encoding="utf-8") as stream:
        rows = {row["name"]: row for row in csv.DictReader(stream)}
    with open(os.path.join(output_dir, "summary.json"), encoding="utf-8") as stream:
        document = json.load(stream)
    return rows, document


def outputs_of(output_dir, name):
    base = os.path.join(output_dir, name)
    return [base + suffix for suffix in (".skeleton.vtp", ".segmentation.vtp", ".json")]


def report_without_timing(path):
    with open(path, encoding="utf-8") as stream:
        report = json.load(stream)
    return {key: value for key, value in report.items() if key not in TIMING_KEYS}


def polydata_content(path):
    """Everything in a .vtp but the stage times of its field data, as comparable lists."""
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
    from vtkmodules.util.numpy_support import vtk_to_numpy
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    data = reader.GetOutput()
    content = {"points": vtk_to_numpy(data.GetPoints().GetData()).tolist()
               if data.GetPoints() else []}
    for kind in ("Lines", "Polys", "Verts"):
        cells = getattr(data, "Get" + kind)()
        content[kind] = (vtk_to_numpy(cells.GetOffsetsArray()).tolist(),
                         vtk_to_numpy(cells.GetConnectivityArray()).tolist())
    for where, attributes in (("point", data.GetPointData()), ("cell", data.GetCellData()),
                              ("field", data.GetFieldData())):
        for i in range(attributes.GetNumberOfArrays()):
            array = attributes.GetAbstractArray(i)
            if where == "field" and array.GetName().endswith("Seconds"):
                continue
            values = [array.GetVariantValue(j).ToString()
                      for j in range(array.GetNumberOfValues())]
            content[f"{where}:{array.GetName()}"] = values
    return content
