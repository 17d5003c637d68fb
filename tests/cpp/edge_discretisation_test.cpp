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
      if (std::abs(points[i].x() - 0.5) < 1e-9)
        points[i].y() = 0.9;
      else
        points[i].y() -= 1e-4;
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
  EXPECT_EQ(moved,
            8);  // the bottom side's 9 interior points but the refused one (the corners are on two curves: not snapped)
}

// The bottom side of the unit square bent 4.6 degrees at (0.55, -0.02), below any
// corner angle, its two straight pieces sampled every 0.05: uniform in arc length, no
// point of 4 segments falls on the kink and the chord from 0.5 to 0.75 cuts it off.
BlockLayout squareWithKinkedBottom(int curve) {
  BlockLayout layout = testing::unitSquareLayout();
  std::vector<Eigen::Vector2d> bottom;
  const Eigen::Vector2d kink(0.55, -0.02);
  for (int i = 0; i <= 11; ++i) bottom.push_back(kink * i / 11.0);
  for (int i = 1; i <= 9; ++i) bottom.push_back(kink + (Eigen::Vector2d(1, 0) - kink) * i / 9.0);
  layout.edges[0].polyline = bottom;
  layout.edges[0].curve = curve;
  return layout;
}

int pointsAt(const EdgeDiscretisation& d, int edge, const Eigen::Vector2d& p) {
  int n = 0;
  for (int v : d.edgeVertices[edge]) n += (d.points[v] - p).norm() < 1e-12;
  return n;
}

TEST(EdgeDiscretisation, APointOfACurveEdgeIsPutOnAKinkOfItsPolyline) {
  const std::vector<int> segments(4, 4);
  const Eigen::Vector2d kink(0.55, -0.02);
  const EdgeDiscretisation onCurve = discretiseEdges(squareWithKinkedBottom(0), segments);
  EXPECT_EQ(pointsAt(onCurve, 0, kink), 1);
  ASSERT_EQ(onCurve.edgeVertices[0].size(), 5u);
  for (std::size_t k = 1; k < 5; ++k)  // still in order along the side
    EXPECT_GT(onCurve.points[onCurve.edgeVertices[0][k]].x(), onCurve.points[onCurve.edgeVertices[0][k - 1]].x());
  // A line (no curve) keeps its uniform points: its polyline is a traced field line,
  // whose vertices are steps of the tracer.
  const EdgeDiscretisation line = discretiseEdges(squareWithKinkedBottom(-1), segments);
  EXPECT_EQ(pointsAt(line, 0, kink), 0);
}

TEST(EdgeDiscretisation, WithKnownKinksOnlyThoseArePinned) {
  // The front end gives its curves' knots: a bend of the polyline that is not one
  // (an arc's sample between two refinement midpoints looks as isolated) keeps the
  // uniform points; the same bend given as a knot gets its point.
  const std::vector<int> segments(4, 4);
  const Eigen::Vector2d kink(0.55, -0.02);
  const KnownKinks elsewhere({Eigen::Vector2d(0.3, 0.7)});
  EXPECT_EQ(pointsAt(discretiseEdges(squareWithKinkedBottom(0), segments, {}, &elsewhere), 0, kink), 0);
  const KnownKinks there({Eigen::Vector2d(0.3, 0.7), kink});
  EXPECT_EQ(pointsAt(discretiseEdges(squareWithKinkedBottom(0), segments, {}, &there), 0, kink), 1);
}

}  // namespace
}  // namespace crossquad
