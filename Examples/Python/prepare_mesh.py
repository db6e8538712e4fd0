"""Reads a mesh, prepares it and prints its topology: the first stage of the skeleton pipeline
used from VTK Python.

usage: PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 prepare_mesh.py MESH_FILE
"""
import sys

from meshskeleton import vtkMeshFileReader, vtkMeshPreparation

reader = vtkMeshFileReader()
reader.SetFileName(sys.argv[1])
preparation = vtkMeshPreparation()
preparation.SetInputConnection(reader.GetOutputPort())
preparation.Update()
if reader.GetErrorMessage():
    sys.exit(1)
mesh = preparation.GetOutput()
print(f"{mesh.GetNumberOfPoints()} vertices, {mesh.GetNumberOfPolys()} triangles, "
      f"{preparation.GetNumberOfComponents()} component(s), genus {preparation.GetGenus()}")
