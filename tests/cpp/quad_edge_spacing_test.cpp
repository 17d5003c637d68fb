// The two non-uniform spacings of the points on layout edges: a graded curve
// (curve_grading.hpp) and a distance size field (size_field.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "quad/curve_grading.hpp"
#include "quad/size_field.hpp"
#include "quad_test_layouts.hpp"

namespace crossquad {
namespace {

// One edge that is the whole curve: the segments grow by exactly the ratio.
TEST(CurveGrading, OneEdgeGrowsByTheRatio) {
  GradedEdge e;
  e.graded = true;
  e.grading = {1.2, false};
  e.a = 0;
  e.b = e.curveLength = 2.0;
  const std::vector<double> s = gradedArcLengths(e, 10, 10, 2.0);
  ASSERT_EQ(s.size(), 11u);
  EXPECT_DOUBLE_EQ(s.front(), 0);
  EXPECT_DOUBLE_EQ(s.back(), 2.0);
  for (int k = 1; k < 10; ++k) EXPECT_NEAR((s[k + 1] - s[k]) / (s[k] - s[k - 1]), 1.2, 1e-9) << k;
  EXPECT_NEAR(gradedShare(e, 10), 10, 1e-9);
}

// An edge run from the curve's end (b < a): its points read from its own start, so the
// segments shrink along it. A bump grows to the middle and shrinks back.
TEST(CurveGrading, ReversedEdgeAndBump) {
  GradedEdge e;
  e.graded = true;
  e.grading = {1.1, false};
  e.a = 1.0;
  e.b = 0.0;
  e.curveLength = 1.0;
  const std::vector<double> s = gradedArcLengths(e, 8, 8, 1.0);
  for (int k = 1; k < 8; ++k) EXPECT_NEAR((s[k] - s[k - 1]) / (s[k + 1] - s[k]), 1.1, 1e-9);
  e.grading = {1.1, true};
  e.a = 0.0;
  e.b = 1.0;
  const std::vector<double> b = gradedArcLengths(e, 8, 8, 1.0);
  for (int k = 1; k < 4; ++k) EXPECT_NEAR((b[k + 1] - b[k]) / (b[k] - b[k - 1]), 1.1, 1e-9);
  EXPECT_NEAR(b[4], 0.5, 1e-12);
  for (int k = 5; k < 8; ++k) EXPECT_NEAR((b[k] - b[k - 1]) / (b[k + 1] - b[k]), 1.1, 1e-9);
}

// A curve split into two layout edges (the T-junction square's bottom, curve 0): the
// chain from the curve's start puts them at [0, 0.43] and [0.43, 1], shares adding up.
TEST(CurveGrading, EdgesOfASplitCurveAreChainedFromItsStart) {
  const BlockLayout layout = testing::tJunctionSquareLayout(0.43);
  std::vector<CurveGrading> byCurve(4);
  byCurve[0] = {1.15, false};
  std::vector<Eigen::Vector2d> start(4, Eigen::Vector2d(0, 0));
  start[0] = Eigen::Vector2d(1, 0);  // graded from the right end
  const std::vector<int> used(layout.edges.size(), 1);
  const std::vector<GradedEdge> g = gradedEdges(layout, used, byCurve, start);
  ASSERT_TRUE(g[0].graded && g[1].graded);
  EXPECT_NEAR(g[1].a, 0.57, 1e-12);  // (0.43, 0) -> (1, 0): its `from` is 0.57 from the curve's start
  EXPECT_NEAR(g[1].b, 0.0, 1e-12);
  EXPECT_NEAR(g[0].a, 1.0, 1e-12);
  EXPECT_NEAR(g[0].b, 0.57, 1e-12);
  EXPECT_NEAR(gradedShare(g[0], 20) + gradedShare(g[1], 20), 20, 1e-9);
  EXPECT_GT(gradedShare(g[1], 20), gradedShare(g[0], 20));  // finer near the start
  for (std::size_t e = 2; e < g.size(); ++e) EXPECT_FALSE(g[e].graded);
}

// The size field: a within distMin, linear to b at distMax; a segment along x = 0 and an
// edge leaving it: its points get coarser away from it, their count the integral.
TEST(SizeField, ThresholdAndEquidistribution) {
  DistanceSizeField f;
  f.segments = {{Eigen::Vector2d(0, -1), Eigen::Vector2d(0, 1)}};
  f.sizeMin = 0.01;
  f.sizeMax = 0.1;
  f.distMin = 0.1;
  f.distMax = 0.5;
  ASSERT_TRUE(f.active());
  EXPECT_DOUBLE_EQ(f.sizeAt(Eigen::Vector2d(0.05, 0)), 0.01);
  EXPECT_NEAR(f.sizeAt(Eigen::Vector2d(0.3, 0)), 0.055, 1e-12);
  EXPECT_DOUBLE_EQ(f.sizeAt(Eigen::Vector2d(2, 0)), 0.1);
  const std::vector<Eigen::Vector2d> edge{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)};
  const SizeFieldProfile p = sizeFieldProfile(edge, f);
  // Exactly: 0.1 / 0.01 + integral from 0.1 to 0.5 of 1 / (0.01 + 0.225 (x - 0.1)) + 0.5 / 0.1.
  const double expected = 10 + std::log(0.1 / 0.01) / 0.225 + 5;
  EXPECT_NEAR(p.total(), expected, 1e-3 * expected);
  const std::vector<double> s = equidistributedArcLengths(p, 20);
  for (int k = 1; k < 20; ++k) EXPECT_GE(s[k + 1] - s[k], s[k] - s[k - 1] - 1e-9) << k;
  EXPECT_NEAR(s[1], p.total() / 20 * 0.01, 1e-9);  // within distMin: one step of the count is 0.01 long per unit
  EXPECT_NEAR(s[20], 1.0, 1e-12);
}

}  // namespace
}  // namespace crossquad
