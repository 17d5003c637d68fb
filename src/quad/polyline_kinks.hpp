// Kinks of a curve's polyline: vertices where a polyline curve bends by less than a
// corner but more than its sampling does (an interface drawn as a polyline, a step of
// a coastline, a joint of two svg segments). A chord across one cuts it off, so the
// edge discretisation puts a mesh point on it where it can, and the smoothing does
// not slide that point away.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace crossquad {

/// A kink turns the polyline by at least this (degrees).
inline constexpr double kKinkTurnDeg = 1.0;
/// Without known kinks: a vertex turning by at least kKinkTurnDeg whose neighbours
/// turn by at most kKinkIsolation of that is a kink; so are two neighbouring vertices
/// that turn so with the polyline straight on either side of the pair (a step shorter
/// than the sampling). A smooth bend's samples turn alike at neighbouring vertices.
inline constexpr double kKinkIsolation = 0.25;

/// The points where the caller's exact curves bend without a corner (the knots of
/// their smooth pieces: polyline vertices, joints of svg segments), which the
/// background triangulation keeps as boundary vertices. With them, a polyline vertex
/// is a kink only at one of them: the samples of an arc that a refinement split at
/// their midpoints look isolated too.
class KnownKinks {
 public:
  explicit KnownKinks(std::vector<Eigen::Vector2d> points);
  /// True when a known kink is within `tol` of p.
  bool contains(const Eigen::Vector2d& p, double tol) const;
  bool empty() const { return points_.empty(); }

 private:
  std::vector<Eigen::Vector2d> points_;  ///< sorted by x
};

struct PolylineKink {
  std::size_t index = 0;  ///< the polyline vertex
  double arcLength = 0;   ///< from the polyline's start
  double turnDeg = 0;
};

/// The kinks of `poly`, the sharpest first: at the `known` kinks when given, else
/// found from the turns (see kKinkIsolation).
std::vector<PolylineKink> polylineKinks(const std::vector<Eigen::Vector2d>& poly, const KnownKinks* known = nullptr);

}  // namespace crossquad
