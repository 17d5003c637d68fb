// The rotation order of the edges at a layout node (layout_graph_faces.cpp): the face
// walk is only as right as that order. Two failure modes seen on real shapes:
//  - a line whose first leg runs a hair outside the boundary (its end was merged onto
//    a boundary node, the leg along a boundary chord): measured there, it sorts into
//    the outside sector and the walk merges a block with the outside (cover check:
//    area missing, fuzz holes-s2-i1919);
//  - two lines that leave a node within a few degrees and separate further along
//    (cfd/dfg_cylinder: a ten-cornered face, then inverted quads).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "layout/layout_graph.hpp"
#include "layout/plane_geometry.hpp"

using namespace crossquad;

namespace {

LayoutGraph::FaceOptions options() {
  LayoutGraph::FaceOptions fo;
  fo.nodeMerge = 0.3;
  fo.sliverWidth = 0.3;
  fo.cornerAngle = plane::radians(30);
  fo.tangentReach = 0.5;
  return fo;
}

double blockArea(const BlockLayout& layout, const Block& b) {
  std::vector<Eigen::Vector2d> polygon;
  for (const BlockSide& side : b.sides)
    for (std::size_t k = 0; k < side.edges.size(); ++k) {
      std::vector<Eigen::Vector2d> pts = layout.edges[side.edges[k]].polyline;
      if (side.reversed[k]) std::reverse(pts.begin(), pts.end());
      polygon.insert(polygon.end(), pts.begin(), pts.end() - 1);
    }
  return plane::signedArea(polygon);
}

/// The square [0, 4]^2 (one domain, corners and the two ends of a line as nodes on
/// its boundary) split by a line from (2, 0) to (2, 4) whose points are `line`.
BlockLayout splitSquare(const std::vector<Eigen::Vector2d>& line, double h) {
  LayoutGraph g(h);
  const int c0 = g.addNode({0, 0}, LayoutNodeKind::BoundaryCorner, 4, -1);
  const int b = g.addNode({2, 0}, LayoutNodeKind::BoundaryEnd, 4, -1);
  const int c1 = g.addNode({4, 0}, LayoutNodeKind::BoundaryCorner, 4, -1);
  const int c2 = g.addNode({4, 4}, LayoutNodeKind::BoundaryCorner, 4, -1);
  const int t = g.addNode({2, 4}, LayoutNodeKind::BoundaryEnd, 4, -1);
  const int c3 = g.addNode({0, 4}, LayoutNodeKind::BoundaryCorner, 4, -1);
  // Counter-clockwise: the domain (0) on the left, the outside (-1) on the right.
  g.addEdge(c0, b, {{0, 0}, {1, 0}, {2, 0}}, 0, -1, 0, -1);
  g.addEdge(b, c1, {{2, 0}, {3, 0}, {4, 0}}, 0, -1, 0, -1);
  g.addEdge(c1, c2, {{4, 0}, {4, 2}, {4, 4}}, 0, -1, 0, -1);
  g.addEdge(c2, t, {{4, 4}, {3, 4}, {2, 4}}, 0, -1, 0, -1);
  g.addEdge(t, c3, {{2, 4}, {1, 4}, {0, 4}}, 0, -1, 0, -1);
  g.addEdge(c3, c0, {{0, 4}, {0, 2}, {0, 0}}, 0, -1, 0, -1);
  LayoutGraph::Line l;
  l.points = line;
  l.segmentDomain.assign(line.size() - 1, 0);
  l.startNode = b;
  l.endNode = t;
  l.separatrix = 0;
  g.addLine(l);
  std::vector<LayoutDefect> defects;
  return g.finish(options(), defects);
}

void expectTwoHalves(const BlockLayout& layout) {
  ASSERT_EQ(layout.blocks.size(), 2u);
  double total = 0;
  for (const Block& blk : layout.blocks) {
    const double a = blockArea(layout, blk);
    EXPECT_GT(a, 4.0);
    total += a;
  }
  EXPECT_NEAR(total, 16.0, 1e-9);
}

}  // namespace

TEST(LayoutHalfEdgeOrder, ALineStartingAHairOutsideTheBoundaryStaysInTheDomain) {
  // The line's first leg runs along the bottom side, 0.01 below it, for 1.5 (more
  // than the reach at which directions are measured, even doubled three times):
  // measured there it points into the outside sector of node (2, 0).
  const double h = 0.2;
  const BlockLayout layout = splitSquare({{2, 0}, {3.5, -0.01}, {3.0, 2.0}, {2, 4}}, h);
  expectTwoHalves(layout);
}

TEST(LayoutHalfEdgeOrder, TwoLinesLeavingANodeAlmostTogetherAreOrderedWhereTheySeparate) {
  // Two lines leave (2, 0) 4 degrees apart: "up" first to (2.5, 0.3), then up to
  // (2, 4); "right" first to (2.45, 0.32), then on to the right side at (4, 1).
  // Measured at the base reach (0.5 along) "right" is counter-clockwise of "up"; they
  // cross nowhere, and further along "up" is the counter-clockwise one: that order
  // gives the three faces, the other winds the walk round one.
  LayoutGraph g(1.0);
  const int c0 = g.addNode({0, 0}, LayoutNodeKind::BoundaryCorner, 4, -1);
  const int b = g.addNode({2, 0}, LayoutNodeKind::BoundaryEnd, 4, -1);
  const int c1 = g.addNode({4, 0}, LayoutNodeKind::BoundaryCorner, 4, -1);
  const int r = g.addNode({4, 1}, LayoutNodeKind::BoundaryEnd, 4, -1);
  const int c2 = g.addNode({4, 4}, LayoutNodeKind::BoundaryCorner, 4, -1);
  const int t = g.addNode({2, 4}, LayoutNodeKind::BoundaryEnd, 4, -1);
  const int c3 = g.addNode({0, 4}, LayoutNodeKind::BoundaryCorner, 4, -1);
  g.addEdge(c0, b, {{0, 0}, {1, 0}, {2, 0}}, 0, -1, 0, -1);
  g.addEdge(b, c1, {{2, 0}, {3, 0}, {4, 0}}, 0, -1, 0, -1);
  g.addEdge(c1, r, {{4, 0}, {4, 1}}, 0, -1, 0, -1);
  g.addEdge(r, c2, {{4, 1}, {4, 2.5}, {4, 4}}, 0, -1, 0, -1);
  g.addEdge(c2, t, {{4, 4}, {3, 4}, {2, 4}}, 0, -1, 0, -1);
  g.addEdge(t, c3, {{2, 4}, {1, 4}, {0, 4}}, 0, -1, 0, -1);
  g.addEdge(c3, c0, {{0, 4}, {0, 2}, {0, 0}}, 0, -1, 0, -1);
  LayoutGraph::Line up, right;
  up.points = {{2, 0}, {2.5, 0.3}, {2.4, 1.0}, {2, 4}};
  right.points = {{2, 0}, {2.45, 0.32}, {3.0, 0.5}, {4, 1}};
  for (LayoutGraph::Line* l : {&up, &right}) l->segmentDomain.assign(l->points.size() - 1, 0);
  up.startNode = b;
  up.endNode = t;
  up.separatrix = 0;
  right.startNode = b;
  right.endNode = r;
  right.separatrix = 1;
  g.addLine(up);
  g.addLine(right);
  std::vector<LayoutDefect> defects;
  const BlockLayout layout = g.finish(options(), defects);
  ASSERT_EQ(layout.blocks.size(), 3u);
  double total = 0;
  for (const Block& blk : layout.blocks) {
    const double a = blockArea(layout, blk);
    EXPECT_GT(a, 0.5);
    total += a;
  }
  EXPECT_NEAR(total, 16.0, 1e-9);
}
