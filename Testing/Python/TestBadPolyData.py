"""A broken vtkPolyData handed to the filters from Python (issue 17): a point id past the points,
a negative one, offsets that do not fit the connectivity, a NaN coordinate. Each filter must
report a VTK error and leave empty outputs; the interpreter must live on (this script reaching
its end is the check that it did).

usage: /usr/bin/python3 TestBadPolyData.py   (with PYTHONPATH holding the package)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402

from vtkmodules.util.misc import calldata_type
from vtkmodules.vtkCommonCore import VTK_STRING, vtkCommand, vtkIdTypeArray, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData

from meshskeleton import (vtkMDSEmbedding, vtkMeshGeodesicDistance, vtkMeshPreparation,
                          vtkMeshSkeleton, vtkNodeRingSkeleton, vtkProminentSegmentation)

checks = Checks("TestBadPolyData")
check = checks.check

TETRAHEDRON = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def mesh(triangles, coordinates=None, offsets=None):
    points = vtkPoints()
    for point in coordinates or [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]:
        points.InsertNextPoint(point)
    offset_array, connectivity = vtkIdTypeArray(), vtkIdTypeArray()
    for value in offsets or range(0, 3 * len(triangles) + 1, 3):
        offset_array.InsertNextValue(value)
    for triangle in triangles:
        for index in triangle:
            connectivity.InsertNextValue(index)
    cells = vtkCellArray()
    cells.SetData(offset_array, connectivity)
    polydata = vtkPolyData()
    polydata.SetPoints(points)
    polydata.SetPolys(cells)
    return polydata


def error_catcher(messages):
    """An ErrorEvent observer that appends the text of each error to `messages`."""
    @calldata_type(VTK_STRING)
    def catch(caller, event, data=None):
        messages.append(str(data))
    return catch


broken = {
    "point id past the points": mesh(TETRAHEDRON[:3] + [(1, 2, 1000000)]),
    "negative point id": mesh(TETRAHEDRON[:3] + [(1, 2, -7)]),
    "offsets past the connectivity": mesh(TETRAHEDRON, offsets=[0, 3, 6, 9, 40]),
    "NaN coordinate": mesh(TETRAHEDRON, [(0, 0, 0), (float("nan"), 0, 0), (0, 1, 0), (0, 0, 1)]),
}
filters = [vtkMeshPreparation, vtkMeshSkeleton, vtkMeshGeodesicDistance, vtkMDSEmbedding,
           vtkProminentSegmentation, vtkNodeRingSkeleton]
for name, polydata in broken.items():
    for filter_class in filters:
        algorithm = filter_class()
        messages = []
        algorithm.AddObserver(vtkCommand.ErrorEvent, error_catcher(messages))
        algorithm.GetExecutive().AddObserver(vtkCommand.ErrorEvent, error_catcher([]))
        algorithm.SetInputData(polydata)
        algorithm.Update()
        what = f"{filter_class.__name__}, {name}"
        message = messages[0].strip().split("\n")[-1] if messages else ""
        check(what + ": an error naming the fault",
              "not a valid mesh" in message or "NaN" in message, message[:140])
        empty = all(algorithm.GetOutputDataObject(port).GetNumberOfPoints() == 0
                    for port in range(algorithm.GetNumberOfOutputPorts()))
        check(what + ": empty outputs", empty)
checks.finish()
