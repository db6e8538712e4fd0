// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file DistributedMesh.h
 * @brief The whole input mesh of a filter whose input is split across MPI ranks (a parallel
 *        pipeline in pvbatch or a ParaView server): every rank's piece gathered onto rank 0,
 *        which computes alone (internal to MeshSkeleton::Filters).
 */
#ifndef MeshSkeleton_DistributedMesh_h
#define MeshSkeleton_DistributedMesh_h

#include "vtkSmartPointer.h"

class vtkInformation;
class vtkPolyData;

namespace meshskeleton
{

/**
 * When the pipeline asks `outputInformation` for one of N > 1 pieces and VTK's global controller
 * has N processes, gathers every rank's piece of `input` onto rank 0 and sets `whole` to the
 * whole mesh there. It is collective: every rank's RequestData calls it. Returns false on the
 * other ranks (their outputs stay empty: each component, indeed the whole mesh, is computed on
 * rank 0). Otherwise (serial) sets `whole` to `input` and returns true.
 *
 * Pieces whose points and cells carry global ids (vtkDataSetAttributes::GetGlobalIds, as
 * vtkGenerateGlobalIds or a distributed reader gives them) are put back in global-id order, the
 * points and triangles two pieces share kept once: the whole mesh is then the serial one, and so
 * is the skeleton. Without global ids the pieces are appended and the preparation's point merging
 * joins them at their seams: the same surface, its points in another order.
 */
bool GatherDistributedMesh(
  vtkPolyData* input, vtkInformation* outputInformation, vtkSmartPointer<vtkPolyData>& whole);

} // namespace meshskeleton

#endif
