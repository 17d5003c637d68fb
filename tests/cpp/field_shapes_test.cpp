// The acceptance shapes of issue 3: answers known without the code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "test_meshes.hpp"

namespace crossquad {
namespace {

using namespace crossquad::testing;
constexpr double kPi = 3.14159265358979323846;

void expectConstantFieldNoSingularity(const TriangleMeshInput& in, double rotation, int concave) {
  const SolvedField s = solveField(in);
  EXPECT_TRUE(s.field.converged);
  EXPECT_EQ(s.singularities.singularities.size(), 0u);
  EXPECT_EQ(static_cast<int>(s.singularities.concaveCorners.size()), concave);
  for (const auto& c : s.singularities.concaveCorners) EXPECT_NEAR(c.angleDeg, 270, 1e-6);
  EXPECT_TRUE(s.singularities.boundaryResolved);
  const Eigen::RowVector2d expected(std::cos(4 * rotation), std::sin(4 * rotation));
  double deviation = 0;
  for (int v = 0; v < s.mesh.vertexCount(); ++v)
    deviation = std::max(deviation, (s.field.field.row(v) - expected).norm());
  EXPECT_LT(deviation, 1e-9);
  EXPECT_LT(s.field.energyFinal, 1e-12);
}

TEST(FieldShapes, SquareRectangleLAndUHaveAConstantFieldAndNoSingularity) {
  expectConstantFieldNoSingularity(unitSquare(0.03), 0, 0);
  expectConstantFieldNoSingularity(rectangle(2, 1, 0.04), 0, 0);
  expectConstantFieldNoSingularity(lShape(0.045), 0, 1);
  expectConstantFieldNoSingularity(uShape(0.06), 0, 2);
}

TEST(FieldShapes, RotatedLShapeStaysConstantWithOneConcaveCorner) {
  for (double deg : {17.0, 45.0}) {
    const double a = deg * kPi / 180;
    const auto in = rotatedInput(lShape(0.045), a, {1, 1});
    expectConstantFieldNoSingularity(in, a, 1);
    const SolvedField s = solveField(in);
    ASSERT_EQ(s.singularities.concaveCorners.size(), 1u);
    // The concave corner (1, 1) is the rotation centre.
    EXPECT_NEAR(s.singularities.concaveCorners[0].x, 1, 1e-12);
    EXPECT_NEAR(s.singularities.concaveCorners[0].y, 1, 1e-12);
  }
}

TEST(FieldShapes, EquilateralTriangleHasOneValence3AtTheCentroid) {
  const double h = 0.016;
  const SolvedField s = solveField(equilateralTriangle(h));
  EXPECT_TRUE(s.field.converged);
  ASSERT_EQ(s.singularities.singularities.size(), 1u);
  const auto& x = s.singularities.singularities[0];
  EXPECT_EQ(x.valence, 3);
  // By symmetry the continuous singularity is at the centroid; the discrete one is
  // pinned by the (unsymmetric) mesh within about an edge length of it.
  EXPECT_LT(std::hypot(x.x - 0.5, x.y - std::sqrt(3.0) / 6), 1.5 * h);
  EXPECT_TRUE(s.singularities.boundaryResolved);
}

void expectPlate(const SolvedField& s, double h, Eigen::Vector2d centre, double rotation) {
  EXPECT_TRUE(s.field.converged);
  EXPECT_EQ(s.singularities.valence5, 4);
  EXPECT_EQ(s.singularities.valence3, 0);
  EXPECT_EQ(s.singularities.domainIndexSum[0], -4);
  EXPECT_TRUE(s.singularities.boundaryResolved);
  // Symmetric about the diagonals of the plate: four at equal distance from the
  // centre, on the diagonals (the domain's symmetry), within an edge length.
  for (const auto& x : s.singularities.singularities) {
    const Eigen::Vector2d d = Eigen::Rotation2Dd(-rotation) * (Eigen::Vector2d(x.x, x.y) - centre);
    EXPECT_NEAR(std::abs(d.x()), std::abs(d.y()), 2 * h) << d.transpose();
  }
}

TEST(FieldShapes, PlateWithAHoleHasFourValence5) {
  const double h = 0.05;
  expectPlate(solveField(plateWithHole(h)), h, {1, 1}, 0);
}

TEST(FieldShapes, QuarterCircleRectangleHasTwoMirrorSymmetricValence5) {
  const double h = 0.032;
  const SolvedField s = solveField(quarterCircleRectangle(h));
  EXPECT_TRUE(s.field.converged);
  ASSERT_EQ(s.singularities.singularities.size(), 2u);
  EXPECT_EQ(s.singularities.valence5, 2);
  EXPECT_TRUE(s.singularities.boundaryResolved);
  const auto& a = s.singularities.singularities[0];
  const auto& b = s.singularities.singularities[1];
  // Mirror about x = 1.
  EXPECT_LT(std::hypot(a.x - (2 - b.x), a.y - b.y), h);
}

TEST(FieldShapes, RotatingThePlateRotatesItsSingularities) {
  const double h = 0.05;
  const auto base = plateWithHole(h);
  const SolvedField s0 = solveField(base);
  for (double deg : {17.0, 45.0}) {
    const double a = deg * kPi / 180;
    const SolvedField s = solveField(rotatedInput(base, a, {1, 1}));
    expectPlate(s, h, {1, 1}, a);
    ASSERT_EQ(s.singularities.singularities.size(), s0.singularities.singularities.size());
    std::vector<Eigen::Vector2d> expected;
    for (const auto& p : singularPoints(s0.singularities))
      expected.push_back(Eigen::Vector2d(1, 1) + Eigen::Rotation2Dd(a) * (p - Eigen::Vector2d(1, 1)));
    EXPECT_LT(hausdorffOneWay(expected, singularPoints(s.singularities)), 1e-6);
  }
}

TEST(FieldShapes, RefinedTriangulationsGiveTheSameCounts) {
  struct Case {
    TriangleMeshInput coarse, fine;
    int v3, v5;
  };
  const std::vector<Case> cases = {
      {equilateralTriangle(0.032), equilateralTriangle(0.016), 1, 0},
      {plateWithHole(0.1), plateWithHole(0.05), 0, 4},
      {quarterCircleRectangle(0.064), quarterCircleRectangle(0.032), 0, 2},
      {disk({0, 0}, 1, 0, 0.084), disk({0, 0}, 1, 0, 0.042), 4, 0},
      {lShape(0.09), lShape(0.045), 0, 0},
  };
  for (const Case& c : cases)
    for (const auto* in : {&c.coarse, &c.fine}) {
      const SolvedField s = solveField(*in);
      EXPECT_TRUE(s.field.converged);
      EXPECT_EQ(s.singularities.valence3, c.v3);
      EXPECT_EQ(s.singularities.valence5, c.v5);
      EXPECT_TRUE(s.singularities.boundaryResolved);
    }
}

}  // namespace
}  // namespace crossquad
