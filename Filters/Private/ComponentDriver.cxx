// SPDX-License-Identifier: BSD-3-Clause
#include "ComponentDriver.h"

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"

namespace meshskeleton
{

ComponentDriver::ComponentDriver(vtkAlgorithm* filter, const TriangleMesh& mesh)
  : Filter(filter)
  , Mesh(mesh)
  , Components(FindMeshComponents(mesh))
{
}

void ComponentDriver::SkipComponentsSmallerThan(int minimumVertices, const std::string& consequence)
{
  this->MinimumVertices = minimumVertices;
  this->SkipConsequence = consequence;
}

std::string ComponentDriver::GetPrefix() const
{
  return this->GetNumberOfComponents() > 1 ? "Component " + std::to_string(this->Current) + ": "
                                           : std::string();
}

void ComponentDriver::Warn(const std::string& message) const
{
  vtkWarningWithObjectMacro(this->Filter, << this->GetPrefix() << message);
}

bool ComponentDriver::Run(const Body& body, std::initializer_list<vtkDataObject*> outputs)
{
  const int numberOfVertices = this->Mesh.GetNumberOfVertices();
  const int numberOfComponents = this->GetNumberOfComponents();
  double verticesDone = 0.0;
  std::vector<int> localIndex;
  this->Aborted = false;
  for (int component = 0; component < numberOfComponents; ++component)
  {
    this->Current = component;
    const std::vector<int>& vertices = this->Components.Vertices[component];
    const int count = static_cast<int>(vertices.size());
    if (count < this->MinimumVertices)
    {
      vtkWarningWithObjectMacro(this->Filter,
        << "Component " << component << " has " << count
        << " vertices, fewer than MinimumComponentVertices: " << this->SkipConsequence << ".");
      verticesDone += count;
      continue;
    }
    // The only component that covers the mesh is the mesh itself: no copy.
    const bool whole = numberOfComponents == 1 && count == numberOfVertices;
    TriangleMesh extracted;
    if (!whole)
    {
      extracted = ExtractMeshComponent(this->Mesh, this->Components, component, localIndex);
    }
    const ProgressFunction progress = [&](double fraction)
    {
      this->Filter->UpdateProgress((verticesDone + fraction * count) / numberOfVertices);
      return !this->Filter->GetAbortExecute();
    };
    std::string error;
    const bool done = body({ component, vertices, this->Components.Triangles[component],
                             whole ? this->Mesh : extracted, progress },
      error);
    verticesDone += count;
    if (this->Filter->GetAbortExecute())
    {
      for (vtkDataObject* output : outputs)
      {
        output->Initialize();
      }
      this->Aborted = true;
      return false;
    }
    if (!done)
    {
      vtkErrorWithObjectMacro(this->Filter, << this->GetPrefix() << error);
      return false;
    }
  }
  return true;
}

} // namespace meshskeleton
