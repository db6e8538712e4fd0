// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file ComponentDriver.h
 * @brief The loop of the filters that run a core on each connected component of their input
 *        (vtkMDSEmbedding, vtkProminentSegmentation, vtkNodeRingSkeleton, vtkMeshSkeleton),
 *        written once (internal to MeshSkeleton::Filters).
 *
 * The cores take one connected mesh (geodesic distances between components are undefined), so
 * these filters split their input. The driver finds the components, skips those too small with a
 * warning, extracts each one as a mesh of its own, reports the progress over the vertices done,
 * polls AbortExecute, and prefixes warnings and errors with "Component i: " when there are
 * several. Every filter behaves the same on abort: its outputs are emptied (Initialize()) and
 * RequestData returns 1, without an error.
 */
#ifndef MeshSkeleton_ComponentDriver_h
#define MeshSkeleton_ComponentDriver_h

#include "MeshComponents.h"
#include "Progress.h"
#include "TriangleMesh.h"

#include <functional>
#include <initializer_list>
#include <string>
#include <vector>

class vtkAlgorithm;
class vtkDataObject;

namespace meshskeleton
{

class ComponentDriver
{
public:
  /// `filter` receives the progress, warnings and errors, and is polled for abort; `mesh` is its
  /// whole input (both must outlive the driver).
  ComponentDriver(vtkAlgorithm* filter, const TriangleMesh& mesh);

  /// Components with fewer than `minimumVertices` vertices are skipped with the warning
  /// "Component i has n vertices, fewer than MinimumComponentVertices: <consequence>." (by
  /// default none is).
  void SkipComponentsSmallerThan(int minimumVertices, const std::string& consequence);

  /// One component, as the body sees it.
  struct Component
  {
    int Index;
    /// Its vertices and triangles in the whole mesh: local vertex k is Vertices[k].
    const std::vector<int>& Vertices;
    const std::vector<int>& Triangles;
    /// The component as a mesh of its own (local indices).
    const TriangleMesh& Mesh;
    /// Receives the fraction of this component done; false when the filter was aborted.
    const ProgressFunction& Progress;
  };
  /// Processes one component; returns false, with `error` set, when it failed (or false when it
  /// stopped because it was aborted).
  using Body = std::function<bool(const Component& component, std::string& error)>;

  /**
   * Runs `body` on each component in turn; true when every component was done. False when the
   * filter was aborted (then `outputs` are emptied) or after the first failure (its error
   * reported with the component's prefix): RequestData then returns GetRequestDataResult().
   */
  bool Run(const Body& body, std::initializer_list<vtkDataObject*> outputs);
  /// After Run returned false: 1 when aborted (empty outputs, no error), 0 when failed.
  int GetRequestDataResult() const { return this->Aborted ? 1 : 0; }

  /// A warning about the component being processed (prefixed, see the file description).
  void Warn(const std::string& message) const;

  const MeshComponents& GetComponents() const { return this->Components; }
  int GetNumberOfComponents() const { return static_cast<int>(this->Components.Vertices.size()); }

private:
  /// "Component i: " for the component being processed when there are several, else empty.
  std::string GetPrefix() const;

  vtkAlgorithm* Filter;
  const TriangleMesh& Mesh;
  const MeshComponents Components;
  int MinimumVertices = 0;
  std::string SkipConsequence;
  int Current = 0;
  bool Aborted = false;
};

} // namespace meshskeleton

#endif
