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
 * has non-manifold edges.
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
 * The filter does the VTK part (triangulation, merging points, consistent windings, the arrays);
 * the dropped triangles, the report (whose inconsistent edges tell whether the windings need the
 * consistency step) and the outward turn of closed components are the core stage Preparation's
 * (DroppedTriangles, MeshTopology, TriangleOrientation).
 */
#ifndef vtkMeshPreparation_h
#define vtkMeshPreparation_h

#include "MeshSkeletonFiltersModule.h" // For export macro
#include "vtkPolyDataAlgorithm.h"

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

  ///@{
  /// Topology of the last output (see the class description).
  vtkGetMacro(NumberOfComponents, vtkIdType);
  vtkGetMacro(NumberOfBoundaryLoops, vtkIdType);
  vtkGetMacro(NumberOfNonManifoldEdges, vtkIdType);
  vtkGetMacro(EulerCharacteristic, vtkIdType);
  vtkGetMacro(Genus, vtkIdType);
  vtkGetMacro(NumberOfRemovedPoints, vtkIdType);
  vtkGetMacro(NumberOfDroppedCells, vtkIdType);
  vtkGetMacro(NumberOfReorientedTriangles, vtkIdType);
  ///@}

protected:
  vtkMeshPreparation();
  ~vtkMeshPreparation() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double MergeTolerance;
  double DegenerateAreaTolerance;

  vtkIdType NumberOfComponents = 0;
  vtkIdType NumberOfBoundaryLoops = 0;
  vtkIdType NumberOfNonManifoldEdges = 0;
  vtkIdType EulerCharacteristic = 0;
  vtkIdType Genus = 0;
  vtkIdType NumberOfRemovedPoints = 0;
  vtkIdType NumberOfDroppedCells = 0;
  vtkIdType NumberOfReorientedTriangles = 0;

private:
  vtkMeshPreparation(const vtkMeshPreparation&) = delete;
  void operator=(const vtkMeshPreparation&) = delete;
};

#endif
