// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkOFFReader
 * @brief   Reads Object File Format (OFF) meshes, as used by the Princeton Shape and
 *          Segmentation Benchmarks and TOSCA, into vtkPolyData.
 *
 * The parsing is the core's (OFFParser.h, which lists what is accepted): strict, with an error
 * naming the line for anything it does not read, and memory bounded by the file. The file must
 * be a regular file, read once.
 *
 * Output: points in double precision and polygons exactly as in the file (no triangulation; see
 * vtkMeshPreparation). After an update, GetErrorMessage() returns the last error, or an empty
 * string.
 */
#ifndef vtkOFFReader_h
#define vtkOFFReader_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For the error message

class MESHSKELETONFILTERS_EXPORT vtkOFFReader : public vtkPolyDataAlgorithm
{
public:
  static vtkOFFReader* New();
  vtkTypeMacro(vtkOFFReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  /// The message of the last error, or "" when the last read succeeded.
  const char* GetErrorMessage() const { return this->ErrorMessage.c_str(); }

  /// True when the first keyword of the file is one of the OFF variants this reader reads.
  static bool CanReadFile(const char* fileName);

protected:
  vtkOFFReader();
  ~vtkOFFReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  std::string ErrorMessage;

private:
  vtkOFFReader(const vtkOFFReader&) = delete;
  void operator=(const vtkOFFReader&) = delete;
};

#endif
