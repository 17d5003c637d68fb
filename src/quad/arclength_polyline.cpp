#include "quad/arclength_polyline.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crossquad {

ArclengthPolyline::ArclengthPolyline(const std::vector<Eigen::Vector2d>& points) : points_(points) {
  cumulative_.reserve(points.size());
  double s = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) s += (points[i] - points[i - 1]).norm();
    cumulative_.push_back(s);
  }
}

Eigen::Vector2d ArclengthPolyline::at(double s) const {
  if (points_.empty()) return Eigen::Vector2d::Zero();
  if (points_.size() == 1 || s <= 0) return points_.front();
  if (s >= length()) return points_.back();
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), s) -
                                                 cumulative_.begin());  // cumulative_[i - 1] <= s < cumulative_[i]
  const double span = cumulative_[i] - cumulative_[i - 1];
  const double t = span > 0 ? (s - cumulative_[i - 1]) / span : 0.0;
  return (1 - t) * points_[i - 1] + t * points_[i];
}

Eigen::Vector2d ArclengthPolyline::tangentAt(double s) const {
  if (points_.size() < 2 || s < 0 || s > length()) return Eigen::Vector2d::Zero();
  std::size_t i =
      static_cast<std::size_t>(std::upper_bound(cumulative_.begin(), cumulative_.end(), s) - cumulative_.begin());
  i = std::min(std::max<std::size_t>(i, 1), points_.size() - 1);
  // Zero-length segments (repeated points) have no direction: the next one that has.
  while (i + 1 < points_.size() && cumulative_[i] - cumulative_[i - 1] <= 0) ++i;
  const double span = cumulative_[i] - cumulative_[i - 1];
  return span > 0 ? Eigen::Vector2d((points_[i] - points_[i - 1]) / span) : Eigen::Vector2d::Zero();
}

double ArclengthPolyline::closestLength(const Eigen::Vector2d& p) const {
  if (points_.size() < 2) return 0;
  double best = std::numeric_limits<double>::infinity(), bestS = 0;
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const Eigen::Vector2d ab = points_[i + 1] - points_[i];
    const double l2 = ab.squaredNorm();
    const double t = l2 > 0 ? std::clamp((p - points_[i]).dot(ab) / l2, 0.0, 1.0) : 0.0;
    const double d = (p - (points_[i] + t * ab)).squaredNorm();
    if (d < best) {
      best = d;
      bestS = cumulative_[i] + t * (cumulative_[i + 1] - cumulative_[i]);
    }
  }
  return bestS;
}

double ArclengthPolyline::chordDeviation(double a, double b) const {
  if (a > b) std::swap(a, b);
  const Eigen::Vector2d p = at(a), q = at(b);
  const Eigen::Vector2d d = q - p;
  const double l2 = d.squaredNorm();
  double worst = 0;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (cumulative_[i] <= a || cumulative_[i] >= b) continue;
    const double t = l2 > 0 ? std::clamp((points_[i] - p).dot(d) / l2, 0.0, 1.0) : 0.0;
    worst = std::max(worst, (points_[i] - (p + t * d)).norm());
  }
  return worst;
}

std::vector<double> ArclengthPolyline::sharpTurns(double degrees) const {
  std::vector<double> out;
  const double cosLimit = std::cos(degrees * 3.14159265358979323846 / 180);
  for (std::size_t i = 1; i + 1 < points_.size(); ++i) {
    const Eigen::Vector2d a = points_[i] - points_[i - 1], b = points_[i + 1] - points_[i];
    if (a.norm() > 0 && b.norm() > 0 && a.dot(b) < cosLimit * a.norm() * b.norm()) out.push_back(cumulative_[i]);
  }
  return out;
}

}  // namespace crossquad
