// Quality measures of CONTRACT.md section 3 on hand-made quads.
#include <gtest/gtest.h>

#include <cmath>

#include "quad/quad_quality.hpp"

namespace crossquad {
namespace {

using V = Eigen::Vector2d;
constexpr double kPi = 3.14159265358979323846;

TEST(QuadQuality, UnitSquareHasScaledJacobianOne) {
  EXPECT_DOUBLE_EQ(quadScaledJacobian({V(0, 0), V(1, 0), V(1, 1), V(0, 1)}), 1.0);
  EXPECT_DOUBLE_EQ(quadMinAngleDeg({V(0, 0), V(1, 0), V(1, 1), V(0, 1)}), 90.0);
}

TEST(QuadQuality, RhombusOfSixtyDegreesHasScaledJacobianSinSixty) {
  const V a(0, 0), b(1, 0), d(std::cos(kPi / 3), std::sin(kPi / 3));
  const std::array<V, 4> rhombus{a, b, b + d, d};
  EXPECT_NEAR(quadScaledJacobian(rhombus), std::sin(kPi / 3), 1e-15);
  EXPECT_NEAR(quadMinAngleDeg(rhombus), 60.0, 1e-12);
}

TEST(QuadQuality, ScaledJacobianIsScaleAndRotationInvariant) {
  const std::array<V, 4> q{V(0, 0), V(2, 0.3), V(2.2, 1.7), V(-0.1, 1.1)};
  std::array<V, 4> r;
  const double c = std::cos(0.7), s = std::sin(0.7);
  for (int k = 0; k < 4; ++k) r[k] = 3.5 * V(c * q[k].x() - s * q[k].y(), s * q[k].x() + c * q[k].y()) + V(5, -2);
  EXPECT_NEAR(quadScaledJacobian(q), quadScaledJacobian(r), 1e-14);
  EXPECT_NEAR(quadMinAngleDeg(q), quadMinAngleDeg(r), 1e-11);
}

TEST(QuadQuality, InvertedQuadsAreNegativeAndCounted) {
  // Clockwise square (orientation flipped) and a bow-tie.
  EXPECT_DOUBLE_EQ(quadScaledJacobian({V(0, 0), V(0, 1), V(1, 1), V(1, 0)}), -1.0);
  EXPECT_LT(quadScaledJacobian({V(0, 0), V(1, 0), V(0, 1), V(1, 1)}), 0.0);
  // A reflex (arrow) quad: at (1.5, 0.5), e1 = (-1.5, -0.5), e2 = (0.5, 1.5): -2 / 2.5.
  EXPECT_NEAR(quadScaledJacobian({V(0, 0), V(2, 0), V(2, 2), V(1.5, 0.5)}), -0.8, 1e-12);
  // Degenerate: a zero-length edge counts as 0 (inverted).
  EXPECT_DOUBLE_EQ(quadScaledJacobian({V(0, 0), V(0, 0), V(1, 1), V(0, 1)}), 0.0);

  const std::vector<V> vertices{V(0, 0), V(1, 0), V(2, 0), V(0, 1), V(1, 1), V(2, 1)};
  // Quad 0 counter-clockwise, quad 1 clockwise (inverted).
  const std::vector<std::array<int, 4>> quads{{0, 1, 4, 3}, {1, 4, 5, 2}};
  const QuadQuality q = measureQuadQuality(vertices, quads);
  EXPECT_EQ(q.quads, 2);
  EXPECT_EQ(q.inverted, 1);
  EXPECT_DOUBLE_EQ(q.scaledJacobian.min, -1.0);
  EXPECT_DOUBLE_EQ(q.scaledJacobian.mean, 0.0);
  // Edge 1-4 is used twice in the same direction: not conforming.
  EXPECT_FALSE(q.conforming);
}

TEST(QuadQuality, StatsAndTopologyOfAGrid) {
  // 3 x 3 grid of unit squares: 16 vertices, 4 interior of valence 4, 12 boundary.
  std::vector<V> vertices;
  for (int j = 0; j <= 3; ++j)
    for (int i = 0; i <= 3; ++i) vertices.push_back(V(i, j));
  std::vector<std::array<int, 4>> quads;
  std::vector<int> domain;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      const int v = 4 * j + i;
      quads.push_back({v, v + 1, v + 5, v + 4});
      domain.push_back(i < 2 ? 0 : 1);
    }
  const QuadQuality q = measureQuadQuality(vertices, quads, domain);
  EXPECT_EQ(q.vertices, 16);
  EXPECT_EQ(q.boundaryVertices, 12);
  EXPECT_EQ(q.irregularInterior, 0);
  EXPECT_TRUE(q.conforming);
  EXPECT_EQ(q.valence[5], 4);
  EXPECT_EQ(q.valence[0], 2);
  EXPECT_EQ(q.valence[1], 3);
  ASSERT_EQ(q.domains.size(), 2u);
  EXPECT_EQ(q.domains[0].quads, 6);
  EXPECT_EQ(q.domains[1].quads, 3);
  EXPECT_EQ(q.domains[1].irregularInterior, 0);  // a 1 x 3 strip has no interior vertex
  EXPECT_DOUBLE_EQ(q.scaledJacobian.p5, 1.0);

  // A hanging node: the boundary list says edge 1-2 of the bottom is interior, so the
  // mesh (which uses it once) is not conforming.
  const QuadQuality h = measureQuadQuality(vertices, quads, domain, {{0, 1}});
  EXPECT_FALSE(h.conforming);
}

TEST(QuadQuality, PercentileInterpolatesOrderStatistics) {
  std::vector<double> v;
  for (int k = 0; k <= 100; ++k) v.push_back(100 - k);  // 0..100
  const QualityStats s = qualityStats(v);
  EXPECT_DOUBLE_EQ(s.min, 0);
  EXPECT_DOUBLE_EQ(s.mean, 50);
  EXPECT_DOUBLE_EQ(s.p5, 5);
}

}  // namespace
}  // namespace crossquad
