// Blocks of 2 to 6 corners meshed by their patterns (block_pattern.hpp): the default
// pattern on free counts, and every side count with an even total forced on them
// (fixed segment counts), which the conversion ladder must accept.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include <map>
#include <set>
#include <utility>

#include "quad/block_pattern.hpp"
#include "quad/interval_assignment.hpp"
#include "quad/pattern_block.hpp"
#include "quad/quad_mesh.hpp"
#include "quad/quad_quality.hpp"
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

/// The square on the unit circle (one edge per side), and interval options that fix
/// its sides' counts.
BlockLayout squareBlock() {
  std::mt19937 rng(1);
  return polygonBlock(4, 0.0, rng);
}
IntervalAssignmentOptions fixedCounts(std::vector<int> counts) {
  IntervalAssignmentOptions io;
  io.size = 0.2;
  io.fixedSegments = std::move(counts);
  return io;
}

TEST(BlockPattern, RingLensTakesCountsNoOtherPatternTakes) {
  // A square with sides 13, 5, 5, 5: a grid needs 13 = 5; the ring lens between
  // corners 0 and 2 (inner sides 11, 3, 3, 3: lens sides 14 and 6) takes it.
  const BlockLayout layout = squareBlock();
  const IntervalAssignmentOptions io = fixedCounts({13, 5, 5, 5});
  EXPECT_THROW(assignIntervals(layout, io), IntervalInfeasible);
  const IntervalAssignment a = assignIntervals(layout, io, {ringLensPattern(4, 0, 2)});
  EXPECT_EQ(a.edgeSegments, (std::vector<int>{13, 5, 5, 5}));
}

TEST(BlockPattern, TransitionTakesThreeToOne) {
  for (int k = 0; k < 4; ++k) EXPECT_EQ(checkPattern(transitionPattern(k)), "") << k;
  EXPECT_THROW(transitionPattern(4), std::invalid_argument);
  EXPECT_STREQ(patternKindName(PatternKind::Transition), "transition");
  // 12 segments on side 0 against 4 on side 2: no grid, the transition with side 0
  // fine; with side 1 fine its rows ask for 4 = 3 x 4 and refuse.
  const BlockLayout layout = squareBlock();
  const IntervalAssignmentOptions io = fixedCounts({12, 4, 4, 4});
  EXPECT_THROW(assignIntervals(layout, io), IntervalInfeasible);
  EXPECT_EQ(assignIntervals(layout, io, {transitionPattern(0)}).edgeSegments, (std::vector<int>{12, 4, 4, 4}));
  EXPECT_THROW(assignIntervals(layout, io, {transitionPattern(1)}), IntervalInfeasible);
}

/// The rectangle [0, 3] x [0, height] as the four vertex chains of a block: 3w
/// uniform segments at the bottom (the fine side 0), w at the top, m on each upright,
/// their k-th point at height height * (k / m)^power (power > 1: fine at the bottom,
/// as a size field grades them).
struct ChainBlock {
  std::vector<Eigen::Vector2d> positions;
  std::vector<std::vector<int>> sides;
};
ChainBlock rectangleChains(int w, int m, double height, double power) {
  ChainBlock c;
  auto add = [&](double x, double y) {
    c.positions.emplace_back(x, y);
    return static_cast<int>(c.positions.size()) - 1;
  };
  const auto y = [&](int k) { return height * std::pow(static_cast<double>(k) / m, power); };
  c.sides.resize(4);
  for (int i = 0; i <= 3 * w; ++i) c.sides[0].push_back(add(3.0 * i / (3 * w), 0));
  c.sides[1].push_back(c.sides[0].back());
  for (int k = 1; k <= m; ++k) c.sides[1].push_back(add(3, y(k)));
  c.sides[2].push_back(c.sides[1].back());
  for (int i = w - 1; i >= 1; --i) c.sides[2].push_back(add(3.0 * i / w, height));
  c.sides[2].push_back(add(0, height));
  c.sides[3].push_back(c.sides[2].back());
  for (int k = m - 1; k >= 1; --k) c.sides[3].push_back(add(0, y(k)));
  c.sides[3].push_back(c.sides[0].front());
  return c;
}

TEST(BlockPattern, TransitionMeshesAConformingRow) {
  // Uniform uprights (rows as high as three fine cells: the templates on side 0) and
  // uprights graded like a size field's (the first rows thinner than a fine cell:
  // the template row further up, a fine grid under it).
  for (const double power : {1.0, 2.5}) {
    const int w = 4, m = 6;
    ChainBlock c = rectangleChains(w, m, 4.0, power);
    const int boundaryVertices = static_cast<int>(c.positions.size());
    std::vector<std::array<int, 4>> quads;
    std::vector<QuadPatch> grids;
    const int irregular = meshPatternBlock(transitionPattern(0), c.sides, {}, c.positions, quads, &grids);
    // 4 quads per template, 3w per fine row under it, w per coarse row over it.
    const int q = static_cast<int>(quads.size());
    const int below = (q - 4 * w - w * (m - 1)) / (2 * w);  // q = 4w + 3w r + w (m - 1 - r)
    EXPECT_EQ(q, 4 * w + 3 * w * below + w * (m - 1 - below)) << power;
    EXPECT_GE(below, 0);
    EXPECT_LT(below, m);
    if (power == 1.0) EXPECT_EQ(below, 0);
    if (power > 1.0) EXPECT_GT(below, 0);
    // Counter-clockwise and shaped like a template at least (every corner 35 degrees or more, before any smoothing).
    for (const auto& quad : quads) EXPECT_GT(quadScaledJacobian(c.positions, quad), 0.57) << power;
    // Conforming: every edge in two quads, or in one and then a segment of a side.
    std::map<std::pair<int, int>, int> uses;
    for (const auto& quad : quads)
      for (int k = 0; k < 4; ++k) ++uses[std::minmax(quad[k], quad[(k + 1) % 4])];
    std::set<std::pair<int, int>> sideSegments;
    for (const auto& side : c.sides)
      for (std::size_t k = 0; k + 1 < side.size(); ++k) sideSegments.insert(std::minmax(side[k], side[k + 1]));
    for (const auto& [edge, n] : uses) {
      EXPECT_TRUE(n == 2 || (n == 1 && sideSegments.count(edge))) << edge.first << "-" << edge.second;
      sideSegments.erase(edge);
    }
    EXPECT_TRUE(sideSegments.empty());  // every side segment bounds a quad
    // The returned count is the inner vertices of valence other than 4.
    std::vector<int> valence(c.positions.size(), 0);
    for (const auto& quad : quads)
      for (int v : quad) ++valence[v];
    int counted = 0;
    for (std::size_t v = boundaryVertices; v < valence.size(); ++v) counted += valence[v] != 4;
    EXPECT_EQ(irregular, counted) << power;
    EXPECT_EQ(irregular, 2 * w + (below + 1 < m ? w - 1 : 0));
    // Every quad the cell of exactly one grid (.p3d).
    std::map<std::array<int, 4>, int> cells;
    for (const QuadPatch& g : grids)
      for (int j = 0; j < g.N; ++j)
        for (int i = 0; i < g.M; ++i) {
          const int m1 = g.M + 1;
          std::array<int, 4> cell{g.grid[j * m1 + i], g.grid[j * m1 + i + 1], g.grid[(j + 1) * m1 + i + 1],
                                  g.grid[(j + 1) * m1 + i]};
          std::sort(cell.begin(), cell.end());
          ++cells[cell];
        }
    EXPECT_EQ(cells.size(), quads.size());
    for (auto quad : quads) {
      std::sort(quad.begin(), quad.end());
      EXPECT_EQ(cells[quad], 1);
    }
  }
  ChainBlock bad = rectangleChains(4, 6, 4.0, 1.0);
  bad.sides[0].pop_back();  // 11 segments against 4
  std::vector<std::array<int, 4>> quads;
  EXPECT_THROW(meshPatternBlock(transitionPattern(0), bad.sides, {}, bad.positions, quads), std::invalid_argument);
}

/// [0, 1] x [0, 1] in two blocks cut at y = 0.2 (block 0 below), its bottom curve 0.
struct StripLayout {
  testing::LayoutBuilder lb;
  int bottom = -1, top = -1;
};
StripLayout stripLayout() {
  StripLayout strip;
  testing::LayoutBuilder& lb = strip.lb;
  const int a = lb.node(0, 0), b = lb.node(1, 0), c = lb.node(1, 1), d = lb.node(0, 1);
  const int e = lb.node(1, 0.2, LayoutNodeKind::BoundaryCorner), f = lb.node(0, 0.2, LayoutNodeKind::BoundaryCorner);
  strip.bottom = lb.line(a, b, 0);
  const int lowRight = lb.line(b, e, 1), middle = lb.line(e, f, -1), lowLeft = lb.line(f, a, 3);
  const int highRight = lb.line(e, c, 1);
  strip.top = lb.line(c, d, 2);
  const int highLeft = lb.line(d, f, 3);
  lb.block(0, {a, b, e, f}, {{strip.bottom}, {lowRight}, {middle}, {lowLeft}});
  lb.block(0, {f, e, c, d}, {{middle}, {highRight}, {strip.top}, {highLeft}});
  return strip;
}

/// The strip's size field: 0.01 within 0.02 of the bottom, 0.2 from 0.5.
QuadMeshOptions stripOptions() {
  QuadMeshOptions o;
  o.size = 0.1;
  o.sizeField.segments = {{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 0)}};
  o.sizeField.sizeMin = 0.01;
  o.sizeField.sizeMax = 0.2;
  o.sizeField.distMin = 0.02;
  o.sizeField.distMax = 0.5;
  return o;
}

TEST(BlockPattern, SizeFieldEndsAFineSheetInATransition) {
  // [0, 1] x [0, 1] in two blocks cut at y = 0.2, the size field 0.01 within 0.02 of
  // the bottom and 0.2 from 0.5: as grids the strip's fine count runs up through the
  // upper block to the top (where 5 are asked); a transition ends it.
  StripLayout strip = stripLayout();
  testing::LayoutBuilder& lb = strip.lb;
  const int bottom = strip.bottom, top = strip.top;
  QuadMeshOptions o = stripOptions();
  QuadMesh grid;  // the default: grids only
  ASSERT_NO_THROW(grid = meshBlocks(lb.layout, o));
  o.sizeFieldTransitions = true;
  QuadMesh mesh;
  ASSERT_NO_THROW(mesh = meshBlocks(lb.layout, o));
  int transitions = 0, added = 0;
  for (const BlockGrid& g : mesh.blockGrids) {
    transitions += g.pattern == PatternKind::Transition;
    added += g.patternIrregular;
  }
  std::printf(
      "[figures] size field strip: grids %d quads, top %d segments, SJ min %.3f; with transitions %d quads, "
      "top %d, bottom %d, SJ min %.3f mean %.3f, %d irregular, %d transition(s)\n",
      grid.quality.quads, grid.edgeSegments[top], grid.quality.scaledJacobian.min, mesh.quality.quads,
      mesh.edgeSegments[top], mesh.edgeSegments[bottom], mesh.quality.scaledJacobian.min,
      mesh.quality.scaledJacobian.mean, mesh.quality.irregularInterior, transitions);
  EXPECT_GE(transitions, 1);
  EXPECT_EQ(mesh.quality.inverted, 0);
  EXPECT_TRUE(mesh.quality.conforming);
  EXPECT_GT(mesh.quality.scaledJacobian.min, 0.5);
  EXPECT_GE(mesh.quality.irregularInterior, added);  // and the report counts the templates' vertices
  EXPECT_GT(added, 0);
  // The grids' common count misses both ends (bottom 39 where 100 are asked, top 39
  // for 5); with the transitions (the lower block, then the upper) the bottom gets
  // its size and the top at most three times fewer than the grids carried there.
  EXPECT_NEAR(mesh.edgeSegments[bottom], 100, 15);
  EXPECT_LT(grid.edgeSegments[bottom], 60);
  EXPECT_LE(3 * mesh.edgeSegments[top], grid.edgeSegments[top]);
}

TEST(BlockPattern, NoTransitionOnAFixedCount) {
  // The bottom fixed at 100 segments: its count is the user's, not the field's, so its
  // block stays a grid (and keeps the 100); the solve does not fail.
  StripLayout strip = stripLayout();
  QuadMeshOptions o = stripOptions();
  o.sizeFieldTransitions = true;
  o.curveSegments = {100, 0, 0, 0};
  QuadMesh mesh;
  ASSERT_NO_THROW(mesh = meshBlocks(strip.lb.layout, o));
  EXPECT_EQ(mesh.blockGrids[0].pattern, PatternKind::Grid);
  EXPECT_EQ(mesh.edgeSegments[strip.bottom], 100);
  EXPECT_EQ(mesh.quality.inverted, 0);
}

}  // namespace
}  // namespace crossquad
