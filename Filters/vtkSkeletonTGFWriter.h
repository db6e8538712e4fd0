// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkeletonTGFWriter
 * @brief   Writes a skeleton as TGF, the joints-and-bones graph of libigl (readTGF) and animation
 *          rigs.
 *
 * One line per skeleton point, `index x y z` (indices from 1 in point order), a line `#`, then
 * one line per edge, `parent child 1 0 0` (a bone), pointing away from the root of its piece (the
 * center of its core, as in vtkSkeletonSWCWriter). TGF holds no radii and no comments.
 *
 * @sa vtkSkeletonWriter vtkSkeletonSWCWriter vtkSkeletonGraphWriter
 */
#ifndef vtkSkeletonTGFWriter_h
#define vtkSkeletonTGFWriter_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkSkeletonWriter.h"

class MESHSKELETONFILTERS_EXPORT vtkSkeletonTGFWriter : public vtkSkeletonWriter
{
public:
  static vtkSkeletonTGFWriter* New();
  vtkTypeMacro(vtkSkeletonTGFWriter, vtkSkeletonWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  int GetFileFormat() override { return TGF; }

protected:
  vtkSkeletonTGFWriter() = default;
  ~vtkSkeletonTGFWriter() override = default;

private:
  vtkSkeletonTGFWriter(const vtkSkeletonTGFWriter&) = delete;
  void operator=(const vtkSkeletonTGFWriter&) = delete;
};

#endif
