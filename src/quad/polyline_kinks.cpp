#include "quad/polyline_kinks.hpp"

#include <algorithm>
#include <cmath>

namespace crossquad {

KnownKinks::KnownKinks(std::vector<Eigen::Vector2d> points) : points_(std::move(points)) {
  std::sort(points_.begin(), points_.end(),
            [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() < b.x(); });
}

bool KnownKinks::contains(const Eigen::Vector2d& p, double tol) const {
  auto it = std::lower_bound(points_.begin(), points_.end(), p.x() - tol,
                             [](const Eigen::Vector2d& a, double x) { return a.x() < x; });
  for (; it != points_.end() && it->x() <= p.x() + tol; ++it)
    if ((*it - p).norm() <= tol) return true;
  return false;
}

std::vector<PolylineKink> polylineKinks(const std::vector<Eigen::Vector2d>& poly, const KnownKinks* known) {
  const std::size_t m = poly.size();
  if (m < 3) return {};
  std::vector<double> turn(m, 0.0), at(m, 0.0);
  Eigen::Vector2d lo = poly.front(), hi = lo;
  for (std::size_t i = 1; i < m; ++i) {
    at[i] = at[i - 1] + (poly[i] - poly[i - 1]).norm();
    lo = lo.cwiseMin(poly[i]);
    hi = hi.cwiseMax(poly[i]);
  }
  // Segments shorter than this (near-duplicate vertices) turn at random: no kink there.
  const double tiny = 1e-9 * at[m - 1];
  for (std::size_t i = 1; i + 1 < m; ++i) {
    const Eigen::Vector2d u = poly[i] - poly[i - 1], v = poly[i + 1] - poly[i];
    if (u.norm() > tiny && v.norm() > tiny)
      turn[i] = std::abs(std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v))) * 180 / 3.14159265358979323846;
  }
  // Straight just before i (after j): the turn there is small against i's (j's).
  auto straightBefore = [&](std::size_t i) { return turn[i - 1] <= kKinkIsolation * turn[i]; };
  auto straightAfter = [&](std::size_t j) { return turn[j + 1] <= kKinkIsolation * turn[j]; };
  const double tol = 1e-9 * std::max(1e-300, (hi - lo).norm());
  std::vector<PolylineKink> kinks;
  for (std::size_t i = 1; i + 1 < m; ++i) {
    if (turn[i] < kKinkTurnDeg) continue;
    bool kink;
    if (known) {
      kink = known->contains(poly[i], tol);
    } else {
      const bool alone = straightBefore(i) && straightAfter(i);
      const bool firstOfPair = i + 2 < m && turn[i + 1] >= kKinkTurnDeg && straightBefore(i) && straightAfter(i + 1);
      const bool secondOfPair = i >= 2 && turn[i - 1] >= kKinkTurnDeg && straightBefore(i - 1) && straightAfter(i);
      kink = alone || firstOfPair || secondOfPair;
    }
    if (kink) kinks.push_back({i, at[i], turn[i]});
  }
  std::sort(kinks.begin(), kinks.end(),
            [](const PolylineKink& a, const PolylineKink& b) { return a.turnDeg > b.turnDeg; });
  return kinks;
}

}  // namespace crossquad
