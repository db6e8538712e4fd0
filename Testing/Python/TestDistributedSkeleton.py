"""vtkMeshSkeleton on a mesh split across 2 MPI ranks, as a parallel pipeline gives it:

  mpirun -np 2 pvbatch --symmetric TestDistributedSkeleton.py MESH.off

Each rank keeps half of the triangles (with their points) and updates its piece; rank 0 gathers
the pieces and computes, rank 1's outputs stay empty. With point and cell global ids the skeleton
and the segmentation are the serial ones exactly; without them (the pieces appended and merged at
their seams) the tree has the same ends and branches and its points lie on the serial skeleton."""
import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402

import vtkmodules.vtkParallelMPI  # noqa: E402,F401 (the controller's MPI methods)
from vtkmodules.vtkCommonCore import vtkIdTypeArray, vtkIntArray  # noqa: E402
from vtkmodules.vtkCommonDataModel import vtkPolyData  # noqa: E402
from vtkmodules.vtkFiltersCore import vtkExtractCells  # noqa: E402
from vtkmodules.vtkFiltersGeometry import vtkGeometryFilter  # noqa: E402
from vtkmodules.vtkParallelCore import vtkCommunicator, vtkMultiProcessController  # noqa: E402
from vtkmodules.util.numpy_support import vtk_to_numpy  # noqa: E402

from meshskeleton import vtkMeshFileReader, vtkMeshSkeleton  # noqa: E402

RANKS = 2
# Without global ids a point of the distributed skeleton is this close to the serial one
# (a fraction of the mesh's bounding-box diagonal): the same axes, sampled from reordered points.
NEAR_FRACTION = 0.02


def global_ids(name, count):
    ids = vtkIdTypeArray()
    ids.SetName(name)
    ids.SetNumberOfValues(count)
    for i in range(count):
        ids.SetValue(i, i)
    return ids


def piece_of(mesh, rank):
    """This rank's contiguous half of the triangles, with the points they use."""
    cells = mesh.GetNumberOfCells()
    extract = vtkExtractCells()
    extract.SetInputData(mesh)
    extract.AddCellRange(rank * cells // RANKS, (rank + 1) * cells // RANKS - 1)
    surface = vtkGeometryFilter()
    surface.SetInputConnection(extract.GetOutputPort())
    surface.Update()
    piece = vtkPolyData()
    piece.ShallowCopy(surface.GetOutput())
    # The extraction's bookkeeping, which the serial mesh does not have.
    piece.GetPointData().RemoveArray("vtkOriginalPointIds")
    piece.GetCellData().RemoveArray("vtkOriginalCellIds")
    return piece


def skeleton_of(data, rank=None):
    skeleton = vtkMeshSkeleton()
    skeleton.SetInputData(data)
    if rank is None:
        skeleton.Update()
    else:
        skeleton.UpdatePiece(rank, RANKS, 0)
    return skeleton


def arrays(data, attributes):
    return {attributes.GetArrayName(i): vtk_to_numpy(attributes.GetArray(i)).tolist()
            for i in range(attributes.GetNumberOfArrays())}


def content(data):
    """Points, lines, polygons and the point and cell arrays of an output."""
    return {"points": vtk_to_numpy(data.GetPoints().GetData()).tolist() if data.GetPoints()
            else [],
            "lines": vtk_to_numpy(data.GetLines().GetConnectivityArray()).tolist(),
            "polys": vtk_to_numpy(data.GetPolys().GetConnectivityArray()).tolist(),
            "point arrays": arrays(data, data.GetPointData()),
            "cell arrays": arrays(data, data.GetCellData())}


def main():
    controller = vtkMultiProcessController.GetGlobalController()
    checks = Checks("DistributedSkeleton")
    if controller is None or controller.GetNumberOfProcesses() != RANKS:
        print("DistributedSkeleton: FAILED: run it on 2 ranks (mpirun -np 2 pvbatch --symmetric)")
        sys.exit(1)
    rank = controller.GetLocalProcessId()
    reader = vtkMeshFileReader()
    reader.SetFileName(sys.argv[1])
    reader.Update()
    mesh = vtkPolyData()
    mesh.ShallowCopy(reader.GetOutput())
    mesh.GetPointData().SetGlobalIds(global_ids("GlobalPointIds", mesh.GetNumberOfPoints()))
    mesh.GetCellData().SetGlobalIds(global_ids("GlobalCellIds", mesh.GetNumberOfCells()))
    serial = skeleton_of(mesh)
    piece = piece_of(mesh, rank)
    checks.check(f"rank {rank}: the piece is half of the mesh and keeps its global ids",
                 piece.GetNumberOfCells() in (mesh.GetNumberOfCells() // RANKS,
                                              (mesh.GetNumberOfCells() + 1) // RANKS) and
                 piece.GetPointData().GetGlobalIds() is not None and
                 piece.GetCellData().GetGlobalIds() is not None,
                 f"{piece.GetNumberOfCells()} of {mesh.GetNumberOfCells()} cells")

    distributed = skeleton_of(piece, rank)
    if rank == 0:
        for port, what in ((0, "skeleton"), (1, "segmentation")):
            checks.check(f"with global ids: the {what} is the serial one",
                         content(distributed.GetOutput(port)) == content(serial.GetOutput(port)))
    else:
        checks.check("rank 1: its outputs are empty", all(
            distributed.GetOutput(port).GetNumberOfPoints() == 0 for port in range(3)))

    piece.GetPointData().RemoveArray("GlobalPointIds")
    piece.GetCellData().RemoveArray("GlobalCellIds")
    appended = skeleton_of(piece, rank)
    if rank == 0:
        checks.check("without global ids: the same ends and branches",
                     (appended.GetNumberOfFeaturePoints(), appended.GetNumberOfBranches()) ==
                     (serial.GetNumberOfFeaturePoints(), serial.GetNumberOfBranches()),
                     f"{appended.GetNumberOfBranches()} vs {serial.GetNumberOfBranches()}")
        bounds = mesh.GetBounds()
        diagonal = math.dist(bounds[0::2], bounds[1::2])
        reference = vtk_to_numpy(serial.GetOutput(0).GetPoints().GetData())
        points = vtk_to_numpy(appended.GetOutput(0).GetPoints().GetData())
        farthest = max(min(math.dist(p, q) for q in reference) for p in points) / diagonal
        checks.check(f"without global ids: every skeleton point within {NEAR_FRACTION} of the "
                     "diagonal of the serial skeleton", farthest <= NEAR_FRACTION,
                     f"farthest {farthest:.4f}")

    # Every rank leaves with the total: MPI reports a job whose ranks' statuses differ as failed.
    mine, total = vtkIntArray(), vtkIntArray()
    mine.InsertNextValue(len(checks.failures))
    controller.AllReduce(mine, total, vtkCommunicator.SUM_OP)
    print(f"DistributedSkeleton: rank {rank}: {total.GetValue(0)} check(s) failed on all ranks")
    if total.GetValue(0):
        sys.exit(1)  # success ends normally: pvbatch finalizes MPI, which sys.exit(0) would skip


if __name__ == "__main__":
    main()
