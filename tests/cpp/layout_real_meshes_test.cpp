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

void checkExample(const std::string& name, LayoutMode mode = LayoutMode::Joint) {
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
  if (smallest > 1e299) smallest = 0;  // every side an input feature
  QuadMeshOptions qo;
  qo.size = d.h;
  const QuadMesh& q = p.meshBlocks(qo);
  std::printf("[layout-real] %-28s v3 %d v5 %d concave %zu  separatrices %zu  blocks %zu (3-sided %d)  repaired %d"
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
TEST(LayoutRealMeshes, QuarterCircleRectangle) { checkExample("rect_two_quarter_circles_sym"); }
TEST(LayoutRealMeshes, TwoDomainsJoint) { checkExample("two_domains_shared_curve", LayoutMode::Joint); }
TEST(LayoutRealMeshes, TwoDomainsSeparate) { checkExample("two_domains_shared_curve", LayoutMode::Separate); }
// Not passing yet (see the issue note): the aerofoil keeps three element faces that a
// line runs into and back (the repair lines from the element surfaces do not find a
// second connection), the disk keeps two thin lenses (a separatrix traced from both
// singularities) and the quad stage inverts one three-sided block there.
TEST(LayoutRealMeshes, DISABLED_Aerofoil3Element) { checkExample("aerofoil_3element"); }
TEST(LayoutRealMeshes, DISABLED_Disk) { checkExample("disk"); }

}  // namespace
}  // namespace crossquad
