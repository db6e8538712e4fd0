// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkSkeletonWriter
 * @brief   Abstract base of the writers of a skeleton in the formats other tools read: SWC, TGF,
 *          and a JSON or CSV node/edge list.
 *
 * The input is a skeleton as vtkMeshSkeleton and vtkNodeRingSkeleton write it: lines and
 * polylines over shared points, with the point arrays Radius, NodeType, SegmentId, ComponentId and
 * the cell array BranchId (a missing array is filled in: radius 0, the node type from the degree,
 * the rest 0). Each pair of consecutive points of a line is an edge. A skeleton without lines, a
 * mesh (polygons) or a non-finite value is refused with an error, and nothing is written.
 *
 * The files are written complete or not at all: each is written beside its target under a
 * temporary name and renamed when every file of the format is written (a program that writes
 * other outputs too commits them all together through WriteInto()). GetErrorCode() is
 * vtkErrorCode::NoError after a successful Write(), which returns 1.
 *
 * NewForFileName() picks the writer of a file name's extension (or of a named format), which the
 * command line tool and the Python package's `save` use.
 *
 * @sa vtkSkeletonSWCWriter vtkSkeletonTGFWriter vtkSkeletonGraphWriter vtkMeshSkeleton
 */
#ifndef vtkSkeletonWriter_h
#define vtkSkeletonWriter_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkWrappingHints.h"          // For VTK_NEWINSTANCE
#include "vtkWriter.h"

#include <string> // For the file names

class vtkPolyData;
namespace meshskeleton
{
class OutputFileSet;
}

class MESHSKELETONFILTERS_EXPORT vtkSkeletonWriter : public vtkWriter
{
public:
  vtkTypeMacro(vtkSkeletonWriter, vtkWriter);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /// The formats of the writers.
  enum FileFormats
  {
    SWC = 0,
    TGF = 1,
    JSON = 2,
    CSV = 3
  };

  ///@{
  /// The file to write.
  vtkSetFilePathMacro(FileName);
  vtkGetFilePathMacro(FileName);
  ///@}

  /// The input skeleton.
  vtkPolyData* GetInput();

  /// The format this writer writes to FileName.
  virtual int GetFileFormat() = 0;

  ///@{
  /// The files Write() writes: FileName, and for CSV the edges' file beside it (none without
  /// a FileName).
  int GetNumberOfOutputFiles();
  std::string GetOutputFileName(int index);
  ///@}

  /**
   * A new writer for `format` ("swc", "tgf", "json" or "csv", any case), or, when `format` is
   * null or empty, for the extension of `fileName`, with its FileName set; nullptr for any other
   * name (a .vtp skeleton is VTK's vtkXMLPolyDataWriter's).
   */
  VTK_NEWINSTANCE
  static vtkSkeletonWriter* NewForFileName(const char* fileName, const char* format = nullptr);

  /// The format named "swc", "tgf", "json" or "csv" (any case), or -1.
  static int FileFormatFromName(const char* name);

  /// The format of `fileName`'s extension (.swc, .tgf, .json, .csv, any case), or -1.
  static int FileFormatFromFileName(const char* fileName);

#ifndef __VTK_WRAP__
  /**
   * Writes the files of the input (updated first) into temporary files of `outputs`, which the
   * caller commits with its other outputs, so that those of one run are complete or absent
   * together (mesh-skeleton). False, with the error reported, when a file could not be written.
   */
  bool WriteInto(meshskeleton::OutputFileSet& outputs);
#endif

protected:
  vtkSkeletonWriter();
  ~vtkSkeletonWriter() override;

  void WriteData() override;
  int FillInputPortInformation(int port, vtkInformation* info) override;

  char* FileName = nullptr;

private:
  vtkSkeletonWriter(const vtkSkeletonWriter&) = delete;
  void operator=(const vtkSkeletonWriter&) = delete;
};

#endif
