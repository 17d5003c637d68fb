// Blocks of 2 to 6 corners meshed by their patterns (block_pattern.hpp): the default
// pattern on free counts, and every side count with an even total forced on them
// (fixed segment counts), which the conversion ladder must accept.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "quad/block_pattern.hpp"
#include "quad/interval_assignment.hpp"
#include "quad/quad_mesh.hpp"
#include "quad_test_layouts.hpp"

namespace crossquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

/// A convex N-gon (N >= 3) on the unit circle, its corners jittered by up to
/// `jitter` of the regular spacing; or for N = 2 a lens of two circular arcs meeting
/// at (+-1, 0) at about 90 degrees. One edge (curve) per side.
BlockLayout polygonBlock(int n, double jitter, std::mt19937& rng) {
  testing::LayoutBuilder lb;
  std::vector<int> nodes, edges;
  if (n == 2) {
    nodes = {lb.node(-1, 0), lb.node(1, 0)};
    edges.push_back(lb.arc(nodes[0], nodes[1], Eigen::Vector2d(0, 1), 12, 0));   // the lower arc, ccw about (0, 1)
    edges.push_back(lb.arc(nodes[1], nodes[0], Eigen::Vector2d(0, -1), 12, 1));  // the upper arc, ccw about (0, -1)
  } else {
    std::uniform_real_distribution<double> u(-jitter, jitter);
    for (int i = 0; i < n; ++i) {
      const double a = 2 * kPi * (i + u(rng)) / n;
      nodes.push_back(lb.node(std::cos(a), std::sin(a)));
    }
    for (int i = 0; i < n; ++i) edges.push_back(lb.line(nodes[i], nodes[(i + 1) % n], i));
  }
  std::vector<std::vector<int>> sides;
  for (int e : edges) sides.push_back({e});
  lb.block(0, nodes, sides);
  return lb.layout;
}

void expectSoundMesh(const QuadMesh& m) {
  EXPECT_EQ(m.quality.inverted, 0);
  EXPECT_GT(m.quality.scaledJacobian.min, 0);
  EXPECT_TRUE(m.quality.conforming) << (m.quality.conformityProblems.empty() ? "" : m.quality.conformityProblems[0]);
  EXPECT_EQ(m.quality.triangles, 0);
  // The irregular vertices are exactly those the patterns added.
  int added = 0;
  for (const BlockGrid& g : m.blockGrids) added += g.patternIrregular;
  EXPECT_EQ(m.quality.irregularInterior, added);
}

TEST(BlockPattern, EveryPatternIsSound) {
  for (int n = 2; n <= 6; ++n) {
    EXPECT_EQ(checkPattern(defaultPattern(n)), "") << n;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        if (a != b) EXPECT_EQ(checkPattern(ringLensPattern(n, a, b)), "") << n;
    if (n >= 3)
      for (int k = 0; k < n; ++k) EXPECT_EQ(checkPattern(cornerCutPattern(n, k)), "") << n << " " << k;
  }
  EXPECT_THROW(defaultPattern(7), std::invalid_argument);
  EXPECT_THROW(cornerCutPattern(2, 0), std::invalid_argument);
}

TEST(BlockPattern, DefaultPatternsAddThePoincareHopfMinimum) {
  // Every corner keeps one quad, so a face of N corners needs interior indices
  // summing to 4 - N: 2 valence-3 vertices for a lens, one valence-3 for a triangle,
  // one valence-5 (-6) vertex for a pentagon (hexagon).
  std::mt19937 rng(7);
  const int expected[] = {0, 0, 2, 1, 0, 1, 1};
  for (int n = 2; n <= 6; ++n) {
    QuadMeshOptions o;
    o.size = 0.12;
    const QuadMesh m = meshBlocks(polygonBlock(n, 0.1, rng), o);
    std::printf("[figures] %d corners: quads %d irregular %d SJ min %.3f mean %.3f pattern %s\n", n, m.quality.quads,
                m.quality.irregularInterior, m.quality.scaledJacobian.min, m.quality.scaledJacobian.mean,
                patternKindName(m.blockGrids[0].pattern));
    expectSoundMesh(m);
    EXPECT_EQ(m.quality.irregularInterior, expected[n]) << n << " corners";
    EXPECT_EQ(m.patternConversions, 0);
  }
}

TEST(BlockPattern, AnyEvenSubdivisionOfTheSidesMeshes) {
  // Random side counts with an even total, kept exactly: the default pattern where
  // they fit it, else the conversion ladder (corner cut, ring lens) finds one. From 6
  // segments a side: the ring takes 2 of them, and a lens triangle needs sides of 2
  // (the ring lens takes ANY counts only up to a multiple, which a free solve may
  // choose; fixed counts this small are the test's own choice).
  std::mt19937 rng(2024);
  std::uniform_int_distribution<int> count(6, 12);
  int trials = 0, converted = 0;
  for (int n = 2; n <= 6; ++n)
    for (int trial = 0; trial < 24; ++trial) {
      const BlockLayout layout = polygonBlock(n, 0.15, rng);
      std::vector<int> fixed(n);
      int total = 0;
      for (int i = 0; i < n; ++i) total += fixed[i] = count(rng);
      if (total % 2) ++fixed[0];
      QuadMeshOptions o;
      o.size = 0.2;
      o.fixedSegments = fixed;
      QuadMesh m;
      ASSERT_NO_THROW(m = meshBlocks(layout, o)) << n << " corners, trial " << trial;
      for (int i = 0; i < n; ++i) EXPECT_EQ(m.edgeSegments[i], fixed[i]);
      expectSoundMesh(m);
      ++trials;
      converted += m.patternConversions > 0;
    }
  std::printf("[figures] %d fixed subdivisions meshed, %d needed another pattern than the default\n", trials,
              converted);
  EXPECT_GT(converted, 0);  // the ladder was exercised
}

TEST(BlockPattern, RingLensTakesCountsNoOtherPatternTakes) {
  // A square with sides 13, 5, 5, 5: a grid needs 13 = 5; the ring lens between
  // corners 0 and 2 (inner sides 11, 3, 3, 3: lens sides 14 and 6) takes it.
  std::mt19937 rng(1);
  const BlockLayout layout = polygonBlock(4, 0.0, rng);
  IntervalAssignmentOptions io;
  io.size = 0.2;
  io.fixedSegments = {13, 5, 5, 5};
  EXPECT_THROW(assignIntervals(layout, io), IntervalInfeasible);
  const IntervalAssignment a = assignIntervals(layout, io, {ringLensPattern(4, 0, 2)});
  EXPECT_EQ(a.edgeSegments, (std::vector<int>{13, 5, 5, 5}));
}

}  // namespace
}  // namespace crossquad
