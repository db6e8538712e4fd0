// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file TrunkPieces.h
 * @brief The part of each central ring that the core's trunk runs through: a slab of the core
 *        that the surface crosses in several pieces (the upper thighs below a crotch, the
 *        fingers' roots past the knuckles) is a fork, where the trunk stops.
 *
 * The central rings (CentralRings.h) cut the core across its long axis in S_MDS. Where the
 * connecting rings LOOP_i land lower on one limb than on another, the core keeps the upper part
 * of that limb, and the slabs there hold two or more separate pieces: their centroid lies in the
 * gap between them, and the core's curve ran on into one of the limbs (a bar across the pelvis
 * from one thigh to the other). How far it ran depended on where the hull cut the limbs, which
 * changes with the pose.
 *
 * Here the trunk is followed slab by slab, both ways, from the largest piece of the largest slab.
 * Walking one way, a slab's pieces are its parts that connect through the slabs farther on, and
 * its vertices along one branch's hole are joined (the hole is the limb's cross-section): the
 * arcs that meet again further on, or on both sides of an arm's hole, are one ring around the
 * body; the two thighs below a crotch are two pieces. The trunk goes on into the next slab's
 * piece that touches the current one. Where two or more touch and the second holds at least
 * ForkAreaRatio of the largest's area, the slab is a fork: the trunk goes on only into the one
 * piece that forks again further on (a palm past the thumb's stub reaches the fingers' roots),
 * and stops when none or several do (a limb's stub runs on to its end without forking). The
 * trunk's centers are the centroids of the followed pieces only, so a stub beside it no longer
 * pulls the center sideways.
 */
#ifndef MeshSkeleton_TrunkPieces_h
#define MeshSkeleton_TrunkPieces_h

#include <vector>

namespace meshskeleton
{

class TriangleMesh;

struct TrunkPiecesParameters
{
  /// A slab is a fork where the second largest piece touching the trunk holds at least this
  /// fraction of the largest's area: below a thigh's stub cut obliquely by its ring or a thumb's
  /// root, well under either (DESIGN.md, Skeleton/TrunkPieces.h); whether the trunk goes on past
  /// the fork is then the stubs' test.
  double ForkAreaRatio = 0.2;
  /// Pieces with less than this fraction of their slab's area are sampling fragments, neither
  /// followed nor counted as a fork.
  double MinimumPieceAreaFraction = 0.05;
  /// Fewest followed slabs for the trunk to replace the whole central rings.
  int MinimumRings = 3;
};

struct TrunkPiecesResult
{
  /// True when the trunk was followed over at least MinimumRings slabs; else the central rings
  /// stand as they are.
  bool Success = false;
  /// Per central ring, the indices (into the core's vertex list) of the trunk's piece in it;
  /// empty for rings the trunk does not pass.
  std::vector<std::vector<int>> PieceVertices;
  /// Rings where the trunk stopped at a fork (at most two: one per direction).
  int NumberOfForks = 0;
};

/**
 * The trunk's piece of each central ring of the core whose vertices are `coreVertices` (mesh
 * vertex ids), `ringOfVertex` (per core vertex, its ring in [0, numberOfRings)) and `areas`
 * (per mesh vertex, e.g. lumped areas); `segmentIds` (per mesh vertex, 0 for the core) tells
 * the branches' holes. Fails (Success false) on mismatched sizes or a ring out of range.
 */
TrunkPiecesResult FollowTrunkPieces(const TriangleMesh& mesh, const std::vector<int>& coreVertices,
  const std::vector<int>& ringOfVertex, int numberOfRings, const std::vector<double>& areas,
  const std::vector<int>& segmentIds, const TrunkPiecesParameters& parameters = {});

} // namespace meshskeleton

#endif
