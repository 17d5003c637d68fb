// The 2D primitives of the layout stage (layout/) and the mirror unfolding
// (symmetry/), in one place: the cross product (orientation of two vectors), the
// turning angle between two directions, the length of a polyline, the signed area of
// a polygon and whether it contains a point, degrees and radians. Plain floating
// point in the order written here; the tolerances that absorb its rounding are in
// layout_tolerances.hpp.
//
// In a namespace of their own (crossquad::plane) so that a file of another stage
// that defines its own kPi or cross2 can include the layout headers.
#pragma once

#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace crossquad::plane {

inline constexpr double kPi = 3.14159265358979323846;

inline double degrees(double radians) { return radians * 180 / kPi; }
inline double radians(double degrees) { return degrees * kPi / 180; }

/// a x b: positive when b points to the left of a (counter-clockwise turn).
inline double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The signed angle from direction a to direction b, in (-pi, pi] (radians,
/// counter-clockwise positive).
inline double turnAngle(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(cross2(a, b), a.dot(b));
}

/// Where the lines a0 + t r and b0 + u s meet: false when they are parallel within
/// `parallel` (|r x s| <= parallel |r| |s|), else the parameters t and u of the
/// meeting point (the segments [a0, a0 + r] and [b0, b0 + s] cross when both are in [0, 1]).
inline bool lineIntersection(const Eigen::Vector2d& a0, const Eigen::Vector2d& r, const Eigen::Vector2d& b0,
                             const Eigen::Vector2d& s, double parallel, double& t, double& u) {
  const double den = cross2(r, s);
  if (std::abs(den) <= parallel * r.norm() * s.norm()) return false;
  t = cross2(b0 - a0, s) / den;
  u = cross2(b0 - a0, r) / den;
  return true;
}

/// Arc length of a polyline (0 for fewer than two points).
inline double polylineLength(const std::vector<Eigen::Vector2d>& p) {
  double s = 0;
  for (std::size_t i = 1; i < p.size(); ++i) s += (p[i] - p[i - 1]).norm();
  return s;
}

/// Signed area of a closed polygon (the shoelace formula): positive when it runs
/// counter-clockwise, 0 for an empty one.
inline double signedArea(const std::vector<Eigen::Vector2d>& polygon) {
  double area = 0;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
    area += 0.5 * cross2(polygon[j], polygon[i]);
  return area;
}

/// Whether the segments [a, b] and [c, d] cross at one point inside both (touching
/// at an end, or collinear overlap, is no crossing).
inline bool segmentsCrossProperly(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                                  const Eigen::Vector2d& d) {
  const double d1 = cross2(d - c, a - c), d2 = cross2(d - c, b - c);
  const double d3 = cross2(b - a, c - a), d4 = cross2(b - a, d - a);
  return d1 * d2 < 0 && d3 * d4 < 0;
}

/// Whether p lies inside the closed polygon (even-odd rule, by a ray in +x).
inline bool pointInPolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon) {
  bool in = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const Eigen::Vector2d &a = polygon[i], &b = polygon[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (x > p.x()) in = !in;
    }
  }
  return in;
}

}  // namespace crossquad::plane
