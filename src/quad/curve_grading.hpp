// Grading along a curve ("grading": r or {"bump": r} in the geometry JSON): the points
// of its mesh edges spaced geometrically, neighbouring segments in ratio r from the
// curve's start (a bump: from both ends towards the middle).
//
// Geometric spacing is equidistribution against a linear size: with h(s) = 1 +
// (r^N - 1) s / L along a curve of length L cut into N segments, equal parts of the
// integral of 1 / h make segments whose lengths grow by exactly r from one to the
// next. A curve that separatrix ends split into several layout edges keeps that
// one size function: each edge [a, b] gets its points by equidistribution of 1 / h
// over [a, b] with its own count n_e, so the ratio inside it is (h(b) / h(a))^(1 /
// n_e), r when n_e is its share log_r(h(b) / h(a)) (the interval assignment's target),
// and the size is continuous across the split points. A bump uses h(s) = 1 +
// (r^(N/2) - 1) min(s, L - s) / (L / 2).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "layout/block_layout.hpp"

namespace crossquad {

struct CurveGrading {
  double ratio = 1;   ///< between neighbouring segments, from the start (1: uniform)
  bool bump = false;  ///< from both ends towards the middle
  bool graded() const { return ratio > 0 && ratio != 1; }
};

/// Where a layout edge lies on its graded curve.
struct GradedEdge {
  bool graded = false;
  CurveGrading grading;
  double a = 0, b = 0;     ///< arc positions of the edge's ends from the curve's start (a at `from`)
  double curveLength = 0;  ///< of the whole curve (its meshed layout edges)
};

/// Per layout edge (only edges with segments[e] > 0 on a graded curve are graded):
/// its place on its curve, the curve's edges chained from the node nearest
/// curveStart[c]. byCurve and curveStart are by curve index (missing: ungraded).
std::vector<GradedEdge> gradedEdges(const BlockLayout& layout, const std::vector<int>& segments,
                                    const std::vector<CurveGrading>& byCurve,
                                    const std::vector<Eigen::Vector2d>& curveStart);

/// The arc lengths, from the edge's `from` end, of its n + 1 points (0 and its
/// polyline length `length` included) when its curve has N segments in all.
std::vector<double> gradedArcLengths(const GradedEdge& edge, int n, int curveSegments, double length);

/// The edge's share of a curve of N segments: the integral of 1 / h over [a, b] in
/// segments (the interval assignment's target for it).
double gradedShare(const GradedEdge& edge, double curveSegments);

}  // namespace crossquad
