// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshFileReader
 * @brief   Reads a surface mesh from any of the formats the tools accept, chosen by extension.
 *
 * `.off`, `.obj`, `.ply` and `.stl` by the cores' strict parsers (MeshFileParser.h), `.vtk` by
 * vtkPolyDataReader after the cores' check of its sizes, `.vtp` by vtkXMLPolyDataReader; the
 * extension is compared without regard to case. The file must be a regular file; it is read once,
 * into memory, and the readers read those bytes. After VTK's readers, every cell's point ids are
 * checked (PolyDataInputGate.h). The output is the polydata as in the file.
 *
 * A missing or unreadable file, an unsupported extension, a parse or reader error (with what VTK
 * printed folded in) or a file without points gives an error whose one-line text, naming the
 * file, GetErrorMessage() returns, and an empty output.
 *
 * @sa vtkOFFReader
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
