// SPDX-License-Identifier: BSD-3-Clause
/**
 * @class   vtkMeshPreparation
 * @brief   Turns any polygonal surface into the clean triangle mesh every later stage expects,
 *          and reports its topology.
 *
 * Steps, each with VTK's own filter where one exists: polygons and strips are triangulated
 * (vtkTriangleFilter); coincident points are merged (vtkStaticCleanPolyData, exact by default or
 * within MergeTolerance times the bounding-box diagonal; the order of the points is kept, so a mesh
 * that needs no cleaning keeps its point ids); triangles that became degenerate (a repeated corner,
 * or an area below DegenerateAreaTolerance times the squared diagonal) and repeated triangles are
 * dropped; vertices and lines are dropped; unused points are removed. Windings are made
 * consistent where two triangles cross an edge the same way (the consistency traversal of
 * vtkPolyDataNormals, without splitting: points and triangle order are kept), and a closed
 * component wound clockwise (normals pointing inwards, negative signed volume) has its triangles
 * turned round, so that inside tests and concave creases read right downstream; an open component
 * keeps its overall winding.
 *
 * The report, computed on the cleaned mesh: connected components (union-find over the triangles'
 * edges), boundary loops and non-manifold edges (edges of one triangle and of three or more;
 * loops are the connected pieces of the boundary edges), the Euler characteristic V - E + F, and
 * the genus g = (2 C - chi - B) / 2, summed over components, which is -1 (undefined) when the mesh
 * has non-manifold edges or rims that touch at a vertex.
 *
 * Input: vtkPolyData with polygons (or strips). A mesh without any polygon, or with a NaN/Inf
 * coordinate, is an error.
 * Output: vtkPolyData of triangles with the input's point data (of the kept points), the point and
 * cell array `ComponentId`, and field data `NumberOfComponents`, `NumberOfBoundaryLoops`,
 * `NumberOfNonManifoldEdges`, `EulerCharacteristic`, `Genus`, `NumberOfRemovedPoints`,
 * `NumberOfDroppedCells`, `NumberOfReorientedTriangles` (one value each; removed points are the
 * merged and the unused ones, dropped cells the degenerate and repeated triangles and the vertices
 * and lines), also returned by the getters after an update.
 *
 * Repair (default Off here, Auto in vtkMeshSkeleton; see PreparationParameters.h and
 * RepairParameters.h): after the cleaning, a mesh that is not made of
 * closed, finely sampled parts can be repaired so that every part gets a good skeleton.
 * FILL_HOLES closes the boundary loops no larger than a fraction of their part (a fan
 * refined to the rim's edge length, vtkAdaptiveSubdivisionFilter, and faired); WRAP replaces
 * the mesh with a watertight proxy of the union of its parts (a voxel volume at a resolution set
 * from the parts' thickness, contoured, decimated and smoothed: touching parts fuse); AUTO wraps
 * a mesh whose parts touch or overlap or that has non-manifold edges, else fills its holes and
 * refines its closed parts that have too few vertices (vtkAdaptiveSubdivisionFilter). On a mesh
 * of closed, manifold, apart and fine parts AUTO is a check that changes nothing. A repaired
 * output is prepared again; the report above describes the input, the field data adds
 * `Repair` (a string: "none", or the steps done, "fill-holes", "wrap", "refine", joined by '+'),
 * `NumberOfFilledHoles`, `NumberOfOpenBoundaryLoops` (left in the output), `RepairSeconds` and
 * `NumberOfOutputPoints` (the output's, repaired or not); ComponentId describes the output.
 *
 * The filter does the VTK part (triangulation, merging points, consistent windings, the arrays);
 * the dropped triangles, the report (whose inconsistent edges tell whether the windings need the
 * consistency step) and the outward turn of closed components are the core stage Preparation's
 * (DroppedTriangles, MeshTopology, TriangleOrientation).
 */
#ifndef vtkMeshPreparation_h
#define vtkMeshPreparation_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

#include <string> // For RepairDescription

namespace meshskeleton
{
struct MeshTopology;
}

class MESHSKELETONFILTERS_EXPORT vtkMeshPreparation : public vtkPolyDataAlgorithm
{
public:
  static vtkMeshPreparation* New();
  vtkTypeMacro(vtkMeshPreparation, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// Points closer than this fraction of the bounding-box diagonal are merged (default in
  /// Filters/Core/Preparation/PreparationParameters.h: coincident points only, so that a mesh is
  /// never changed more than it must be).
  vtkSetClampMacro(MergeTolerance, double, 0.0, 0.1);
  vtkGetMacro(MergeTolerance, double);
  ///@}

  ///@{
  /// Triangles whose area is below this fraction of the squared bounding-box diagonal are dropped
  /// (default in PreparationParameters.h: zero-area triangles up to rounding).
  vtkSetClampMacro(DegenerateAreaTolerance, double, 0.0, 1e-3);
  vtkGetMacro(DegenerateAreaTolerance, double);
  ///@}

  /// The values of Repair (see the class description and RepairMode in RepairParameters.h).
  enum RepairModes
  {
    REPAIR_OFF = 0,
    REPAIR_FILL_HOLES = 1,
    REPAIR_WRAP = 2,
    REPAIR_AUTO = 3
  };

  ///@{
  /// What the repair stage may do (default in PreparationParameters.h: OFF, so that the filter
  /// alone changes a mesh no more than cleaning needs; vtkMeshSkeleton's is AUTO).
  vtkSetClampMacro(Repair, int, REPAIR_OFF, REPAIR_AUTO);
  vtkGetMacro(Repair, int);
  ///@}

  ///@{
  /// The repair of the last output: the steps done ("none" when none), the holes filled, the
  /// boundary loops left open in the output and the time taken.
  const char* GetRepairDescription() const { return this->RepairDescription.c_str(); }
  vtkGetMacro(NumberOfFilledHoles, vtkIdType);
  vtkGetMacro(NumberOfOpenBoundaryLoops, vtkIdType);
  vtkGetMacro(RepairSeconds, double);
  ///@}

  ///@{
  /// Topology of the last input, as cleaned before any repair (see the class description).
  vtkGetMacro(NumberOfComponents, vtkIdType);
  vtkGetMacro(NumberOfBoundaryLoops, vtkIdType);
  vtkGetMacro(NumberOfNonManifoldEdges, vtkIdType);
  vtkGetMacro(EulerCharacteristic, vtkIdType);
  vtkGetMacro(Genus, vtkIdType);
  vtkGetMacro(NumberOfRemovedPoints, vtkIdType);
  vtkGetMacro(NumberOfDroppedCells, vtkIdType);
  vtkGetMacro(NumberOfReorientedTriangles, vtkIdType);
  /// The size of the cleaned mesh, before any repair (the output's when nothing was repaired).
  vtkGetMacro(NumberOfCleanedPoints, vtkIdType);
  vtkGetMacro(NumberOfCleanedTriangles, vtkIdType);
  ///@}

protected:
  vtkMeshPreparation();
  ~vtkMeshPreparation() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// Replaces `output` (prepared, with its ComponentId arrays; `topology` describes it) with its
  /// repair under Repair, when one is needed. False, with the error reported, when the repaired
  /// mesh cannot be prepared.
  bool RepairOutput(vtkPolyData* output, const meshskeleton::MeshTopology& topology);

  double MergeTolerance;
  double DegenerateAreaTolerance;
  int Repair;

  vtkIdType NumberOfComponents = 0;
  vtkIdType NumberOfBoundaryLoops = 0;
  vtkIdType NumberOfNonManifoldEdges = 0;
  vtkIdType EulerCharacteristic = 0;
  vtkIdType Genus = 0;
  vtkIdType NumberOfRemovedPoints = 0;
  vtkIdType NumberOfDroppedCells = 0;
  vtkIdType NumberOfReorientedTriangles = 0;
  vtkIdType NumberOfCleanedPoints = 0;
  vtkIdType NumberOfCleanedTriangles = 0;
  std::string RepairDescription = "none";
  vtkIdType NumberOfFilledHoles = 0;
  vtkIdType NumberOfOpenBoundaryLoops = 0;
  double RepairSeconds = 0.0;

private:
  vtkMeshPreparation(const vtkMeshPreparation&) = delete;
  void operator=(const vtkMeshPreparation&) = delete;
};

#endif
