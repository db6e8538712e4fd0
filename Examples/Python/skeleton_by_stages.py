"""The curve skeleton of a closed mesh built stage by stage, each stage a filter whose output can
be inspected: reader -> preparation -> MDS embedding -> prominent segmentation -> node-ring
skeleton -> .vtp files. vtkMeshSkeleton does the same in one filter, sharing the work.

usage: PYTHONPATH=build/lib/python3.11/dist-packages /usr/bin/python3 skeleton_by_stages.py \
           MESH_FILE SKELETON.vtp [SEGMENTED.vtp]
"""
import sys

from meshskeleton import (vtkMDSEmbedding, vtkMeshFileReader, vtkMeshPreparation,
                          vtkNodeRingSkeleton, vtkProminentSegmentation)
from vtkmodules.vtkIOXML import vtkXMLPolyDataWriter

if len(sys.argv) not in (3, 4):
    sys.exit(__doc__)

reader = vtkMeshFileReader()
reader.SetFileName(sys.argv[1])

# Triangles only, coincident points merged: what the later stages expect.
preparation = vtkMeshPreparation()
preparation.SetInputConnection(reader.GetOutputPort())

# S_MDS: the points moved so that Euclidean distances follow the geodesic ones.
embedding = vtkMDSEmbedding()
embedding.SetInputConnection(preparation.GetOutputPort())
embedding.SetNumberOfLandmarks(64)

# Core and branches; the landmark rows of the geodesic sums are recomputed on the original
# coordinates, which the output is in. Port 1 holds the feature points.
segmentation = vtkProminentSegmentation()
segmentation.SetInputConnection(embedding.GetOutputPort())

skeleton = vtkNodeRingSkeleton()
skeleton.SetInputConnection(segmentation.GetOutputPort(0))
skeleton.SetNumberOfNodeRings(25)


def write(port, file_name):
    writer = vtkXMLPolyDataWriter()
    writer.SetInputConnection(port)
    writer.SetFileName(file_name)
    return writer.Write() == 1


if not write(skeleton.GetOutputPort(), sys.argv[2]):
    sys.exit(1)  # The failing stage has said why.
if len(sys.argv) == 4 and not write(segmentation.GetOutputPort(0), sys.argv[3]):
    sys.exit(1)

mesh = preparation.GetOutput()
result = skeleton.GetOutput()
print(f"{mesh.GetNumberOfPoints()} vertices, {preparation.GetNumberOfComponents()} component(s); "
      f"MDS stress {embedding.GetNormalizedStressAfter():.4f}; "
      f"{segmentation.GetNumberOfFeaturePoints()} feature points; skeleton of "
      f"{result.GetNumberOfPoints()} points in {result.GetNumberOfLines()} polylines, "
      f"{100 * skeleton.GetInsideFraction():.1f}% inside")
