// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file InsideMesh.h
 * @brief Inside / outside of points against a triangle mesh by the generalized winding number
 *        (Jacobson, Kavan, Sorkine-Hornung 2013), and moving a skeleton point that fell outside
 *        back to the center of the largest inscribed ball near its ring.
 *
 * Winding number. w(q) = (1 / 4 pi) sum_f Omega_f(q), Omega_f the signed solid angle of
 * triangle f seen from q (Van Oosterom-Strackee formula). It is exactly 1 inside and 0 outside a
 * closed, consistently oriented mesh (counter-clockwise seen from outside), and degrades smoothly
 * where there are holes: a small hole only lowers w inside by its solid angle / 4 pi, so the
 * threshold 1/2 still classifies all but points right at the hole.
 *
 * Acceleration (exact, the hierarchical scheme of the same paper): triangles are grouped in a
 * bounding-box tree. For a query outside a node's box the node's patch P and any surface closing
 * its boundary inside the box form a closed surface that lies in the (convex) box, whose winding
 * number at q is therefore 0; so w_P(q) equals the winding number of the fan from the box center
 * over P's boundary edges, which has O(sqrt |P|) triangles instead of |P|. Only the boxes that
 * contain q are opened. For a closed mesh the root has no boundary: far points cost nothing.
 * TestSkeletonCurveCores measures the speed-up over the brute-force O(F) sum (DESIGN.md,
 * Skeleton).
 *
 * The tester is immutable after construction; every query is const and thread-safe.
 */
#ifndef MeshSkeleton_InsideMesh_h
#define MeshSkeleton_InsideMesh_h

#include "Parallel.h"
#include "TriangleMesh.h"

#include <Eigen/Core>
#include <array>
#include <vector>

namespace meshskeleton
{

class InsideMeshTester
{
public:
  /// Copies the mesh's points and triangles and builds the tree (O(F log F)), its subtrees
  /// through `parallelFor` (empty: the std::thread runner of GetDefaultParallelFor); the tree,
  /// and so every query's result, is the same whatever the runner.
  explicit InsideMeshTester(const TriangleMesh& mesh, const ParallelFor& parallelFor = {});

  /// Generalized winding number of the mesh at `point` (hierarchical, exact up to rounding).
  double ComputeWindingNumber(const Eigen::Vector3d& point) const;
  /// The same by the O(F) sum over all triangles (reference and benchmark).
  double ComputeWindingNumberBruteForce(const Eigen::Vector3d& point) const;
  /// Winding numbers of many points, run through `parallelFor` (empty: the std::thread runner
  /// of GetDefaultParallelFor); each point's number is the same whatever the runner.
  std::vector<double> ComputeWindingNumbers(const std::vector<Eigen::Vector3d>& points,
    const ParallelFor& parallelFor = ParallelFor()) const;
  /// w(point) > 1/2.
  bool IsInside(const Eigen::Vector3d& point) const
  {
    return this->ComputeWindingNumber(point) > 0.5;
  }

  /// Unsigned distance from `point` to the nearest triangle; the nearest surface point goes to
  /// `closest` when given. +infinity for a mesh without triangles.
  double ComputeDistance(const Eigen::Vector3d& point, Eigen::Vector3d* closest = nullptr) const;

  const std::vector<Eigen::Vector3d>& GetPoints() const { return this->Points; }
  int GetNumberOfTriangles() const { return static_cast<int>(this->Triangles.size()); }
  /// Boundary edges stored over all tree nodes (memory diagnostic).
  std::size_t GetNumberOfStoredBoundaryEdges() const { return this->BoundaryEdges.size(); }

private:
  struct Node
  {
    Eigen::Vector3d Lower;
    Eigen::Vector3d Upper;
    int Children[2] = { -1, -1 };
    int TriangleBegin = 0;
    int TriangleEnd = 0;
    int EdgeBegin = 0;
    int EdgeEnd = 0;
    /// The boundary fan is cheaper than the node's triangles.
    bool UseBoundary = false;
  };

  using Edge = std::array<int, 2>;
  /// A subtree built, and its boundaries computed, as one job.
  struct Subtree
  {
    int Begin = 0, End = 0, Index = 0;
    /// The boundary edges of the nodes that keep theirs, their EdgeBegin and EdgeEnd counted
    /// from the first of these until they are stored; and the boundary of the subtree's patch.
    std::vector<Edge> Kept, Boundary;
  };

  /// Nodes of the subtree over `count` triangles; `counts` remembers them (two sizes a level).
  static int CountNodes(int count, std::vector<std::pair<int, int>>& counts);
  /// Builds node `index` over Order[begin, end) and its subtree in preorder (the left child is
  /// index + 1); the subtrees at depth `jobDepth` go into `jobs` instead, to be built
  /// concurrently (a negative depth builds them all here).
  void Build(int begin, int end, int index, const std::vector<Eigen::Vector3d>& centroids,
    int depth, int jobDepth, std::vector<Subtree>* jobs, std::vector<std::pair<int, int>>& counts);
  /// An inner node's box from its children's.
  void UniteChildBounds(Node& node);
  /// The boxes of the nodes above depth `jobDepth` (built before their subtrees' jobs), from
  /// their children's once the jobs are done.
  void UniteTopBounds(int index, int depth, int jobDepth);
  /// The boundary of node `index`'s patch from its children's (its triangles' edges at a leaf);
  /// a node whose boundary has fewer edges than it has triangles keeps it in `kept`. The nodes at
  /// `jobDepth` take theirs from `jobs`, in Build's order.
  std::vector<Edge> ComputeBoundary(int index, std::vector<Edge>& kept, int depth, int jobDepth,
    std::vector<Subtree>* jobs, std::size_t* nextJob);
  double SumTriangles(const Eigen::Vector3d& point, int begin, int end) const;
  double SumBoundaryFan(const Eigen::Vector3d& point, const Node& node) const;

  std::vector<Eigen::Vector3d> Points;
  /// Reordered so that every node's triangles are contiguous.
  std::vector<std::array<int, 3>> Triangles;
  std::vector<Node> Nodes;
  /// Triangle permutation while building.
  std::vector<int> Order;
  /// Directed boundary edges (a, b) of each node's patch, concatenated.
  std::vector<std::array<int, 2>> BoundaryEdges;
  double Margin = 0.0;
};

struct MovePointInsideParameters
{
  /// A point already inside whose distance to the surface is at least this fraction of the
  /// ring's mean radius is returned unchanged. 0.3: a round section's center has depth 1.
  double MinimumRelativeDepth = 0.3;
  /// Candidates per ray from the point and from the ring centroid to each ring vertex.
  int SamplesPerRay = 6;
  /// At most this many ring vertices (evenly strided) spawn rays.
  int MaximumNumberOfRays = 32;
  /// A move is worth the depth it reaches less MoveCost times its length (see MovePointInside).
  double MoveCost = 0.5;
  /// The in-plane pattern search stops when its step falls below this fraction of the radius.
  double RelativeTolerance = 1e-2;
};

struct MovePointInsideResult
{
  /// An inside point was found (for Moved == false: the input was deep enough already).
  bool Success = false;
  bool Moved = false;
  Eigen::Vector3d Point = Eigen::Vector3d::Zero();
  /// Distance from Point to the surface: the radius of the inscribed ball centered there.
  double Depth = 0.0;
  double WindingNumber = 0.0;
};

/**
 * Moves `point` (a ring centroid outside the mesh or too close to its surface) within the plane
 * of the ring it came from, towards the middle of the ring's cross-section, as far as the move
 * pays: to the in-plane point q of greatest worth depth(q) - MoveCost |q - start|, depth(q)
 * being q's distance to the surface (the radius of the largest ball centered there) and -1
 * outside (w <= 1/2).
 *
 * The ring's plane is the best-fit plane of its vertices (least-variance PCA axis as normal). An
 * inside point starts where it is. An outside point starts from the inside candidate of greatest
 * worth, measured from the point, or with a `hint` (the previous point of a polyline) from the
 * hint, candidates being sampled on the segments from the projected point and from the ring
 * centroid to each projected ring vertex; with the hint, the centers of successive rings round a
 * cavity (an animal's open mouth) stay on one side of it instead of alternating between jaws. A
 * pattern search in the plane, kept within the ring's extent so that it cannot wander to another
 * part of the mesh, then climbs to the local maximum of the worth. Where the depth grows as fast
 * as the move (towards the axis of a round section, across the thickness of a flat one) the
 * point goes to the middle; along the ridge of a flat section, where the depth barely changes, it
 * stays: a climb to the deepest ball instead sent the centers of successive rings of a thin wing
 * wherever each section was thickest, a zigzag along the chord.
 * Fails (Success false, Point = input) when the ring has fewer than 3 distinct vertices or no
 * candidate is inside.
 */
MovePointInsideResult MovePointInside(const InsideMeshTester& tester, const Eigen::Vector3d& point,
  const std::vector<int>& ringVertexIds, const MovePointInsideParameters& parameters = {},
  const Eigen::Vector3d* hint = nullptr);

/**
 * Moves `point` to the deepest point (farthest from the surface) of the inward segment from its
 * nearest surface point, at most `depth` long, on the line from the point through that surface
 * point; when that is not inside, halves the depth until it is. On a tube of radius r, depth r
 * lands on the axis; across a part thinner than 2 depth, in the middle of its thickness. Returns
 * false (point unchanged) when no inside position is found. Used on skeleton nodes that the joining
 * left outside, which have no ring to search in.
 */
bool PushPointInside(const InsideMeshTester& tester, Eigen::Vector3d& point, double depth);

/**
 * Slides `point` along the segment towards `towards`, at most `maximumFraction` of the way, to
 * the first of 32 evenly spaced positions that lies inside with at least `minimumDepth` to the
 * surface. Returns false (point unchanged) when none does. Used on an end of the core's curve
 * that lies outside: a straight curve through a bent core (TOSCA's cat torso, lower in the middle
 * than at the neck and the hips) leaves it at both ends, and moving such an end within its end
 * ring's plane (MovePointInside) would swing the whole line up to the back.
 */
bool SlidePointInside(const InsideMeshTester& tester, Eigen::Vector3d& point,
  const Eigen::Vector3d& towards, double minimumDepth, double maximumFraction = 0.5);

} // namespace meshskeleton

#endif
