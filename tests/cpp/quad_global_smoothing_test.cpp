// The two passes of meshBlocks step 4b over the whole mesh: the minimum pass across
// block sides (SmoothingOptions::globalMinBelowScaledJacobian) and the sliding of curve
// vertices along their curve in the mean pass (slideAlongCurves). Each is compared
// with the same run without it, on the test layouts of quad_test_layouts.hpp.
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
  // smoothing cannot move (measured: min 0.498 -> 0.564, p5 0.543 -> 0.712).
  const BlockLayout layout = testing::slottedBlockLayout();
  const QuadMesh without = run(layout, false, true), with = run(layout, true, true);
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
