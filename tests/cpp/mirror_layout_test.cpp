// unfoldBlockLayout on a hand-made half layout: the square [0,1]^2, mirror axis x = 1
// (curve 4), cut by one line from the left side to the axis. Reflected, the line and
// its image are one line across [0,2] x [0,1] and the two blocks on each side merge;
// when the line meets the axis at a slant the blocks stay apart and the axis stays as
// an interior line between them.
#include <gtest/gtest.h>

#include "symmetry/unfold_layout.hpp"

namespace crossquad {
namespace {

BlockSide side(std::vector<int> edges, std::vector<bool> reversed) { return {std::move(edges), std::move(reversed)}; }

/// The half layout; `axisEnd` is where the line meets the axis.
BlockLayout halfSquare(double axisEnd) {
  BlockLayout l;
  auto node = [&](double x, double y, LayoutNodeKind k) {
    LayoutNode n;
    n.point = {x, y};
    n.kind = k;
    l.nodes.push_back(n);
  };
  node(0, 0, LayoutNodeKind::BoundaryCorner);     // 0
  node(1, 0, LayoutNodeKind::BoundaryCorner);     // 1: the axis meets the bottom
  node(1, axisEnd, LayoutNodeKind::BoundaryEnd);  // 2: the line ends on the axis
  node(1, 1, LayoutNodeKind::BoundaryCorner);     // 3
  node(0, 1, LayoutNodeKind::BoundaryCorner);     // 4
  node(0, 0.5, LayoutNodeKind::BoundaryEnd);      // 5: the line's start
  auto edge = [&](int a, int b, int curve, int separatrix) {
    LayoutEdge e;
    e.from = a;
    e.to = b;
    e.polyline = {l.nodes[a].point, l.nodes[b].point};
    e.curve = curve;
    e.separatrix = separatrix;
    l.edges.push_back(e);
  };
  edge(0, 1, 0, -1);  // e0 bottom
  edge(1, 2, 4, -1);  // e1 axis
  edge(2, 3, 4, -1);  // e2 axis
  edge(3, 4, 2, -1);  // e3 top
  edge(4, 5, 3, -1);  // e4 left
  edge(5, 0, 3, -1);  // e5 left
  edge(5, 2, -1, 0);  // e6 the line
  Block lower;
  lower.domain = 0;
  lower.corners = {0, 1, 2, 5};
  lower.sides = {side({0}, {false}), side({1}, {false}), side({6}, {true}), side({5}, {false})};
  Block upper;
  upper.domain = 0;
  upper.corners = {5, 2, 3, 4};
  upper.sides = {side({6}, {false}), side({2}, {false}), side({3}, {false}), side({4}, {false})};
  l.blocks = {lower, upper};
  Separatrix s;
  s.polyline = l.edges[6].polyline;
  s.startNode = 5;
  s.endNode = 2;
  s.endReason = "boundary";
  l.separatrices = {s};
  return l;
}

MirrorUnfolding unfoldingAboutX1() {
  MirrorStep step;
  step.axis.point = {1, 0};
  step.axis.direction = {0, 1};
  step.axis.curve = 4;
  step.axis.curveMirror = {0, 3, 2, 1, 4};
  MirrorUnfolding u;
  u.inputCurveCount = 4;
  u.steps = {step};
  return u;
}

/// Every block's sides chain from corner to corner through the edges' end nodes.
void expectConsistentBlocks(const BlockLayout& l) {
  for (const Block& b : l.blocks) {
    ASSERT_EQ(b.sides.size(), b.corners.size());
    for (std::size_t i = 0; i < b.sides.size(); ++i) {
      int at = b.corners[i];
      for (std::size_t k = 0; k < b.sides[i].edges.size(); ++k) {
        const LayoutEdge& e = l.edges[b.sides[i].edges[k]];
        const bool rev = b.sides[i].reversed[k];
        ASSERT_EQ(rev ? e.to : e.from, at);
        at = rev ? e.from : e.to;
      }
      EXPECT_EQ(at, b.corners[(i + 1) % b.corners.size()]);
    }
    // Counter-clockwise: positive area of the corner polygon.
    double area = 0;
    for (std::size_t i = 0; i < b.corners.size(); ++i) {
      const auto& p = l.nodes[b.corners[i]].point;
      const auto& q = l.nodes[b.corners[(i + 1) % b.corners.size()]].point;
      area += p.x() * q.y() - p.y() * q.x();
    }
    EXPECT_GT(area, 0);
  }
}

TEST(MirrorLayout, BlocksMergeAcrossARightAngledAxisSide) {
  const BlockLayout full = unfoldBlockLayout(halfSquare(0.5), unfoldingAboutX1());
  expectConsistentBlocks(full);
  ASSERT_EQ(full.blocks.size(), 2u);
  for (const Block& b : full.blocks) EXPECT_EQ(b.corners.size(), 4u);
  EXPECT_EQ(full.nodes.size(), 6u);  // the three axis points are gone
  EXPECT_EQ(full.edges.size(), 7u);  // bottom, top and the line joined across the axis
  int right = 0;
  for (const LayoutEdge& e : full.edges) {
    EXPECT_NE(e.curve, 4);
    right += e.curve == 1 ? 1 : 0;
    if (e.separatrix == 0) EXPECT_NEAR(e.length(), 2.0, 1e-12);
  }
  EXPECT_EQ(right, 2);
  ASSERT_EQ(full.separatrices.size(), 1u);
  EXPECT_NEAR(full.separatrices[0].polyline.front().x(), 0, 1e-12);
  EXPECT_NEAR(full.separatrices[0].polyline.back().x(), 2, 1e-12);
}

TEST(MirrorLayout, ASlantedAxisEndKeepsTheAxisAsALine) {
  const BlockLayout full = unfoldBlockLayout(halfSquare(0.9), unfoldingAboutX1());
  expectConsistentBlocks(full);
  EXPECT_EQ(full.blocks.size(), 4u);
  int axisLines = 0;
  for (const LayoutEdge& e : full.edges) {
    EXPECT_NE(e.curve, 4);
    axisLines += (std::abs(e.polyline.front().x() - 1) < 1e-12 && std::abs(e.polyline.back().x() - 1) < 1e-12) ? 1 : 0;
  }
  EXPECT_EQ(axisLines, 2);
  EXPECT_EQ(full.separatrices.size(), 1u);
}

}  // namespace
}  // namespace crossquad
