// SPDX-License-Identifier: BSD-3-Clause
#include "vtkMeshFileReader.h"

#include "MeshFile.h"
#include "MeshFileParser.h"
#include "PolyDataInputGate.h"
#include "PolygonMeshConversion.h"
#include "vtkErrorMessageObserver.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkXMLPolyDataReader.h"

vtkStandardNewMacro(vtkMeshFileReader);

namespace
{

/// Reads `text` (the bytes of a `.vtk` or `.vtp` file) with VTK's reader into `output`; false,
/// with `error` set to the reader's first message (or what VTK printed), when it failed.
bool ReadWithVTK(meshskeleton::MeshFileFormat format, const std::string& text, vtkPolyData* output,
  std::string& error)
{
  vtkSmartPointer<vtkAlgorithm> reader;
  if (format == meshskeleton::MeshFileFormat::LegacyVTK)
  {
    auto legacy = vtkSmartPointer<vtkPolyDataReader>::New();
    legacy->ReadFromInputStringOn();
    legacy->SetInputString(text);
    reader = legacy;
  }
  else
  {
    auto xml = vtkSmartPointer<vtkXMLPolyDataReader>::New();
    xml->ReadFromInputStringOn();
    xml->SetInputString(text);
    reader = xml;
  }
  // The reader's error, its executive's, and what its internals print, kept as one message.
  vtkNew<vtkErrorMessageObserver> errors;
  reader->AddObserver(vtkCommand::ErrorEvent, errors);
  reader->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, errors);
  errors->SetCaptureOutputWindow(true);
  reader->Update();
  errors->SetCaptureOutputWindow(false);
  vtkPolyData* mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (errors->HasError() || !mesh)
  {
    error = errors->HasError() ? errors->GetErrorMessage() : "the reader gave no polydata";
    return false;
  }
  if (errors->GetNumberOfWarnings() > 0 && mesh->GetNumberOfPoints() == 0)
  {
    error = errors->GetWarningMessage();
    return false;
  }
  output->ShallowCopy(mesh);
  return true;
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
  return meshskeleton::GetSupportedMeshExtensions();
}

bool vtkMeshFileReader::IsSupportedExtension(const char* fileName)
{
  return fileName &&
    meshskeleton::FindMeshFileFormat(fileName) != meshskeleton::MeshFileFormat::Unsupported;
}

int vtkMeshFileReader::RequestData(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  this->ErrorMessage.clear();
  auto fail = [this, output](const std::string& message)
  {
    this->ErrorMessage = message;
    output->Initialize();
    vtkErrorMacro(<< message);
    return 0;
  };

  if (!this->FileName || !*this->FileName)
  {
    return fail("No file name was set.");
  }
  const std::string fileName = this->FileName;
  const meshskeleton::MeshFileFormat format = meshskeleton::FindMeshFileFormat(fileName);
  if (format == meshskeleton::MeshFileFormat::Unsupported)
  {
    return fail("Unsupported file format '" + fileName + "': expected one of ." +
      std::string("off .obj .ply .stl .vtp .vtk") + ".");
  }
  // The file is opened once, here; the parsers and VTK's readers read these bytes.
  std::string text, error;
  if (!meshskeleton::ReadRegularFile(fileName, text, error))
  {
    return fail(error);
  }
  meshskeleton::PolygonMesh mesh;
  if (format != meshskeleton::MeshFileFormat::XMLPolyData &&
    !meshskeleton::ParseMeshFile(format, text, fileName, mesh, error))
  {
    return fail(error);
  }
  if (format == meshskeleton::MeshFileFormat::LegacyVTK ||
    format == meshskeleton::MeshFileFormat::XMLPolyData)
  {
    if (!ReadWithVTK(format, text, output, error))
    {
      return fail(fileName + ": " + error);
    }
    // VTK's readers do not check what the cells refer to.
    if (!meshskeleton::CheckPolyDataInput(output, error))
    {
      return fail(fileName + ": " + error);
    }
  }
  else
  {
    meshskeleton::CopyToPolyData(mesh, output);
  }
  if (output->GetNumberOfPoints() == 0)
  {
    return fail(fileName + ": the file holds no points (not a mesh).");
  }
  return 1;
}

void vtkMeshFileReader::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ErrorMessage: " << this->ErrorMessage << "\n";
}
