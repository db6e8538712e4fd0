"""The Python package: `import meshskeleton` beside ParaView's vtkmodules, and a small pipeline.

usage: /usr/bin/python3 TestPythonImport.py DATA_DIR   (with PYTHONPATH holding the package)
"""
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks  # noqa: E402

from vtkmodules.vtkFiltersCore import vtkTriangleFilter

import meshskeleton
from meshskeleton import vtkMeshPreparation, vtkOFFReader

data_dir = sys.argv[1]
checks = Checks("TestPythonImport")
check = checks.check


reader = vtkOFFReader()
reader.SetFileName(data_dir + "/cube-awkward.off")
# A VTK filter from vtkmodules between two of ours: the types are shared.
triangles = vtkTriangleFilter()
triangles.SetInputConnection(reader.GetOutputPort())
preparation = vtkMeshPreparation()
preparation.SetInputConnection(triangles.GetOutputPort())
preparation.Update()
mesh = preparation.GetOutput()
check("meshskeleton is a package", hasattr(meshskeleton, "__path__"), meshskeleton.__file__)
check("cube: 8 points", mesh.GetNumberOfPoints() == 8, str(mesh.GetNumberOfPoints()))
check("cube: 12 triangles", mesh.GetNumberOfPolys() == 12, str(mesh.GetNumberOfPolys()))
check("cube: genus 0", preparation.GetGenus() == 0, str(preparation.GetGenus()))
check("cube: one component", preparation.GetNumberOfComponents() == 1)
check("field data reaches Python", mesh.GetFieldData().GetArray("Genus").GetValue(0) == 0)

broken = vtkOFFReader()
broken.SetFileName(data_dir + "/bad-index.off")
broken.AddObserver("ErrorEvent", lambda *args: None)  # keep the expected error off stderr
broken.Update()
check("broken file: error message", "line 9" in broken.GetErrorMessage(), broken.GetErrorMessage())

checks.finish()
