// Meshing on the fundamental domain and unfolding (src/symmetry): the plate with a
// hole given as its half (axis x = 1) and as its quarter (axes x = 1 and y = 1), the
// way the front end hands a mirror-symmetric input to the core. The unfolded mesh is
// the full plate, the layout is exactly mirror-symmetric with only four-sided blocks,
// the singularities are those of the full solve, and the quads are valid.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "pipeline.hpp"
#include "symmetry/mirror_unfolding.hpp"
#include "test_meshes.hpp"

namespace crossquad {
namespace {

constexpr double kPi = 3.14159265358979323846;
using testing::TestCurve;

// Curve indices of the full plate: 0 bottom, 1 right, 2 top, 3 left, 4 hole; the
// fundamental domains add 5 (axis x = 1) and 6 (axis y = 1).
TriangleMeshInput relabelled(TriangleMeshInput in, const std::vector<int>& curveOf, int curveCount) {
  for (int& c : in.constrainedEdgeCurve) c = curveOf.at(c);
  for (int& c : in.tangentCurve) c = curveOf.at(c);
  in.curveCount = curveCount;
  return in;
}

MirrorAxis verticalAxis() {
  MirrorAxis a;
  a.point = {1, 0};
  a.direction = {0, 1};
  a.curve = 5;
  a.curveMirror = {0, 3, 2, 1, 4};
  return a;
}

MirrorAxis horizontalAxis(int curve) {
  MirrorAxis a;
  a.point = {0, 1};
  a.direction = {-1, 0};  // the quarter y < 1 on its left
  a.curve = curve;
  a.curveMirror = {2, 1, 0, 3, 4};
  return a;
}

/// The left half of [0,2]^2 minus the disk of radius 0.4 at (1, 1).
TriangleMeshInput plateHalf(double h) {
  testing::TestLoop loop{TestCurve::line({0, 0}, {1, 0}),
                         TestCurve::line({1, 0}, {1, 0.6}),
                         TestCurve::circleArc({1, 1}, 0.4, -kPi / 2, -3 * kPi / 2),
                         TestCurve::line({1, 1.4}, {1, 2}),
                         TestCurve::line({1, 2}, {0, 2}),
                         TestCurve::line({0, 2}, {0, 0})};
  return relabelled(testing::meshShape({loop}, h), {0, 5, 4, 5, 2, 3}, 6);
}

/// Its lower left quarter.
TriangleMeshInput plateQuarter(double h) {
  testing::TestLoop loop{TestCurve::line({0, 0}, {1, 0}), TestCurve::line({1, 0}, {1, 0.6}),
                         TestCurve::circleArc({1, 1}, 0.4, -kPi / 2, -kPi), TestCurve::line({0.6, 1}, {0, 1}),
                         TestCurve::line({0, 1}, {0, 0})};
  return relabelled(testing::meshShape({loop}, h), {0, 5, 4, 6, 3}, 7);
}

struct MirrorRun {
  BlockLayout layout;
  SingularityResult singularities;
  QuadMesh quads;
  double h = 0;
  int vertices = 0, triangles = 0;
  double area = 0;
};

MirrorRun run(Pipeline& p) {
  p.solveField();
  MirrorRun r;
  r.singularities = p.findSingularities();
  r.layout = p.buildLayout();
  r.h = p.layoutDetails().h;
  QuadMeshOptions qo;
  qo.size = r.h;
  r.quads = p.meshBlocks(qo);
  r.vertices = p.mesh().vertexCount();
  r.triangles = p.mesh().triangleCount();
  for (int t = 0; t < p.mesh().triangleCount(); ++t) r.area += p.mesh().triangleArea(t);
  return r;
}

/// Every block corner, quad vertex and singularity has one at its mirror image (to
/// rounding), and the blocks are four-sided.
void expectExactlyMirrored(const MirrorRun& r, const MirrorAxis& axis) {
  std::vector<Eigen::Vector2d> corners;
  for (const Block& b : r.layout.blocks) {
    EXPECT_EQ(b.corners.size(), 4u);
    for (int n : b.corners) corners.push_back(r.layout.nodes[n].point);
  }
  for (const auto& p : corners) {
    double best = 1e300;
    for (const auto& q : corners) best = std::min(best, (axis.reflect(p) - q).norm());
    EXPECT_LT(best, 1e-9) << "corner " << p.transpose();
  }
  // The quads too: meshed on the fundamental layout and reflected.
  for (const auto& p : r.quads.vertices) {
    double best = 1e300;
    for (const auto& q : r.quads.vertices) best = std::min(best, (axis.reflect(p) - q).norm());
    EXPECT_LT(best, 1e-9) << "quad vertex " << p.transpose();
  }
  std::vector<Eigen::Vector2d> sing;
  for (const auto& s : r.singularities.singularities) sing.emplace_back(s.x, s.y);
  for (const auto& p : sing) {
    double best = 1e300;
    for (const auto& q : sing) best = std::min(best, (axis.reflect(p) - q).norm());
    EXPECT_LT(best, 1e-9);
  }
}

void expectValidQuads(const MirrorRun& r) {
  EXPECT_GT(r.quads.quality.quads, 0);
  EXPECT_EQ(r.quads.quality.triangles, 0);
  EXPECT_EQ(r.quads.quality.inverted, 0);
  EXPECT_TRUE(r.quads.quality.conforming);
  for (const auto& d : r.layout.defects) EXPECT_TRUE(d.repaired) << d.what;
}

TEST(MirrorSymmetry, TheHalfPlateUnfoldsIntoAMirrorSymmetricLayout) {
  const double h = 0.08;
  Pipeline half(plateHalf(h), {verticalAxis()});
  Pipeline full(testing::plateWithHole(h));
  const MirrorRun a = run(half), b = run(full);
  EXPECT_NEAR(a.area, 4 - kPi * 0.16, 0.01);  // the full plate (chords of the hole: within 1%)
  EXPECT_EQ(half.mesh().curveCount(), 5);
  EXPECT_EQ(
      a.vertices, 2 * half.solveMesh().vertexCount() - [&] {
        int onAxis = 0;
        for (bool x : half.unfolding().steps[0].onAxis) onAxis += x ? 1 : 0;
        return onAxis;
      }());
  // No axis edge is left constrained: every boundary edge is on the plate's curves.
  for (int e = 0; e < half.mesh().edgeCount(); ++e) EXPECT_LT(half.mesh().edgeCurve(e), 5);
  EXPECT_EQ(a.singularities.valence3, b.singularities.valence3);
  EXPECT_EQ(a.singularities.valence5, b.singularities.valence5);
  expectExactlyMirrored(a, verticalAxis());
  expectValidQuads(a);
  std::printf("[mirror] plate half: %zu blocks (full solve %zu), v5 %d, quads %d (full solve %d), min SJ %.3f (%.3f)\n",
              a.layout.blocks.size(), b.layout.blocks.size(), a.singularities.valence5, a.quads.quality.quads,
              b.quads.quality.quads, a.quads.quality.scaledJacobian.min, b.quads.quality.scaledJacobian.min);
}

TEST(MirrorSymmetry, TheQuarterPlateUnfoldsAboutBothAxes) {
  const double h = 0.08;
  Pipeline quarter(plateQuarter(h), {verticalAxis(), horizontalAxis(6)});
  const MirrorRun a = run(quarter);
  EXPECT_NEAR(a.area, 4 - kPi * 0.16, 0.01);
  EXPECT_EQ(quarter.mesh().curveCount(), 5);
  expectExactlyMirrored(a, verticalAxis());
  expectExactlyMirrored(a, horizontalAxis(6));
  expectValidQuads(a);
  EXPECT_EQ(a.layout.blocks.size() % 4, 0u);
  // The corners where an axis met the plate are smooth points of the full boundary.
  int corners = 0;
  for (int v = 0; v < quarter.mesh().vertexCount(); ++v) corners += quarter.mesh().isCornerVertex(v) ? 1 : 0;
  EXPECT_EQ(corners, 4);
  std::printf("[mirror] plate quarter: %zu blocks, v3 %d v5 %d, quads %d, min SJ %.3f\n", a.layout.blocks.size(),
              a.singularities.valence3, a.singularities.valence5, a.quads.quality.quads,
              a.quads.quality.scaledJacobian.min);
}

TEST(MirrorSymmetry, BadAxesAreRefusedByName) {
  const TriangleMeshInput in = plateHalf(0.1);
  MirrorAxis a = verticalAxis();
  a.curveMirror = {0, 3, 2, 2, 4};
  EXPECT_THROW(Pipeline(in, {a}), std::invalid_argument);
  a = verticalAxis();
  a.point = {1.2, 0};  // the axis curve's vertices are not on it
  EXPECT_THROW(Pipeline(in, {a}), std::invalid_argument);
  a = verticalAxis();
  a.curve = 2;  // an input curve
  EXPECT_THROW(Pipeline(in, {a}), std::invalid_argument);
  MirrorAxis b = horizontalAxis(5);
  b.direction = {std::sqrt(0.5), std::sqrt(0.5)};
  EXPECT_THROW(Pipeline(in, {verticalAxis(), b}), std::invalid_argument);
}

}  // namespace
}  // namespace crossquad
