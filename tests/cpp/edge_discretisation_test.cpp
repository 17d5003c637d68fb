// discretiseEdges: points once per edge, snapped onto the exact curves by the caller's
// hook, and a snap that jumps to another part of the curve refused.
#include <gtest/gtest.h>

#include <cmath>

#include "quad/edge_discretisation.hpp"
#include "quad_test_layouts.hpp"

namespace crossquad {
namespace {

TEST(EdgeDiscretisation, SnapsOntoTheCurveButRefusesAJumpAcrossIt) {
  const BlockLayout layout = testing::unitSquareLayout();  // sides are curves 0..3
  const std::vector<int> segments(layout.edges.size(), 10);
  // A hook that moves every point of curve 0 (the bottom side, y = 0) by a tiny
  // sagitta, except the one at x = 0.5, which it sends across the square (as the
  // closest point of a whole curve can be, on the far side of a thin neck).
  int calls = 0;
  const SnapToCurves hook = [&](const std::vector<int>& curves, std::vector<Eigen::Vector2d>& points) {
    ++calls;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (curves[i] != 0) continue;
      if (std::abs(points[i].x() - 0.5) < 1e-9) points[i].y() = 0.9;
      else points[i].y() -= 1e-4;
    }
  };
  const EdgeDiscretisation d = discretiseEdges(layout, segments, hook);
  EXPECT_EQ(calls, 1);
  EXPECT_EQ(d.refusedSnaps, 1);
  int moved = 0, kept = 0;
  for (std::size_t v = 0; v < d.points.size(); ++v) {
    if (d.pointCurve[v] != 0) continue;
    if (std::abs(d.points[v].x() - 0.5) < 1e-9) {
      EXPECT_NEAR(d.points[v].y(), 0.0, 1e-12);  // refused: still on its chord
      ++kept;
    } else {
      EXPECT_NEAR(d.points[v].y(), -1e-4, 1e-12);  // the small snap is taken
      ++moved;
    }
  }
  EXPECT_EQ(kept, 1);
  EXPECT_EQ(moved, 8);  // the bottom side's 9 interior points but the refused one (the corners are on two curves: not snapped)
}

}  // namespace
}  // namespace crossquad
