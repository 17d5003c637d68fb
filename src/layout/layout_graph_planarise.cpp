// LayoutGraph, planarisation: two edges that cross with no node at the crossing get
// one there. The graph is planar when it is built (every crossing of two traced
// lines is a node), but contracting a short edge moves the end of every edge at the
// merged node, and the first leg of a line can then cut across a neighbour (a
// singularity merged onto a boundary node: its lines' first legs run back to where
// it was), or a line can pass a boundary corner a hair outside it. The face walk on
// a graph that is not planar makes faces that visit a node several times and use
// a line on both sides: cut open and meshed, their quads fold (20 of the 28 fuzz
// cases of seed 1 that failed at the first attempt, session 11). The new nodes are
// usually within the merge distance of a node, and the contraction after the
// planarisation merges them there: a line that passed a corner then runs through it.
#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "layout/layout_graph.hpp"
#include "layout/layout_tolerances.hpp"
#include "layout/plane_geometry.hpp"
#include "layout/point_text.hpp"

namespace crossquad {

namespace {

/// Where the segment [a0, a1] of one edge properly crosses the segment [b0, b1] of
/// another: the parameters along each.
struct SegmentCrossing {
  int edgeA = -1, segA = -1, edgeB = -1, segB = -1;
  double tA = 0, tB = 0;
  Eigen::Vector2d point{0, 0};
};

}  // namespace

int LayoutGraph::planarise(std::vector<LayoutDefect>& defects) {
  int added = 0;
  Eigen::Vector2d first{0, 0};
  std::set<int> made;
  std::set<std::pair<int, int>> skip;
  for (int round = 0; round < layout_tol::kPlanariseMaxCrossings; ++round) {
    // The first proper crossing of two live edges (boxes first: most pairs are far).
    std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> box(edges_.size());
    for (std::size_t k = 0; k < edges_.size(); ++k) {
      if (!edges_[k].alive || edges_[k].pts.empty()) continue;
      Eigen::Vector2d lo = edges_[k].pts.front(), hi = lo;
      for (const auto& p : edges_[k].pts) {
        lo = lo.cwiseMin(p);
        hi = hi.cwiseMax(p);
      }
      box[k] = {lo, hi};
    }
    SegmentCrossing found;
    for (std::size_t x = 0; x < edges_.size() && found.edgeA < 0; ++x) {
      const Edge& a = edges_[x];
      if (!a.alive) continue;
      for (std::size_t y = x + 1; y < edges_.size() && found.edgeA < 0; ++y) {
        const Edge& b = edges_[y];
        if (!b.alive) continue;
        // Two curves meet only at their nodes; chords of two curved curves that pass
        // near each other may cross by rounding, which says nothing.
        if (a.curve >= 0 && b.curve >= 0) continue;
        if (skip.count({static_cast<int>(x), static_cast<int>(y)})) continue;
        if ((box[x].first.array() > box[y].second.array()).any() ||
            (box[y].first.array() > box[x].second.array()).any())
          continue;
        for (std::size_t p = 0; p + 1 < a.pts.size() && found.edgeA < 0; ++p)
          for (std::size_t q = 0; q + 1 < b.pts.size(); ++q) {
            if (!plane::segmentsCrossProperly(a.pts[p], a.pts[p + 1], b.pts[q], b.pts[q + 1])) continue;
            double t = 0, u = 0;
            plane::lineIntersection(a.pts[p], a.pts[p + 1] - a.pts[p], b.pts[q], b.pts[q + 1] - b.pts[q], 0.0, t, u);
            found = {static_cast<int>(x),
                     static_cast<int>(p),
                     static_cast<int>(y),
                     static_cast<int>(q),
                     t,
                     u,
                     a.pts[p] + t * (a.pts[p + 1] - a.pts[p])};
            break;
          }
      }
    }
    if (found.edgeA < 0) break;
    // A crossing at an end of one edge (within kSplitSnap of it) is at that node: the
    // other edge goes through it.
    auto endNode = [&](int e, int segment, double t) {
      const Edge& x = edges_[e];
      if (segment == 0 && t <= layout_tol::kSplitSnap) return x.from;
      if (segment + 2 == static_cast<int>(x.pts.size()) && t >= 1 - layout_tol::kSplitSnap) return x.to;
      return -1;
    };
    const int endA = endNode(found.edgeA, found.segA, found.tA), endB = endNode(found.edgeB, found.segB, found.tB);
    if (endA >= 0 && endB >= 0) {
      skip.insert({found.edgeA, found.edgeB});  // two ends that nearly meet: the contraction's business
      continue;
    }
    int node = endA >= 0 ? endA : endB;
    if (node < 0) {
      // On a curve, the node is a point of the boundary where a line ends (or crosses
      // an interface, a curve with a domain on both sides).
      const Edge& curve = edges_[edges_[found.edgeA].curve >= 0 ? found.edgeA : found.edgeB];
      LayoutNodeKind kind = LayoutNodeKind::Crossing;
      if (curve.curve >= 0)
        kind = curve.left >= 0 && curve.right >= 0 ? LayoutNodeKind::InterfaceCrossing : LayoutNodeKind::BoundaryEnd;
      node = addNode(found.point, kind, 4, -1);
    }
    made.insert(node);
    if (endA < 0) splitEdgeInSegment(found.edgeA, found.segA, found.tA, found.point, node);
    if (endB < 0) splitEdgeInSegment(found.edgeB, found.segB, found.tB, found.point, node);
    if (added++ == 0) first = found.point;
  }
  if (added > 0) relabelLinesBetweenCurves(&made, defects);
  if (added > 0)
    defects.push_back(
        {LayoutDefectKind::Crossing,
         std::to_string(added) +
             " crossing(s) of two edges with no node there (a node merge moved a line's end across "
             "another): nodes put at the crossings, the first at " +
             pointText(first) +
             (added == layout_tol::kPlanariseMaxCrossings ? " (the bound on them reached: more may be left)" : ""),
         first, true});
  return added;
}

int LayoutGraph::domainAt(const Eigen::Vector2d& p) const {
  // Winding numbers of the domains' boundaries, each curve edge counted forward for
  // the domain on its left and backward for the one on its right (an outer loop is
  // counter-clockwise, a hole's clockwise, round the domain they bound).
  std::map<int, int> winding;
  for (const Edge& e : edges_) {
    if (!e.alive || e.curve < 0 || e.left == e.right) continue;
    for (std::size_t i = 0; i + 1 < e.pts.size(); ++i) {
      const Eigen::Vector2d& a = e.pts[i];
      const Eigen::Vector2d& b = e.pts[i + 1];
      int w = 0;  // +1: [a, b] crosses the ray from p to +x upwards with p on its left
      if (a.y() <= p.y() && b.y() > p.y() && plane::cross2(b - a, p - a) > 0)
        w = 1;
      else if (a.y() > p.y() && b.y() <= p.y() && plane::cross2(b - a, p - a) < 0)
        w = -1;
      if (w == 0) continue;
      if (e.left >= 0) winding[e.left] += w;
      if (e.right >= 0) winding[e.right] -= w;
    }
  }
  for (const auto& [domain, w] : winding)
    if (w != 0) return domain;
  return -1;
}

void LayoutGraph::relabelLinesBetweenCurves(const std::set<int>* made, std::vector<LayoutDefect>& defects) {
  // A line that crossed a curve and came back (past a boundary corner, a hair
  // outside) has a piece between two of the nodes `made`, on curves, outside its
  // domain: outside every domain it goes (the line ends at the curve on both sides);
  // in another domain (across an interface) it is that domain's. Without `made`,
  // every line piece between two nodes on curves: a merge that moved both ends of a
  // short piece onto the coast on either side of a narrow bay leaves it across the
  // water (coastline land_americas, a 0.03 chord at a background size of 0.035).
  int dropped = 0;
  Eigen::Vector2d where{0, 0};
  for (Edge& e : edges_) {
    if (!e.alive || e.curve >= 0 || e.pts.size() < 2) continue;
    if (made && !made->count(e.from) && !made->count(e.to)) continue;
    if (!isOnCurve(nodes_[find(e.from)].kind) || !isOnCurve(nodes_[find(e.to)].kind)) continue;
    const double half = 0.5 * plane::polylineLength(e.pts);
    Eigen::Vector2d mid = e.pts.front();
    double s = 0;
    for (std::size_t i = 0; i + 1 < e.pts.size(); ++i) {
      const double len = (e.pts[i + 1] - e.pts[i]).norm();
      if (s + len >= half && len > 0) {
        mid = e.pts[i] + (half - s) / len * (e.pts[i + 1] - e.pts[i]);
        break;
      }
      s += len;
    }
    const int d = domainAt(mid);
    if (d >= 0 && d == e.left && d == e.right) continue;
    if (d < 0) {
      e.alive = false;
      if (dropped++ == 0) where = mid;
    } else {
      e.left = e.right = d;
    }
  }
  if (dropped == 0) return;
  // At the planarisation's new nodes the piece came from a crossing; else from a merge.
  const std::string how = made ? " crossing(s) of two edges with no node there bounded a line's piece outside the "
                                 "domains (it passed a boundary corner outside)"
                               : " line piece(s) between two nodes on curves ran outside the domains (a node merge "
                                 "moved their ends across a gap of the boundary)";
  defects.push_back({LayoutDefectKind::Crossing,
                     std::to_string(dropped) + how + ": removed, the first at " + pointText(where), where, true});
}

}  // namespace crossquad
