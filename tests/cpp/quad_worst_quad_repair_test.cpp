// The worst-quad repair (meshBlocks step 4d, worst_quad_repair.hpp) and the chains its
// curve vertices slide along (sliding_chains.hpp): each compared with the same run
// without it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "layout/polyline_distance.hpp"
#include "quad/quad_mesh.hpp"
#include "quad_test_layouts.hpp"

namespace crossquad {
namespace {

QuadMesh run(const BlockLayout& layout, bool repair, bool slideEnds = true) {
  QuadMeshOptions o;
  o.size = 0.1;
  if (!repair) o.smoothing.worstQuadRepair.iterations = 0;
  o.smoothing.worstQuadRepair.slideSeparatrixEnds = slideEnds;
  return meshBlocks(layout, o);
}

/// [0,4] x [0,1] cut by a separatrix from (0.5, 0) to (3.5, 1): it meets the bottom and
/// the top at 18 degrees, so the two blocks' corners there are 18 and 162 degrees
/// whatever their interiors do, unless its ends slide along the boundary.
BlockLayout obliqueSeparatrixLayout() {
  using K = LayoutNodeKind;
  testing::LayoutBuilder lb;
  const int p00 = lb.node(0, 0), pb = lb.node(0.5, 0, K::BoundaryEnd), p40 = lb.node(4, 0);
  const int p41 = lb.node(4, 1), pt = lb.node(3.5, 1, K::BoundaryEnd), p01 = lb.node(0, 1);
  // curves: 0 bottom, 1 right, 2 top, 3 left
  const int b0 = lb.line(p00, pb, 0), b1 = lb.line(pb, p40, 0), r = lb.line(p40, p41, 1);
  const int t0 = lb.line(p41, pt, 2), t1 = lb.line(pt, p01, 2), l = lb.line(p01, p00, 3);
  const int s = lb.line(pb, pt);
  lb.block(0, {p00, pb, pt, p01}, {{b0}, {s}, {t1}, {l}});
  lb.block(0, {pb, p40, p41, pt}, {{b1}, {r}, {t0}, {s}});
  return lb.layout;
}

void expectOnTheirEdges(const QuadMesh& m, const BlockLayout& layout) {
  for (const CurveSegment& s : m.curveSegments)
    for (int v : s.vertices) {
      // A vertex that slid along a chain lies on the curve's chain, which is the
      // union of the curve's edges: on one of them.
      double d = 1e300;
      for (const LayoutEdge& e : layout.edges)
        if (e.curve == s.curve) d = std::min(d, pointToPolyline(m.vertices[v], e.polyline));
      EXPECT_LT(d, 1e-12) << "vertex " << v;
    }
}

TEST(WorstQuadRepair, SlidesSeparatrixEndsThatMeetTheBoundaryObliquely) {
  // Measured: min 0.316 without the repair, 0.501 with it and the separatrix's ends
  // fixed, 0.522 with them sliding. The gain of the sliding is modest here because
  // the shear spans both blocks and the repair moves only the clusters round the
  // quads below 0.5; on the corpus it is what lifted the United States 0.014 -> 0.29.
  const BlockLayout layout = obliqueSeparatrixLayout();
  const QuadMesh without = run(layout, false), fixedEnds = run(layout, true, false), with = run(layout, true);
  std::printf(
      "[figures] oblique separatrix SJ min %.4f without the repair, %.4f with it and fixed ends, %.4f sliding "
      "(%d quads below, %d of %d clusters kept, %d vertices slid)\n",
      without.quality.scaledJacobian.min, fixedEnds.quality.scaledJacobian.min, with.quality.scaledJacobian.min,
      with.worstQuadRepair.quadsBelow, with.worstQuadRepair.improved, with.worstQuadRepair.clusters,
      with.worstQuadRepair.slidVertices);
  EXPECT_LT(without.quality.scaledJacobian.min, 0.35);
  EXPECT_GT(fixedEnds.quality.scaledJacobian.min, 0.45);
  EXPECT_GE(with.quality.scaledJacobian.min, fixedEnds.quality.scaledJacobian.min);
  EXPECT_GE(with.quality.scaledJacobian.mean, without.quality.scaledJacobian.mean);
  EXPECT_EQ(with.quality.inverted, 0);
  EXPECT_TRUE(with.quality.conforming);
  expectOnTheirEdges(with, layout);
  // The separatrix's ends moved along their curves (bottom y = 0, top y = 1); the
  // boundary corners stayed. The first vertices are the nodes' (EdgeDiscretisation).
  int movedEnds = 0;
  for (int n = 0; n < static_cast<int>(layout.nodes.size()); ++n) {
    const Eigen::Vector2d& p = with.vertices[n];
    if (layout.nodes[n].kind == LayoutNodeKind::BoundaryCorner) {
      EXPECT_EQ(p, layout.nodes[n].point) << "corner " << n;
      continue;
    }
    EXPECT_NEAR(p.y(), layout.nodes[n].point.y(), 1e-12) << "separatrix end " << n;
    if (std::abs(p.x() - layout.nodes[n].point.x()) > 1e-3) ++movedEnds;
    EXPECT_EQ(fixedEnds.vertices[n], layout.nodes[n].point) << "separatrix end " << n << " without the chains";
  }
  EXPECT_EQ(movedEnds, 2);
}

TEST(WorstQuadRepair, RaisesTheWorstQuadsAndNeverLowersTheMinimumOrTheMean) {
  // Measured: the slotted blocks 0.611 (nothing below 0.5) and 0.411 -> 0.561; the
  // 20-degree sector keeps its tip's sin 20 = 0.342 (no vertex there can move), its
  // mean 0.951 -> 0.957.
  for (const BlockLayout& layout : {testing::slottedBlockLayout(), testing::slottedBlockLayout(1.7, 0.6, 0.2),
                                    testing::sectorLayout(20.0, 8), testing::diskLayout(1.0, 0.4, 6)}) {
    const QuadMesh without = run(layout, false), with = run(layout, true);
    std::printf("[figures] SJ min / mean %.4f / %.4f without the repair, %.4f / %.4f with it (%d below 0.5)\n",
                without.quality.scaledJacobian.min, without.quality.scaledJacobian.mean,
                with.quality.scaledJacobian.min, with.quality.scaledJacobian.mean, with.worstQuadRepair.quadsBelow);
    EXPECT_GE(with.quality.scaledJacobian.min, without.quality.scaledJacobian.min);
    EXPECT_GE(with.quality.scaledJacobian.mean, without.quality.scaledJacobian.mean - 1e-12);
    EXPECT_EQ(with.quality.inverted, 0);
    EXPECT_TRUE(with.quality.conforming);
    expectOnTheirEdges(with, layout);
  }
  const QuadMesh deep = run(testing::slottedBlockLayout(1.7, 0.6, 0.2), true);
  EXPECT_GT(deep.quality.scaledJacobian.min, 0.5);
  EXPECT_GT(deep.worstQuadRepair.improved, 0);
}

}  // namespace
}  // namespace crossquad
