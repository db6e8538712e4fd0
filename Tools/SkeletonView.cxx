// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonView.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkGlyph3D.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRenderingOpenGLConfigure.h"
#include "vtkSkeletonTubes.h"
#include "vtkSmartPointer.h"
#include "vtkSphereSource.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace meshskeleton
{

namespace
{

/// A lookup table mapping each id 0..maximum of `array` (SegmentId, BranchId) to its color.
vtkSmartPointer<vtkLookupTable> SegmentLookupTable(vtkDataArray* array)
{
  const int maximum = array ? std::max(0, static_cast<int>(array->GetRange()[1])) : 0;
  auto table = vtkSmartPointer<vtkLookupTable>::New();
  table->SetNumberOfTableValues(maximum + 1);
  table->SetTableRange(0, maximum);
  for (int id = 0; id <= maximum; ++id)
  {
    double rgb[3];
    vtkSkeletonTubes::GetSegmentColor(id, rgb);
    table->SetTableValue(id, rgb[0], rgb[1], rgb[2], 1.0);
  }
  table->Build();
  return table;
}

/// Colors `mapper` by the named point or cell array with SegmentLookupTable, or not at all
/// when `data` has no such array.
void ColorBySegment(vtkPolyDataMapper* mapper, vtkDataArray* array, bool cells)
{
  if (!array)
  {
    mapper->ScalarVisibilityOff();
    return;
  }
  mapper->ScalarVisibilityOn();
  if (cells)
  {
    mapper->SetScalarModeToUseCellFieldData();
  }
  else
  {
    mapper->SetScalarModeToUsePointFieldData();
  }
  mapper->SelectColorArray(array->GetName());
  mapper->SetLookupTable(SegmentLookupTable(array));
  mapper->SetScalarRange(0, std::max(0.0, array->GetRange()[1]));
  mapper->SetColorModeToMapScalars();
}

} // namespace

bool CanRender(std::string& why)
{
#if defined(VTK_USE_X) && !defined(VTK_OPENGL_HAS_OSMESA) && !defined(VTK_OPENGL_HAS_EGL)
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    why = "rendering needs an X display with this VTK (GLX only): run under xvfb-run";
    return false;
  }
#endif
  why.clear();
  return true;
}

bool WriteSkeletonView(vtkPolyData* mesh, vtkPolyData* skeleton, vtkPolyData* featurePoints,
  const std::string& pngFile, int width, int height, std::string& error)
{
  if (!CanRender(error))
  {
    return false;
  }
  double bounds[6];
  mesh->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) +
    (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);

  vtkNew<vtkPolyDataMapper> meshMapper;
  meshMapper->SetInputData(mesh);
  ColorBySegment(meshMapper, mesh->GetPointData()->GetArray("SegmentId"), false);
  vtkNew<vtkActor> meshActor;
  meshActor->SetMapper(meshMapper);
  meshActor->GetProperty()->SetColor(0.75, 0.75, 0.78);
  meshActor->GetProperty()->SetOpacity(0.22);
  renderer->AddActor(meshActor);

  vtkNew<vtkSkeletonTubes> tubes;
  tubes->SetInputData(skeleton);
  tubes->Update();
  vtkNew<vtkPolyDataMapper> skeletonMapper;
  skeletonMapper->SetInputConnection(tubes->GetOutputPort());
  ColorBySegment(skeletonMapper, tubes->GetOutput()->GetCellData()->GetArray("BranchId"), true);
  vtkNew<vtkActor> skeletonActor;
  skeletonActor->SetMapper(skeletonMapper);
  skeletonActor->GetProperty()->SetColor(0.85, 0.1, 0.1);
  skeletonActor->GetProperty()->SetSpecular(0.3);
  renderer->AddActor(skeletonActor);

  if (featurePoints && featurePoints->GetNumberOfPoints() > 0)
  {
    vtkNew<vtkSphereSource> ball;
    ball->SetRadius(0.012 * diagonal);
    ball->SetThetaResolution(16);
    ball->SetPhiResolution(12);
    vtkNew<vtkGlyph3D> balls;
    balls->SetInputData(featurePoints);
    balls->SetSourceConnection(ball->GetOutputPort());
    balls->ScalingOff();
    vtkNew<vtkPolyDataMapper> ballMapper;
    ballMapper->SetInputConnection(balls->GetOutputPort());
    ballMapper->ScalarVisibilityOff();
    vtkNew<vtkActor> ballActor;
    ballActor->SetMapper(ballMapper);
    ballActor->GetProperty()->SetColor(0.12, 0.12, 0.12);
    renderer->AddActor(ballActor);
  }

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(0.3, -1.0, 0.35);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera(bounds);
  camera->Zoom(1.4); // ResetCamera leaves room for a sphere around the box; the mesh can fill more.
  // Depth peeling sorts the translucent mesh's triangles, which plain blending gets wrong.
  renderer->SetUseDepthPeeling(1);
  renderer->SetMaximumNumberOfPeels(8);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0); // Multisampling differs between drivers; baselines must not.
  window->SetAlphaBitPlanes(1);
  window->SetSize(width, height);
  window->AddRenderer(renderer);
  window->Render();

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  vtkNew<vtkPNGWriter> writer;
  writer->SetFileName(pngFile.c_str());
  writer->SetInputConnection(grab->GetOutputPort());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    error = "cannot write '" + pngFile + "'";
    return false;
  }
  return true;
}

} // namespace meshskeleton

const meshskeleton::SkeletonViewFunctions* MeshSkeletonViewFunctions()
{
  static const meshskeleton::SkeletonViewFunctions functions = { &meshskeleton::CanRender,
    &meshskeleton::WriteSkeletonView };
  return &functions;
}
