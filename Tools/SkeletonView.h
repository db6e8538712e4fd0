// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SkeletonView.h
 * @brief A picture of a skeleton over its translucent mesh, written as PNG: what
 *        `mesh-skeleton --png` shows and what the skeleton's baseline-image tests compare.
 *
 * The shared library libMeshSkeletonView holds it with VTK's rendering. The tests link it;
 * mesh-skeleton loads it with dlopen only for --png (SkeletonViewLoader.h), so that a run without
 * a picture loads no rendering or OpenGL library, and finds the functions through
 * MeshSkeletonViewFunctions.
 */
#ifndef MeshSkeletonSkeletonView_h
#define MeshSkeletonSkeletonView_h

#include <string>

class vtkPolyData;

namespace meshskeleton
{

/// True when this VTK can render here: it renders offscreen (OSMesa, EGL), or an X display is set.
bool CanRender(std::string& why);

/**
 * Renders `skeleton` as tubes (vtkSkeletonTubes: thickness from Radius, colored by BranchId) and
 * `featurePoints` (dark balls, may be null) over `mesh` (translucent, colored by its point array
 * SegmentId when it has one, else gray; vtkSkeletonTubes::GetSegmentColor) into a `width` x
 * `height` image with a camera that frames the mesh, seen from the front (-y) and slightly above,
 * and writes it to `pngFile`. Returns false with `error` set when rendering or writing fails.
 */
bool WriteSkeletonView(vtkPolyData* mesh, vtkPolyData* skeleton, vtkPolyData* featurePoints,
  const std::string& pngFile, int width, int height, std::string& error);

/// The functions above, as MeshSkeletonViewFunctions hands them to a program that loaded this
/// library at run time.
struct SkeletonViewFunctions
{
  bool (*CanRender)(std::string& why);
  bool (*WriteSkeletonView)(vtkPolyData* mesh, vtkPolyData* skeleton, vtkPolyData* featurePoints,
    const std::string& pngFile, int width, int height, std::string& error);
};

} // namespace meshskeleton

/// The one unmangled name of the library, for dlsym.
extern "C" const meshskeleton::SkeletonViewFunctions* MeshSkeletonViewFunctions();

#endif
