// The corner pieces of the vertex optimisers (quad/corner_gradient.hpp): their values
// equal quad_quality's, their gradients the central differences of those values, and
// the steepest ascent direction of a minimum is the smallest vector of the hull of
// the active gradients.
#include <gtest/gtest.h>

#include <cmath>

#include "quad/corner_gradient.hpp"
#include "quad/quad_quality.hpp"

namespace crossquad {
namespace {

TEST(CornerGradient, ValuesAreTheCornerScaledJacobiansAndGradientsMatchDifferences) {
  // A skewed convex quad and a non-convex (arrow) one.
  for (const std::vector<Eigen::Vector2d>& shape :
       {std::vector<Eigen::Vector2d>{{0, 0}, {1.3, 0.2}, {1.1, 0.9}, {-0.2, 1.1}},
        std::vector<Eigen::Vector2d>{{0, 0}, {1, 0.3}, {0.3, 0.35}, {0.1, 1}}}) {
    const std::array<int, 4> quad{0, 1, 2, 3};
    double worst = 1;
    for (int v = 0; v < 4; ++v) {
      const std::array<CornerPiece, 4> pieces = quadCornersAround(shape, quad, v);
      for (int k = 0; k < 4; ++k) {
        const double expected = cornerScaledJacobian(shape[(k + 3) % 4], shape[k], shape[(k + 1) % 4]);
        EXPECT_NEAR(pieces[k].value, expected, 1e-14);
        worst = std::min(worst, pieces[k].value);
        for (int d = 0; d < 2; ++d) {
          const double h = 1e-6;
          std::vector<Eigen::Vector2d> plus = shape, minus = shape;
          plus[v][d] += h;
          minus[v][d] -= h;
          const double fd = (cornerScaledJacobian(plus[(k + 3) % 4], plus[k], plus[(k + 1) % 4]) -
                             cornerScaledJacobian(minus[(k + 3) % 4], minus[k], minus[(k + 1) % 4])) /
                            (2 * h);
          EXPECT_NEAR(pieces[k].gradient[d], fd, 1e-7) << "vertex " << v << " corner " << k << " axis " << d;
        }
      }
      // The corner opposite v does not move with it.
      EXPECT_EQ(pieces[(v + 2) % 4].gradient.norm(), 0.0);
    }
    EXPECT_NEAR(worst, quadScaledJacobian(shape, quad), 1e-14);
  }
}

TEST(CornerGradient, MinimumNormInHull) {
  using V = Eigen::Vector2d;
  // One point: itself.
  EXPECT_NEAR((minimumNormInHull({V(2, 1)}) - V(2, 1)).norm(), 0, 1e-15);
  // Two points: the foot of the perpendicular from the origin to their segment.
  EXPECT_NEAR((minimumNormInHull({V(1, 2), V(1, -1)}) - V(1, 0)).norm(), 0, 1e-15);
  // The foot outside the segment: the nearer end.
  EXPECT_NEAR((minimumNormInHull({V(3, 2), V(1, 2)}) - V(1, 2)).norm(), 0, 1e-15);
  // A point inside the hull of the others does not matter; the origin inside: zero.
  EXPECT_NEAR((minimumNormInHull({V(2, 0), V(3, 1), V(3, -1), V(2.5, 0)}) - V(2, 0)).norm(), 0, 1e-15);
  EXPECT_EQ(minimumNormInHull({V(1, 0), V(-1, 1), V(-1, -1)}).norm(), 0.0);
  EXPECT_EQ(minimumNormInHull({V(1, 1), V(-1, -1)}).norm(), 0.0);
  EXPECT_EQ(minimumNormInHull({}).norm(), 0.0);
  // Along the result every point rises at least as fast as its squared norm.
  const std::vector<V> g{V(0.3, 1.2), V(1.1, 0.1), V(0.9, 0.8)};
  const V d = minimumNormInHull(g);
  EXPECT_GT(d.norm(), 0.1);
  for (const V& p : g) EXPECT_GE(p.dot(d), d.squaredNorm() - 1e-12);
}

}  // namespace
}  // namespace crossquad
