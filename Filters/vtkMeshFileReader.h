// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshFileReader
 * @brief   Reads a surface mesh from any of the formats the tools accept, chosen by extension.
 *
 * `.off` (vtkOFFReader), `.obj` (vtkOBJReader), `.ply` (vtkPLYReader), `.stl` (vtkSTLReader),
 * `.vtp` (vtkXMLPolyDataReader) and `.vtk` (legacy vtkPolyDataReader); the extension is compared
 * without regard to case. The output is the reader's polydata unchanged. A missing or unreadable
 * file, an unsupported extension, a reader error or a file without points gives an error whose
 * one-line text GetErrorMessage() returns, and an empty output.
 */
#ifndef vtkMeshFileReader_h
#define vtkMeshFileReader_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For the error message

class MESHSKELETONFILTERS_EXPORT vtkMeshFileReader : public vtkPolyDataAlgorithm
{
public:
  static vtkMeshFileReader* New();
  vtkTypeMacro(vtkMeshFileReader, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The file to read.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  /// The message of the last error, or "" when the last read succeeded.
  const char* GetErrorMessage() const { return this->ErrorMessage.c_str(); }

  /// The extensions read, as "off obj ply stl vtp vtk".
  static const char* GetSupportedExtensions();

  /// True when the extension of `fileName` is one of GetSupportedExtensions().
  static bool IsSupportedExtension(const char* fileName);

protected:
  vtkMeshFileReader();
  ~vtkMeshFileReader() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  char* FileName = nullptr;
  std::string ErrorMessage;

private:
  vtkMeshFileReader(const vtkMeshFileReader&) = delete;
  void operator=(const vtkMeshFileReader&) = delete;
};

#endif
