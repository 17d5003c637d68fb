// Kinks of a curve's polyline: vertices where a polyline curve bends by less than a
// corner but more than its sampling does (an interface drawn as a polyline, a step of
// a coastline). A chord across one cuts it off, so the edge discretisation puts a
// mesh point on it where it can, and the smoothing does not slide that point away.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace crossquad {

/// A vertex where the polyline turns by at least kKinkTurnDeg (degrees), and its
/// neighbours by at most kKinkIsolation of that, is a kink; so are two neighbouring
/// vertices that turn so with the polyline straight on either side of the pair (a step
/// shorter than the sampling). A smooth bend's samples turn alike at neighbouring
/// vertices, and where a bend meets a straight piece one side of its last vertex turns.
inline constexpr double kKinkTurnDeg = 1.0;
inline constexpr double kKinkIsolation = 0.25;

struct PolylineKink {
  std::size_t index = 0;  ///< the polyline vertex
  double arcLength = 0;   ///< from the polyline's start
  double turnDeg = 0;
};

/// The kinks of `poly`, the sharpest first.
std::vector<PolylineKink> polylineKinks(const std::vector<Eigen::Vector2d>& poly);

}  // namespace crossquad
