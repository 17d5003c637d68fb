// LayoutGraph, construction: nodes, edges, the crossings between separatrix lines,
// and each line split at its cuts into edges.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <unordered_map>

#include "layout/layout_graph.hpp"
#include "layout/layout_tolerances.hpp"
#include "layout/plane_geometry.hpp"

namespace crossquad {

namespace {

struct Segment {
  int line, index;
};

/// Every segment of the lines, binned in a uniform grid of cells kCrossingGridCell h
/// (a segment is shorter than a triangle, so it touches few): crossings are looked for
/// between the segments of one cell.
struct SegmentGrid {
  std::vector<Segment> segments;
  std::unordered_map<long long, std::vector<int>> cells;  ///< cell -> segment indices
};

SegmentGrid binSegments(const std::vector<LayoutGraph::Line>& lines, double h) {
  SegmentGrid grid;
  std::vector<Segment>& segs = grid.segments;
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (std::size_t l = 0; l < lines.size(); ++l)
    for (std::size_t i = 0; i + 1 < lines[l].points.size(); ++i) {
      segs.push_back({static_cast<int>(l), static_cast<int>(i)});
      lo = lo.cwiseMin(lines[l].points[i]);
      hi = hi.cwiseMax(lines[l].points[i]);
    }
  if (segs.empty()) return grid;
  const double cell = layout_tol::kCrossingGridCell * h;
  const int maxCells = layout_tol::kCrossingGridMaxCells;
  const int nx = std::max(1, std::min(maxCells, static_cast<int>((hi.x() - lo.x()) / cell) + 1));
  const int ny = std::max(1, std::min(maxCells, static_cast<int>((hi.y() - lo.y()) / cell) + 1));
  auto cellOf = [&](double v, double o, int n) { return std::clamp(static_cast<int>((v - o) / cell), 0, n - 1); };
  for (std::size_t s = 0; s < segs.size(); ++s) {
    const Eigen::Vector2d a = lines[segs[s].line].points[segs[s].index];
    const Eigen::Vector2d b = lines[segs[s].line].points[segs[s].index + 1];
    for (int i = cellOf(std::min(a.x(), b.x()), lo.x(), nx); i <= cellOf(std::max(a.x(), b.x()), lo.x(), nx); ++i)
      for (int j = cellOf(std::min(a.y(), b.y()), lo.y(), ny); j <= cellOf(std::max(a.y(), b.y()), lo.y(), ny); ++j)
        grid.cells[static_cast<long long>(i) * ny + j].push_back(static_cast<int>(s));
  }
  return grid;
}

/// Whether the segments a0 a1 and b0 b1 cross transversally, with t along the first
/// and u along the second (within kCrossingSlack of [0, 1], not clamped). Parallel (or
/// overlapping) pieces do not: nearly coincident lines are taken care of by the sliver
/// clean-up.
bool segmentsCross(const Eigen::Vector2d& a0, const Eigen::Vector2d& a1, const Eigen::Vector2d& b0,
                   const Eigen::Vector2d& b1, double& t, double& u) {
  if (!plane::lineIntersection(a0, a1 - a0, b0, b1 - b0, layout_tol::kParallel, t, u)) return false;
  const double eps = layout_tol::kCrossingSlack;
  return !(t < -eps || t > 1 + eps || u < -eps || u > 1 + eps);
}

/// Whether x is an end of line l (within `same`), and then its node.
bool lineEnd(const LayoutGraph::Line& l, const Eigen::Vector2d& x, double same, int& node) {
  if ((x - l.points.front()).norm() < same) {
    node = l.startNode;
    return true;
  }
  if ((x - l.points.back()).norm() < same) {
    node = l.endNode;
    return true;
  }
  return false;
}

}  // namespace

int LayoutGraph::addNode(const Eigen::Vector2d& p, LayoutNodeKind kind, int valence, int meshVertex) {
  LayoutNode n;
  n.point = p;
  n.kind = kind;
  n.valence = valence;
  n.meshVertex = meshVertex;
  nodes_.push_back(n);
  nodeSize_.push_back(-1);
  parent_.push_back(static_cast<int>(parent_.size()));
  return static_cast<int>(nodes_.size()) - 1;
}

void LayoutGraph::addEdge(int from, int to, std::vector<Eigen::Vector2d> polyline, int curve, int separatrix, int left,
                          int right) {
  if (polyline.size() < 2) return;
  Edge e;
  e.from = from;
  e.to = to;
  e.pts = std::move(polyline);
  e.pts.front() = nodes_[from].point;
  e.pts.back() = nodes_[to].point;
  e.curve = curve;
  e.separatrix = separatrix;
  e.left = left;
  e.right = right;
  edges_.push_back(std::move(e));
}

double LayoutGraph::size(int n) const {
  if (nodeSize_[n] < 0) nodeSize_[n] = sizeAt(nodes_[n].point);
  return nodeSize_[n];
}

int LayoutGraph::find(int n) const {
  while (parent_[n] != n) {
    parent_[n] = parent_[parent_[n]];
    n = parent_[n];
  }
  return n;
}

void LayoutGraph::addLineCrossings(std::vector<Line>& lines) {
  const SegmentGrid grid = binSegments(lines, h_);
  if (grid.segments.empty()) return;
  const std::vector<Segment>& segs = grid.segments;
  const double same = layout_tol::kSamePoint * h_;  // points this close are the same point (rounding only)
  std::set<std::pair<int, int>> tested;
  std::map<std::pair<int, int>, std::vector<Eigen::Vector2d>> found;  // line pair -> crossing points
  for (const auto& [key, list] : grid.cells) {
    (void)key;
    for (std::size_t p = 0; p < list.size(); ++p)
      for (std::size_t q = p + 1; q < list.size(); ++q) {
        int sa = list[p], sb = list[q];
        if (sa > sb) std::swap(sa, sb);
        const Segment A = segs[sa], B = segs[sb];
        if (A.line == B.line && std::abs(A.index - B.index) <= 1) continue;
        if (!tested.insert({sa, sb}).second) continue;
        Line& LA = lines[A.line];
        Line& LB = lines[B.line];
        // Pieces in different domains never cross: on a curved interface the chords of
        // two lines on either side can overlap by a little (the polyline of the curve
        // cuts the arc), and a crossing there would join two domains in one face.
        if (A.index < static_cast<int>(LA.segmentDomain.size()) &&
            B.index < static_cast<int>(LB.segmentDomain.size()) &&
            LA.segmentDomain[A.index] != LB.segmentDomain[B.index])
          continue;
        const Eigen::Vector2d a0 = LA.points[A.index], a1 = LA.points[A.index + 1];
        const Eigen::Vector2d b0 = LB.points[B.index], b1 = LB.points[B.index + 1];
        double t = 0, u = 0;
        if (!segmentsCross(a0, a1, b0, b1, t, u)) continue;
        const double tc = std::clamp(t, 0.0, 1.0), uc = std::clamp(u, 0.0, 1.0);
        const Eigen::Vector2d x = a0 + tc * (a1 - a0);
        int nodeA = -1, nodeB = -1;
        bool endA = lineEnd(LA, x, same, nodeA), endB = lineEnd(LB, x, same, nodeB);
        if (A.line == B.line) {
          // A line that came back onto its own earlier part (TraceEnd::SelfReturn):
          // the point is an end only on the line's first or last segment.
          const int last = static_cast<int>(LA.points.size()) - 2;
          endA = endA && (A.index == 0 || A.index == last);
          endB = endB && (B.index == 0 || B.index == last);
        }
        if (endA && endB) {
          // Lines from or to the same point: nothing, or the same point twice (merged
          // by the contraction, being 0 apart).
          continue;
        }
        auto& pts = found[{std::min(A.line, B.line), std::max(A.line, B.line)}];
        bool dup = false;
        for (const auto& y : pts)
          if ((y - x).norm() < same) dup = true;
        if (dup) continue;
        pts.push_back(x);
        if (endA) {
          LB.cuts.push_back({B.index + uc, nodeA});
        } else if (endB) {
          LA.cuts.push_back({A.index + tc, nodeB});
        } else {
          const int n = addNode(x, LayoutNodeKind::Crossing, 4, -1);
          LA.cuts.push_back({A.index + tc, n});
          LB.cuts.push_back({B.index + uc, n});
        }
      }
  }
}

void LayoutGraph::addLine(const Line& line) {
  std::vector<Cut> cuts = line.cuts;
  std::sort(cuts.begin(), cuts.end(), [](const Cut& a, const Cut& b) { return a.param < b.param; });
  const int nseg = static_cast<int>(line.points.size()) - 1;
  std::vector<Eigen::Vector2d> cur{line.points.front()};
  int from = line.startNode;
  int nextVertex = 1;
  int pieceSegment = 0;
  for (const Cut& c : cuts) {
    const int i = std::clamp(static_cast<int>(std::floor(c.param)), 0, nseg - 1);
    const double t = c.param - i;
    const int last = t > 0 ? i : i - 1;
    for (; nextVertex <= last && nextVertex < nseg; ++nextVertex) cur.push_back(line.points[nextVertex]);
    nextVertex = std::max(nextVertex, i + 1);
    cur.push_back(nodes_[c.node].point);
    const int d = line.segmentDomain[std::clamp(pieceSegment, 0, nseg - 1)];
    if (c.node == from && plane::polylineLength(cur) == 0) {
      cur = {nodes_[c.node].point};
      continue;
    }
    addEdge(from, c.node, cur, -1, line.separatrix, d, d);
    from = c.node;
    cur = {nodes_[c.node].point};
    pieceSegment = t >= 1 ? i + 1 : i;
  }
  for (; nextVertex < nseg; ++nextVertex) cur.push_back(line.points[nextVertex]);
  cur.push_back(line.points.back());
  const int d = line.segmentDomain[std::clamp(pieceSegment, 0, nseg - 1)];
  addEdge(from, line.endNode, cur, -1, line.separatrix, d, d);
}

}  // namespace crossquad
