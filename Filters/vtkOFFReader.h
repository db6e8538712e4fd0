// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkOFFReader
 * @brief   Reads Object File Format (OFF) meshes, as used by the Princeton Shape and
 *          Segmentation Benchmarks and TOSCA, into vtkPolyData.
 *
 * Accepted: the `OFF` keyword followed by the counts `vertices faces edges` on the same line or on
 * a later one; `#` comments and blank lines anywhere; one vertex per line (`x y z`, any further
 * columns ignored); one face per line (`n i_1 ... i_n`, polygons of any size n >= 3, trailing
 * color columns ignored); Windows line ends. The variants `COFF`, `NOFF`, `CNOFF`, `STOFF` and
 * their combinations are read with their per-vertex colors, normals and texture coordinates
 * ignored. `4OFF`, `nOFF` and `OFF BINARY` are refused by name.
 *
 * The reader is strict: a short file, a token that is not a number, a vertex index out of range,
 * a negative or absurd count, or a NaN/Inf coordinate produce an error naming the line, and the
 * output is left empty. The counts of the header are checked against the size of the file before
 * any memory is allocated, so a corrupt header cannot exhaust memory.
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
