// SPDX-License-Identifier: BSD-3-Clause
// The curve skeleton of a closed mesh built stage by stage, each stage a filter whose output can
// be inspected: reader -> preparation -> MDS embedding -> prominent segmentation -> node-ring
// skeleton -> .vtp file. vtkMeshSkeleton does the same in one filter, sharing the work.
// usage: SkeletonByStages MESH_FILE SKELETON.vtp
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkMDSEmbedding.h"
#include "vtkMeshFileReader.h"
#include "vtkMeshPreparation.h"
#include "vtkNew.h"
#include "vtkNodeRingSkeleton.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProminentSegmentation.h"
#include "vtkXMLPolyDataWriter.h"

#include <iostream>

int main(int argc, char* argv[])
{
  if (argc != 3)
  {
    std::cerr << "usage: SkeletonByStages MESH_FILE SKELETON.vtp\n";
    return 2;
  }
  vtkNew<vtkMeshFileReader> reader;
  reader->SetFileName(argv[1]);

  // Triangles only, coincident points merged: what the later stages expect.
  vtkNew<vtkMeshPreparation> preparation;
  preparation->SetInputConnection(reader->GetOutputPort());

  // S_MDS: the points moved so that Euclidean distances follow the geodesic ones.
  vtkNew<vtkMDSEmbedding> embedding;
  embedding->SetInputConnection(preparation->GetOutputPort());
  embedding->SetNumberOfLandmarks(64);

  // Core and branches; the landmark rows of the geodesic sums are recomputed on the original
  // coordinates, which the output is in.
  vtkNew<vtkProminentSegmentation> segmentation;
  segmentation->SetInputConnection(embedding->GetOutputPort());

  vtkNew<vtkNodeRingSkeleton> skeleton;
  skeleton->SetInputConnection(segmentation->GetOutputPort(0));
  skeleton->SetNumberOfNodeRings(25);

  vtkNew<vtkXMLPolyDataWriter> writer;
  writer->SetInputConnection(skeleton->GetOutputPort());
  writer->SetFileName(argv[2]);
  if (!writer->Write())
  {
    return 1; // The failing stage has said why.
  }
  vtkPolyData* mesh = preparation->GetOutput();
  vtkPolyData* result = skeleton->GetOutput();
  std::cout << mesh->GetNumberOfPoints() << " vertices, " << preparation->GetNumberOfComponents()
            << " component(s); MDS stress " << embedding->GetNormalizedStressAfter() << "; "
            << segmentation->GetNumberOfFeaturePoints() << " feature points; skeleton of "
            << result->GetNumberOfPoints() << " points in " << result->GetNumberOfLines()
            << " polylines, " << 100.0 * skeleton->GetInsideFraction() << "% inside\n";
  return 0;
}
