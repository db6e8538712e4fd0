// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file RepairShapes.h
 * @brief Generated meshes that need the preparation's repair: soups of closed boxes (an animal
 *        built of 8-vertex boxes that touch and overlap), a closed shape with holes cut into it,
 *        a sphere whose holes touch, a shape decimated to a low-poly mesh and a soup of fine
 * overlapping ellipsoids. For the repair tests and benchmarks and the WriteRepairShape tool.
 */
#ifndef MeshSkeleton_RepairShapes_h
#define MeshSkeleton_RepairShapes_h

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>
#include <vtkSmartPointer.h>

class vtkPolyData;

namespace meshskeleton
{
namespace synthetic
{

/// A four-legged animal of separate closed boxes (8 vertices, 12 triangles each): a body along
/// x, a head box overlapping its front, a tail box touching its back, and four legs of two boxes
/// each (the upper overlapping the body, the lower the upper). Six limbs: legs, head, tail.
/// `copies` animals stand side by side, `gap` apart (a multiple of the body length).
vtkSmartPointer<vtkPolyData> MakeBoxAnimal(int copies = 1, double gap = 0.5);
constexpr int BoxAnimalLimbs = 6;

/// The boxes of a six-legged insect of separate closed 8-vertex boxes: a big body, a tail box
/// overlapping its back and a head touching its front, six legs of two boxes each (out of the
/// body's side, then down) 1.5% of the diagonal thick and two antennae of two boxes each (up out
/// of the head, then forward) 1% of it. The body sets a coarse wrap grid, on which the legs and
/// antennae are about one voxel thick. Nine limbs: legs, antennae, tail; BoxInsectTips are
/// their tips (legs, antennae, tail last).
std::vector<Eigen::AlignedBox3d> BoxInsectParts();
std::vector<Eigen::Vector3d> BoxInsectTips();
constexpr int BoxInsectLimbs = 9;
/// BoxInsectParts as one mesh, each box 8 vertices and 12 triangles.
vtkSmartPointer<vtkPolyData> MakeBoxInsect();

/// An ant of separate closed 8-vertex boxes: a gaster much bigger than the rest, overlapping the
/// thorax, a head touching the thorax's front, six legs (out, then down) and two antennae (up,
/// then forward) of two boxes each, all 1% of the diagonal thick. The gaster's area sets a grid
/// on which the legs and antennae are under a voxel thick. BoxAntTips are the tips of those
/// eight thin limbs (the gaster, a box far bigger than the thorax, may or may not give an end).
std::vector<Eigen::AlignedBox3d> BoxAntParts();
std::vector<Eigen::Vector3d> BoxAntTips();
constexpr int BoxAntThinLimbs = 8;
vtkSmartPointer<vtkPolyData> MakeBoxAnt();

struct ArticulatedShape;

/// Where to cut holes into a star (MakeStarParameters): the surface tip of each limb and the
/// point of the body furthest from the limbs; of radius StarHoleRadius, they take some 6% of
/// the area of the 5-limbed star.
std::vector<Eigen::Vector3d> StarHoleCenters(const ArticulatedShape& star);
constexpr double StarHoleRadius = 0.35;

/// `closed` without the triangles whose centroid lies within `radius` of one of `centers`.
vtkSmartPointer<vtkPolyData> CutHoles(
  vtkPolyData* closed, const std::vector<Eigen::Vector3d>& centers, double radius);

/// A coarse UV sphere (146 vertices, as ../shared's broken/sphereWithHole.stl) with holes that
/// touch at a vertex on its equator: of the triangles round that vertex, those that share no edge
/// are left out, so the rims meet there (a pinch) and are as long as the mesh's longest edges.
vtkSmartPointer<vtkPolyData> MakePinchedHolesSphere();

/// `mesh` decimated (vtkQuadricDecimation) to about `vertices` vertices.
vtkSmartPointer<vtkPolyData> DecimateTo(vtkPolyData* mesh, int vertices);

/// A soup of fine closed parts: a sphere body and `limbs` elongated ellipsoids sunk into it, of
/// about `vertices` vertices in all.
vtkSmartPointer<vtkPolyData> MakeEllipsoidSoup(int limbs, int vertices);

} // namespace synthetic
} // namespace meshskeleton

#endif
