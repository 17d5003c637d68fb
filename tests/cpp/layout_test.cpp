// The block layout (paper section 3.3) on shapes whose answer is known without the
// code, plus the properties every layout must have: blocks four-sided or marked
// three-sided, no sliver, no silent defect, symmetric for symmetric input, the same
// for rotated input.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "field/cross_field.hpp"
#include "field/singularities.hpp"
#include "layout/build_block_layout.hpp"
#include "layout/layout_svg.hpp"
#include "layout_test_meshes.hpp"
#include "test_meshes.hpp"

namespace crossquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct LayoutRun {
  TriangleMesh mesh;
  SingularityResult sing;
  BlockLayout layout;
  BlockLayoutDetails details;
};

LayoutRun runLayout(const std::string& name, const TriangleMeshInput& input, LayoutMode mode = LayoutMode::Joint) {
  const auto t0 = std::chrono::steady_clock::now();
  LayoutRun r{TriangleMesh(input), {}, {}, {}};
  const CrossFieldResult field = computeCrossField(r.mesh);
  const auto t1 = std::chrono::steady_clock::now();
  r.sing = computeSingularities(r.mesh, field.field);
  LayoutOptions opt;
  opt.mode = mode;
  r.layout = buildBlockLayout(r.mesh, field, r.sing, opt, &r.details);
  int unrepaired = 0;
  for (const auto& d : r.layout.defects) unrepaired += d.repaired ? 0 : 1;
  std::printf(
      "[layout] %-22s vertices %5d  sing v3 %d v5 %d concave %zu  separatrices %zu  blocks %zu (3-sided %d)"
      "  defects %zu (unrepaired %d)  min side %.2f h  field %.0f ms  trace %.1f ms  layout %.1f ms\n",
      name.c_str(), r.mesh.vertexCount(), r.sing.valence3, r.sing.valence5, r.sing.concaveCorners.size(),
      r.layout.separatrices.size(), r.layout.blocks.size(), r.details.threeSided, r.layout.defects.size(), unrepaired,
      r.details.smallestBlockSide / r.details.h, std::chrono::duration<double, std::milli>(t1 - t0).count(),
      1e3 * r.details.secondsSeparatrices, 1e3 * r.details.secondsLayout);
  for (const auto& d : r.layout.defects)
    std::printf("[layout]   defect%s: %s\n", d.repaired ? " (repaired)" : "", d.what.c_str());
  std::ofstream("layout_" + name + ".svg") << layoutSvg(r.layout);
  return r;
}

/// Every block four-sided or three-sided, no unrepaired defect, sides >= h / 2,
/// block sides consistent with the graph (each side runs corner to corner).
void expectSoundLayout(const LayoutRun& r) {
  for (const auto& d : r.layout.defects) EXPECT_TRUE(d.repaired) << d.what;
  ASSERT_FALSE(r.layout.blocks.empty());
  for (const Block& b : r.layout.blocks) {
    ASSERT_TRUE(b.corners.size() == 3 || b.corners.size() == 4);
    ASSERT_EQ(b.sides.size(), b.corners.size());
    for (std::size_t i = 0; i < b.sides.size(); ++i) {
      const BlockSide& s = b.sides[i];
      ASSERT_FALSE(s.edges.empty());
      ASSERT_EQ(s.edges.size(), s.reversed.size());
      const LayoutEdge& first = r.layout.edges[s.edges.front()];
      const LayoutEdge& last = r.layout.edges[s.edges.back()];
      EXPECT_EQ(s.reversed.front() ? first.to : first.from, b.corners[i]);
      EXPECT_EQ(s.reversed.back() ? last.from : last.to, b.corners[(i + 1) % b.corners.size()]);
    }
  }
  EXPECT_GE(r.details.smallestBlockSide, 0.5 * r.details.h);
  for (const auto& n : r.layout.nodes) EXPECT_TRUE(n.point.allFinite());
  for (const auto& e : r.layout.edges)
    for (const auto& p : e.polyline) EXPECT_TRUE(p.allFinite());
}

int fourSided(const BlockLayout& l) {
  int n = 0;
  for (const Block& b : l.blocks) n += b.corners.size() == 4 ? 1 : 0;
  return n;
}

TEST(Layout, UnitSquareIsOneBlock) {
  LayoutRun r = runLayout("square", testing::unitSquare(0.1));
  expectSoundLayout(r);
  ASSERT_EQ(r.layout.blocks.size(), 1u);
  EXPECT_EQ(r.layout.blocks[0].corners.size(), 4u);
  EXPECT_TRUE(r.layout.defects.empty());
  EXPECT_TRUE(r.layout.separatrices.empty());
}

TEST(Layout, DiskIsFiveFourSidedBlocks) {
  LayoutRun r = runLayout("disk", testing::disk({0, 0}, 1.0, 0.0, 0.05));
  expectSoundLayout(r);
  EXPECT_EQ(r.sing.valence3, 4);
  EXPECT_EQ(r.layout.blocks.size(), 5u);
  EXPECT_EQ(fourSided(r.layout), static_cast<int>(r.layout.blocks.size()));
}

TEST(Layout, LShapeIsThreeSquaresWithLinesOnTheFarBoundary) {
  LayoutRun r = runLayout("lshape", testing::lShape(0.1));
  expectSoundLayout(r);
  EXPECT_EQ(r.layout.blocks.size(), 3u);
  EXPECT_EQ(fourSided(r.layout), 3);
  ASSERT_EQ(r.layout.separatrices.size(), 2u);
  for (const Separatrix& s : r.layout.separatrices) {
    EXPECT_EQ(s.endReason.rfind("boundary", 0), 0u) << s.endReason;
    const Eigen::Vector2d e = s.polyline.back();
    const bool bottom = std::abs(e.y()) < 1e-9 && std::abs(e.x() - 1) < 0.05;
    const bool left = std::abs(e.x()) < 1e-9 && std::abs(e.y() - 1) < 0.05;
    EXPECT_TRUE(bottom || left) << e.transpose();
  }
}

TEST(Layout, UShape) {
  LayoutRun r = runLayout("ushape", testing::uShape(0.1));
  expectSoundLayout(r);
  EXPECT_EQ(fourSided(r.layout), static_cast<int>(r.layout.blocks.size()));
}

TEST(Layout, PlateWithHole) {
  LayoutRun r = runLayout("plate_with_hole", testing::plateWithHole(0.08));
  expectSoundLayout(r);
}

TEST(Layout, QuarterCircleRectangle) {
  LayoutRun r = runLayout("quarter_circles", testing::quarterCircleRectangle(0.05));
  expectSoundLayout(r);
}

TEST(Layout, TwoDomainsJoint) {
  LayoutRun r = runLayout("two_domains_joint", testing::squareWithDisk(0.08), LayoutMode::Joint);
  expectSoundLayout(r);
  bool crossesInterface = false;
  for (const auto& n : r.layout.nodes) crossesInterface |= n.kind == LayoutNodeKind::InterfaceCrossing;
  EXPECT_TRUE(crossesInterface);
}

TEST(Layout, TwoDomainsSeparate) {
  LayoutRun r = runLayout("two_domains_separate", testing::squareWithDisk(0.08), LayoutMode::Separate);
  expectSoundLayout(r);
  for (const auto& n : r.layout.nodes) EXPECT_NE(n.kind, LayoutNodeKind::InterfaceCrossing);
  for (const Block& b : r.layout.blocks) EXPECT_TRUE(b.domain == 0 || b.domain == 1);
}

/// Mirror symmetry about x = c: the same number of block corners on both sides and
/// each corner within h of a mirrored corner.
void expectMirrorSymmetric(const LayoutRun& r, double c) {
  std::vector<Eigen::Vector2d> corners;
  for (const Block& b : r.layout.blocks)
    for (int n : b.corners) corners.push_back(r.layout.nodes[n].point);
  int left = 0, right = 0;
  for (const Block& b : r.layout.blocks) {
    Eigen::Vector2d m(0, 0);
    for (int n : b.corners) m += r.layout.nodes[n].point;
    m /= static_cast<double>(b.corners.size());
    if (m.x() < c - 0.25 * r.details.h) ++left;
    if (m.x() > c + 0.25 * r.details.h) ++right;
  }
  EXPECT_EQ(left, right);
  for (const auto& p : corners) {
    const Eigen::Vector2d q(2 * c - p.x(), p.y());
    double best = 1e300;
    for (const auto& o : corners) best = std::min(best, (o - q).norm());
    EXPECT_LE(best, r.details.h) << "corner " << p.transpose();
  }
}

TEST(Layout, MirrorSymmetricInputsGiveMirrorSymmetricLayouts) {
  expectMirrorSymmetric(runLayout("sym_quarter_circles", testing::quarterCircleRectangle(0.05)), 1.0);
  expectMirrorSymmetric(runLayout("sym_plate_with_hole", testing::plateWithHole(0.08)), 1.0);
  expectMirrorSymmetric(runLayout("sym_ushape", testing::uShape(0.1)), 1.5);
}

TEST(Layout, RotatedInputsGiveTheSameBlockCount) {
  struct Case {
    const char* name;
    TriangleMeshInput input;
    Eigen::Vector2d centre;
  };
  std::vector<Case> cases{{"lshape", testing::lShape(0.1), {1, 1}},
                          {"plate_with_hole", testing::plateWithHole(0.08), {1, 1}},
                          {"quarter_circles", testing::quarterCircleRectangle(0.05), {1, 0.5}}};
  for (const Case& c : cases) {
    const LayoutRun base = runLayout(std::string("rot0_") + c.name, c.input);
    for (double deg : {17.0, 45.0}) {
      const LayoutRun rot = runLayout(std::string("rot") + std::to_string(static_cast<int>(deg)) + "_" + c.name,
                                      testing::rotatedInput(c.input, deg * kPi / 180, c.centre));
      expectSoundLayout(rot);
      EXPECT_EQ(rot.layout.blocks.size(), base.layout.blocks.size()) << c.name << " rotated " << deg;
    }
  }
}

}  // namespace
}  // namespace crossquad
