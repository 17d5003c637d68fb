#include "quad/size_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crossquad {

double DistanceSizeField::distance(const Eigen::Vector2d& p) const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : segments) {
    const Eigen::Vector2d d = s[1] - s[0];
    const double len2 = d.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - s[0]).dot(d) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (s[0] + t * d - p).squaredNorm());
  }
  return std::sqrt(best);
}

double DistanceSizeField::sizeAt(const Eigen::Vector2d& p) const {
  const double d = distance(p);
  if (d <= distMin) return sizeMin;
  if (d >= distMax) return sizeMax;
  return sizeMin + (sizeMax - sizeMin) * (d - distMin) / (distMax - distMin);
}

SizeFieldProfile sizeFieldProfile(const std::vector<Eigen::Vector2d>& polyline, const DistanceSizeField& field) {
  SizeFieldProfile p;
  p.arc.push_back(0);
  p.count.push_back(0);
  const double step = field.sizeMin / 4;
  double prevSize = field.sizeAt(polyline.front());
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Eigen::Vector2d a = polyline[i], b = polyline[i + 1];
    const double len = (b - a).norm();
    const int pieces = std::max(1, static_cast<int>(std::ceil(len / step)));
    for (int k = 1; k <= pieces; ++k) {
      const double t = static_cast<double>(k) / pieces;
      const double size = field.sizeAt(a + t * (b - a));
      // The trapezoidal rule on 1 / size.
      p.count.push_back(p.count.back() + 0.5 * (1 / prevSize + 1 / size) * len / pieces);
      p.arc.push_back(p.arc.back() + len / pieces);
      prevSize = size;
    }
  }
  return p;
}

std::vector<double> equidistributedArcLengths(const SizeFieldProfile& profile, int n) {
  std::vector<double> s(n + 1, 0.0);
  const double total = profile.total();
  std::size_t j = 1;
  for (int k = 1; k < n; ++k) {
    const double target = total * k / n;
    while (j + 1 < profile.count.size() && profile.count[j] < target) ++j;
    const double c0 = profile.count[j - 1], c1 = profile.count[j];
    const double t = c1 > c0 ? (target - c0) / (c1 - c0) : 0.0;
    s[k] = profile.arc[j - 1] + t * (profile.arc[j] - profile.arc[j - 1]);
  }
  s[n] = profile.arc.back();
  return s;
}

}  // namespace crossquad
