// VertexStar (quad/vertex_star.hpp) gives the vertex optimisers the scaled Jacobians
// of the quads around a vertex at trial positions: the same values as
// quadScaledJacobian with the vertex moved there.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "quad/quad_quality.hpp"
#include "quad/vertex_star.hpp"

namespace crossquad {
namespace {

TEST(VertexStar, MatchesQuadScaledJacobianAtTrialPositions) {
  // A 3 x 3 grid of vertices, jittered, centre vertex 4, and its four quads
  // (counter-clockwise, the centre at a different corner in each).
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.3, 0.3);
  for (int round = 0; round < 50; ++round) {
    std::vector<Eigen::Vector2d> x;
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) x.emplace_back(i + jitter(rng), j + jitter(rng));
    const std::vector<std::array<int, 4>> quads{{0, 1, 4, 3}, {1, 2, 5, 4}, {4, 5, 8, 7}, {3, 4, 7, 6}};
    const std::vector<int> around{0, 1, 2, 3};
    const VertexStar star(x, quads, around, 4);
    for (int trial = 0; trial < 10; ++trial) {
      // Far enough to fold some quads too (negative values must match as well).
      const Eigen::Vector2d p(1 + 2 * jitter(rng), 1 + 2 * jitter(rng));
      std::vector<Eigen::Vector2d> moved = x;
      moved[4] = p;
      double m = 1, sum = 0;
      for (const auto& q : quads) {
        const double s = quadScaledJacobian(moved, q);
        m = std::min(m, s);
        sum += s;
      }
      const auto [starMin, starSum] = star.minAndSum(p);
      EXPECT_NEAR(starMin, m, 1e-13);
      EXPECT_NEAR(starSum, sum, 1e-12);
      EXPECT_NEAR(star.min(p), m, 1e-13);
    }
  }
}

TEST(VertexStar, ADegenerateEdgeCountsAsZero) {
  // The vertex on top of its neighbour: that corner has an edge of length 0.
  const std::vector<Eigen::Vector2d> x{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const std::vector<std::array<int, 4>> quads{{0, 1, 2, 3}};
  const VertexStar star(x, quads, std::vector<int>{0}, 0);
  EXPECT_NEAR(star.min({0, 0}), 1.0, 1e-15);
  EXPECT_EQ(star.min({1, 0}), 0.0);
}

}  // namespace
}  // namespace crossquad
