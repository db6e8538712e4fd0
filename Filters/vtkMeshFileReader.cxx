// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshFileReader.h"

#include "vtkErrorMessageObserver.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkOBJReader.h"
#include "vtkOFFReader.h"
#include "vtkObjectFactory.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSTLReader.h"
#include "vtkSmartPointer.h"
#include "vtkXMLPolyDataReader.h"

#include <algorithm>
#include <cctype>
#include <fstream>

vtkStandardNewMacro(vtkMeshFileReader);

namespace
{

std::string LowerCaseExtension(const std::string& fileName)
{
  const std::size_t dot = fileName.find_last_of('.');
  const std::size_t slash = fileName.find_last_of("/\\");
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
  {
    return std::string();
  }
  std::string extension = fileName.substr(dot + 1);
  std::transform(extension.begin(), extension.end(), extension.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

} // namespace

vtkMeshFileReader::vtkMeshFileReader()
{
  this->SetNumberOfInputPorts(0);
}

vtkMeshFileReader::~vtkMeshFileReader()
{
  this->SetFileName(nullptr);
}

const char* vtkMeshFileReader::GetSupportedExtensions()
{
  return "off obj ply stl vtp vtk";
}

bool vtkMeshFileReader::IsSupportedExtension(const char* fileName)
{
  if (!fileName)
  {
    return false;
  }
  const std::string extension = LowerCaseExtension(fileName);
  return extension == "off" || extension == "obj" || extension == "ply" || extension == "stl" ||
    extension == "vtp" || extension == "vtk";
}

int vtkMeshFileReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->ErrorMessage.clear();
  auto fail = [this](const std::string& message)
  {
    this->ErrorMessage = message;
    vtkErrorMacro(<< message);
    return 0;
  };

  if (!this->FileName || !*this->FileName)
  {
    return fail("No file name was set.");
  }
  const std::string fileName = this->FileName;
  if (!std::ifstream(fileName, std::ios::binary))
  {
    return fail("Cannot open '" + fileName + "'.");
  }
  const std::string extension = LowerCaseExtension(fileName);
  vtkSmartPointer<vtkAlgorithm> reader;
  if (extension == "off")
  {
    auto off = vtkSmartPointer<vtkOFFReader>::New();
    off->SetFileName(fileName.c_str());
    reader = off;
  }
  else if (extension == "obj")
  {
    auto obj = vtkSmartPointer<vtkOBJReader>::New();
    obj->SetFileName(fileName.c_str());
    reader = obj;
  }
  else if (extension == "ply")
  {
    auto ply = vtkSmartPointer<vtkPLYReader>::New();
    ply->SetFileName(fileName.c_str());
    reader = ply;
  }
  else if (extension == "stl")
  {
    auto stl = vtkSmartPointer<vtkSTLReader>::New();
    stl->SetFileName(fileName.c_str());
    reader = stl;
  }
  else if (extension == "vtp")
  {
    auto vtp = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    vtp->SetFileName(fileName.c_str());
    reader = vtp;
  }
  else if (extension == "vtk")
  {
    auto legacy = vtkSmartPointer<vtkPolyDataReader>::New();
    legacy->SetFileName(fileName.c_str());
    reader = legacy;
  }
  else
  {
    return fail("Unsupported file format '" + (extension.empty() ? fileName : "." + extension) +
      "': expected one of ." + std::string("off .obj .ply .stl .vtp .vtk") + ".");
  }

  // The wrapped reader's error is kept (not printed with VTK's prefix) and reported as this
  // reader's own, in one line.
  vtkNew<vtkErrorMessageObserver> errorObserver;
  reader->AddObserver(vtkCommand::ErrorEvent, errorObserver);
  // Some readers report pipeline errors on their executive rather than on the algorithm.
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errorObserver);
  reader->Update();
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (errorObserver->HasError())
  {
    const std::string message = errorObserver->GetErrorMessage();
    // Readers that already name the file (as vtkOFFReader does) are not prefixed twice.
    return fail(
      message.compare(0, fileName.size(), fileName) == 0 ? message : fileName + ": " + message);
  }
  if (!mesh || mesh->GetNumberOfPoints() == 0)
  {
    return fail(fileName + ": the file holds no points (not a mesh, or not a readable " +
      extension + " file).");
  }
  output->ShallowCopy(mesh);
  return 1;
}

void vtkMeshFileReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
