// SPDX-License-Identifier: BSD-3-Clause
// Checks of the preparation core (DroppedTriangles, MeshTopology, TriangleOrientation) on small
// hand-made meshes whose topology is known: closed, toroidal, open, non-manifold, inconsistently
// wound, in two components, inside out; and of the wrap's voxel work (VoxelDilation, the thin
// parts of RepairPlan). The consistency step itself is vtkPolyDataNormals'
// (vtkMeshPreparation), checked in TestMeshPreparation. Returns 0 when every check passes, 1
// otherwise.
#include "DroppedTriangles.h"
#include "MeshSkeletonTestUtilities.h"
#include "MeshTopology.h"
#include "RepairPlan.h"
#include "SyntheticMeshes.h"
#include "TriangleMesh.h"
#include "TriangleOrientation.h"
#include "VoxelDilation.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <string>
#include <vector>

using namespace meshskeleton;

namespace
{

using Triangles = std::vector<std::array<int, 3>>;

/// Unit tetrahedron wound counter-clockwise seen from outside.
const std::vector<Eigen::Vector3d> TetrahedronPoints = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 },
  { 0, 0, 1 } };
const Triangles TetrahedronTriangles = { { 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } };

/// The tetrahedron and a copy of it moved by (offset, 0, 0), wound inwards when `inward`.
TriangleMesh MakeTwoTetrahedra(double offset, bool inward)
{
  std::vector<Eigen::Vector3d> points = TetrahedronPoints;
  Triangles triangles = TetrahedronTriangles;
  for (const Eigen::Vector3d& point : TetrahedronPoints)
  {
    points.push_back(point + Eigen::Vector3d(offset, 0, 0));
  }
  for (const std::array<int, 3>& triangle : TetrahedronTriangles)
  {
    triangles.push_back(inward
        ? std::array<int, 3>{ triangle[0] + 4, triangle[2] + 4, triangle[1] + 4 }
        : std::array<int, 3>{ triangle[0] + 4, triangle[1] + 4, triangle[2] + 4 });
  }
  return TriangleMesh(std::move(points), std::move(triangles));
}

/// Unit cube, two counter-clockwise triangles per face.
TriangleMesh MakeCube()
{
  std::vector<Eigen::Vector3d> points;
  for (int corner = 0; corner < 8; ++corner)
  {
    points.emplace_back(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
  }
  Triangles triangles = { { 0, 2, 3 }, { 0, 3, 1 }, { 4, 5, 7 }, { 4, 7, 6 }, { 0, 1, 5 },
    { 0, 5, 4 }, { 2, 6, 7 }, { 2, 7, 3 }, { 0, 4, 6 }, { 0, 6, 2 }, { 1, 3, 7 }, { 1, 7, 5 } };
  return TriangleMesh(std::move(points), std::move(triangles));
}

/// A strip of `numberOfSquares` unit squares along x, two triangles each: one boundary loop.
TriangleMesh MakeStrip(int numberOfSquares)
{
  std::vector<Eigen::Vector3d> points;
  Triangles triangles;
  for (int column = 0; column <= numberOfSquares; ++column)
  {
    points.emplace_back(column, 0, 0);
    points.emplace_back(column, 1, 0);
  }
  for (int column = 0; column < numberOfSquares; ++column)
  {
    const int a = 2 * column;
    triangles.push_back({ a, a + 2, a + 3 });
    triangles.push_back({ a, a + 3, a + 1 });
  }
  return TriangleMesh(std::move(points), std::move(triangles));
}

/// Signed volume enclosed by the triangles [first, end) of `triangles`.
double SignedVolume(const TriangleMesh& mesh, const Triangles& triangles, std::size_t first)
{
  double volume = 0.0;
  for (std::size_t k = first; k < triangles.size(); ++k)
  {
    const std::array<int, 3>& t = triangles[k];
    volume += mesh.GetPoint(t[0]).dot(mesh.GetPoint(t[1]).cross(mesh.GetPoint(t[2]))) / 6.0;
  }
  return volume;
}

void CheckTopology(testing::Checker& check, const std::string& name, const MeshTopology& topology,
  int components, int loops, long long nonManifold, long long euler, long long genus)
{
  check.Equal(name + ": components", topology.NumberOfComponents, components);
  check.Equal(name + ": boundary loops", topology.NumberOfBoundaryLoops, loops);
  check.Equal(name + ": non-manifold edges", topology.NumberOfNonManifoldEdges, nonManifold);
  check.Equal(name + ": Euler characteristic", topology.EulerCharacteristic, euler);
  check.Equal(name + ": genus", topology.Genus, genus);
}

/// A mesh already consistent and outward keeps every triangle as it is.
void CheckUnchanged(testing::Checker& check, const std::string& name, const TriangleMesh& mesh,
  const MeshTopology& topology)
{
  const TriangleOrientation orientation = OrientTriangles(mesh, topology, mesh.GetTriangles());
  check.Equal(name + ": inconsistent edges", topology.NumberOfInconsistentEdges, 0);
  check.Equal(name + ": reoriented triangles", orientation.NumberOfReorientedTriangles, 0);
  check.True(name + ": corners kept",
    !orientation.CornersChanged && orientation.Triangles == mesh.GetTriangles());
}

} // namespace

int main()
{
  testing::Checker check("TestMeshTopology");

  const TriangleMesh tetrahedron(TetrahedronPoints, TetrahedronTriangles);
  const MeshTopology tetrahedronTopology = AnalyzeMeshTopology(tetrahedron);
  CheckTopology(check, "tetrahedron", tetrahedronTopology, 1, 0, 0, 2, 0);
  check.Equal("tetrahedron: edges", tetrahedronTopology.NumberOfEdges, 6);
  check.True("tetrahedron: closed", tetrahedronTopology.ComponentIsOpen == std::vector<char>{ 0 });
  CheckUnchanged(check, "tetrahedron", tetrahedron, tetrahedronTopology);

  const TriangleMesh cube = MakeCube();
  const MeshTopology cubeTopology = AnalyzeMeshTopology(cube);
  CheckTopology(check, "cube", cubeTopology, 1, 0, 0, 2, 0);
  CheckUnchanged(check, "cube", cube, cubeTopology);

  const TriangleMesh torus = synthetic::MakeTorus(2.0, 0.5, 12, 8);
  const MeshTopology torusTopology = AnalyzeMeshTopology(torus);
  CheckTopology(check, "torus", torusTopology, 1, 0, 0, 0, 1);
  CheckUnchanged(check, "torus", torus, torusTopology);

  const TriangleMesh strip = MakeStrip(3);
  const MeshTopology stripTopology = AnalyzeMeshTopology(strip);
  CheckTopology(check, "strip", stripTopology, 1, 1, 0, 1, 0);
  check.True("strip: open", stripTopology.ComponentIsOpen == std::vector<char>{ 1 });
  // Wound clockwise seen from +z, but open: an open component keeps its overall winding.
  Triangles reversedStrip = strip.GetTriangles();
  for (std::array<int, 3>& triangle : reversedStrip)
  {
    std::swap(triangle[1], triangle[2]);
  }
  const TriangleMesh clockwiseStrip(strip.GetPoints(), reversedStrip);
  CheckUnchanged(check, "clockwise strip", clockwiseStrip, AnalyzeMeshTopology(clockwiseStrip));

  const TriangleMesh cylinder = synthetic::MakeOpenCylinder(1.0, 2.0, 10, 4);
  CheckTopology(check, "open cylinder", AnalyzeMeshTopology(cylinder), 1, 2, 0, 0, 0);

  // Two holes whose rims touch at a vertex (a pinch): the boundary is one connected loop, the
  // genus undefined (B counts rims, which meet there).
  {
    const TriangleMesh sphere = synthetic::MakeIcosphere(1);
    Triangles kept;
    std::vector<std::array<int, 3>> removed;
    for (const std::array<int, 3>& triangle : sphere.GetTriangles())
    {
      const bool atPinch = std::count(triangle.begin(), triangle.end(), 0) > 0;
      const bool sharesEdge = std::any_of(removed.begin(), removed.end(),
        [&](const std::array<int, 3>& other)
        {
          return std::count_if(triangle.begin(), triangle.end(),
                   [&](int v) { return std::count(other.begin(), other.end(), v) > 0; }) >= 2;
        });
      if (atPinch && !sharesEdge && removed.size() < 2)
      {
        removed.push_back(triangle);
      }
      else
      {
        kept.push_back(triangle);
      }
    }
    const MeshTopology pinched = AnalyzeMeshTopology(TriangleMesh(sphere.GetPoints(), kept));
    CheckTopology(check, "holes touching at a vertex", pinched, 1, 1, 0, 0, -1);
    check.Equal("holes touching at a vertex: one pinch", pinched.NumberOfPinchVertices, 1);
  }

  // A fin on the tetrahedron's edge {0, 1}: three triangles there, the genus undefined.
  std::vector<Eigen::Vector3d> finPoints = TetrahedronPoints;
  finPoints.emplace_back(0.5, -1.0, -1.0);
  Triangles finTriangles = TetrahedronTriangles;
  finTriangles.push_back({ 0, 1, 4 });
  const TriangleMesh fin(finPoints, finTriangles);
  const MeshTopology finTopology = AnalyzeMeshTopology(fin);
  CheckTopology(check, "non-manifold fin", finTopology, 1, 1, 1, 2, -1);
  check.Equal("non-manifold fin: edges", finTopology.NumberOfEdges, 8);

  // Triangle 2 of the tetrahedron wound against its three neighbors. vtkMeshPreparation makes
  // the windings consistent (vtkPolyDataNormals reverses triangle 2 to (c, b, a)); the core counts
  // the triangles wound against the input from what it is given.
  Triangles shuffled = TetrahedronTriangles;
  shuffled[2] = { 0, 2, 3 };
  const TriangleMesh inconsistent(TetrahedronPoints, shuffled);
  const MeshTopology inconsistentTopology = AnalyzeMeshTopology(inconsistent);
  CheckTopology(check, "one triangle flipped", inconsistentTopology, 1, 0, 0, 2, 0);
  check.Equal(
    "one triangle flipped: inconsistent edges", inconsistentTopology.NumberOfInconsistentEdges, 3);
  const Triangles madeConsistent = { { 0, 2, 1 }, { 0, 1, 3 }, { 3, 2, 0 }, { 1, 2, 3 } };
  check.Equal("one triangle flipped: consistent after the step",
    AnalyzeMeshTopology(TriangleMesh(TetrahedronPoints, madeConsistent)).NumberOfInconsistentEdges,
    0);
  const TriangleOrientation consistent =
    OrientTriangles(inconsistent, inconsistentTopology, madeConsistent);
  check.Equal("one triangle flipped: reoriented", consistent.NumberOfReorientedTriangles, 1);
  check.True("one triangle flipped: outward already, the consistent windings kept",
    consistent.CornersChanged && consistent.Triangles == madeConsistent);

  const TriangleMesh twoTetrahedra = MakeTwoTetrahedra(3.0, false);
  const MeshTopology twoTopology = AnalyzeMeshTopology(twoTetrahedra);
  CheckTopology(check, "two components", twoTopology, 2, 0, 0, 4, 0);
  check.True("two components: numbered by their smallest vertex",
    twoTopology.ComponentOfVertex == std::vector<int>{ 0, 0, 0, 0, 1, 1, 1, 1 });
  CheckUnchanged(check, "two components", twoTetrahedra, twoTopology);

  // The second tetrahedron inside out: turned round as (a, c, b), the first kept.
  const TriangleMesh insideOut = MakeTwoTetrahedra(3.0, true);
  const MeshTopology insideOutTopology = AnalyzeMeshTopology(insideOut);
  const TriangleOrientation outward =
    OrientTriangles(insideOut, insideOutTopology, insideOut.GetTriangles());
  check.Equal("inside-out component: reoriented", outward.NumberOfReorientedTriangles, 4);
  check.True("inside-out component: turned round, the other kept",
    outward.CornersChanged && outward.Triangles == twoTetrahedra.GetTriangles());
  check.True("inside-out component: its signed volume before < 0 < after",
    SignedVolume(insideOut, insideOut.GetTriangles(), 4) < 0.0 &&
      SignedVolume(insideOut, outward.Triangles, 4) > 0.0);

  // Shuffled and inside out at once: triangle 2 reversed by the consistency step, then all turned
  // round; (a, b, c) ends as (c, a, b), the same winding at other corners, so not reoriented.
  Triangles shuffledInward = TetrahedronTriangles;
  for (std::array<int, 3>& triangle : shuffledInward)
  {
    std::swap(triangle[1], triangle[2]);
  }
  shuffledInward[2] = TetrahedronTriangles[2];
  const TriangleMesh both(TetrahedronPoints, shuffledInward);
  const Triangles bothConsistent = { { 0, 1, 2 }, { 0, 3, 1 }, { 2, 3, 0 }, { 1, 3, 2 } };
  const TriangleOrientation bothOriented =
    OrientTriangles(both, AnalyzeMeshTopology(both), bothConsistent);
  check.Equal("shuffled and inside out: reoriented", bothOriented.NumberOfReorientedTriangles, 3);
  check.True("shuffled and inside out: outward, the twice-turned triangle rotated",
    bothOriented.CornersChanged &&
      bothOriented.Triangles == Triangles{ { 0, 2, 1 }, { 0, 1, 3 }, { 2, 0, 3 }, { 1, 2, 3 } });

  // A vertex no triangle uses (left by a triangle that cleaning made a line) is a component.
  std::vector<Eigen::Vector3d> isolatedPoints = { { 5, 5, 5 } };
  Triangles shifted;
  for (const Eigen::Vector3d& point : TetrahedronPoints)
  {
    isolatedPoints.push_back(point);
  }
  for (const std::array<int, 3>& triangle : TetrahedronTriangles)
  {
    shifted.push_back({ triangle[0] + 1, triangle[1] + 1, triangle[2] + 1 });
  }
  const MeshTopology isolated = AnalyzeMeshTopology(TriangleMesh(isolatedPoints, shifted));
  check.True("unused vertex: a component of its own, first",
    isolated.NumberOfComponents == 2 &&
      isolated.ComponentOfVertex == std::vector<int>{ 0, 1, 1, 1, 1 });

  // Dropped: a repeated corner, a zero area, a repeat of an earlier triangle in another order.
  const std::vector<Eigen::Vector3d> dropPoints = { { 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0 },
    { 2, 0, 0 } };
  const TriangleMesh withDegenerate(
    dropPoints, Triangles{ { 0, 1, 2 }, { 0, 0, 2 }, { 0, 1, 3 }, { 2, 0, 1 }, { 1, 2, 3 } });
  check.True("dropped triangles: degenerate and repeated ones, the first of a repeat kept",
    FindDroppedTriangles(withDegenerate, 1e-12) == std::vector<char>{ 0, 1, 1, 1, 0 });
  check.True("dropped triangles: an area at the threshold dropped",
    FindDroppedTriangles(withDegenerate, 0.5) == std::vector<char>{ 1, 1, 1, 1, 1 });

  // Dilation: one voxel in a 5^3 grid grown by one step along all axes is the 3^3 cube round
  // it; along x and y only, a 3 x 3 square; at a corner, clipped by the grid.
  {
    const std::array<int, 3> size = { 5, 5, 5 };
    std::vector<unsigned char> mask(125, 0);
    mask[2 + 5 * (2 + 5 * 2)] = 1;
    auto count = [](const std::vector<unsigned char>& v)
    { return static_cast<int>(std::count(v.begin(), v.end(), 1)); };
    check.Equal("dilation: a voxel grown on all axes", count(DilateVoxels(size, mask, 1)), 27);
    check.Equal("dilation: along x and y", count(DilateVoxels(size, mask, 1, 1 | 2)), 9);
    check.Equal("dilation: two steps", count(DilateVoxels(size, mask, 2)), 125);
    std::vector<unsigned char> corner(125, 0);
    corner[0] = 1;
    check.Equal("dilation: clipped at the grid's corner", count(DilateVoxels(size, corner, 1)), 8);
  }

  // The wrap of a big box and a bar thinner than the grid can keep: the grid is set by the bar,
  // at the cap of voxels per side, and the bar grown across (y and z), not along its x axis.
  {
    std::vector<Eigen::Vector3d> points;
    Triangles triangles;
    auto addBox = [&](const Eigen::Vector3d& low, const Eigen::Vector3d& high)
    {
      const int first = static_cast<int>(points.size());
      for (int k = 0; k < 8; ++k)
      {
        points.emplace_back(
          k & 1 ? high.x() : low.x(), k & 2 ? high.y() : low.y(), k & 4 ? high.z() : low.z());
      }
      const int quads[6][4] = { { 0, 2, 3, 1 }, { 4, 5, 7, 6 }, { 0, 1, 5, 4 }, { 2, 6, 7, 3 },
        { 0, 4, 6, 2 }, { 1, 3, 7, 5 } };
      for (const auto& q : quads)
      {
        triangles.push_back({ first + q[0], first + q[1], first + q[2] });
        triangles.push_back({ first + q[0], first + q[2], first + q[3] });
      }
    };
    addBox({ 0, 0, 0 }, { 4, 4, 4 });
    addBox({ 3.9, 1.98, 1.98 }, { 10, 2.02, 2.02 }); // 0.04 thick: thickness 2 V / A = 0.02
    const TriangleMesh soup(points, triangles);
    const MeshTopology topology = AnalyzeMeshTopology(soup);
    RepairParameters parameters;
    parameters.Mode = RepairMode::Wrap;
    const RepairPlan plan =
      PlanRepair(soup, topology, MeasureParts(soup, topology), {}, false, parameters);
    check.True("thin bar: wrapped at the finest grid",
      std::abs(plan.VoxelSize - 10.0 / parameters.MaximumVoxelsPerSide) < 1e-12,
      std::to_string(plan.VoxelSize));
    check.True("thin bar: grown across it, the box not at all",
      plan.ThinPartAxes == std::vector<char>{ 0, 2 | 4 }, std::to_string(plan.ThinPartAxes.size()));
  }

  return check.Result();
}
