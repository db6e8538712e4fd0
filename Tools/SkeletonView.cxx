// SPDX-License-Identifier: BSD-3-Clause
#include "SkeletonView.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkGlyph3D.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRenderingOpenGLConfigure.h"
#include "vtkSphereSource.h"
#include "vtkTubeFilter.h"
#include "vtkWindowToImageFilter.h"

#include <cmath>
#include <cstdlib>

namespace meshskeleton
{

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
  meshMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> meshActor;
  meshActor->SetMapper(meshMapper);
  meshActor->GetProperty()->SetColor(0.75, 0.75, 0.78);
  meshActor->GetProperty()->SetOpacity(0.25);
  renderer->AddActor(meshActor);

  // Tubes of a fixed fraction of the size, so every mesh's skeleton reads the same.
  vtkNew<vtkTubeFilter> tubes;
  tubes->SetInputData(skeleton);
  tubes->SetRadius(0.005 * diagonal);
  tubes->SetNumberOfSides(12);
  tubes->CappingOn();
  vtkNew<vtkPolyDataMapper> skeletonMapper;
  skeletonMapper->SetInputConnection(tubes->GetOutputPort());
  skeletonMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> skeletonActor;
  skeletonActor->SetMapper(skeletonMapper);
  skeletonActor->GetProperty()->SetColor(0.85, 0.1, 0.1);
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
    ballActor->GetProperty()->SetColor(0.1, 0.65, 0.2);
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
