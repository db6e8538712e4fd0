// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkeletonSWCWriter
 * @brief   Writes a skeleton as SWC, the neuron morphology format of NEURON, navis and skeletor.
 *
 * One line per skeleton point, `id type x y z radius parent` (ids from 1, parents before their
 * children), after three `#` comment lines. Each connected piece of the skeleton is one tree,
 * rooted (parent -1, type 1 soma) at the point of its core (SegmentId 0) nearest the mean of the
 * core's points; every other point has type 3 (dendrite), and its radius is the point array
 * Radius. Numbers are written in the shortest form that reads back to the same double.
 *
 * @sa vtkSkeletonWriter vtkSkeletonTGFWriter vtkSkeletonGraphWriter
 */
#ifndef vtkSkeletonSWCWriter_h
#define vtkSkeletonSWCWriter_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkSkeletonWriter.h"

class MESHSKELETONFILTERS_EXPORT vtkSkeletonSWCWriter : public vtkSkeletonWriter
{
public:
  static vtkSkeletonSWCWriter* New();
  vtkTypeMacro(vtkSkeletonSWCWriter, vtkSkeletonWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int GetFileFormat() override { return SWC; }

protected:
  vtkSkeletonSWCWriter() = default;
  ~vtkSkeletonSWCWriter() override = default;

private:
  vtkSkeletonSWCWriter(const vtkSkeletonSWCWriter&) = delete;
  void operator=(const vtkSkeletonSWCWriter&) = delete;
};

#endif
