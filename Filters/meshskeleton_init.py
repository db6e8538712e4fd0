"""MeshSkeleton: curve skeletons of closed triangle meshes by prominent segmentation.

The classes are VTK algorithms (``vtkOFFReader``, ``vtkMeshPreparation``, ...) that connect to
the ones of ParaView's ``vtkmodules``.
"""

# The wrapped classes derive from VTK's; load those modules first so their types are known.
from vtkmodules import vtkCommonCore, vtkCommonDataModel, vtkCommonExecutionModel  # noqa: F401

from .MeshSkeletonFilters import *  # noqa: F401,F403

# The convenience layer: one call from a mesh to its skeleton as arrays, graphs and files.
from .convenience import MeshSkeletonError, Skeleton, parameter_names, skeletonize  # noqa: F401,E402
