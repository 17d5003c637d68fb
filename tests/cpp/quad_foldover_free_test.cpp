// untangleFoldoverFree (foldover_free_untangling.hpp): the global barrier untangler
// must unfold patches that admit a valid position of their free vertices, leave the
// fixed vertices where they are, keep to its counts, and give back the start when
// it cannot do better.
#include <gtest/gtest.h>

#include <array>
#include <random>
#include <vector>

#include "quad/foldover_free_untangling.hpp"
#include "quad/quad_quality.hpp"
#include "quad/smoothing.hpp"

using namespace crossquad;

namespace {

struct Patch {
  std::vector<Eigen::Vector2d> x;
  std::vector<std::array<int, 4>> quads;
  std::vector<int> freeVertices;
};

/// An n x n grid of quads whose boundary nodes lie on the boundary of `boundary`
/// (a map of the unit square's boundary, evaluated at its nodes) and whose interior
/// nodes are put by `interior`.
template <class B, class I>
Patch grid(int n, B boundary, I interior) {
  Patch p;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double u = double(i) / n, v = double(j) / n;
      const bool onBoundary = i == 0 || j == 0 || i == n || j == n;
      p.x.push_back(onBoundary ? boundary(u, v) : interior(u, v));
      if (!onBoundary) p.freeVertices.push_back(j * (n + 1) + i);
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i;
      p.quads.push_back({a, a + 1, a + n + 2, a + n + 1});
    }
  return p;
}

int inverted(const Patch& p) {
  int n = 0;
  for (const auto& q : p.quads) n += !(quadScaledJacobian(p.x, q) > 0);
  return n;
}

}  // namespace

TEST(FoldoverFreeUntangling, UnfoldsAScrambledGrid) {
  // A 12 x 12 grid of the unit square whose interior nodes are thrown anywhere in it.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> any(0.05, 0.95);
  Patch p = grid(
      12, [](double u, double v) { return Eigen::Vector2d(u, v); },
      [&](double, double) { return Eigen::Vector2d(any(rng), any(rng)); });
  const std::vector<Eigen::Vector2d> start = p.x;
  const int before = inverted(p);
  ASSERT_GT(before, 30);
  FoldoverFreeOptions o;
  const FoldoverFreeResult r = untangleFoldoverFree(p.x, p.quads, p.freeVertices, o);
  EXPECT_EQ(r.invertedBefore, before);
  EXPECT_TRUE(r.untangled);
  EXPECT_TRUE(r.applied);
  EXPECT_EQ(inverted(p), 0);
  EXPECT_GT(r.minDetAfter, 0);
  EXPECT_LE(r.outerIterations, o.outerIterations);
  for (std::size_t v = 0; v < p.x.size(); ++v)
    if (std::find(p.freeVertices.begin(), p.freeVertices.end(), int(v)) == p.freeVertices.end())
      EXPECT_EQ(p.x[v], start[v]) << v;
}

TEST(FoldoverFreeUntangling, UnfoldsAShakenGridUnderANotch) {
  // The top side of the square dips in a V to (0.5, 0.3), a non-convex patch; its
  // transfinite interpolation is valid, then every interior node is shaken by up to
  // 0.15 (two grid spacings): many quads fold, some nodes leave the patch.
  const auto boundary = [](double u, double v) {
    if (v < 1) return Eigen::Vector2d(u, v);
    return Eigen::Vector2d(u, 1 - 1.4 * (0.5 - std::abs(u - 0.5)));
  };
  const int n = 16;
  const auto tfi = [&](double u, double v) {
    const Eigen::Vector2d b = boundary(u, 0), t = boundary(u, 1), l = boundary(0, v), r = boundary(1, v);
    return Eigen::Vector2d((1 - v) * b + v * t + (1 - u) * l + u * r -
                           ((1 - u) * (1 - v) * boundary(0, 0) + u * (1 - v) * boundary(1, 0) +
                            (1 - u) * v * boundary(0, 1) + u * v * boundary(1, 1)));
  };
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> shake(-0.15, 0.15);
  Patch p = grid(n, boundary, [&](double u, double v) {
    return Eigen::Vector2d(tfi(u, v) + Eigen::Vector2d(shake(rng), shake(rng)));
  });
  ASSERT_GT(inverted(p), 20);
  Patch q = p;
  untangleAndSmooth(q.x, q.quads, q.freeVertices, SmoothingOptions{});
  const FoldoverFreeResult r = untangleFoldoverFree(p.x, p.quads, p.freeVertices);
  EXPECT_TRUE(r.untangled);
  EXPECT_EQ(inverted(p), 0);
  EXPECT_LT(inverted(p), inverted(q) + 1);
  // The comparison that motivates the method, recorded (the vertex-by-vertex
  // untangler is not required to fail here).
  RecordProperty("vertexByVertexInverted", inverted(q));
}

TEST(FoldoverFreeUntangling, GivesBackTheStartWhenNoValidPositionExists) {
  // One free vertex in a 2 x 2 grid whose right-hand middle boundary node is pulled
  // across to the left: the boundary polygon crosses itself, no position of the
  // centre makes all four quads valid.
  Patch p = grid(
      2, [](double u, double v) { return Eigen::Vector2d(u, v); },
      [](double, double) { return Eigen::Vector2d(0.5, 0.5); });
  p.x[5] = {-0.5, 0.5};  // vertex (2, 1)
  const std::vector<Eigen::Vector2d> start = p.x;
  const int before = inverted(p);
  ASSERT_GT(before, 0);
  FoldoverFreeOptions o;
  o.outerIterations = 10;
  const FoldoverFreeResult r = untangleFoldoverFree(p.x, p.quads, p.freeVertices, o);
  EXPECT_FALSE(r.untangled);
  EXPECT_FALSE(r.applied);
  EXPECT_LE(r.outerIterations, 10);
  EXPECT_EQ(p.x, start);
}
