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
#include "Parallel.h"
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
  /// default none is), or, when the component has a boundary (a tiny open patch, which no size
  /// setting would give a skeleton), one that says so: "Component i (The mesh, when it is the only
  /// one) is an open patch of n vertices, ...: <consequence>."
  void SkipComponentsSmallerThan(int minimumVertices, const std::string& consequence);
  /// Why a skipped open patch was left open, said in its warning's parentheses (none by default).
  void SetOpenPatchReason(const std::string& reason) { this->OpenPatchReason = reason; }
  /// Whether every component is skipped.
  bool SkipsAll() const;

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

  /// Computes one component concurrently with the others: like Body, but it must not touch VTK
  /// objects, and it returns its warnings in `warnings` instead of issuing them.
  using ComputeBody = std::function<bool(
    const Component& component, std::vector<std::string>& warnings, std::string& error)>;
  /// Stores what ComputeBody computed for component `index` in the outputs.
  using StoreBody = std::function<void(int index)>;
  /**
   * Run with the components computed at the same time: `compute` runs on every component that
   * is not skipped through `parallelFor`, with VTK's nested parallelism on, so that a large
   * component's stages keep their threads beside the small ones; then, in component order, each
   * one's warnings are issued (prefixed) and `store` takes it, as Run would have. Outcome, abort
   * and errors as Run's (the first failed component's error). The progress functions poll the
   * abort; the progress itself is reported from the calling thread only (VTK's progress events
   * are not thread-safe): by a component computed there, and as the components are stored.
   */
  bool RunConcurrently(const ComputeBody& compute, const StoreBody& store,
    const ParallelFor& parallelFor, std::initializer_list<vtkDataObject*> outputs);

  /// After Run returned false: 1 when aborted (empty outputs, no error), 0 when failed.
  int GetRequestDataResult() const { return this->Aborted ? 1 : 0; }

  /// A warning about the component being processed (prefixed, see the file description).
  void Warn(const std::string& message) const;

  const MeshComponents& GetComponents() const { return this->Components; }
  int GetNumberOfComponents() const { return static_cast<int>(this->Components.Vertices.size()); }

private:
  /// Whether component `index` has fewer vertices than the smallest kept.
  bool IsTooSmall(int index) const;
  /// Whether component `index` is skipped (IsTooSmall); warns when it is.
  bool Skip(int index) const;
  /// Whether an edge of component `index` borders one of its triangles only.
  bool IsOpen(int index) const;
  /// Whether component `index` is the whole mesh, which is then used without a copy.
  bool IsWhole(int index) const;
  /// Component `index` as a mesh of its own.
  TriangleMesh Extract(int index) const;
  /// Empties `outputs` and records the abort; returns false, for Run.
  bool Abort(std::initializer_list<vtkDataObject*> outputs);

  /// "Component i: " for the component being processed when there are several, else empty.
  std::string GetPrefix() const;

  vtkAlgorithm* Filter;
  const TriangleMesh& Mesh;
  const MeshComponents Components;
  int MinimumVertices = 0;
  std::string SkipConsequence;
  std::string OpenPatchReason;
  int Current = 0;
  bool Aborted = false;
};

} // namespace meshskeleton

#endif
