// Fuzz cases (bench/fuzz) the layout once got wrong, on the background triangulation
// the front end makes for them (tests/data/*.cqmesh, scripts/dump_mesh.mjs), meshed
// at the size the command line uses for them.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "io/mesh_input_file.hpp"
#include "layout/plane_geometry.hpp"
#include "pipeline.hpp"

namespace crossquad {
namespace {

// Meshes `file` (tests/data) at `size`: every layout defect repaired, one of them
// the repair named by `repair`, and a valid all-quad mesh.
void expectRepairedLayoutMeshes(const std::string& file, const std::string& repair, double size) {
  Pipeline p(readMeshInputFile(std::string(CROSSQUAD_SOURCE_DIR) + "/tests/data/" + file));
  p.solveField();
  p.findSingularities();
  const BlockLayout& l = p.buildLayout();
  bool found = false;
  for (const auto& x : l.defects) {
    EXPECT_TRUE(x.repaired) << x.what;
    found |= x.what.find(repair) != std::string::npos;
  }
  EXPECT_TRUE(found) << "no repair \"" << repair << "\"";
  QuadMeshOptions qo;
  qo.size = size;
  const QuadMesh& q = p.meshBlocks(qo);
  EXPECT_GT(q.quality.quads, 0);
  EXPECT_EQ(q.quality.inverted, 0);
  EXPECT_TRUE(q.quality.conforming);
  EXPECT_GT(q.quality.scaledJacobian.min, 0);
}

// short_edges-s1-i7: polylines with steps of 1e-3 of the diagonal. A step (a spike
// of 21 deg next to a reflex corner of 225 deg, 0.1 h apart) was a block corner
// pair, and the quad at the reflex corner was inverted whatever the smoothing did
// (scaled Jacobian -0.71). The reflex end of the step is now a kink of a side.
TEST(LayoutRegressions, ShortEdgesStepIsNoReflexBlockCorner) {
  // The size is the command line's default for this geometry.
  expectRepairedLayoutMeshes("short_edges-s1-i7.cqmesh", "at a step of a curve", 0.015444784995833858);
}

// arcs_splines-s1-i12: a four-sided face with a reflex corner (a line ending near a
// curved boundary) was taken as a block; the quad at that corner was inverted
// (scaled Jacobian -0.99). A face with 3 or 4 corners one of which is reflex now gets
// the repair line from that corner, like a face with 5.
TEST(LayoutRegressions, FourCornerFaceWithReflexCornerGetsALine) {
  expectRepairedLayoutMeshes("arcs_splines-s1-i12.cqmesh", "had 4 corners: added a field line", 0.06705162340775936);
}

// holes-s1-i191: a singularity 0.013 from a hole's corner, one of its lines running
// along the hole's side 0.0015 from it. At the singularity that line and the short
// edge to the corner leave 7 degrees apart; measured each at 8 times the reach capped
// by its own length, the long line's chord had turned past the short edge and the two
// swapped: a face ran round both sides of them, was "cut open" into six corners and
// its ring-lens quads folded at every attempt of the first background size. Measured
// at one common reach, the order is right and every face is simply connected.
/// The layout of tests/data/`file` has no face cut open and no block visiting a node
/// twice, and it meshes at `size` (the command line's default for the geometry)
/// without an inverted quad. Returns the layout's defects.
std::vector<LayoutDefect> expectSimplyConnectedFacesMesh(const std::string& file, double size) {
  Pipeline p(readMeshInputFile(std::string(CROSSQUAD_SOURCE_DIR) + "/tests/data/" + file));
  p.solveField();
  p.findSingularities();
  const BlockLayout& l = p.buildLayout();
  for (const auto& x : l.defects) EXPECT_NE(x.kind, LayoutDefectKind::CutOpenFace) << x.what;
  for (const Block& b : l.blocks) {
    std::vector<int> corners = b.corners;
    std::sort(corners.begin(), corners.end());
    EXPECT_EQ(std::adjacent_find(corners.begin(), corners.end()), corners.end()) << "a block visits a node twice";
  }
  QuadMeshOptions qo;
  qo.size = size;
  const QuadMesh& q = p.meshBlocks(qo);
  EXPECT_EQ(q.quality.inverted, 0);
  EXPECT_TRUE(q.quality.conforming);
  return l.defects;
}

bool hasDefect(const std::vector<LayoutDefect>& defects, LayoutDefectKind kind) {
  return std::any_of(defects.begin(), defects.end(), [&](const LayoutDefect& d) { return d.kind == kind; });
}

TEST(LayoutRegressions, LinesNearlyAlongEachOtherAreOrderedAtOneReach) {
  expectSimplyConnectedFacesMesh("holes-s1-i191.cqmesh", 0.03535789994234384);
}

// holes-s1-i9821: a line from a node on a small circular hole whose first leg hooks
// back 0.005 (where its start was before a merge) across the two lines leaving the
// node next to it, crossing one 0.008 from the node. Measured at the reach, it sat
// two places off in the node's order: a face used the line on both sides, was cut
// open into six corners and its quads folded. Measured beyond the crossings (or with
// a node put at the crossing), every face is simply connected.
TEST(LayoutRegressions, ALineHookingAcrossItsNeighboursIsOrderedBeyondTheCrossings) {
  expectSimplyConnectedFacesMesh("holes-s1-i9821.cqmesh", 0.018353267504120477);
}

// star-s1-i738: a line from a singularity passes the star's concave corner 0.0014
// outside it, crossing both boundary edges there without a node. The face walk on
// that graph made a six-cornered face visiting the singularity three times; with
// nodes at the two crossings, merged onto the corner, the line runs through it.
TEST(LayoutRegressions, ALinePassingACornerOutsideIsMadeToRunThroughIt) {
  const std::vector<LayoutDefect> defects = expectSimplyConnectedFacesMesh("star-s1-i738.cqmesh", 0.07254702640780086);
  EXPECT_TRUE(hasDefect(defects, LayoutDefectKind::Crossing));
}

// icon rust (corpus, simple-icons): a gear notch 0.012 wide (0.9 background edges)
// between two concave corners. One corner's line curled back to the corner along its
// other line, with no node where they meet: a loop from the corner to itself with the
// face on both sides. The face was cut open along it into six corners and its quads
// folded (three at -0.0007) at every pattern of the ladder; the loop, which bounds
// nothing, is now removed like a sliver's edge.
TEST(LayoutRegressions, ALineLoopingBackAlongAnotherToItsCornerIsRemoved) {
  const std::vector<LayoutDefect> defects = expectSimplyConnectedFacesMesh("icon_rust.cqmesh", 0.028279555002909712);
  EXPECT_TRUE(std::any_of(defects.begin(), defects.end(), [](const LayoutDefect& d) {
    return d.kind == LayoutDefectKind::Sliver && d.what.find("returns to its node") != std::string::npos;
  }));
}

// multi_domain-s1-i9499: three strips; strip 0 is bounded by four straight curves and
// the interface "cut1", a polyline bent 3.7 degrees at (-0.7988, 7.0330). The interval
// balance gave the interface's upper part 0.65-long segments, and uniform in arc
// length no point fell on the bend: the chord across it moved 0.0034 of strip 0's
// area to its neighbour (the fuzz area check flagged it). With a point pinned on the
// kink, strip 0's quads cover its polygon exactly.
TEST(LayoutRegressions, AKinkOfAnInterfacePolylineIsAMeshVertex) {
  Pipeline p(readMeshInputFile(std::string(CROSSQUAD_SOURCE_DIR) + "/tests/data/multi_domain-s1-i9499.cqmesh"));
  p.solveField();
  p.findSingularities();
  p.buildLayout();
  QuadMeshOptions qo;
  qo.size = 0.18470570798462052;  // the command line's default for this geometry
  const QuadMesh& q = p.meshBlocks(qo);
  ASSERT_EQ(q.quality.inverted, 0);
  const Eigen::Vector2d kink(-0.7988026870111851, 7.032986483081331);
  int atKink = 0;
  for (const Eigen::Vector2d& v : q.vertices) atKink += (v - kink).norm() < 1e-9;
  EXPECT_EQ(atKink, 1);
  // Strip 0: x from cut1 to 2.750340355147129, y from 5.476034697240544 to 8.589938268922118.
  const std::vector<Eigen::Vector2d> strip0 = {{-0.722352573447473, 5.476034697240544},
                                               {2.750340355147129, 5.476034697240544},
                                               {2.750340355147129, 8.589938268922118},
                                               {-0.7742777504451226, 8.589938268922118},
                                               kink};
  double area = 0;
  for (std::size_t k = 0; k < q.quads.size(); ++k) {
    if (q.quadDomain[k] != 0) continue;
    for (int c = 0; c < 4; ++c) {
      const Eigen::Vector2d& a = q.vertices[q.quads[k][c]];
      const Eigen::Vector2d& b = q.vertices[q.quads[k][(c + 1) % 4]];
      area += 0.5 * (a.x() * b.y() - b.x() * a.y());
    }
  }
  EXPECT_NEAR(area, plane::signedArea(strip0), 1e-9);
}

// Corpus shapes (bench/corpus) that needed a second background size.
//
// icons/docker: a box of the whale's stack, a rounded square 7 background sizes wide
// (corner radii 0.6 h): its four singularities' lines all went as lenses and left a
// face with no corner, refused. A field line across it makes two faces of two
// corners each (lens patterns, the O-grid's four valence-3 vertices).
TEST(LayoutRegressions, AFaceWithoutCornersIsCutByAFieldLine) {
  expectRepairedLayoutMeshes("icon_docker.cqmesh", "had 0 corner(s): added a field line", 0.024616502917178026);
}

// coastlines/country_united_states_of_america: a line running close along the coast
// cuts across a notch of it; its polyline and the coast make a clockwise face outside
// the domain, taken for a hole no line reaches, and the face around it was refused.
// The line's edge there went, as a sliver's does ("runs clockwise, outside the
// domain"); since session 17 the clean-up drops that piece before the face walk (it
// runs between two nodes on the coast with its middle outside the domain).
TEST(LayoutRegressions, AFaceOutsideTheDomainLosesItsLine) {
  expectRepairedLayoutMeshes("coastline_usa.cqmesh", "ran outside the domains", 0.11346641914731247);
}

}  // namespace
}  // namespace crossquad
