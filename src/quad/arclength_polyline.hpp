// A polyline measured by arc length: the point at a given length along it, and the
// length at which it comes closest to a point. What a vertex sliding along a curve
// needs (the sliding Winslow smoothing, winslow_sliding.hpp): its position is one
// number, kept between its neighbours' along the curve, so it cannot pass them.
#pragma once

#include <vector>

#include <Eigen/Core>

namespace crossquad {

class ArclengthPolyline {
 public:
  /// `points` must outlive this object (it is not copied).
  explicit ArclengthPolyline(const std::vector<Eigen::Vector2d>& points);

  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  double length() const { return cumulative_.empty() ? 0.0 : cumulative_.back(); }
  /// The point at arc length s (clamped to [0, length()]).
  Eigen::Vector2d at(double s) const;
  /// The unit direction of the segment that contains arc length s (zero past either
  /// end: a point there cannot move further): d at(s) / ds, for a gradient along it.
  Eigen::Vector2d tangentAt(double s) const;
  /// The arc length of the point of the polyline closest to p (the first such point).
  double closestLength(const Eigen::Vector2d& p) const;
  /// How far the polyline between arc lengths a and b strays from the chord joining
  /// its points there (the largest distance of its vertices in between).
  double chordDeviation(double a, double b) const;
  /// The arc lengths of the inner vertices where the polyline turns by more than
  /// `degrees` (a step of a stepped outline, a kink below the corner threshold).
  std::vector<double> sharpTurns(double degrees) const;

 private:
  const std::vector<Eigen::Vector2d>& points_;
  std::vector<double> cumulative_;  ///< arc length at each point
};

}  // namespace crossquad
