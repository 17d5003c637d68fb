// Fuzz cases (bench/fuzz) the layout once got wrong, on the background triangulation
// the front end makes for them (tests/data/*.cqmesh, scripts/dump_mesh.mjs), meshed
// at the size the command line uses for them.
#include <gtest/gtest.h>

#include <string>

#include "io/mesh_input_file.hpp"
#include "pipeline.hpp"

namespace crossquad {
namespace {

// short_edges-s1-i7: polylines with steps of 1e-3 of the diagonal. A step (a spike
// of 21 deg next to a reflex corner of 225 deg, 0.1 h apart) was a block corner
// pair, and the quad at the reflex corner was inverted whatever the smoothing did
// (scaled Jacobian -0.71). The reflex end of the step is now a kink of a side.
TEST(LayoutRegressions, ShortEdgesStepIsNoReflexBlockCorner) {
  Pipeline p(readMeshInputFile(std::string(CROSSQUAD_SOURCE_DIR) + "/tests/data/short_edges-s1-i7.cqmesh"));
  p.solveField();
  p.findSingularities();
  const BlockLayout& l = p.buildLayout();
  bool stepRepair = false;
  for (const auto& x : l.defects) {
    EXPECT_TRUE(x.repaired) << x.what;
    stepRepair |= x.what.find("at a step of a curve") != std::string::npos;
  }
  EXPECT_TRUE(stepRepair);
  QuadMeshOptions qo;
  qo.size = 0.015444784995833858;  // the command line's default size for this geometry
  const QuadMesh& q = p.meshBlocks(qo);
  EXPECT_GT(q.quality.quads, 0);
  EXPECT_EQ(q.quality.inverted, 0);
  EXPECT_TRUE(q.quality.conforming);
  EXPECT_GT(q.quality.scaledJacobian.min, 0);
}

// arcs_splines-s1-i12: a four-sided face with a reflex corner (a line ending near a
// curved boundary) was taken as a block; the quad at that corner was inverted
// (scaled Jacobian -0.99). A face with 3 or 4 corners one of which is reflex now gets
// the repair line from that corner, like a face with 5.
TEST(LayoutRegressions, FourCornerFaceWithReflexCornerGetsALine) {
  Pipeline p(readMeshInputFile(std::string(CROSSQUAD_SOURCE_DIR) + "/tests/data/arcs_splines-s1-i12.cqmesh"));
  p.solveField();
  p.findSingularities();
  const BlockLayout& l = p.buildLayout();
  bool lineAdded = false;
  for (const auto& x : l.defects) {
    EXPECT_TRUE(x.repaired) << x.what;
    lineAdded |= x.what.find("had 4 corners: added a field line") != std::string::npos;
  }
  EXPECT_TRUE(lineAdded);
  QuadMeshOptions qo;
  qo.size = 0.06705162340775936;  // the command line's default size for this geometry
  const QuadMesh& q = p.meshBlocks(qo);
  EXPECT_GT(q.quality.quads, 0);
  EXPECT_EQ(q.quality.inverted, 0);
  EXPECT_TRUE(q.quality.conforming);
  EXPECT_GT(q.quality.scaledJacobian.min, 0);
}

}  // namespace
}  // namespace crossquad
