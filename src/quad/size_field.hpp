// A size field along the mesh ("sizeField" in the geometry JSON, Gmsh's Distance +
// Threshold fields): size sizeMin within distMin of the chosen curves, rising
// linearly to sizeMax at distMax, sizeMax beyond. Every layout edge is then cut by
// equidistribution of 1 / size along it: its target count is the integral of 1 / size
// over it (the interval assignment balances those), and its points sit at equal
// parts of that integral, so the block sides are graded and the transfinite
// interpolation carries the grading inside.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace crossquad {

struct DistanceSizeField {
  /// The chosen curves as segments (the background triangulation's edges along them).
  std::vector<std::array<Eigen::Vector2d, 2>> segments;
  double sizeMin = 0, sizeMax = 0, distMin = 0, distMax = 0;
  bool active() const { return !segments.empty() && sizeMin > 0 && sizeMax >= sizeMin && distMax > distMin; }
  /// The distance from p to the curves.
  double distance(const Eigen::Vector2d& p) const;
  double sizeAt(const Eigen::Vector2d& p) const;
};

/// Arc length and integral of 1 / size at samples along `polyline` (no step longer
/// than a quarter of sizeMin), both from its first point.
struct SizeFieldProfile {
  std::vector<double> arc, count;
  double total() const { return count.empty() ? 0 : count.back(); }
};
SizeFieldProfile sizeFieldProfile(const std::vector<Eigen::Vector2d>& polyline, const DistanceSizeField& field);

/// The n + 1 arc lengths (from the polyline's first point) at equal parts of the profile's integral.
std::vector<double> equidistributedArcLengths(const SizeFieldProfile& profile, int n);

}  // namespace crossquad
