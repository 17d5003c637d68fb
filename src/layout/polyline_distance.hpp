// Distances between a point or a polyline and a polyline, shared by the layout's
// clean-up rules (twin separatrices, duplicate edges, repair lines along a line) and
// the quad smoothing (curve vertices sliding along their layout edge).
#pragma once

#include <algorithm>
#include <vector>

#include <Eigen/Core>

namespace crossquad {

/// The point of the segment [a, b] closest to p (a when the segment has length 0).
inline Eigen::Vector2d closestOnSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

/// The distance from p to the polyline q (to its single point if it has one).
inline double pointToPolyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& q) {
  double best = q.empty() ? 1e300 : (p - q.front()).norm();
  for (std::size_t i = 0; i + 1 < q.size(); ++i)
    best = std::min(best, (p - closestOnSegment(p, q[i], q[i + 1])).norm());
  return best;
}

/// The largest distance from a point of `a` to the polyline `b` (one-sided Hausdorff).
inline double polylineDistance(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double worst = 0;
  for (const Eigen::Vector2d& p : a) worst = std::max(worst, pointToPolyline(p, b));
  return worst;
}

}  // namespace crossquad
