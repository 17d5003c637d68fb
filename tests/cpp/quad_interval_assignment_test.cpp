// Interval assignment and its LP solver.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "quad/bounded_simplex.hpp"
#include "quad/interval_assignment.hpp"
#include "quad_test_layouts.hpp"

namespace crossquad {
namespace {

using testing::LayoutBuilder;

TEST(QuadSimplex, SolvesASmallBoundedProgram) {
  // max x + y s.t. x + 2y <= 4, 3x + y <= 6, 0 <= x <= 1.5, y >= 0  -> x = 1.5, y = 1.25
  LinearProgram lp;
  lp.columns = 2;
  lp.cost = {-1, -1};
  lp.lower = {0, 0};
  lp.upper = {1.5, LinearProgram::infinity};
  lp.rows = {{{0, 1}, {1, 2}}, {{0, 3}, {1, 1}}};
  lp.sense = {RowSense::LessEqual, RowSense::LessEqual};
  lp.rhs = {4, 6};
  const LpResult r = solveLinearProgram(lp);
  ASSERT_EQ(r.status, LpStatus::Optimal);
  EXPECT_NEAR(r.x[0], 1.5, 1e-9);
  EXPECT_NEAR(r.x[1], 1.25, 1e-9);
  EXPECT_NEAR(r.objective, -2.75, 1e-9);
}

TEST(QuadSimplex, DetectsInfeasibility) {
  LinearProgram lp;
  lp.columns = 2;
  lp.cost = {1, 1};
  lp.lower = {1, 1};
  lp.upper = {LinearProgram::infinity, LinearProgram::infinity};
  lp.rows = {{{0, 1}, {1, 1}}};
  lp.sense = {RowSense::Equal};
  lp.rhs = {1};  // x + y = 1 with x, y >= 1
  EXPECT_EQ(solveLinearProgram(lp).status, LpStatus::Infeasible);
}

TEST(QuadIntervals, UnitSquareGetsTenByTen) {
  IntervalAssignmentOptions o;
  o.size = 0.1;
  const IntervalAssignment a = assignIntervals(testing::unitSquareLayout(), o);
  EXPECT_EQ(a.edgeSegments, (std::vector<int>{10, 10, 10, 10}));
  EXPECT_NEAR(a.objective, 0, 1e-9);
  EXPECT_TRUE(a.warnings.empty());
}

TEST(QuadIntervals, TJunctionIsBalancedAndOptimal) {
  IntervalAssignmentOptions o;
  o.size = 0.1;
  const BlockLayout layout = testing::tJunctionSquareLayout(0.43);
  const IntervalAssignment a = assignIntervals(layout, o);
  for (int b = 0; b < static_cast<int>(layout.blocks.size()); ++b) {
    const std::vector<int> t = blockSideTotals(layout, b, a.edgeSegments);
    EXPECT_EQ(t[0], t[2]) << "block " << b;
    EXPECT_EQ(t[1], t[3]) << "block " << b;
  }
  // Bottom edges 4.3 and 5.7 segments long, the blocks above 10: 4 + 6 = 10 is exact.
  EXPECT_EQ(a.edgeSegments[0], 4);
  EXPECT_EQ(a.edgeSegments[1], 6);
  EXPECT_EQ(blockSideTotals(layout, 2, a.edgeSegments)[0], 10);
}

TEST(QuadIntervals, SideOfSeveralEdgesNeedsBranching) {
  // Block A: side 0 = e0 + e1, side 2 = e2; block B ties e0 = e1 (combinatorial
  // layout). Targets 2.5, 2.5 and 5.2: the relaxation is fractional (the constraint
  // matrix is not totally unimodular), the integer optimum is {3, 3, 6}
  // (cost 0.2 + 0.2 + 0.8 / 5.2 = 0.554 against 0.631 for {2, 2, 4}).
  LayoutBuilder lb;
  auto segment = [&](double y, double length) { return lb.line(lb.node(0, y), lb.node(length, y)); };
  const int e0 = segment(0, 0.25), e1 = segment(1, 0.25), e2 = segment(2, 0.52);
  const int e3 = segment(3, 0.1), e4 = segment(4, 0.1), e5 = segment(5, 0.1), e6 = segment(6, 0.1);
  lb.blockUnchecked(0, {0, 1, 2, 3}, {{e0, e1}, {e3}, {e2}, {e4}});
  lb.blockUnchecked(0, {0, 1, 2, 3}, {{e0}, {e5}, {e1}, {e6}});
  IntervalAssignmentOptions o;
  o.size = 0.1;
  const IntervalAssignment r = assignIntervals(lb.layout, o);
  EXPECT_EQ(r.edgeSegments[e0], 3);
  EXPECT_EQ(r.edgeSegments[e1], 3);
  EXPECT_EQ(r.edgeSegments[e2], 6);
  EXPECT_NEAR(r.objective, 0.25 + 0.25 + 0.64 + 0, 1e-9);
  EXPECT_GT(r.branchNodes, 1);
}

TEST(QuadIntervals, ThreeSidedBlockGetsEvenMatchedCounts) {
  IntervalAssignmentOptions o;
  o.size = 0.1;
  const BlockLayout layout = testing::sectorLayout(45.0);
  const IntervalAssignment a = assignIntervals(layout, o);
  const std::vector<int> t = blockSideTotals(layout, 0, a.edgeSegments);
  const auto& s = a.spokeSegments[0];
  EXPECT_EQ((t[0] + t[1] + t[2]) % 2, 0);
  EXPECT_EQ(t[0], s[1] + s[2]);
  EXPECT_EQ(t[1], s[2] + s[0]);
  EXPECT_EQ(t[2], s[0] + s[1]);
  for (int k : s) EXPECT_GE(k, 1);
}

TEST(QuadIntervals, InfeasibleLayoutThrowsNamingTheBlocks) {
  IntervalAssignmentOptions o;
  o.size = 0.1;
  try {
    assignIntervals(testing::infeasibleLayout(), o);
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("infeasible"), std::string::npos) << what;
    EXPECT_NE(what.find("blocks 0"), std::string::npos) << what;
    EXPECT_NE(what.find("1 (domain 0)"), std::string::npos) << what;
  }
}

TEST(QuadIntervals, BadSizeIsRejected) {
  IntervalAssignmentOptions o;
  o.size = 0;
  EXPECT_THROW(assignIntervals(testing::unitSquareLayout(), o), std::invalid_argument);
}

TEST(QuadIntervals, CurveSizeIsHonouredOrReported) {
  // Size 0.05 asked on the bottom of the unit square: the top must follow (20), the
  // top then misses its own target (10) and is reported; the sides keep 10.
  IntervalAssignmentOptions o;
  o.size = 0.1;
  o.curveSizes = {0.05, 0, 0, 0};
  const IntervalAssignment a = assignIntervals(testing::unitSquareLayout(), o);
  EXPECT_EQ(a.edgeSegments[0], a.edgeSegments[2]);
  EXPECT_EQ(a.edgeSegments[1], 10);
  EXPECT_EQ(a.edgeSegments[3], 10);
  EXPECT_FALSE(a.warnings.empty());
  // A per-domain size on a disk (one domain) is honoured by the chords it controls.
  IntervalAssignmentOptions d;
  d.size = 0.1;
  d.domainSizes = {0.05};
  const IntervalAssignment ad = assignIntervals(testing::unitSquareLayout(), d);
  EXPECT_EQ(ad.edgeSegments, (std::vector<int>{20, 20, 20, 20}));
}

// Issue 20 item 1: a fixed count on a whole curve split into several layout edges
// (the bottom of the T-junction square is two edges, its right side three) is a row
// sum(edges) = N: kept exactly, shared among the edges by length, the blocks balanced.
TEST(QuadIntervals, FixedCurveCountsAreKeptOverTheirEdges) {
  IntervalAssignmentOptions o;
  o.size = 0.1;
  o.curveSegments = {7, 12, 0, 0};
  const BlockLayout layout = testing::tJunctionSquareLayout(0.43);
  const IntervalAssignment a = assignIntervals(layout, o);
  EXPECT_EQ(a.edgeSegments[0] + a.edgeSegments[1], 7);
  EXPECT_EQ(a.edgeSegments[0], 3);  // 0.43 of 7: 3 + 4
  int right = 0;
  for (std::size_t e = 0; e < layout.edges.size(); ++e)
    if (layout.edges[e].curve == 1) right += a.edgeSegments[e];
  EXPECT_EQ(right, 12);
  for (int b = 0; b < static_cast<int>(layout.blocks.size()); ++b) {
    const std::vector<int> t = blockSideTotals(layout, b, a.edgeSegments);
    EXPECT_EQ(t[0], t[2]) << "block " << b;
    EXPECT_EQ(t[1], t[3]) << "block " << b;
  }
}

// The top of that square is tied to its bottom through every block (all grids): 7 and
// 6 cannot both hold. The error names both curves and the blocks that tie them.
TEST(QuadIntervals, ConflictingFixedCountsNameTheCurves) {
  IntervalAssignmentOptions o;
  o.size = 0.1;
  o.curveSegments = {7, 0, 6, 0};
  const BlockLayout layout = testing::tJunctionSquareLayout(0.43);
  try {
    assignIntervals(layout, o);
    FAIL() << "7 on the bottom and 6 on the top were both accepted";
  } catch (const IntervalInfeasible& e) {
    EXPECT_NE(std::string(e.what()).find("keep the segment counts asked for curve #0 (7), curve #2 (6)"),
              std::string::npos)
        << e.what();
    EXPECT_FALSE(e.blocks.empty());
  }
}

}  // namespace
}  // namespace crossquad
