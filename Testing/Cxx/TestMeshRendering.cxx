// SPDX-License-Identifier: BSD-3-Clause
// Renders a prepared mesh read from an OFF file and compares it with the baseline image
// (vtkRegressionTestImage): the image-test path that the skeleton tests build on.
// usage: TestMeshRendering DATA_DIR -V BASELINE.png -T TEMP_DIR
#include "MeshSkeletonTestUtilities.h"
#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkMeshPreparation.h"
#include "vtkNew.h"
#include "vtkOFFReader.h"
#include "vtkParametricFunctionSource.h"
#include "vtkParametricTorus.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRegressionTestImage.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkRenderingOpenGLConfigure.h"

#include <cstdlib>
#include <iostream>
#include <string>

int TestMeshRendering(int argc, char* argv[])
{
#if defined(VTK_USE_X) && !defined(VTK_OPENGL_HAS_OSMESA) && !defined(VTK_OPENGL_HAS_EGL)
  // This VTK renders through GLX only: without an X display (Xvfb) the test cannot run.
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    std::cerr << "SKIPPED: no X display, and this VTK has neither OSMesa nor EGL; run under "
                 "xvfb-run\n";
    return meshskeleton::testing::SkipReturnCode;
  }
  const bool offScreen = false;
#else
  const bool offScreen = true;
#endif
  if (argc < 2)
  {
    std::cerr << "usage: TestMeshRendering DATA_DIR -V BASELINE -T TEMP_DIR\n";
    return EXIT_FAILURE;
  }

  vtkNew<vtkOFFReader> reader;
  reader->SetFileName((std::string(argv[1]) + "/cube-awkward.off").c_str());
  vtkNew<vtkMeshPreparation> cube;
  cube->SetInputConnection(reader->GetOutputPort());

  vtkNew<vtkParametricTorus> torusFunction;
  torusFunction->SetRingRadius(1.2);
  torusFunction->SetCrossSectionRadius(0.35);
  vtkNew<vtkParametricFunctionSource> torusSource;
  torusSource->SetParametricFunction(torusFunction);
  torusSource->SetUResolution(48);
  torusSource->SetVResolution(24);
  vtkNew<vtkMeshPreparation> torus;
  torus->SetInputConnection(torusSource->GetOutputPort());
  torus->SetMergeTolerance(1e-6);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  const double colors[2][3] = { { 0.85, 0.45, 0.25 }, { 0.3, 0.5, 0.8 } };
  vtkAlgorithm* meshes[2] = { cube, torus };
  for (int i = 0; i < 2; ++i)
  {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(meshes[i]->GetOutputPort());
    mapper->ScalarVisibilityOff();
    vtkNew<vtkActor> actor;
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(colors[i][0], colors[i][1], colors[i][2]);
    actor->GetProperty()->EdgeVisibilityOn();
    actor->GetProperty()->SetEdgeColor(0.1, 0.1, 0.1);
    renderer->AddActor(actor);
  }
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetPosition(2.5, -4.0, 3.0);
  camera->SetFocalPoint(0, 0, 0);
  camera->SetViewUp(0, 0, 1);
  renderer->ResetCamera();

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(offScreen);
  window->SetMultiSamples(0); // Multisampling differs between drivers; baselines must not.
  window->SetSize(320, 320);
  window->AddRenderer(renderer);
  window->Render();

  const int result = vtkRegressionTestImage(window);
  // NOT_RUN (no -V baseline given) is a misconfigured test, not a pass.
  return result == vtkTesting::PASSED ? EXIT_SUCCESS : EXIT_FAILURE;
}
