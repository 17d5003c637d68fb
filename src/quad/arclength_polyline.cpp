#include "quad/arclength_polyline.hpp"

#include <algorithm>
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

}  // namespace crossquad
