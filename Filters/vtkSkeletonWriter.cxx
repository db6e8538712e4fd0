// SPDX-License-Identifier: BSD-3-Clause
#include "vtkSkeletonWriter.h"

#include "GraphCSVFormat.h"
#include "GraphJSONFormat.h"
#include "OutputFile.h"
#include "SWCFormat.h"
#include "SkeletonGraphConversion.h"
#include "TGFFormat.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkPolyData.h"
#include "vtkSkeletonGraphWriter.h"
#include "vtkSkeletonSWCWriter.h"
#include "vtkSkeletonTGFWriter.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <utility>
#include <vector>

namespace
{

/// The formats by name, which is also their file extension.
const char* const FormatNames[] = { "swc", "tgf", "json", "csv" };

std::string Lowercase(std::string text)
{
  std::transform(text.begin(), text.end(), text.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

} // namespace

vtkSkeletonWriter::vtkSkeletonWriter() = default;

vtkSkeletonWriter::~vtkSkeletonWriter()
{
  this->SetFileName(nullptr);
}

vtkPolyData* vtkSkeletonWriter::GetInput()
{
  return vtkPolyData::SafeDownCast(this->Superclass::GetInput());
}

int vtkSkeletonWriter::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int vtkSkeletonWriter::FileFormatFromName(const char* name)
{
  const std::string lower = Lowercase(name ? name : "");
  for (int format = SWC; format <= CSV; ++format)
  {
    if (lower == FormatNames[format])
    {
      return format;
    }
  }
  return -1;
}

int vtkSkeletonWriter::FileFormatFromFileName(const char* fileName)
{
  const std::string name = fileName ? fileName : "";
  const std::size_t dot = name.find_last_of('.');
  const std::size_t slash = name.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return -1;
  }
  return FileFormatFromName(name.c_str() + dot + 1);
}

vtkSkeletonWriter* vtkSkeletonWriter::NewForFileName(const char* fileName, const char* format)
{
  const int chosen =
    format && *format ? FileFormatFromName(format) : FileFormatFromFileName(fileName);
  vtkSkeletonWriter* writer = nullptr;
  switch (chosen)
  {
    case SWC:
      writer = vtkSkeletonSWCWriter::New();
      break;
    case TGF:
      writer = vtkSkeletonTGFWriter::New();
      break;
    case JSON:
    case CSV:
    {
      vtkSkeletonGraphWriter* graphWriter = vtkSkeletonGraphWriter::New();
      graphWriter->SetFormat(chosen == CSV ? vtkSkeletonGraphWriter::CSV_TABLES
                                           : vtkSkeletonGraphWriter::JSON_NODE_LINK);
      writer = graphWriter;
      break;
    }
    default:
      return nullptr;
  }
  writer->SetFileName(fileName);
  return writer;
}

int vtkSkeletonWriter::GetNumberOfOutputFiles()
{
  if (!this->FileName || !*this->FileName)
  {
    return 0;
  }
  return this->GetFileFormat() == CSV ? 2 : 1;
}

std::string vtkSkeletonWriter::GetOutputFileName(int index)
{
  const std::string fileName = this->FileName ? this->FileName : "";
  return index == 1 && this->GetFileFormat() == CSV ? meshskeleton::GraphCSVEdgesFileName(fileName)
                                                    : fileName;
}

void vtkSkeletonWriter::WriteData()
{
  meshskeleton::OutputFileSet outputs;
  if (this->WriteInto(outputs) && !outputs.Commit())
  {
    vtkErrorMacro(<< outputs.GetError());
    this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
  }
}

bool vtkSkeletonWriter::WriteInto(meshskeleton::OutputFileSet& outputs)
{
  this->SetErrorCode(vtkErrorCode::NoError);
  if (!this->FileName || !*this->FileName)
  {
    vtkErrorMacro("no FileName given");
    this->SetErrorCode(vtkErrorCode::NoFileNameError);
    return false;
  }
  if (this->GetNumberOfInputConnections(0) == 0)
  {
    vtkErrorMacro("no input skeleton");
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return false;
  }
  // Write() updates the input itself; WriteInto() is called without it.
  this->GetInputAlgorithm()->Update();
  meshskeleton::SkeletonGraph graph;
  std::string error;
  if (!meshskeleton::ConvertToSkeletonGraph(this->GetInput(), graph, error))
  {
    vtkErrorMacro("cannot write '" << this->FileName << "': " << error);
    this->SetErrorCode(vtkErrorCode::UnknownError);
    return false;
  }
  std::vector<std::pair<std::string, std::string>> files;
  const int format = this->GetFileFormat();
  if (format == SWC || format == TGF)
  {
    const meshskeleton::RootedSkeletonGraph rooted = meshskeleton::RootSkeletonGraph(graph);
    if (rooted.NumberOfDroppedEdges > 0)
    {
      vtkWarningMacro("'" << this->FileName << "': " << rooted.NumberOfDroppedEdges
                          << " edge(s) close cycles, which a tree format cannot hold; left out");
    }
    files.emplace_back(this->FileName,
      format == SWC ? meshskeleton::FormatSWC(graph, rooted)
                    : meshskeleton::FormatTGF(graph, rooted));
  }
  else if (format == JSON)
  {
    files.emplace_back(this->FileName, meshskeleton::FormatGraphJSON(graph));
  }
  else
  {
    files.emplace_back(this->FileName, meshskeleton::FormatGraphCSVNodes(graph));
    files.emplace_back(meshskeleton::GraphCSVEdgesFileName(this->FileName),
      meshskeleton::FormatGraphCSVEdges(graph));
  }
  for (const auto& [target, text] : files)
  {
    meshskeleton::OutputFile* file = outputs.Add(target);
    if (!file)
    {
      vtkErrorMacro(<< outputs.GetError());
      this->SetErrorCode(vtkErrorCode::CannotOpenFileError);
      return false;
    }
    std::ofstream stream(file->GetTemporaryPath(), std::ios::binary);
    stream << text;
    stream.close();
    if (!stream)
    {
      vtkErrorMacro("cannot write '" << target << "': " << std::strerror(errno));
      this->SetErrorCode(vtkErrorCode::OutOfDiskSpaceError);
      return false;
    }
  }
  return true;
}

void vtkSkeletonWriter::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
}
