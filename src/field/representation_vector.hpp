// The representation vector of a cross (paper section 2.1, Fig. 2): a cross of angle
// t (its four branches t + k pi/2) is encoded as u = (cos 4t, sin 4t), which is the
// same for all four branches and for the tangent and the normal of a curve, so a
// boundary imposes one well-defined vector. Rotating the domain by a rotates every
// representation vector by 4a.
#pragma once

#include <array>
#include <cmath>

#include <Eigen/Core>

namespace crossquad {

/// (cos 4t, sin 4t) for a cross with a branch at angle t (radians).
inline Eigen::Vector2d representationFromAngle(double t) { return {std::cos(4.0 * t), std::sin(4.0 * t)}; }

/// Representation vector of the cross containing direction d (any length > 0, any
/// sign): (cos 4t, sin 4t) with t = atan2(d).
inline Eigen::Vector2d representationFromDirection(const Eigen::Vector2d& d) {
  return representationFromAngle(std::atan2(d.y(), d.x()));
}

/// The branch angle in [-pi/4, pi/4] of the cross encoded by u (u != 0).
inline double crossAngle(const Eigen::Vector2d& u) { return std::atan2(u.y(), u.x()) / 4.0; }

/// The four unit branches of the cross encoded by u (u != 0), counter-clockwise from
/// the branch at crossAngle(u).
inline std::array<Eigen::Vector2d, 4> crossDirections(const Eigen::Vector2d& u) {
  const double t = crossAngle(u);
  std::array<Eigen::Vector2d, 4> out;
  for (int k = 0; k < 4; ++k) {
    const double a = t + k * 0.5 * 3.14159265358979323846;
    out[k] = {std::cos(a), std::sin(a)};
  }
  return out;
}

/// perp(v): v rotated by +90 degrees.
inline Eigen::Vector2d perp(const Eigen::Vector2d& v) { return {-v.y(), v.x()}; }

/// Signed angle from a to b in (-pi, pi] (atan2 of cross and dot). Exactly
/// antisymmetric except when a and b are exactly opposite (cross == 0, dot < 0),
/// where it returns +pi both ways; callers that need a consistent orientation there
/// (singularities.cpp) break the tie themselves.
inline double signedAngle(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

/// x reduced to (-pi, pi].
inline double reduceAngle(double x) {
  const double twoPi = 2.0 * 3.14159265358979323846;
  double r = std::fmod(x, twoPi);
  if (r <= -0.5 * twoPi) r += twoPi;
  if (r > 0.5 * twoPi) r -= twoPi;
  return r;
}

}  // namespace crossquad
