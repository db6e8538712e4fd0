"""vtkMDSEmbedding on a real pair: TOSCA's wolf in two poses (same connectivity), embedded,
aligned by Procrustes (rotation, reflection and translation), compared against the diagonal.

usage: /usr/bin/python3 TestMDSEmbedding.py SHARED_DATA_DIR   (with PYTHONPATH holding the package)

SHARED_DATA_DIR is ../shared/data; when the meshes are missing the test is skipped (exit 125),
or fails under CI=true.
"""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

from meshskeleton import vtkMDSEmbedding, vtkMeshPreparation, vtkOFFReader

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from checks import Checks, require_files  # noqa: E402

# Measured (4,344 vertices, heat, default parameters): the poses differ by 2.29% of the diagonal
# after alignment, the embeddings by 1.71%. The wolves differ in head and tail more than in their
# legs, so the gain is modest; the bound is the task's 4%.
TOLERANCE = 0.04

default_shared = os.path.join(os.path.dirname(__file__), "..", "..", "..", "shared", "data")
shared = sys.argv[1] if len(sys.argv) > 1 else default_shared
paths = [os.path.join(shared, "tosca", f"wolf{pose}.off") for pose in (0, 1)]
require_files("TestMDSEmbedding", paths)
checks = Checks("TestMDSEmbedding")
check = checks.check

def points_of(mesh):
    return vtk_to_numpy(mesh.GetPoints().GetData()).astype(np.float64)


def procrustes_rms(moving, fixed):
    """Root mean square distance after the best rotation (or reflection) and translation."""
    moving = moving - moving.mean(axis=0)
    fixed = fixed - fixed.mean(axis=0)
    u, _, vt = np.linalg.svd(fixed.T @ moving)
    rotation = u @ vt  # orthogonal; a reflection when det < 0, which MDS cannot tell apart
    return float(np.sqrt(((moving @ rotation.T - fixed) ** 2).sum(axis=1).mean()))


meshes, embeddings = [], []
for path in paths:
    reader = vtkOFFReader()
    reader.SetFileName(path)
    preparation = vtkMeshPreparation()
    preparation.SetInputConnection(reader.GetOutputPort())
    embedding = vtkMDSEmbedding()
    embedding.SetInputConnection(preparation.GetOutputPort())
    embedding.Update()
    output = embedding.GetOutput()
    meshes.append(points_of(preparation.GetOutput()))
    embeddings.append(points_of(output))
    field = output.GetFieldData()
    stress = field.GetArray("NormalizedStress")
    print(
        f"{os.path.basename(path)}: {output.GetNumberOfPoints()} vertices, "
        f"{field.GetArray('MDSSeconds').GetValue(0):.2f} s, normalized stress "
        f"{stress.GetValue(0):.5f} -> {stress.GetValue(1):.5f}"
    )
    name = os.path.basename(path)
    check(f"{name}: one component", embedding.GetNumberOfEmbeddedComponents() == 1)
    check(f"{name}: stress after <= before", stress.GetValue(1) <= stress.GetValue(0))
    original = vtk_to_numpy(output.GetPointData().GetArray("OriginalCoordinates"))
    check(f"{name}: OriginalCoordinates = input points", np.array_equal(original, meshes[-1]))

check("same vertex count", meshes[0].shape == meshes[1].shape,
      f"{meshes[0].shape} {meshes[1].shape}")
diagonal = float(np.linalg.norm(meshes[0].max(axis=0) - meshes[0].min(axis=0)))
poses = procrustes_rms(meshes[1], meshes[0]) / diagonal
embedded = procrustes_rms(embeddings[1], embeddings[0]) / diagonal
print(f"RMS / diagonal after Procrustes: poses {poses:.4f}, embeddings {embedded:.4f}")
check(f"embeddings agree within {TOLERANCE:.0%} of the diagonal", embedded <= TOLERANCE,
      f"{embedded:.4f}")
check("embeddings closer than the poses", embedded < poses, f"{embedded:.4f} < {poses:.4f}")

checks.finish()
