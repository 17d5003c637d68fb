// The rotation order of the edges at a layout node (layout_graph_faces.cpp): the face
// walk is only as right as that order. Three failure modes seen on real shapes:
//  - a line whose first leg runs a hair outside the boundary (its end was merged onto
//    a boundary node, the leg along a boundary chord): measured there, it sorts into
//    the outside sector and the walk merges a block with the outside (cover check:
//    area missing, fuzz holes-s2-i1919);
//  - two lines that leave a node within a few degrees and separate further along
//    (cfd/dfg_cylinder: a ten-cornered face, then inverted quads);
//  - two lines that cross just past where they are measured, no node at the crossing
//    (fuzz holes-s1-i1784: a face through one node three times), or cross further on
//    with no node at all (a node put there: layout_graph_planarise.cpp).
// And one of the clean-up: a line out and back along one chord, a loop of no area.
#include <gtest/gtest.h>

#include <algorithm>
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

/// The square [0, 4]^2 of one domain, with boundary nodes at its corners and at
/// (2, 0), (4, 1) and (2, 4), where the lines of a test end.
struct Square {
  LayoutGraph graph;
  int bottom = -1, right = -1, top = -1;  ///< the nodes (2, 0), (4, 1), (2, 4)
  explicit Square(double h) : graph(h) {
    LayoutGraph& g = graph;
    const int c0 = g.addNode({0, 0}, LayoutNodeKind::BoundaryCorner, 4, -1);
    bottom = g.addNode({2, 0}, LayoutNodeKind::BoundaryEnd, 4, -1);
    const int c1 = g.addNode({4, 0}, LayoutNodeKind::BoundaryCorner, 4, -1);
    right = g.addNode({4, 1}, LayoutNodeKind::BoundaryEnd, 4, -1);
    const int c2 = g.addNode({4, 4}, LayoutNodeKind::BoundaryCorner, 4, -1);
    top = g.addNode({2, 4}, LayoutNodeKind::BoundaryEnd, 4, -1);
    const int c3 = g.addNode({0, 4}, LayoutNodeKind::BoundaryCorner, 4, -1);
    // Counter-clockwise: the domain (0) on the left, the outside (-1) on the right.
    g.addEdge(c0, bottom, {{0, 0}, {1, 0}, {2, 0}}, 0, -1, 0, -1);
    g.addEdge(bottom, c1, {{2, 0}, {3, 0}, {4, 0}}, 0, -1, 0, -1);
    g.addEdge(c1, right, {{4, 0}, {4, 1}}, 0, -1, 0, -1);
    g.addEdge(right, c2, {{4, 1}, {4, 2.5}, {4, 4}}, 0, -1, 0, -1);
    g.addEdge(c2, top, {{4, 4}, {3, 4}, {2, 4}}, 0, -1, 0, -1);
    g.addEdge(top, c3, {{2, 4}, {1, 4}, {0, 4}}, 0, -1, 0, -1);
    g.addEdge(c3, c0, {{0, 4}, {0, 2}, {0, 0}}, 0, -1, 0, -1);
  }
  /// A line of the domain through `points`, from node `from` to node `to`.
  void addLine(const std::vector<Eigen::Vector2d>& points, int from, int to, int separatrix) {
    LayoutGraph::Line l;
    l.points = points;
    l.segmentDomain.assign(points.size() - 1, 0);
    l.startNode = from;
    l.endNode = to;
    l.separatrix = separatrix;
    graph.addLine(l);
  }
  BlockLayout finish(const LayoutGraph::FaceOptions& fo = options()) {
    std::vector<LayoutDefect> defects;
    return graph.finish(fo, defects);
  }
};

/// The square split by a line from (2, 0) to (2, 4) whose points are `line`.
BlockLayout splitSquare(const std::vector<Eigen::Vector2d>& line, double h) {
  Square square(h);
  square.addLine(line, square.bottom, square.top, 0);
  return square.finish();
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

/// The square in three blocks, none visiting a node twice, each larger than 0.5.
void expectThreeBlocks(const BlockLayout& layout) {
  ASSERT_EQ(layout.blocks.size(), 3u);
  double total = 0;
  for (const Block& blk : layout.blocks) {
    std::vector<int> corners = blk.corners;
    std::sort(corners.begin(), corners.end());
    EXPECT_EQ(std::adjacent_find(corners.begin(), corners.end()), corners.end()) << "a block visits a node twice";
    const double a = blockArea(layout, blk);
    EXPECT_GT(a, 0.5);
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
  Square square(1.0);
  square.addLine({{2, 0}, {2.5, 0.3}, {2.4, 1.0}, {2, 4}}, square.bottom, square.top, 0);      // up
  square.addLine({{2, 0}, {2.45, 0.32}, {3.0, 0.5}, {4, 1}}, square.bottom, square.right, 1);  // right
  expectThreeBlocks(square.finish());
}

TEST(LayoutHalfEdgeOrder, TwoLinesCrossingJustPastWhereTheyAreMeasuredAreSwapped) {
  // Both leave (2, 0); measured 0.1 along, "up" points at 51 degrees and "right" at 90,
  // but 0.15 from the node (a crossing merged onto it, in the layouts this was seen
  // in: fuzz holes-s1-i1784) they cross, and for the rest of their length "right" is
  // the clockwise one. In the measured order the walk winds a face through the node
  // twice; swapped, the square has its three blocks.
  Square square(1.0);
  square.addLine({{2, 0}, {2.08, 0.1}, {1.95, 0.25}, {2, 4}}, square.bottom, square.top, 0);   // up
  square.addLine({{2, 0}, {2.0, 0.1}, {2.15, 0.22}, {4, 1}}, square.bottom, square.right, 1);  // right
  LayoutGraph::FaceOptions fo = options();
  fo.tangentReach = 0.1;
  fo.nodeMerge = 0.05;
  expectThreeBlocks(square.finish(fo));
}

TEST(LayoutHalfEdgeOrder, TwoLinesCrossingWithNoNodeThereGetOne) {
  // "up" runs from (2, 0) to (2, 4); "hook" from (4, 1) to (1, 1), then round to (2, 0),
  // crossing "up" at (2, 1) with no node there (in a real layout a node merge moves a
  // line's end so). The face walk on that graph is meaningless; with a node put at the
  // crossing (layout_graph_planarise.cpp) the square is four faces of area 16.
  Square square(1.0);
  square.addLine({{2, 0}, {2, 2}, {2, 4}}, square.bottom, square.top, 0);                      // up
  square.addLine({{4, 1}, {3, 1}, {1, 1}, {1, 0.5}, {2, 0}}, square.right, square.bottom, 1);  // hook
  std::vector<LayoutDefect> defects;
  const BlockLayout layout = square.graph.finish(options(), defects);
  EXPECT_TRUE(std::any_of(defects.begin(), defects.end(),
                          [](const LayoutDefect& d) { return d.kind == LayoutDefectKind::Crossing; }));
  EXPECT_EQ(layout.blocks.size(), 4u);
  double total = 0;
  for (const Block& blk : layout.blocks) {
    const double a = blockArea(layout, blk);
    EXPECT_GT(a, 0.2);
    total += a;
  }
  EXPECT_NEAR(total, 16.0, 1e-9);
}

TEST(LayoutHalfEdgeOrder, ALineOutAndBackAlongOneChordIsDropped) {
  // A line's loop [A, B, A] (two ends of a line traced out and back, contracted onto
  // one node) encloses nothing: kept, its inside was a face of no area that extraction
  // took for a hole no line reaches, refusing the square round it (fuzz holes-s1-i5555
  // and ten more cases of seed 1 at the first background size).
  Square square(1.0);
  square.addLine({{2, 0}, {2, 1.5}, {2, 0}}, square.bottom, square.bottom, 0);
  std::vector<LayoutDefect> defects;
  const BlockLayout layout = square.graph.finish(options(), defects);
  for (const LayoutDefect& d : defects) EXPECT_TRUE(d.repaired) << d.what;
  ASSERT_EQ(layout.blocks.size(), 1u);
  EXPECT_NEAR(blockArea(layout, layout.blocks[0]), 16.0, 1e-9);
}

TEST(LayoutHalfEdgeOrder, ALinePieceAcrossABayOutsideTheDomainIsDropped) {
  // A square with a bay 0.5 wide cut from its top, and a line piece straight across
  // the bay's mouth between two boundary nodes on its sides: all of it outside the
  // domain, and no crossing with a curve to flag it (coastline land_americas: a merge
  // moved both ends of a short piece onto the coast either side of a narrow bay, and
  // the block there folded). The piece goes at the clean-up, by that rule (here the
  // clockwise face it closes would lose it later as a sliver too; on the coast that
  // did not happen). The domain is left as blocks inside it.
  LayoutGraph g(1.0);
  const std::vector<Eigen::Vector2d> corner = {{0, 0},    {4, 0},    {4, 4},    {2.25, 4},
                                               {2.25, 2}, {1.75, 2}, {1.75, 4}, {0, 4}};
  std::vector<int> n;
  for (const Eigen::Vector2d& p : corner) n.push_back(g.addNode(p, LayoutNodeKind::BoundaryCorner, 4, -1));
  const int right = g.addNode({2.25, 3}, LayoutNodeKind::BoundaryEnd, 4, -1);  // on the bay's right side
  const int left = g.addNode({1.75, 3}, LayoutNodeKind::BoundaryEnd, 4, -1);   // on its left side
  // Counter-clockwise: the domain (0) on the left, the outside (-1) on the right.
  const std::vector<int> loop = {n[0], n[1], n[2], n[3], right, n[4], n[5], left, n[6], n[7], n[0]};
  const std::vector<Eigen::Vector2d> at = {corner[0], corner[1], corner[2], corner[3], {2.25, 3}, corner[4],
                                           corner[5], {1.75, 3}, corner[6], corner[7], corner[0]};
  for (std::size_t k = 0; k + 1 < loop.size(); ++k) g.addEdge(loop[k], loop[k + 1], {at[k], at[k + 1]}, 0, -1, 0, -1);
  LayoutGraph::Line across;
  across.points = {{1.75, 3}, {2, 3}, {2.25, 3}};
  across.segmentDomain.assign(2, 0);
  across.startNode = left;
  across.endNode = right;
  across.separatrix = 0;
  g.addLine(across);
  std::vector<LayoutDefect> defects;
  const BlockLayout layout = g.finish(options(), defects);
  EXPECT_TRUE(std::any_of(defects.begin(), defects.end(), [](const LayoutDefect& d) {
    return d.kind == LayoutDefectKind::Crossing && d.what.find("ran outside the domains") != std::string::npos;
  }));
  for (const LayoutEdge& e : layout.edges)
    for (const Eigen::Vector2d& p : e.polyline)
      EXPECT_FALSE(p.x() > 1.76 && p.x() < 2.24 && p.y() > 2.01) << "an edge point in the bay at " << p.transpose();
  double total = 0;
  for (const Block& blk : layout.blocks) total += blockArea(layout, blk);
  EXPECT_NEAR(total, 16.0 - 0.5 * 2, 1e-9);
}
