#include "quad/corner_gradient.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crossquad {

std::array<CornerPiece, 4> quadCornersAround(const std::vector<Eigen::Vector2d>& x, const std::array<int, 4>& quad,
                                             int v) {
  std::array<CornerPiece, 4> out;
  for (int k = 0; k < 4; ++k) {
    const int at = quad[k], next = quad[(k + 1) % 4], prev = quad[(k + 3) % 4];
    const Eigen::Vector2d e1 = x[next] - x[at], e2 = x[prev] - x[at];
    const double l1 = e1.squaredNorm(), l2 = e2.squaredNorm();
    CornerPiece& c = out[k];
    c.gradient.setZero();
    if (!(l1 > 0) || !(l2 > 0)) continue;  // value 0, as quadScaledJacobian
    const double inv = 1.0 / std::sqrt(l1 * l2);
    const double s = (e1.x() * e2.y() - e1.y() * e2.x()) * inv;
    c.value = s;
    if (v != at && v != next && v != prev) continue;  // the opposite corner
    const Eigen::Vector2d d1 = Eigen::Vector2d(e2.y(), -e2.x()) * inv - (s / l1) * e1;
    const Eigen::Vector2d d2 = Eigen::Vector2d(-e1.y(), e1.x()) * inv - (s / l2) * e2;
    c.gradient = v == at ? Eigen::Vector2d(-(d1 + d2)) : v == next ? d1 : d2;
  }
  return out;
}

Eigen::Vector2d minimumNormInHull(const std::vector<Eigen::Vector2d>& points) {
  // In the plane the closest point of a polygon to the origin outside it is a vertex
  // or lies on an edge between two of the points: try each point and each pair, and
  // keep the smallest candidate d that is optimal, i.e. d . g >= |d|^2 for every
  // point g (the hull lies beyond the line through d normal to it). None is optimal
  // exactly when the origin is inside the hull.
  if (points.empty()) return Eigen::Vector2d::Zero();
  const double scale = [&] {
    double m = 0;
    for (const auto& g : points) m = std::max(m, g.squaredNorm());
    return m;
  }();
  if (!(scale > 0)) return Eigen::Vector2d::Zero();
  const double slack = 1e-12 * scale;
  Eigen::Vector2d best = Eigen::Vector2d::Zero();
  double bestNorm = std::numeric_limits<double>::infinity();
  auto consider = [&](const Eigen::Vector2d& d) {
    const double n = d.squaredNorm();
    if (!(n < bestNorm)) return;
    for (const auto& g : points)
      if (d.dot(g) < n - slack) return;
    best = d;
    bestNorm = n;
  };
  for (std::size_t i = 0; i < points.size(); ++i) {
    consider(points[i]);
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      const Eigen::Vector2d e = points[j] - points[i];
      const double ee = e.squaredNorm();
      if (!(ee > 0)) continue;
      const double t = -points[i].dot(e) / ee;
      if (t > 0 && t < 1) consider(points[i] + t * e);
    }
  }
  return std::isfinite(bestNorm) ? best : Eigen::Vector2d::Zero();
}

}  // namespace crossquad
