// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SMPParallelFor.h
 * @brief The one ParallelFor (Parallel.h) the filters hand to the cores: vtkSMPTools underneath,
 *        so that the cores run on VTK's threads and follow its backend and thread settings
 *        (internal to MeshSkeleton::Filters).
 */
#ifndef MeshSkeleton_SMPParallelFor_h
#define MeshSkeleton_SMPParallelFor_h

#include "Parallel.h"

namespace meshskeleton
{

/// VTK's default SMP backend is Sequential; when it is, and VTK_SMP_BACKEND_IN_USE does not ask
/// for it, selects STDThread, for the cores and for the VTK filters run after.
void SelectThreadedSMPBackend();

/// A ParallelFor running on vtkSMPTools, with the backend SelectThreadedSMPBackend selects.
ParallelFor MakeSMPParallelFor();

} // namespace meshskeleton

#endif
