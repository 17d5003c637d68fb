// The disk: four valence-3 singularities, symmetric, near 0.8 R once converged.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_meshes.hpp"

namespace crossquad {
namespace {

using namespace crossquad::testing;
constexpr double kPi = 3.14159265358979323846;

/// Four valence 3, each radius within 5% of their mean, consecutive angles 90 +- 10.
void expectDiskPattern(const SolvedField& s, Eigen::Vector2d centre, double R) {
  EXPECT_TRUE(s.field.converged);
  ASSERT_EQ(s.singularities.singularities.size(), 4u);
  EXPECT_EQ(s.singularities.valence3, 4);
  EXPECT_TRUE(s.singularities.boundaryResolved);
  std::vector<double> radius, angle;
  for (const auto& x : s.singularities.singularities) {
    radius.push_back(std::hypot(x.x - centre.x(), x.y - centre.y()));
    angle.push_back(std::atan2(x.y - centre.y(), x.x - centre.x()));
  }
  double mean = 0;
  for (double r : radius) mean += r / 4;
  for (double r : radius) EXPECT_LT(std::abs(r - mean), 0.05 * mean) << r << " vs mean " << mean;
  EXPECT_GT(mean, 0.77 * R);
  // The Ginzburg-Landau optimum of the continuous problem is 0.85 R; the discrete
  // problem has pinned local minima on both sides of it (measured 0.77 to 0.82 R for
  // the paper iteration, 0.86 to 0.88 R for coarse-to-fine Newton, at lower J).
  EXPECT_LT(mean, 0.9 * R);
  std::sort(angle.begin(), angle.end());
  for (int i = 0; i < 4; ++i) {
    const double gap = (i < 3 ? angle[i + 1] - angle[i] : angle[0] + 2 * kPi - angle[3]) * 180 / kPi;
    EXPECT_NEAR(gap, 90, 10);
  }
}

TEST(FieldDisk, FourValence3Symmetric) { expectDiskPattern(solveField(disk({0, 0}, 1, 0, 0.042)), {0, 0}, 1); }

TEST(FieldDisk, OffCentreAndAnotherStartAngle) {
  expectDiskPattern(solveField(disk({3.5, -1.25}, 1, 0, 0.042)), {3.5, -1.25}, 1);
  expectDiskPattern(solveField(disk({0, 0}, 1, 1.0, 0.042)), {0, 0}, 1);
  expectDiskPattern(solveField(disk({0.2, 0.1}, 2, 0.3, 0.084)), {0.2, 0.1}, 2);
}

TEST(FieldDisk, RotatingTheDiskRotatesItsSingularities) {
  const double h = 0.042;
  const auto base = disk({0, 0}, 1, 0, h);
  const SolvedField s0 = solveField(base);
  for (double deg : {17.0, 45.0}) {
    const double a = deg * kPi / 180;
    const SolvedField s = solveField(rotatedInput(base, a, {0, 0}));
    expectDiskPattern(s, {0, 0}, 1);
    std::vector<Eigen::Vector2d> expected;
    for (const auto& p : singularPoints(s0.singularities)) expected.push_back(Eigen::Rotation2Dd(a) * p);
    // Not to rounding as for the plate: the disk's continuous problem is invariant
    // under rotation, the singularities can sit at any common angle and only the mesh
    // pins them, so the rounding of the rotated coordinates may tip a singularity
    // into a neighbouring triangle (measured: 0.041 at h = 0.042). One edge length.
    EXPECT_LT(hausdorffOneWay(expected, singularPoints(s.singularities)), h);
  }
}

}  // namespace
}  // namespace crossquad
