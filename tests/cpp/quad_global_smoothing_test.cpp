// The two passes of meshBlocks step 4b over the whole mesh: the minimum pass across
// block sides (SmoothingOptions::globalMinBelowScaledJacobian) and the sliding of curve
// vertices along their curve in the mean pass (slideAlongCurves). Each is compared
// with the same run without it, on the test layouts of quad_test_layouts.hpp. The
// worst-quad repair after them (step 4d, worst_quad_repair.hpp) is off here: it would
// lift the runs without the pass too (the slotted block's minimum to about 0.6), and
// it has tests of its own.
#include <gtest/gtest.h>

#include <cstdio>

#include "layout/polyline_distance.hpp"
#include "quad/quad_mesh.hpp"
#include "quad_test_layouts.hpp"

namespace crossquad {
namespace {

QuadMesh run(const BlockLayout& layout, bool minimumPass, bool slide) {
  QuadMeshOptions o;
  o.size = 0.1;
  o.smoothing.globalMinBelowScaledJacobian = minimumPass ? 0.95 : 0.0;
  o.smoothing.slideAlongCurves = slide;
  o.smoothing.worstQuadRepair.iterations = 0;
  return meshBlocks(layout, o);
}

TEST(GlobalSmoothing, SlidingAlongCurvesRaisesTheMeanAndKeepsVerticesOnTheirEdges) {
  // The 45-degree sector: its arc's grid lines meet the straight sides obliquely
  // unless the vertices on the sides may move along them (measured: mean 0.931 -> 0.977).
  const BlockLayout layout = testing::sectorLayout(45.0, 8);
  const QuadMesh fixed = run(layout, false, false), sliding = run(layout, false, true);
  std::printf("[figures] sector SJ mean %.4f fixed, %.4f sliding (%d vertices slid)\n",
              fixed.quality.scaledJacobian.mean, sliding.quality.scaledJacobian.mean, sliding.slidVertices);
  EXPECT_EQ(fixed.slidVertices, 0);
  EXPECT_GT(sliding.slidVertices, 0);
  EXPECT_GT(sliding.quality.scaledJacobian.mean, fixed.quality.scaledJacobian.mean + 0.02);
  EXPECT_GE(sliding.quality.scaledJacobian.min, fixed.quality.scaledJacobian.min - 1e-12);
  EXPECT_EQ(sliding.quality.inverted, 0);
  // Without a snap hook a slid vertex stays on its layout edge's polyline (the
  // background boundary); every vertex of a curve edge is on it.
  for (const CurveSegment& s : sliding.curveSegments)
    for (int v : s.vertices)
      EXPECT_LT(pointToPolyline(sliding.vertices[v], layout.edges[s.layoutEdge].polyline), 1e-12) << "vertex " << v;
}

TEST(GlobalSmoothing, MinimumPassRaisesTheMinimumAcrossBlockSides) {
  // The slotted block: its worst quads sit against block sides that the per-block
  // smoothing cannot move (measured: min 0.335 -> 0.407, p5 0.519 -> 0.650). Without
  // sliding along the curves: the per-block Winslow smoothing that slides its curve
  // vertices takes most of what this pass would gain.
  const BlockLayout layout = testing::slottedBlockLayout();
  const QuadMesh without = run(layout, false, false), with = run(layout, true, false);
  std::printf("[figures] slotted SJ min / p5 %.4f / %.4f without the minimum pass, %.4f / %.4f with it (%d moves)\n",
              without.quality.scaledJacobian.min, without.quality.scaledJacobian.p5, with.quality.scaledJacobian.min,
              with.quality.scaledJacobian.p5, with.globalMinMoves);
  EXPECT_EQ(without.globalMinMoves, 0);
  EXPECT_GT(with.globalMinMoves, 0);
  EXPECT_GT(with.quality.scaledJacobian.min, without.quality.scaledJacobian.min + 0.03);
  EXPECT_GT(with.quality.scaledJacobian.p5, without.quality.scaledJacobian.p5 + 0.1);
  EXPECT_EQ(with.quality.inverted, 0);
  EXPECT_TRUE(with.quality.conforming);
}

TEST(GlobalSmoothing, WinslowSlidingAlongTheCurvesUnshearsABentBand) {
  // The S-shaped band: arc length pairs points of its two long sides that are pi w
  // apart along the band at its middle, and with the sides fixed every smoothing keeps
  // that shear. Sliding the side vertices towards the feet of the grid lines (the
  // per-block Winslow smoothing, slideAlongCurves) takes it out.
  const BlockLayout layout = testing::sBandLayout(0.2, 24);
  const QuadMesh fixed = run(layout, true, false), sliding = run(layout, true, true);
  std::printf("[figures] S band SJ min %.4f / p5 %.4f fixed sides, %.4f / %.4f sliding (%d quads)\n",
              fixed.quality.scaledJacobian.min, fixed.quality.scaledJacobian.p5, sliding.quality.scaledJacobian.min,
              sliding.quality.scaledJacobian.p5, static_cast<int>(sliding.quads.size()));
  EXPECT_LT(fixed.quality.scaledJacobian.min, 0.5);
  EXPECT_GT(sliding.quality.scaledJacobian.min, 0.8);
  EXPECT_GT(sliding.quality.scaledJacobian.p5, fixed.quality.scaledJacobian.p5 + 0.2);
  EXPECT_EQ(sliding.quality.inverted, 0);
  EXPECT_TRUE(sliding.quality.conforming);
  EXPECT_TRUE(sliding.blockGrids[0].smoothed);
  // The side vertices stay on their sides, in order (no side segment reversed).
  for (const CurveSegment& s : sliding.curveSegments)
    for (int v : s.vertices)
      EXPECT_LT(pointToPolyline(sliding.vertices[v], layout.edges[s.layoutEdge].polyline), 1e-12) << "vertex " << v;
}

TEST(GlobalSmoothing, MeanPassStopsWhenASweepGainsLittle) {
  // globalStopMeanGain: the sweeps end once one raises the mean scaled Jacobian by
  // less than 5e-5; run to the sweep bound instead (0), the mean is barely higher
  // (measured on the disk: 11 sweeps, 0.98850, against 20, 0.98862).
  for (const BlockLayout& layout : {testing::diskLayout(1.0, 0.4, 6), testing::sectorLayout(45.0, 8)}) {
    QuadMeshOptions o;
    o.size = 0.1;
    const QuadMesh stopped = meshBlocks(layout, o);
    o.smoothing.globalStopMeanGain = 0;
    const QuadMesh full = meshBlocks(layout, o);
    std::printf("[figures] mean pass: %d sweeps, SJ mean %.5f; to the bound: %d sweeps, %.5f\n",
                stopped.globalSmoothingSweeps, stopped.quality.scaledJacobian.mean, full.globalSmoothingSweeps,
                full.quality.scaledJacobian.mean);
    EXPECT_LE(stopped.globalSmoothingSweeps, full.globalSmoothingSweeps);
    EXPECT_GT(stopped.quality.scaledJacobian.mean, full.quality.scaledJacobian.mean - 1e-3);
    EXPECT_EQ(stopped.quality.inverted, 0);
  }
}

TEST(GlobalSmoothing, SteepestAscentOfTheMinimumDoesAtLeastAsWellAsTheWorstCorner) {
  // The minimum optimiser's step along the smallest vector in the hull of the
  // gradients of the corners near the minimum, against its step along the worst
  // corner's gradient alone (optimiserActiveBand 0 leaves only that one). Measured:
  // 0.553 against 0.473 on the slotted block.
  const BlockLayout layout = testing::slottedBlockLayout();
  QuadMeshOptions o;
  o.size = 0.1;
  o.smoothing.worstQuadRepair.iterations = 0;
  const QuadMesh hull = meshBlocks(layout, o);
  o.smoothing.optimiserActiveBand = 0;
  const QuadMesh worst = meshBlocks(layout, o);
  std::printf(
      "[figures] slotted SJ min %.4f (%d minimum-pass moves) with the hull of the gradients, %.4f (%d) with "
      "the worst corner's\n",
      hull.quality.scaledJacobian.min, hull.globalMinMoves, worst.quality.scaledJacobian.min, worst.globalMinMoves);
  EXPECT_GT(hull.quality.scaledJacobian.min, worst.quality.scaledJacobian.min + 0.03);
  EXPECT_EQ(hull.quality.inverted, 0);
}

TEST(GlobalSmoothing, MinimumPassNeverLowersTheMinimum) {
  for (const BlockLayout& layout : {testing::diskLayout(1.0, 0.4, 6), testing::sectorLayout(45.0, 8),
                                    testing::slottedBlockLayout(), testing::lShapeLayout()}) {
    const QuadMesh without = run(layout, false, true), with = run(layout, true, true);
    EXPECT_GE(with.quality.scaledJacobian.min, without.quality.scaledJacobian.min - 1e-12);
    EXPECT_EQ(with.quads.size(), without.quads.size());
  }
}

}  // namespace
}  // namespace crossquad
