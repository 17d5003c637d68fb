// meshBlocks on hand-built layouts: grid sizes, conformity, irregular vertices,
// snapping, smoothing of folded blocks, three-sided blocks, failures.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <stdexcept>

#include "quad/interval_assignment.hpp"
#include "quad/quad_mesh.hpp"
#include "quad/transfinite_interpolation.hpp"
#include "quad_test_layouts.hpp"

namespace crossquad {
namespace {

using testing::circleProjector;

void printFigures(const char* name, const QuadMesh& m) {
  const QuadQuality& q = m.quality;
  std::printf(
      "[figures] %-10s quads %d vertices %d irregular %d inverted %d conforming %d  SJ min %.4f mean %.4f "
      "p5 %.4f  angle min %.2f mean %.2f p5 %.2f\n",
      name, q.quads, q.vertices, q.irregularInterior, q.inverted, q.conforming ? 1 : 0, q.scaledJacobian.min,
      q.scaledJacobian.mean, q.scaledJacobian.p5, q.minAngleDeg.min, q.minAngleDeg.mean, q.minAngleDeg.p5);
}

// Every quad counter-clockwise and valid, every quad's block and domain set.
void expectValidMesh(const QuadMesh& m) {
  ASSERT_EQ(m.quadBlock.size(), m.quads.size());
  ASSERT_EQ(m.quadDomain.size(), m.quads.size());
  ASSERT_EQ(m.vertexCurve.size(), m.vertices.size());
  EXPECT_EQ(m.quality.inverted, 0);
  EXPECT_GT(m.quality.scaledJacobian.min, 0);
  EXPECT_TRUE(m.quality.conforming) << (m.quality.conformityProblems.empty() ? "" : m.quality.conformityProblems[0]);
  EXPECT_EQ(m.quality.triangles, 0);
}

TEST(QuadMesh, UnitSquareIsTenByTenWithScaledJacobianOne) {
  QuadMeshOptions o;
  o.size = 0.1;
  const QuadMesh m = meshBlocks(testing::unitSquareLayout(), o);
  printFigures("square", m);
  expectValidMesh(m);
  EXPECT_EQ(m.quads.size(), 100u);
  EXPECT_EQ(m.vertices.size(), 121u);
  EXPECT_EQ(m.blockGrids[0].size, (std::array<int, 2>{10, 10}));
  for (double sj : m.quality.quadScaledJacobian) EXPECT_NEAR(sj, 1.0, 1e-12);
  EXPECT_EQ(m.quality.irregularInterior, 0);
  EXPECT_EQ(m.curveSegments.size(), 40u);
}

TEST(QuadMesh, TJunctionSquareIsBalancedAndConforming) {
  QuadMeshOptions o;
  o.size = 0.1;
  const BlockLayout layout = testing::tJunctionSquareLayout(0.43);
  const QuadMesh m = meshBlocks(layout, o);
  printFigures("tjunction", m);
  expectValidMesh(m);
  EXPECT_EQ(m.quality.irregularInterior, 0);  // the T node has valence 4 in the mesh
  EXPECT_EQ(m.blockGrids[0].size[0] + m.blockGrids[1].size[0], m.blockGrids[2].size[0]);
  EXPECT_EQ(m.quads.size(), 100u);
}

TEST(QuadMesh, LShapeInThreeBlocksIsConformingAndRegular) {
  QuadMeshOptions o;
  o.size = 0.1;
  const QuadMesh m = meshBlocks(testing::lShapeLayout(), o);
  printFigures("lshape", m);
  expectValidMesh(m);
  EXPECT_EQ(m.quality.irregularInterior, 0);
  EXPECT_EQ(m.quads.size(), 300u);
  EXPECT_NEAR(m.quality.scaledJacobian.min, 1.0, 1e-12);
}

TEST(QuadMesh, DiskInFiveBlocksSnapsOntoTheCircle) {
  QuadMeshOptions o;
  o.size = 0.1;
  int calls = 0;
  const SnapToCurves project = circleProjector({0, 0}, 1.0);
  o.snapToCurves = [&](const std::vector<int>& curve, std::vector<Eigen::Vector2d>& points) {
    ++calls;
    for (int c : curve) EXPECT_EQ(c, 0);
    project(curve, points);
  };
  const BlockLayout layout = testing::diskLayout(1.0, 0.4, 6);
  const QuadMesh m = meshBlocks(layout, o);
  printFigures("disk", m);
  expectValidMesh(m);
  // Two batched calls: every point placed on the circle, then the vertices the
  // global smoothing slid along it (each still on the circle to 1e-15, below).
  EXPECT_EQ(calls, 2);
  EXPECT_GT(m.slidVertices, 0);
  EXPECT_EQ(m.quality.irregularInterior, 4);
  int valence3 = 0;
  for (std::size_t v = 0; v < m.vertices.size(); ++v)
    if (!m.quality.boundaryVertex[v] && m.quality.valence[v] == 3) ++valence3;
  EXPECT_EQ(valence3, 4);
  int onCircle = 0;
  for (std::size_t v = 0; v < m.vertices.size(); ++v) {
    if (!m.quality.boundaryVertex[v]) continue;
    EXPECT_EQ(m.vertexCurve[v], 0);
    EXPECT_NEAR(m.vertices[v].norm(), 1.0, 1e-15);
    ++onCircle;
  }
  int arcSegments = 0;
  for (std::size_t e = 0; e < layout.edges.size(); ++e)
    if (layout.edges[e].curve == 0) arcSegments += m.edgeSegments[e];
  EXPECT_EQ(onCircle, arcSegments);  // a closed curve: as many vertices as segments
}

TEST(QuadMesh, HalvingTheSizeRoughlyQuadruplesTheQuads) {
  QuadMeshOptions o;
  o.snapToCurves = circleProjector({0, 0}, 1.0);
  o.size = 0.1;
  const QuadMesh coarse = meshBlocks(testing::diskLayout(), o);
  o.size = 0.05;
  const QuadMesh fine = meshBlocks(testing::diskLayout(), o);
  printFigures("disk h/2", fine);
  expectValidMesh(fine);
  const double ratio = static_cast<double>(fine.quads.size()) / coarse.quads.size();
  EXPECT_GT(ratio, 3.5);
  EXPECT_LT(ratio, 4.6);
  EXPECT_EQ(fine.quality.irregularInterior, coarse.quality.irregularInterior);
  EXPECT_EQ(fine.blockGrids.size(), coarse.blockGrids.size());
}

TEST(QuadMesh, FoldedConcaveBlockIsSmoothedToNoInversion) {
  QuadMeshOptions o;
  o.size = 0.1;
  const BlockLayout layout = testing::slottedBlockLayout(1.4, 0.9, 0.3);
  // Plain TFI folds: with smoothing off the run fails, naming the block and where.
  o.smoothing.enabled = false;
  try {
    meshBlocks(layout, o);
    FAIL() << "expected the folded block to be reported";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("block 0"), std::string::npos) << what;
    EXPECT_NE(what.find("inverted"), std::string::npos) << what;
    EXPECT_NE(what.find(" at ("), std::string::npos) << what;
  }
  o.smoothing.enabled = true;
  const QuadMesh m = meshBlocks(layout, o);
  printFigures("slot", m);
  expectValidMesh(m);
  EXPECT_LT(m.blockGrids[0].minScaledJacobianInterpolated, 0);
  EXPECT_TRUE(m.blockGrids[0].smoothed);
  EXPECT_GT(m.blockGrids[0].minScaledJacobian, 0.2);
  // The boundary did not move: every boundary vertex still on the block outline.
  for (std::size_t v = 0; v < m.vertices.size(); ++v) {
    if (!m.quality.boundaryVertex[v]) continue;
    const Eigen::Vector2d p = m.vertices[v];
    const bool onOutline = std::abs(p.x()) < 1e-12 || std::abs(p.x() - 2) < 1e-12 || std::abs(p.y()) < 1e-12 ||
                           std::abs(p.y() - 2) < 1e-12 || std::abs(p.x() - 1.4) < 1e-12 ||
                           std::abs(p.y() - 0.9) < 1e-12 || std::abs(p.y() - 1.2) < 1e-12;
    EXPECT_TRUE(onOutline) << p.transpose();
  }
}

TEST(QuadMesh, SmoothingNeverRunsOnGoodBlocks) {
  QuadMeshOptions o;
  o.size = 0.1;
  o.snapToCurves = circleProjector({0, 0}, 1.0);
  const QuadMesh m = meshBlocks(testing::diskLayout(), o);
  for (const BlockGrid& g : m.blockGrids) EXPECT_FALSE(g.smoothed) << "block " << g.block;
}

TEST(QuadMesh, ThreeSidedSectorIsAllQuadsAndValid) {
  for (double angle : {30.0, 45.0, 60.0}) {
    QuadMeshOptions o;
    o.size = 0.1;
    // Snap only the arc (curve 1); the hook sees curves 0..2.
    o.snapToCurves = [](const std::vector<int>& curve, std::vector<Eigen::Vector2d>& pts) {
      for (std::size_t k = 0; k < pts.size(); ++k)
        if (curve[k] == 1) pts[k].normalize();
    };
    const QuadMesh m = meshBlocks(testing::sectorLayout(angle), o);
    printFigures(angle == 45.0 ? "sector45" : angle == 30.0 ? "sector30" : "sector60", m);
    expectValidMesh(m);
    EXPECT_TRUE(m.blockGrids[0].threeSided);
    // One irregular interior vertex: the centre of the three patches (valence 3).
    EXPECT_EQ(m.quality.irregularInterior, 1);
    // The small corner keeps its angle in a single quad: SJ there is sin(angle).
    EXPECT_GT(m.quality.scaledJacobian.min, 0.95 * std::sin(angle * 3.14159265358979 / 180) - 0.15);
  }
}

TEST(QuadMesh, ThreeSidedBlockConformsWithItsNeighbours) {
  // A triangle glued on top of a square: the three-sided block's split point on the
  // shared side is a vertex of the square's grid too.
  testing::LayoutBuilder lb;
  const int a = lb.node(0, 0), b = lb.node(1, 0), c = lb.node(1, 1), d = lb.node(0, 1), apex = lb.node(0.5, 1.8);
  const int ab = lb.line(a, b, 0), bc = lb.line(b, c, 1), cd = lb.line(c, d), da = lb.line(d, a, 2);
  const int ce = lb.line(c, apex, 3), ed = lb.line(apex, d, 4);
  lb.block(0, {a, b, c, d}, {{ab}, {bc}, {cd}, {da}});
  lb.block(0, {d, c, apex}, {{cd}, {ce}, {ed}});
  QuadMeshOptions o;
  o.size = 0.1;
  const QuadMesh m = meshBlocks(lb.layout, o);
  printFigures("sq+tri", m);
  expectValidMesh(m);
  EXPECT_EQ(m.quality.irregularInterior, 1);
}

TEST(QuadMesh, InfeasibleRingIsBrokenByACornerCut) {
  // The ring of infeasibleLayout (block 1 wraps around block 0: e3 would need 0
  // segments): the plain assignment names both blocks; with block 0 cut at a corner
  // (a triangle there, its opposite sides free to differ) it balances.
  const BlockLayout layout = testing::infeasibleLayout();
  IntervalAssignmentOptions io;
  io.size = 0.1;
  try {
    assignIntervals(layout, io);
    ADD_FAILURE() << "the ring balanced without a corner cut";
  } catch (const IntervalInfeasible& e) {
    EXPECT_NE(std::string(e.what()).find("interval assignment: infeasible"), std::string::npos);
    EXPECT_EQ(e.blocks, (std::vector<int>{0, 1}));
  }
  int balanced = 0;
  for (int corner = 0; corner < 4; ++corner) {
    std::vector<BlockPattern> patterns{cornerCutPattern(4, corner), defaultPattern(4)};
    try {
      const IntervalAssignment a = assignIntervals(layout, io, patterns);
      ++balanced;
      EXPECT_GE(a.edgeSegments[3], 1);
      ASSERT_EQ(a.patternCounts[0].size(), patterns[0].variables.size());
    } catch (const IntervalInfeasible&) {
    }
  }
  EXPECT_GE(balanced, 1);
}

TEST(QuadMesh, ClockwiseBlockIsRejected) {
  BlockLayout layout = testing::unitSquareLayout();
  Block& b = layout.blocks[0];
  // Reverse the block: corners a, d, c, b with reversed sides.
  Block r;
  r.domain = 0;
  r.corners = {b.corners[0], b.corners[3], b.corners[2], b.corners[1]};
  r.sides = {{{3}, {true}}, {{2}, {true}}, {{1}, {true}}, {{0}, {true}}};
  layout.blocks[0] = r;
  QuadMeshOptions o;
  o.size = 0.1;
  EXPECT_THROW(meshBlocks(layout, o), std::invalid_argument);
}

TEST(QuadMesh, SharedEdgesAreDiscretisedOnceAcrossDomains) {
  // The L-shape's three blocks in three domains: the separatrix edges are interfaces;
  // one set of vertices on each, counted once per domain.
  BlockLayout layout = testing::lShapeLayout();
  for (int b = 0; b < 3; ++b) layout.blocks[b].domain = b;
  QuadMeshOptions o;
  o.size = 0.1;
  const QuadMesh m = meshBlocks(layout, o);
  expectValidMesh(m);
  ASSERT_EQ(m.quality.domains.size(), 3u);
  for (const DomainQuadQuality& d : m.quality.domains) EXPECT_EQ(d.quads, 100);
  EXPECT_EQ(m.quality.vertices, 341);  // 3 x 121 - 2 x 11 shared
}

TEST(QuadMesh, CoonsPatchReproducesABilinearMap) {
  // A uniform parallelogram boundary: TFI is the bilinear (here affine) map.
  std::vector<Eigen::Vector2d> bottom, top, left, right, grid;
  const Eigen::Vector2d o(1, 2), u(2, 0.5), v(0.3, 1.5);
  for (int i = 0; i <= 5; ++i) {
    bottom.push_back(o + u * i / 5.0);
    top.push_back(o + v + u * i / 5.0);
  }
  for (int j = 0; j <= 3; ++j) {
    left.push_back(o + v * j / 3.0);
    right.push_back(o + u + v * j / 3.0);
  }
  coonsPatch(bottom, right, top, left, grid);
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 5; ++i) EXPECT_NEAR((grid[j * 6 + i] - (o + u * i / 5.0 + v * j / 3.0)).norm(), 0, 1e-14);
}

}  // namespace
}  // namespace crossquad
