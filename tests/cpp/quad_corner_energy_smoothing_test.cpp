// The final corner-energy smoothing of the whole mesh (meshBlocks step 4c,
// SmoothingOptions::cornerEnergyIterations): on the disk at 7,844 quads, the
// issue-18 targets (scaled Jacobian mean >= 0.997, 5th percentile >= 0.99) are met,
// the minimum (the valence-3 vertices' 0.866) is kept, and both targets are missed
// with the pass disabled, so the test fails without it.
#include <gtest/gtest.h>

#include <string>

#include "io/mesh_input_file.hpp"
#include "pipeline.hpp"

namespace crossquad {
namespace {

QuadQuality diskAt7800Quads(int cornerEnergyIterations) {
  Pipeline p(readMeshInputFile(std::string(CROSSQUAD_SOURCE_DIR) + "/tests/data/disk.cqmesh"));
  p.solveField();
  p.findSingularities();
  p.buildLayout();
  QuadMeshOptions qo;
  qo.size = 0.0187;
  qo.smoothing.cornerEnergyIterations = cornerEnergyIterations;
  return p.meshBlocks(qo).quality;
}

TEST(CornerEnergySmoothing, TheDiskMeetsTheMeanAndFifthPercentileTargetsAndKeepsItsMinimum) {
  const QuadQuality with = diskAt7800Quads(SmoothingOptions{}.cornerEnergyIterations);
  const QuadQuality without = diskAt7800Quads(0);
  ASSERT_GT(with.quads, 7000);
  EXPECT_EQ(with.quads, without.quads);
  EXPECT_EQ(with.inverted, 0);
  EXPECT_TRUE(with.conforming);
  EXPECT_GE(with.scaledJacobian.mean, 0.997);
  EXPECT_GE(with.scaledJacobian.p5, 0.99);
  EXPECT_GE(with.scaledJacobian.min, without.scaledJacobian.min);
  EXPECT_LT(without.scaledJacobian.mean, 0.997);
  EXPECT_LT(without.scaledJacobian.p5, 0.99);
}

}  // namespace
}  // namespace crossquad
