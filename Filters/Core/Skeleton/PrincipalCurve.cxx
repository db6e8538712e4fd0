// SPDX-License-Identifier: BSD-3-Clause
#include "PrincipalCurve.h"

#include "Infinity.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace meshskeleton
{

namespace
{

/// A candidate segment needs at least this many points in its region V_c. One, so that sparse
/// input (a few ring centers) can still grow segments; noise seeds are filtered by the gain.
constexpr int MinimumSegmentSupport = 1;
/// A segment whose own points leave a gap wider than this many sigma along it is split in two
/// (it spans two separate pieces of the cloud; see SplitAtGap).
constexpr double GapInDeviations = 4.0;
/// Two segments closer to parallel than this (radians) may be duplicates (RemoveRedundant).
constexpr double RedundantAngle = 0.5;
/// Insertion ends after this many consecutive insertions without enough improvement.
constexpr int InsertionPatience = 2;

/// A line segment m -+ h u (a point when h = 0).
struct LineSegment
{
  Eigen::Vector3d Center = Eigen::Vector3d::Zero();
  Eigen::Vector3d Direction = Eigen::Vector3d::UnitX();
  double HalfLength = 0.0;

  /// End 0 is m - h u, end 1 is m + h u.
  Eigen::Vector3d End(int end) const
  {
    return this->Center + (end == 0 ? -this->HalfLength : this->HalfLength) * this->Direction;
  }
  double SquaredDistance(const Eigen::Vector3d& point) const
  {
    const Eigen::Vector3d offset = point - this->Center;
    const double along =
      std::clamp(offset.dot(this->Direction), -this->HalfLength, this->HalfLength);
    return (offset - along * this->Direction).squaredNorm();
  }
};

double SquaredDistanceToEdge(
  const Eigen::Vector3d& point, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d edge = b - a;
  const double lengthSquared = edge.squaredNorm();
  const double t =
    lengthSquared > 0.0 ? std::clamp((point - a).dot(edge) / lengthSquared, 0.0, 1.0) : 0.0;
  return (point - a - t * edge).squaredNorm();
}

double SquaredDistanceToPolyline(
  const Eigen::Vector3d& point, const std::vector<Eigen::Vector3d>& polyline)
{
  if (polyline.size() == 1)
  {
    return (point - polyline[0]).squaredNorm();
  }
  double best = Infinity;
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i)
  {
    best = std::min(best, SquaredDistanceToEdge(point, polyline[i], polyline[i + 1]));
  }
  return best;
}

/// Local PCA segment of the points with weights `pointWeights` (zeros ignored); returns the
/// total weight. Length 3 sigma along the first principal direction, as in k-segments.
double FitSegment(const std::vector<Eigen::Vector3d>& points,
  const std::vector<double>& pointWeights, double halfLengthInDeviations, LineSegment& segment)
{
  double total = 0.0;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    total += pointWeights[i];
    mean += pointWeights[i] * points[i];
  }
  if (!(total > 0.0))
  {
    return 0.0;
  }
  mean /= total;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (pointWeights[i] > 0.0)
    {
      const Eigen::Vector3d offset = points[i] - mean;
      covariance.noalias() += pointWeights[i] * offset * offset.transpose();
    }
  }
  covariance /= total;
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  Eigen::Vector3d direction = eigen.eigenvectors().col(2);
  // Fix the eigenvector's sign so that results do not depend on the solver's choice.
  Eigen::Index largest = 0;
  direction.cwiseAbs().maxCoeff(&largest);
  if (direction(largest) < 0.0)
  {
    direction = -direction;
  }
  segment.Center = mean;
  segment.Direction = direction;
  segment.HalfLength = halfLengthInDeviations * std::sqrt(std::max(eigen.eigenvalues()(2), 0.0));
  return total;
}

/// Ordering of the segments into one path: node 2 s + o traverses segment s from End(o) to
/// End(1 - o).
class SegmentConnector
{
public:
  SegmentConnector(const std::vector<LineSegment>& segments, const PrincipalCurveParameters& p)
    : Segments(segments)
    , Parameters(p)
  {
    double meanLength = 0.0;
    for (const LineSegment& segment : segments)
    {
      meanLength += 2.0 * segment.HalfLength;
    }
    meanLength /= static_cast<double>(segments.size());
    this->AngleWeight = p.Smoothing * meanLength;
  }

  /// Best node sequence and its cost.
  std::vector<int> Solve(double& cost) const
  {
    const int count = static_cast<int>(this->Segments.size());
    return count <= this->Parameters.MaximumExactSegments ? this->SolveExactly(cost)
                                                          : this->SolveGreedily(cost);
  }

  Eigen::Vector3d Entry(int node) const { return this->Segments[node / 2].End(node % 2); }
  Eigen::Vector3d Exit(int node) const { return this->Segments[node / 2].End(1 - node % 2); }
  Eigen::Vector3d Heading(int node) const { return this->Exit(node) - this->Entry(node); }

  /// Soft segments often overlap a little: the exit of one lies past the entry of the next, and
  /// the connecting edge is a short hop backwards whose angles (near pi twice) would wrongly
  /// forbid the natural order. Such a hop (shorter than half of either segment, pointing back
  /// along one of them, between segments within RedundantAngle of each other) is an overlap: it
  /// costs the turn between the segments themselves, and the polygonal line joins them at the hop's
  /// midpoint.
  bool Overlaps(int from, int to) const
  {
    const Eigen::Vector3d edge = this->Entry(to) - this->Exit(from);
    const Eigen::Vector3d a = this->Heading(from), b = this->Heading(to);
    const double shorter = std::min(a.norm(), b.norm());
    return edge.norm() < 0.5 * shorter && Angle(a, b) < RedundantAngle &&
      (edge.dot(a) < 0.0 || edge.dot(b) < 0.0);
  }

private:
  static double Angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b)
  {
    const double norms = a.norm() * b.norm();
    if (!(norms > 0.0))
    {
      return 0.0; // a point segment has no direction to turn from
    }
    return std::acos(std::clamp(a.dot(b) / norms, -1.0, 1.0));
  }

  double Transition(int from, int to) const
  {
    const Eigen::Vector3d edge = this->Entry(to) - this->Exit(from);
    const double length = edge.norm();
    // Segments that touch or overlap turn directly from one to the other.
    const double turning = length > 0.0 && !this->Overlaps(from, to)
      ? Angle(this->Heading(from), edge) + Angle(edge, this->Heading(to))
      : Angle(this->Heading(from), this->Heading(to));
    return length + this->AngleWeight * turning;
  }

  double StartCost(int node) const
  {
    if (!this->Parameters.StartPoint)
    {
      return 0.0;
    }
    const Eigen::Vector3d edge = this->Entry(node) - *this->Parameters.StartPoint;
    return edge.norm() + this->AngleWeight * Angle(edge, this->Heading(node));
  }

  double EndCost(int node) const
  {
    if (!this->Parameters.EndPoint)
    {
      return 0.0;
    }
    const Eigen::Vector3d edge = *this->Parameters.EndPoint - this->Exit(node);
    return edge.norm() + this->AngleWeight * Angle(this->Heading(node), edge);
  }

  double PathCost(const std::vector<int>& path) const
  {
    double cost = this->StartCost(path.front()) + this->EndCost(path.back());
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
      cost += this->Transition(path[i], path[i + 1]);
    }
    return cost;
  }

  /// Held-Karp over (set of used segments, last oriented segment): O(2^k k^2).
  std::vector<int> SolveExactly(double& cost) const
  {
    const int count = static_cast<int>(this->Segments.size());
    const int nodes = 2 * count;
    const std::size_t subsets = std::size_t(1) << count;
    std::vector<double> best(subsets * nodes, Infinity);
    std::vector<int> previous(subsets * nodes, -1);
    for (int node = 0; node < nodes; ++node)
    {
      best[(std::size_t(1) << (node / 2)) * nodes + node] = this->StartCost(node);
    }
    for (std::size_t subset = 1; subset < subsets; ++subset)
    {
      for (int last = 0; last < nodes; ++last)
      {
        const double here = best[subset * nodes + last];
        if (here == Infinity)
        {
          continue;
        }
        for (int next = 0; next < nodes; ++next)
        {
          const std::size_t bit = std::size_t(1) << (next / 2);
          if (subset & bit)
          {
            continue;
          }
          const double candidate = here + this->Transition(last, next);
          double& slot = best[(subset | bit) * nodes + next];
          if (candidate < slot)
          {
            slot = candidate;
            previous[(subset | bit) * nodes + next] = last;
          }
        }
      }
    }
    const std::size_t full = subsets - 1;
    int last = 0;
    cost = Infinity;
    for (int node = 0; node < nodes; ++node)
    {
      const double total = best[full * nodes + node] + this->EndCost(node);
      if (total < cost)
      {
        cost = total;
        last = node;
      }
    }
    std::vector<int> path;
    std::size_t subset = full;
    while (last >= 0)
    {
      path.push_back(last);
      const int before = previous[subset * nodes + last];
      subset &= ~(std::size_t(1) << (last / 2));
      last = before;
    }
    std::reverse(path.begin(), path.end());
    return path;
  }

  /// Nearest-neighbor chains from every start, then 2-opt (reverse a run of segments, which
  /// also flips their orientation) and or-opt (move one segment) until no move improves.
  std::vector<int> SolveGreedily(double& cost) const
  {
    const int count = static_cast<int>(this->Segments.size());
    std::vector<int> bestPath;
    cost = Infinity;
    for (int first = 0; first < 2 * count; ++first)
    {
      std::vector<int> path{ first };
      std::vector<char> used(count, 0);
      used[first / 2] = 1;
      for (int step = 1; step < count; ++step)
      {
        int chosen = -1;
        double chosenCost = Infinity;
        for (int next = 0; next < 2 * count; ++next)
        {
          if (!used[next / 2])
          {
            const double c = this->Transition(path.back(), next);
            if (c < chosenCost)
            {
              chosenCost = c;
              chosen = next;
            }
          }
        }
        path.push_back(chosen);
        used[chosen / 2] = 1;
      }
      const double total = this->PathCost(path);
      if (total < cost)
      {
        cost = total;
        bestPath = path;
      }
    }
    for (bool improved = true; improved;)
    {
      improved = false;
      for (int i = 0; i < count; ++i)
      {
        for (int j = i; j < count; ++j)
        {
          std::vector<int> trial = bestPath;
          std::reverse(trial.begin() + i, trial.begin() + j + 1);
          for (int t = i; t <= j; ++t)
          {
            trial[t] ^= 1;
          }
          const double total = this->PathCost(trial);
          if (total < cost - 1e-12 * std::abs(cost))
          {
            cost = total;
            bestPath.swap(trial);
            improved = true;
          }
        }
      }
      // Or-opt: move one segment elsewhere, in either orientation.
      for (int i = 0; i < count; ++i)
      {
        for (int j = 0; j < count; ++j)
        {
          for (int flip = 0; flip < 2; ++flip)
          {
            std::vector<int> trial = bestPath;
            const int moved = trial[i] ^ flip;
            trial.erase(trial.begin() + i);
            trial.insert(trial.begin() + j, moved);
            const double total = this->PathCost(trial);
            if (total < cost - 1e-12 * std::abs(cost))
            {
              cost = total;
              bestPath.swap(trial);
              improved = true;
            }
          }
        }
      }
    }
    return bestPath;
  }

  const std::vector<LineSegment>& Segments;
  const PrincipalCurveParameters& Parameters;
  double AngleWeight = 0.0;
};

/// Cuts the part of segment a -> b that lies before `terminal` (projection parameter t > 0).
Eigen::Vector3d TrimTowards(
  const Eigen::Vector3d& terminal, const Eigen::Vector3d& a, const Eigen::Vector3d& b)
{
  const Eigen::Vector3d edge = b - a;
  const double lengthSquared = edge.squaredNorm();
  if (!(lengthSquared > 0.0))
  {
    return a;
  }
  const double t = (terminal - a).dot(edge) / lengthSquared;
  return t > 0.0 ? Eigen::Vector3d(a + std::min(t, 1.0) * edge) : a;
}

struct Connection
{
  std::vector<Eigen::Vector3d> Polyline;
  double Cost = 0.0;
};

Connection ConnectSegments(const std::vector<LineSegment>& segments,
  const PrincipalCurveParameters& parameters, double scale)
{
  const SegmentConnector connector(segments, parameters);
  Connection connection;
  const std::vector<int> path = connector.Solve(connection.Cost);
  std::vector<Eigen::Vector3d> entries, exits;
  for (int node : path)
  {
    entries.push_back(connector.Entry(node));
    exits.push_back(connector.Exit(node));
  }
  for (std::size_t i = 0; i + 1 < path.size(); ++i)
  {
    if (connector.Overlaps(path[i], path[i + 1]))
    {
      exits[i] = entries[i + 1] = 0.5 * (exits[i] + entries[i + 1]);
    }
  }
  if (parameters.StartPoint)
  {
    entries.front() = TrimTowards(*parameters.StartPoint, entries.front(), exits.front());
  }
  if (parameters.EndPoint)
  {
    exits.back() = TrimTowards(*parameters.EndPoint, exits.back(), entries.back());
  }
  std::vector<Eigen::Vector3d> line;
  if (parameters.StartPoint)
  {
    line.push_back(*parameters.StartPoint);
  }
  for (std::size_t i = 0; i < path.size(); ++i)
  {
    line.push_back(entries[i]);
    line.push_back(exits[i]);
  }
  if (parameters.EndPoint)
  {
    line.push_back(*parameters.EndPoint);
  }
  // Drop repeated vertices (point segments, touching segments, trimmed ends); the last vertex
  // wins so that a fixed end point stays exact.
  const double duplicateDistance = 1e-12 * scale;
  for (const Eigen::Vector3d& point : line)
  {
    if (!connection.Polyline.empty() &&
      (point - connection.Polyline.back()).squaredNorm() <= duplicateDistance * duplicateDistance)
    {
      if (connection.Polyline.size() > 1 || !parameters.StartPoint)
      {
        connection.Polyline.back() = point;
      }
      continue;
    }
    connection.Polyline.push_back(point);
  }
  return connection;
}

/// Soft k-segments: EM over responsibilities and segments for a fixed number of segments.
class SoftSegmentsFit
{
public:
  SoftSegmentsFit(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& weights,
    const PrincipalCurveParameters& parameters, double scale)
    : Points(points)
    , Weights(weights)
    , Parameters(parameters)
    , MinimumVariance(1e-12 * scale * scale)
  {
  }

  /// Alternates E and M steps until the soft squared distance settles; removes segments that
  /// lost all responsibility.
  void Refine(std::vector<LineSegment>& segments)
  {
    const std::size_t n = this->Points.size();
    std::vector<double> distances;
    std::vector<double> segmentWeights(n);
    double variance = -1.0;
    double previousObjective = Infinity;
    for (int iteration = 0; iteration < this->Parameters.MaximumIterations; ++iteration)
    {
      const std::size_t k = segments.size();
      distances.assign(n * k, 0.0);
      double hard = 0.0;
      for (std::size_t i = 0; i < n; ++i)
      {
        double nearest = Infinity;
        for (std::size_t s = 0; s < k; ++s)
        {
          distances[i * k + s] = segments[s].SquaredDistance(this->Points[i]);
          nearest = std::min(nearest, distances[i * k + s]);
        }
        hard += this->Weights[i] * nearest;
      }
      if (variance < 0.0)
      {
        variance = std::max(hard / 2.0, this->MinimumVariance); // first pass: hard residual
      }
      // E step: r_is ~ exp(-d_is^2 / (2 sigma^2)), shifted by the nearest distance for range.
      std::vector<double> responsibilities(n * k);
      double objective = 0.0;
      for (std::size_t i = 0; i < n; ++i)
      {
        const double* d = &distances[i * k];
        const double nearest = *std::min_element(d, d + k);
        double sum = 0.0;
        for (std::size_t s = 0; s < k; ++s)
        {
          responsibilities[i * k + s] = std::exp(-(d[s] - nearest) / (2.0 * variance));
          sum += responsibilities[i * k + s];
        }
        for (std::size_t s = 0; s < k; ++s)
        {
          responsibilities[i * k + s] /= sum;
          objective += this->Weights[i] * responsibilities[i * k + s] * d[s];
        }
      }
      // sigma^2: residual spread over the two directions orthogonal to the segments.
      variance = std::max(objective / 2.0, this->MinimumVariance);
      this->Deviation = std::sqrt(variance);
      // M step: weighted local PCA per segment.
      std::vector<LineSegment> updated;
      for (std::size_t s = 0; s < k; ++s)
      {
        for (std::size_t i = 0; i < n; ++i)
        {
          segmentWeights[i] = this->Weights[i] * responsibilities[i * k + s];
        }
        LineSegment segment = segments[s];
        if (FitSegment(this->Points, segmentWeights, this->Parameters.SegmentHalfLength, segment) >
          1e-12)
        {
          updated.push_back(segment);
        }
      }
      segments.swap(updated);
      if (std::abs(previousObjective - objective) <=
        this->Parameters.Tolerance * std::max(objective, this->MinimumVariance))
      {
        break;
      }
      previousObjective = objective;
    }
  }

  /// Inserts the candidate segment that most reduces sum_i w_i min_s d(x_i, s)^2; false when no
  /// candidate has enough support or reduces it.
  bool Insert(std::vector<LineSegment>& segments) const
  {
    const std::size_t n = this->Points.size();
    std::vector<double> nearest(n, Infinity);
    for (std::size_t i = 0; i < n; ++i)
    {
      for (const LineSegment& segment : segments)
      {
        nearest[i] = std::min(nearest[i], segment.SquaredDistance(this->Points[i]));
      }
    }
    const std::size_t candidates =
      std::min<std::size_t>(n, std::max(1, this->Parameters.MaximumInsertionCandidates));
    std::vector<double> regionWeights(n);
    double bestGain = 0.0;
    LineSegment bestSegment;
    for (std::size_t c = 0; c < candidates; ++c)
    {
      const std::size_t seed = c * n / candidates;
      if (!(this->Weights[seed] > 0.0) || !(nearest[seed] > 0.0))
      {
        continue;
      }
      // V_c: the points closer to the seed than to the current curve.
      int support = 0;
      for (std::size_t i = 0; i < n; ++i)
      {
        const bool inside = (this->Points[i] - this->Points[seed]).squaredNorm() < nearest[i] &&
          this->Weights[i] > 0.0;
        regionWeights[i] = inside ? this->Weights[i] : 0.0;
        support += inside ? 1 : 0;
      }
      if (support < MinimumSegmentSupport)
      {
        continue;
      }
      LineSegment candidate;
      FitSegment(this->Points, regionWeights, this->Parameters.SegmentHalfLength, candidate);
      double gain = 0.0;
      for (std::size_t i = 0; i < n; ++i)
      {
        gain +=
          this->Weights[i] * std::max(0.0, nearest[i] - candidate.SquaredDistance(this->Points[i]));
      }
      if (gain > bestGain)
      {
        bestGain = gain;
        bestSegment = candidate;
      }
    }
    if (!(bestGain > 0.0))
    {
      return false;
    }
    segments.push_back(bestSegment);
    return true;
  }

  /// Local PCA can make one segment span two separate parts of the cloud (a chord across a bend
  /// whose middle other segments took): its data are then not contiguous along it, and the
  /// polygonal line would cut through empty space. Splits the segment with the widest such gap
  /// (> GapInDeviations sigma between consecutive projections of its hard-assigned points) into
  /// the PCA segments of the two sides; false when no segment has such a gap.
  bool SplitAtGap(std::vector<LineSegment>& segments) const
  {
    const std::size_t n = this->Points.size(), k = segments.size();
    std::vector<std::vector<std::pair<double, std::size_t>>> members(k);
    for (std::size_t i = 0; i < n; ++i)
    {
      if (!(this->Weights[i] > 0.0))
      {
        continue;
      }
      std::size_t nearest = 0;
      double nearestDistance = Infinity;
      for (std::size_t s = 0; s < k; ++s)
      {
        const double d = segments[s].SquaredDistance(this->Points[i]);
        if (d < nearestDistance)
        {
          nearestDistance = d;
          nearest = s;
        }
      }
      const LineSegment& segment = segments[nearest];
      members[nearest].emplace_back((this->Points[i] - segment.Center).dot(segment.Direction), i);
    }
    double widest = GapInDeviations * std::max(this->Deviation, 1e-300);
    std::size_t split = k;
    double splitAt = 0.0;
    for (std::size_t s = 0; s < k; ++s)
    {
      std::sort(members[s].begin(), members[s].end());
      for (std::size_t j = 0; j + 1 < members[s].size(); ++j)
      {
        const double gap = members[s][j + 1].first - members[s][j].first;
        if (gap > widest)
        {
          widest = gap;
          split = s;
          splitAt = 0.5 * (members[s][j + 1].first + members[s][j].first);
        }
      }
    }
    if (split == k)
    {
      return false;
    }
    std::vector<double> lowerWeights(n, 0.0), upperWeights(n, 0.0);
    for (const auto& member : members[split])
    {
      (member.first < splitAt ? lowerWeights : upperWeights)[member.second] =
        this->Weights[member.second];
    }
    LineSegment lower, upper;
    FitSegment(this->Points, lowerWeights, this->Parameters.SegmentHalfLength, lower);
    FitSegment(this->Points, upperWeights, this->Parameters.SegmentHalfLength, upper);
    segments[split] = lower;
    segments.push_back(upper);
    return true;
  }

  /// Soft EM can settle with two segments side by side on the same stretch of the cloud (each
  /// fitting one flank of the noise tube): their union adds nothing to the curve but forces the
  /// path to double back; so can a blob (half-length below 4 sigma) fitted to a noise
  /// clump beside a segment. Removes the shorter of two segments when it is nearly parallel to
  /// the longer one (within RedundantAngle) or a blob, and its center projects inside the longer
  /// one within max(2 sigma, a quarter of the longer one's half-length) of it; EM and the next
  /// insertions then re-fit the stretch. False when there is no such pair. (A true hairpin whose
  /// strands are closer than that is merged: not a shape a skeleton core has.)
  bool RemoveRedundant(std::vector<LineSegment>& segments) const
  {
    const double reach = 2.0 * this->Deviation;
    for (std::size_t s = 0; s < segments.size(); ++s)
    {
      for (std::size_t t = 0; t < segments.size(); ++t)
      {
        const LineSegment& shorter = segments[s];
        const LineSegment& longer = segments[t];
        if (s == t || shorter.HalfLength > longer.HalfLength ||
          (shorter.HalfLength == longer.HalfLength && s < t))
        {
          continue;
        }
        const Eigen::Vector3d offset = shorter.Center - longer.Center;
        const double along = offset.dot(longer.Direction);
        // A blob (shorter than the tube is wide) has no meaningful direction.
        const bool parallel =
          std::abs(shorter.Direction.dot(longer.Direction)) > std::cos(RedundantAngle) ||
          shorter.HalfLength <= 2.0 * reach;
        // Near: within the noise tube, or within a quarter of the longer segment's half-length
        // (a chord across a bend with a shorter segment on the arc beside it).
        const double near = std::max(reach, 0.25 * longer.HalfLength);
        if (parallel && std::abs(along) < longer.HalfLength &&
          (offset - along * longer.Direction).norm() < near)
        {
          segments.erase(segments.begin() + s);
          return true;
        }
      }
    }
    return false;
  }

  /// A 3-sigma segment stops short of its data (87% of a uniform run), harmless inside the line
  /// where connecting edges bridge the gaps, but at a free end the last points are left beyond
  /// the line. Extends each free end along its edge to the farthest projection of the points
  /// whose nearest edge it is.
  void ExtendFreeEnds(std::vector<Eigen::Vector3d>& polyline, bool freeStart, bool freeEnd) const
  {
    if (polyline.size() < 2)
    {
      return;
    }
    const std::size_t last = polyline.size() - 2; // index of the last edge
    double startReach = 0.0, endReach = 1.0;
    for (std::size_t i = 0; i < this->Points.size(); ++i)
    {
      if (!(this->Weights[i] > 0.0))
      {
        continue;
      }
      std::size_t nearest = 0;
      double nearestDistance = Infinity;
      for (std::size_t e = 0; e + 1 < polyline.size(); ++e)
      {
        const double d = SquaredDistanceToEdge(this->Points[i], polyline[e], polyline[e + 1]);
        if (d < nearestDistance)
        {
          nearestDistance = d;
          nearest = e;
        }
      }
      const Eigen::Vector3d edge = polyline[nearest + 1] - polyline[nearest];
      const double lengthSquared = edge.squaredNorm();
      if (!(lengthSquared > 0.0))
      {
        continue;
      }
      const double t = (this->Points[i] - polyline[nearest]).dot(edge) / lengthSquared;
      if (freeStart && nearest == 0)
      {
        startReach = std::min(startReach, t);
      }
      if (freeEnd && nearest == last)
      {
        endReach = std::max(endReach, t);
      }
    }
    const Eigen::Vector3d first = polyline[0], second = polyline[1];
    const Eigen::Vector3d beforeLast = polyline[last], lastPoint = polyline[last + 1];
    if (startReach < 0.0)
    {
      polyline[0] = first + startReach * (second - first);
    }
    if (endReach > 1.0)
    {
      polyline[last + 1] = beforeLast + endReach * (lastPoint - beforeLast);
    }
  }

  /// Weighted mean squared distance of the points to `polyline`.
  double MeanSquaredDistance(const std::vector<Eigen::Vector3d>& polyline) const
  {
    double sum = 0.0;
    for (std::size_t i = 0; i < this->Points.size(); ++i)
    {
      sum += this->Weights[i] * SquaredDistanceToPolyline(this->Points[i], polyline);
    }
    return sum;
  }

private:
  const std::vector<Eigen::Vector3d>& Points;
  const std::vector<double>& Weights; // normalized to sum 1
  const PrincipalCurveParameters& Parameters;
  double MinimumVariance;
  double Deviation = 0.0; // sigma of the last EM iteration
};

} // namespace

double DistanceToPolyline(
  const Eigen::Vector3d& point, const std::vector<Eigen::Vector3d>& polyline)
{
  return polyline.empty() ? Infinity : std::sqrt(SquaredDistanceToPolyline(point, polyline));
}

PrincipalCurveResult FitPrincipalCurve(const std::vector<Eigen::Vector3d>& points,
  const std::vector<double>& weights, const PrincipalCurveParameters& parameters)
{

  PrincipalCurveResult result;
  if (points.empty())
  {
    result.Error = "no points";
    return result;
  }
  if (!weights.empty() && weights.size() != points.size())
  {
    result.Error = "the number of weights differs from the number of points";
    return result;
  }
  std::vector<double> normalized(points.size(), 1.0);
  double total = 0.0;
  Eigen::Vector3d lower = points[0], upper = points[0];
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    if (!points[i].allFinite() ||
      (!weights.empty() && !(weights[i] >= 0.0 && std::isfinite(weights[i]))))
    {
      result.Error = "non-finite point or negative / non-finite weight";
      return result;
    }
    normalized[i] = weights.empty() ? 1.0 : weights[i];
    total += normalized[i];
    lower = lower.cwiseMin(points[i]);
    upper = upper.cwiseMax(points[i]);
  }
  if (!(total > 0.0))
  {
    result.Error = "zero total weight";
    return result;
  }
  for (double& w : normalized)
  {
    w /= total;
  }
  const double scale = std::max((upper - lower).norm(), std::numeric_limits<double>::min());

  // Price of one more segment, as a relative drop of the mean squared distance.
  double requiredImprovement = parameters.MinimumRelativeImprovement;
  if (requiredImprovement < 0.0)
  {
    // BIC of an isotropic residual in the 2 directions across the curve: 2 n ln E + 6 k ln n
    // (6 parameters per segment), n the effective (Kish) number of points.
    double sumSquares = 0.0;
    for (double w : normalized)
    {
      sumSquares += w * w;
    }
    const double effective = std::max(1.0 / sumSquares, 2.0);
    requiredImprovement = 1.0 - std::exp(-3.0 * std::log(effective) / effective);
  }

  SoftSegmentsFit fit(points, normalized, parameters, scale);
  std::vector<LineSegment> segments(1);
  FitSegment(points, normalized, parameters.SegmentHalfLength, segments[0]);
  const bool freeStart = !parameters.StartPoint, freeEnd = !parameters.EndPoint;
  Connection best = ConnectSegments(segments, parameters, scale);
  fit.ExtendFreeEnds(best.Polyline, freeStart, freeEnd);
  double bestError = fit.MeanSquaredDistance(best.Polyline);
  int bestCount = 1;
  const int maximum = std::max(1, parameters.MaximumNumberOfSegments);
  // Segments that lose all responsibility are dropped, so cap the attempts as well.
  int failures = 0;
  for (int attempt = 0; attempt < 2 * maximum && static_cast<int>(segments.size()) < maximum &&
       bestError > 1e-24 * scale * scale;
       ++attempt)
  {
    if (!fit.Insert(segments))
    {
      break;
    }
    fit.Refine(segments);
    while (static_cast<int>(segments.size()) < maximum && fit.SplitAtGap(segments))
    {
      fit.Refine(segments);
    }
    while (fit.RemoveRedundant(segments))
    {
      fit.Refine(segments);
    }
    Connection connection = ConnectSegments(segments, parameters, scale);
    fit.ExtendFreeEnds(connection.Polyline, freeStart, freeEnd);
    const double error = fit.MeanSquaredDistance(connection.Polyline);
    // Each segment added since the best line must have paid for itself.
    const int added = static_cast<int>(segments.size()) - bestCount;
    if (error <= std::pow(1.0 - requiredImprovement, std::max(added, 1)) * bestError)
    {
      best = std::move(connection);
      bestError = error;
      bestCount = static_cast<int>(segments.size());
      failures = 0;
    }
    else if (++failures >= InsertionPatience)
    {
      break; // the extra segments fit noise, not shape
    }
  }
  result.Success = true;
  result.Polyline = std::move(best.Polyline);
  result.NumberOfSegments = bestCount;
  result.ConnectionCost = best.Cost;
  result.RootMeanSquareDistance = std::sqrt(bestError);
  return result;
}

} // namespace meshskeleton
