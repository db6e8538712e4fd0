// SPDX-License-Identifier: BSD-3-Clause
#include "ComponentDriver.h"

#include "vtkAlgorithm.h"
#include "vtkDataObject.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <mutex>
#include <thread>
#include <unordered_map>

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

bool ComponentDriver::IsWhole(int index) const
{
  return this->GetNumberOfComponents() == 1 &&
    static_cast<int>(this->Components.Vertices[index].size()) == this->Mesh.GetNumberOfVertices();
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

bool ComponentDriver::IsTooSmall(int index) const
{
  return static_cast<int>(this->Components.Vertices[index].size()) < this->MinimumVertices;
}

bool ComponentDriver::Skip(int index) const
{
  if (!this->IsTooSmall(index))
  {
    return false;
  }
  const int count = static_cast<int>(this->Components.Vertices[index].size());
  if (this->IsOpen(index))
  {
    // Said as what it is: a larger MinimumComponentVertices would not help, a closed surface
    // would.
    vtkWarningWithObjectMacro(
      this->Filter, << (this->GetNumberOfComponents() > 1 ? "Component " + std::to_string(index)
                                                          : std::string("The mesh"))
                    << " is an open patch of " << count
                    << " vertices: a sheet, with no inside for a curve skeleton to run through"
                    << (this->OpenPatchReason.empty() ? "" : " (" + this->OpenPatchReason + ")")
                    << ": " << this->SkipConsequence << ".");
    return true;
  }
  vtkWarningWithObjectMacro(this->Filter,
    << "Component " << index << " has " << count
    << " vertices, fewer than MinimumComponentVertices: " << this->SkipConsequence << ".");
  return true;
}

bool ComponentDriver::IsOpen(int index) const
{
  // Only asked of skipped, small components: a map of their few edges.
  std::unordered_map<std::uint64_t, int> uses;
  for (const int triangle : this->Components.Triangles[index])
  {
    const std::array<int, 3>& corners = this->Mesh.GetTriangle(triangle);
    for (int k = 0; k < 3; ++k)
    {
      ++uses[UndirectedEdgeKey(corners[k], corners[(k + 1) % 3])];
    }
  }
  return std::any_of(uses.begin(), uses.end(), [](const auto& edge) { return edge.second == 1; });
}

bool ComponentDriver::SkipsAll() const
{
  for (int index = 0; index < this->GetNumberOfComponents(); ++index)
  {
    if (!this->IsTooSmall(index))
    {
      return false;
    }
  }
  return true;
}

bool ComponentDriver::Abort(std::initializer_list<vtkDataObject*> outputs)
{
  for (vtkDataObject* output : outputs)
  {
    output->Initialize();
  }
  this->Aborted = true;
  return false;
}

TriangleMesh ComponentDriver::Extract(int index) const
{
  std::vector<int> localIndex;
  return ExtractMeshComponent(this->Mesh, this->Components, index, localIndex);
}

bool ComponentDriver::Run(const Body& body, std::initializer_list<vtkDataObject*> outputs)
{
  const int numberOfVertices = this->Mesh.GetNumberOfVertices();
  const int numberOfComponents = this->GetNumberOfComponents();
  double verticesDone = 0.0;
  this->Aborted = false;
  for (int component = 0; component < numberOfComponents; ++component)
  {
    this->Current = component;
    const std::vector<int>& vertices = this->Components.Vertices[component];
    const int count = static_cast<int>(vertices.size());
    if (this->Skip(component))
    {
      verticesDone += count;
      continue;
    }
    const bool whole = this->IsWhole(component);
    const TriangleMesh extracted = whole ? TriangleMesh() : this->Extract(component);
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
      return this->Abort(outputs);
    }
    if (!done)
    {
      vtkErrorWithObjectMacro(this->Filter, << this->GetPrefix() << error);
      return false;
    }
  }
  return true;
}

bool ComponentDriver::RunConcurrently(const ComputeBody& compute, const StoreBody& store,
  const ParallelFor& parallelFor, std::initializer_list<vtkDataObject*> outputs)
{
  const int numberOfVertices = this->Mesh.GetNumberOfVertices();
  const int numberOfComponents = this->GetNumberOfComponents();
  this->Aborted = false;
  std::vector<int> computed;
  for (int component = 0; component < numberOfComponents; ++component)
  {
    if (!this->IsTooSmall(component))
    {
      computed.push_back(component);
    }
  }
  struct Outcome
  {
    bool Done = false;
    std::vector<std::string> Warnings;
    std::string Error;
    double Fraction = 0.0; ///< of the component done, under `progressMutex`
  };
  std::vector<Outcome> outcomes(computed.size());
  std::mutex progressMutex;
  const std::thread::id caller = std::this_thread::get_id();
  auto computeOne = [&](std::size_t k)
  {
    const int component = computed[k];
    const std::vector<int>& vertices = this->Components.Vertices[component];
    const bool whole = this->IsWhole(component);
    const TriangleMesh extracted = whole ? TriangleMesh() : this->Extract(component);
    const ProgressFunction progress = [&, k](double fraction)
    {
      std::lock_guard<std::mutex> lock(progressMutex);
      outcomes[k].Fraction = fraction;
      if (std::this_thread::get_id() == caller)
      {
        double done = 0.0;
        for (std::size_t j = 0; j < computed.size(); ++j)
        {
          done += outcomes[j].Fraction * this->Components.Vertices[computed[j]].size();
        }
        this->Filter->UpdateProgress(done / numberOfVertices);
      }
      return !this->Filter->GetAbortExecute();
    };
    Outcome& outcome = outcomes[k];
    outcome.Done = compute({ component, vertices, this->Components.Triangles[component],
                             whole ? this->Mesh : extracted, progress },
      outcome.Warnings, outcome.Error);
  };
  vtkSMPTools::LocalScope(vtkSMPTools::Config(true),
    [&]()
    {
      RunParallelFor(parallelFor, static_cast<std::int64_t>(computed.size()),
        [&](std::int64_t begin, std::int64_t end)
        {
          for (std::int64_t k = begin; k < end; ++k)
          {
            computeOne(static_cast<std::size_t>(k));
          }
        });
    });
  if (this->Filter->GetAbortExecute())
  {
    return this->Abort(outputs);
  }
  double verticesDone = 0.0;
  std::size_t next = 0;
  for (int component = 0; component < numberOfComponents; ++component)
  {
    this->Current = component;
    verticesDone += static_cast<double>(this->Components.Vertices[component].size());
    if (this->Skip(component))
    {
      continue;
    }
    const Outcome& outcome = outcomes[next++];
    for (const std::string& warning : outcome.Warnings)
    {
      this->Warn(warning);
    }
    if (!outcome.Done)
    {
      vtkErrorWithObjectMacro(this->Filter, << this->GetPrefix() << outcome.Error);
      return false;
    }
    store(component);
    this->Filter->UpdateProgress(verticesDone / numberOfVertices);
    if (this->Filter->GetAbortExecute())
    {
      return this->Abort(outputs);
    }
  }
  return true;
}

} // namespace meshskeleton
