"""MeshSkeleton: curve skeletons of closed triangle meshes by prominent segmentation.

The classes are VTK algorithms (``vtkOFFReader``, ``vtkMeshPreparation``, ...) that connect to
the ones of ParaView's ``vtkmodules``.
"""

# The wrapped classes derive from VTK's; load those modules first so their types are known.
from vtkmodules import vtkCommonCore, vtkCommonDataModel, vtkCommonExecutionModel  # noqa: F401

from .MeshSkeletonFilters import *  # noqa: F401,F403
