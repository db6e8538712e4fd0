// SPDX-License-Identifier: BSD-3-Clause
#include "vtkOFFReader.h"

#include "MeshFile.h"
#include "OFFParser.h"
#include "PolygonMeshConversion.h"
#include "vtkErrorCode.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"

#include <fstream>

vtkStandardNewMacro(vtkOFFReader);

vtkOFFReader::vtkOFFReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkOFFReader::~vtkOFFReader()
{
  this->SetFileName(nullptr);
}

bool vtkOFFReader::CanReadFile(const char* fileName)
{
  if (!fileName)
  {
    return false;
  }
  std::ifstream stream(fileName, std::ios::binary);
  std::string head(4096, '\0');
  stream.read(&head[0], static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(stream.gcount()));
  return meshskeleton::HasReadableOFFKeyword(head);
}

int vtkOFFReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->ErrorMessage.clear();
  this->SetErrorCode(vtkErrorCode::NoError);
  auto fail = [this](const std::string& message, unsigned long code)
  {
    this->ErrorMessage = message;
    this->SetErrorCode(code);
    vtkErrorMacro(<< message);
    return 0;
  };

  if (!this->FileName || !*this->FileName)
  {
    return fail("No file name was set.", vtkErrorCode::NoFileNameError);
  }
  std::string text, error;
  if (!meshskeleton::ReadRegularFile(this->FileName, text, error))
  {
    return fail(error, vtkErrorCode::CannotOpenFileError);
  }
  meshskeleton::PolygonMesh mesh;
  if (!meshskeleton::ParseOFF(text, this->FileName, mesh, error))
  {
    return fail(error, vtkErrorCode::FileFormatError);
  }
  meshskeleton::CopyToPolyData(mesh, output);
  return 1;
}

void vtkOFFReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
