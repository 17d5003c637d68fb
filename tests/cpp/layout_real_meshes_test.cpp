// The block layout on the background triangulations the TypeScript front end makes
// for the examples at their default size (tests/data/*.cqmesh), through the whole
// native pipeline: no unrepaired defect, every block four-sided or marked three-
// sided, no sliver (smallest side >= h/2 except an input feature: one curve edge
// between two corners), and the quad stage meshes it (all quads, conforming, none
// inverted).
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "io/mesh_input_file.hpp"
#include "layout/layout_svg.hpp"
#include "pipeline.hpp"

namespace crossquad {
namespace {

void checkExample(const std::string& name, LayoutMode mode = LayoutMode::Joint, int maxThreeSided = -1) {
  Pipeline p(readMeshInputFile(std::string(CROSSQUAD_SOURCE_DIR) + "/tests/data/" + name + ".cqmesh"));
  p.solveField();
  const SingularityResult& s = p.findSingularities();
  LayoutOptions lo;
  lo.mode = mode;
  const BlockLayout& l = p.buildLayout(lo);
  const BlockLayoutDetails& d = p.layoutDetails();
  std::ofstream("layout_real_" + name + (mode == LayoutMode::Separate ? "_separate" : "") + ".svg") << layoutSvg(l);
  int repaired = 0;
  for (const auto& x : l.defects) {
    repaired += x.repaired ? 1 : 0;
    EXPECT_TRUE(x.repaired) << name << ": " << x.what;
  }
  ASSERT_FALSE(l.blocks.empty());
  double smallest = 1e300;
  for (const Block& b : l.blocks) {
    ASSERT_TRUE(b.corners.size() == 3 || b.corners.size() == 4) << name;
    ASSERT_EQ(b.sides.size(), b.corners.size());
    for (const BlockSide& side : b.sides) {
      double len = 0;
      for (int e : side.edges) len += l.edges[e].length();
      const bool feature = side.edges.size() == 1 && l.edges[side.edges[0]].curve >= 0;
      if (!feature) smallest = std::min(smallest, len);
    }
  }
  EXPECT_GE(smallest, 0.5 * d.h) << name;
  if (maxThreeSided >= 0) EXPECT_LE(d.threeSided, maxThreeSided) << name;
  if (smallest > 1e299) smallest = 0;  // every side an input feature
  QuadMeshOptions qo;
  qo.size = d.h;
  const QuadMesh& q = p.meshBlocks(qo);
  std::printf(
      "[layout-real] %-28s v3 %d v5 %d concave %zu  separatrices %zu  blocks %zu (3-sided %d)  repaired %d"
      "  min side %.2f h  quads %d  min SJ %.3f\n",
      name.c_str(), s.valence3, s.valence5, s.concaveCorners.size(), l.separatrices.size(), l.blocks.size(),
      d.threeSided, repaired, smallest / d.h, q.quality.quads, q.quality.scaledJacobian.min);
  EXPECT_GT(q.quality.quads, 0);
  EXPECT_EQ(q.quality.triangles, 0);
  EXPECT_EQ(q.quality.inverted, 0);
  EXPECT_TRUE(q.quality.conforming);
}

TEST(LayoutRealMeshes, Gear12) { checkExample("gear12"); }
TEST(LayoutRealMeshes, SymmetricHoles) { checkExample("symmetric_holes"); }
TEST(LayoutRealMeshes, PlateWithHole) { checkExample("plate_with_hole"); }
// Two valence-5 singularities and no three-sided block (a tiny three-sided face near
// them once gave a third irregular vertex and a quad of SJ 0.5).
TEST(LayoutRealMeshes, QuarterCircleRectangle) { checkExample("rect_two_quarter_circles_sym", LayoutMode::Joint, 0); }
TEST(LayoutRealMeshes, TwoDomainsJoint) { checkExample("two_domains_shared_curve", LayoutMode::Joint); }
TEST(LayoutRealMeshes, TwoDomainsSeparate) { checkExample("two_domains_shared_curve", LayoutMode::Separate); }
TEST(LayoutRealMeshes, Disk) { checkExample("disk"); }
// The aerofoil on an old background triangulation (tests/data): every face is a block
// (the far-field face of 7 corners gives back its flattest), so the layout has no
// unrepaired defect, and it meshes at this fine size without a fold. Until session 11
// the lines passing the elements' trailing edges a hair outside them, crossing both
// boundary edges there with no node, made faces "cut open" along them, and a
// six-corner block folded: planarising the graph (a node at each crossing, the
// piece outside the domain removed) took them out.
TEST(LayoutRealMeshes, Aerofoil3ElementLayoutIsCompleteAndMeshesWithoutAFold) {
  Pipeline p(readMeshInputFile(std::string(CROSSQUAD_SOURCE_DIR) + "/tests/data/aerofoil_3element.cqmesh"));
  p.solveField();
  p.findSingularities();
  const BlockLayout& l = p.buildLayout();
  std::ofstream("layout_real_aerofoil_3element.svg") << layoutSvg(l);
  int unrepaired = 0;
  for (const auto& x : l.defects) unrepaired += x.repaired ? 0 : 1;
  EXPECT_EQ(unrepaired, 0);
  EXPECT_FALSE(l.blocks.empty());
  // The extra-corner repair stays bounded (one line per reflex corner, none on the
  // faces its own lines make): far below the 100 lines it may add.
  EXPECT_LT(static_cast<int>(l.separatrices.size()) - static_cast<int>(p.layoutDetails().traced.lines.size()), 20);
  QuadMeshOptions qo;
  qo.size = p.layoutDetails().h;
  for (const auto& x : l.defects) EXPECT_NE(x.kind, LayoutDefectKind::CutOpenFace) << x.what;
  const QuadMesh& q = p.meshBlocks(qo);
  EXPECT_GT(q.quality.quads, 0);
  EXPECT_EQ(q.quality.inverted, 0);
  EXPECT_TRUE(q.quality.conforming);
  // No quad collapsed to a triangle by the optimisers, which the scaled Jacobian
  // cannot see (an edge of length 0 between two corners near 135 degrees). Its
  // shortest edge squared against its area: about its aspect ratio for a thin quad
  // (0.006 at the least here, rows between two elements), 0 for a collapsed one. Without the
  // collapse guard (SmoothingOptions::minEdgeFraction) the minimum pass pulled an
  // interior vertex to 1e-5 of its neighbour at the main element's trailing edge.
  double worst = 1;
  for (const auto& quad : q.quads) {
    double shortest = 1e300, area2 = 0;
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector2d& a = q.vertices[quad[c]];
      const Eigen::Vector2d& b = q.vertices[quad[(c + 1) % 4]];
      shortest = std::min(shortest, (b - a).squaredNorm());
      area2 += a.x() * b.y() - a.y() * b.x();
    }
    worst = std::min(worst, shortest / (0.5 * area2));
  }
  EXPECT_GT(worst, 1e-3);
}

}  // namespace
}  // namespace crossquad

namespace crossquad {
namespace {

// gear12's separatrices from the concave tooth corners wind round the rim (the field
// lines there close or spiral): each ends on its own earlier part after a full turn,
// a T-junction, instead of running to the length bound and being cut there.
TEST(LayoutRealMeshes, Gear12LinesRoundTheRimEndOnThemselves) {
  Pipeline p(readMeshInputFile(std::string(CROSSQUAD_SOURCE_DIR) + "/tests/data/gear12.cqmesh"));
  p.solveField();
  p.findSingularities();
  const BlockLayout& l = p.buildLayout();
  int selfReturn = 0, bounded = 0;
  for (const Separatrix& s : l.separatrices) {
    selfReturn += s.endReason.rfind("self-return", 0) == 0;
    bounded += s.endReason.rfind("length-bound", 0) == 0 || s.endReason.rfind("step-bound", 0) == 0;
  }
  EXPECT_GT(selfReturn, 0);
  EXPECT_EQ(bounded, 0);
  for (const LayoutDefect& d : l.defects) EXPECT_TRUE(d.repaired) << d.what;
}

}  // namespace
}  // namespace crossquad
