// untangleAcrossBlocks: the rescue for a block that its own interior cannot unfold
// (quad_mesh.cpp step 4a). Here the blocks are single quads, so no block has an
// interior vertex: only the shared vertices can move.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "quad/quad_quality.hpp"
#include "quad/smoothing.hpp"

using namespace crossquad;

namespace {

// A 2 x 2 grid of unit quads (four one-quad blocks) on [0, 2]^2; vertex (i, j) at 3 j + i.
struct Grid {
  std::vector<Eigen::Vector2d> x;
  std::vector<std::array<int, 4>> quads;
  std::vector<char> fixed;
};

Grid twoByTwo() {
  Grid g;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) g.x.emplace_back(i, j);
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) g.quads.push_back({3 * j + i, 3 * j + i + 1, 3 * j + i + 4, 3 * j + i + 3});
  g.fixed.assign(9, 1);
  g.fixed[4] = 0;  // the centre: the corner shared by the four blocks
  return g;
}

int inverted(const Grid& g) {
  int n = 0;
  for (const auto& q : g.quads) n += quadScaledJacobian(g.x, q) <= 0;
  return n;
}

}  // namespace

TEST(UntangleAcrossBlocks, MovesTheSharedCornerOutOfAFold) {
  Grid g = twoByTwo();
  g.x[4] = {1.9, 1.95};  // pushed past the far corner: the quad at the origin stays, others fold
  const int before = inverted(g);
  ASSERT_GT(before, 0);
  const CrossBlockUntangling u = untangleAcrossBlocks(g.x, g.quads, g.fixed, SmoothingOptions{});
  EXPECT_EQ(u.invertedBefore, before);
  EXPECT_EQ(u.invertedAfter, 0);
  EXPECT_EQ(inverted(g), 0);
  EXPECT_GT(u.moves, 0);
  EXPECT_EQ(u.freeVertices, 1);
  EXPECT_EQ(u.rings, 2);  // the first, smallest neighbourhood sufficed
  // The fixed vertices did not move.
  for (int v = 0; v < 9; ++v)
    if (g.fixed[v]) EXPECT_EQ(g.x[v], Eigen::Vector2d(v % 3, v / 3)) << v;
}

TEST(UntangleAcrossBlocks, LeavesAValidMeshAlone) {
  Grid g = twoByTwo();
  g.x[4] = {1.2, 0.9};
  const std::vector<Eigen::Vector2d> start = g.x;
  const CrossBlockUntangling u = untangleAcrossBlocks(g.x, g.quads, g.fixed, SmoothingOptions{});
  EXPECT_EQ(u.invertedBefore, 0);
  EXPECT_EQ(u.moves, 0);
  EXPECT_EQ(g.x, start);
}

TEST(UntangleAcrossBlocks, ReportsAFoldThatNoFreeVertexCanUndo) {
  // Every vertex fixed: the fold stays and is reported as such (the caller then
  // refuses the mesh naming the block).
  Grid g = twoByTwo();
  g.x[4] = {1.9, 1.95};
  g.fixed[4] = 1;
  const CrossBlockUntangling u = untangleAcrossBlocks(g.x, g.quads, g.fixed, SmoothingOptions{});
  EXPECT_GT(u.invertedAfter, 0);
  EXPECT_EQ(u.invertedAfter, u.invertedBefore);
  EXPECT_EQ(u.moves, 0);
}
