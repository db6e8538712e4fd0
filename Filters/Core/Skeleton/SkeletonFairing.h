// SPDX-License-Identifier: BSD-3-Clause
/**
 * @file SkeletonFairing.h
 * @brief Final fairing of the joined skeleton tree: every chain between nodes of degree != 2 is
 *        refined and smoothed, its ends (tips and junctions) fixed, every node kept inside.
 *
 * Why: the branch polylines join ring centers one by one, and on thin or flat parts (wings,
 * fins, tails, ears) successive centers fall on alternate sides of the part's middle; the corner
 * rounding at the junctions and the splits of RepairTreeOutside leave turns too. Those zigzags
 * are sharp turns at the scale of the part, although each center is inside. Smoothing each chain
 * as a whole, after the joining, removes them wherever they come from, without moving what the
 * other stages decided: the tips, the junctions and the tree's topology.
 *
 * Each chain's edges longer than Spacing are first cut into equal pieces (a turn at a node whose
 * edges are long cannot be rounded otherwise). The chain is then the smoothing curve through its
 * nodes, ends fixed: the minimum of sum |p_i - q_i|^2 + stiffness * sum |p_{i-1} - 2 p_i +
 * p_{i+1}|^2 (one banded system per chain), whose stiffness at each node makes it reach
 * SmoothingRadii times the node's radius along the chain (at least MinimumReach of the diagonal
 * on thin parts). Plain Laplacian iterations needed hundreds of passes, each testing every node
 * against the mesh, to smooth as far; Taubin's lambda|mu smoothing kept the zigzags, which are
 * longer than its pass band at this spacing. A node that the curve takes out of the mesh is pinned
 * inside, near where it was, and the pieces between pins are smoothed again.
 *
 * Near a tip the rings are sections of the part's rounded end, whose radii fall to zero; the
 * nodes nearer the tip than their own radius (inside the ball that ends the part) are smoothed
 * with the radius of the first node beyond it, so that the last ring centers' hook is smoothed
 * like any other bend sharper than the part.
 *
 * Before the smoothing, a run of nodes outside the mesh (a link drawn straight across the web
 * between two fingers or the gap between two thighs) is moved inside as a whole, along the
 * direction across the chain in which the inside is nearest to it, with tapered sides; a detour
 * that would take a side node outside is not made in that direction. The smoothing then pins
 * those nodes inside like any other.
 *
 * Before the smoothing, folds are cut: a chain that comes back within FoldRadii radii of one of
 * its nodes after a path much longer than the way back (FoldPathRatio) has doubled back on
 * itself, which the axis of a part never does (two stretches of one tube are at least its
 * diameter apart); the chain crosses that ball in a straight line instead. Such folds come from
 * ring centers that go back and forth where a part's cross-section is not a tube (the wall of a
 * cup, a limb's wide root) and are too long for the smoothing, whose reach is a fraction of a
 * radius.
 */
#ifndef MeshSkeleton_SkeletonFairing_h
#define MeshSkeleton_SkeletonFairing_h

#include "Parallel.h"
#include "SkeletonTree.h"

namespace meshskeleton
{

class InsideMeshTester;

struct SkeletonFairingParameters
{
  /// How far along a chain the smoothing reaches, in radii of the part at each node (capped at
  /// the chain's median radius; 0: no fairing). Bends much sharper than the part's own
  /// thickness are noise (centers of successive rings on alternate sides of a thin part, the
  /// splits of RepairTreeOutside), while a limb's joint, whose axis bends over about a radius,
  /// keeps most of its bend. Half a radius keeps the synthetic axes and pose pairs near their
  /// unfaired figures; a whole radius removed more kinks but cut the corners of bent joints by
  /// amounts that differ between poses (DESIGN.md, Skeleton).
  double SmoothingRadii = 0.5;
  /// However thin the part, the smoothing reaches at least this far along a chain (a fraction
  /// of the bounding-box diagonal; 0: radii only). Where a thin part (a tail, a fin, a glasses'
  /// frame) leaves the body, its link and its first ring centers turn back and forth within a
  /// few hundredths of the diagonal: half the part's radius reaches a fraction of that and left
  /// those Z-shapes whole. 1.5% is the step at which the real-mesh benchmark measures turns: a
  /// curve is not bent sharper than the scale it is drawn at, while a thick limb's joint is
  /// still smoothed at its own radius.
  double MinimumReach = 0.015;
  /// A fold: the chain comes back within FoldRadii times a node's radius of that node after a
  /// path longer than FoldPathRatio times the distance (0: folds are kept). Half a radius: a
  /// limb's axis bent at a joint leaves that ball for good; only a chain that turns back inside
  /// its own part returns.
  double FoldRadii = 0.5;
  double FoldPathRatio = 2.0;
  /// A run of nodes outside the mesh (a link drawn straight across the gap between two fingers,
  /// or two thighs) is moved inside before the smoothing, along the one direction across the
  /// chain in which the inside is nearest, searched up to this many radii (0: left outside, where
  /// the smoothing takes it).
  double OutsideRunOffsetRadii = 2.0;
  /// Chains are refined to edges at most this long (as a fraction of the bounding-box diagonal)
  /// before the smoothing.
  double Spacing = 0.005;
};

/// Fairs `tree` in place (see the file doc); `tester` is the mesh's inside test and
/// `diagonal` is its bounding-box diagonal. The chains are faired concurrently through
/// `parallelFor` (empty: the std::thread default): each moves only its own inner nodes and reads
/// its ends, which no chain moves, so the result does not depend on the threads. Returns the
/// number of nodes added.
int FairSkeletonTree(SkeletonTree& tree, const InsideMeshTester& tester, double diagonal,
  const SkeletonFairingParameters& parameters, const ParallelFor& parallelFor = ParallelFor());

} // namespace meshskeleton

#endif
