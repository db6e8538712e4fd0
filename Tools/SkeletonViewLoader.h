// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SkeletonViewLoader.h
 * @brief Loads the picture library (SkeletonView.h) at run time, for mesh-skeleton's --png: a run
 *        without a picture then loads none of VTK's rendering and OpenGL libraries.
 */
#ifndef MeshSkeletonSkeletonViewLoader_h
#define MeshSkeletonSkeletonViewLoader_h

#include "SkeletonView.h"

#include <string>

namespace meshskeleton
{

/// SkeletonView's functions from libMeshSkeletonView, loaded on the first call (found like the
/// program's own libraries, through its run path). Null with `error` set when the library or its
/// entry point cannot be loaded.
const SkeletonViewFunctions* LoadSkeletonView(std::string& error);

} // namespace meshskeleton

#endif
