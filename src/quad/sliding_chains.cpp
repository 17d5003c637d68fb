#include "quad/sliding_chains.hpp"

#include <algorithm>
#include <cmath>

#include "layout/plane_geometry.hpp"

namespace crossquad {

namespace {

/// The direction of edge e's polyline at node n, pointing away from n.
Eigen::Vector2d directionAwayFrom(const LayoutEdge& edge, int n) {
  const std::vector<Eigen::Vector2d>& p = edge.polyline;
  if (edge.from == n) {
    for (std::size_t i = 1; i < p.size(); ++i)
      if (p[i] != p[0]) return p[i] - p[0];
  } else {
    for (std::size_t i = p.size() - 1; i-- > 0;)
      if (p[i] != p.back()) return p[i] - p.back();
  }
  return Eigen::Vector2d::Zero();
}

}  // namespace

SlidingChains slidingChains(const BlockLayout& layout, const EdgeDiscretisation& disc, const std::vector<int>& sideUses,
                            const std::vector<std::vector<char>>& pinned, std::size_t vertices,
                            double smoothTurnDegrees) {
  SlidingChains chains;
  chains.arcOf.assign(vertices, nullptr);
  chains.curveOf.assign(vertices, -1);
  const std::size_t nEdges = layout.edges.size(), nNodes = layout.nodes.size();
  const auto candidate = [&](int e) {
    const LayoutEdge& edge = layout.edges[e];
    return edge.curve >= 0 && sideUses[e] == 1 && disc.edgeVertices[e].size() >= 2 && edge.polyline.size() >= 2;
  };
  std::vector<std::vector<int>> curveEdgesAt(nNodes);
  for (std::size_t e = 0; e < nEdges; ++e) {
    const LayoutEdge& edge = layout.edges[e];
    if (edge.curve < 0) continue;
    curveEdgesAt[edge.from].push_back(static_cast<int>(e));
    if (edge.to != edge.from) curveEdgesAt[edge.to].push_back(static_cast<int>(e));
  }
  // A node joins its two curve edges: a separatrix end (never a corner), both edges
  // boundary edges of one curve, the curve smooth there.
  std::vector<char> joins(nNodes, 0);
  for (std::size_t n = 0; n < nNodes; ++n) {
    const std::vector<int>& at = curveEdgesAt[n];
    if (layout.nodes[n].kind != LayoutNodeKind::BoundaryEnd || at.size() != 2 || at[0] == at[1]) continue;
    const LayoutEdge &a = layout.edges[at[0]], &b = layout.edges[at[1]];
    if (!candidate(at[0]) || !candidate(at[1]) || a.curve != b.curve || a.from == a.to || b.from == b.to) continue;
    const int node = static_cast<int>(n);
    const Eigen::Vector2d in = -directionAwayFrom(a, node), out = directionAwayFrom(b, node);
    if (in.squaredNorm() == 0 || out.squaredNorm() == 0) continue;
    if (std::abs(plane::degrees(plane::turnAngle(in, out))) <= smoothTurnDegrees) joins[n] = 1;
  }
  const auto otherEdge = [&](int n, int e) {
    return curveEdgesAt[n][0] == e ? curveEdgesAt[n][1] : curveEdgesAt[n][0];
  };
  const auto otherEnd = [&](int e, int n) {
    return layout.edges[e].from == n ? layout.edges[e].to : layout.edges[e].from;
  };

  // Each chain's vertices in order, and which of them slide; the polylines first, the
  // arcs over them after (an ArclengthPolyline keeps a reference to its points, and
  // moving the outer vector does not move the inner ones).
  std::vector<std::vector<int>> chainVertices;
  std::vector<std::vector<char>> chainSlides;
  std::vector<int> chainCurve;
  std::vector<char> used(nEdges, 0);
  for (std::size_t e0 = 0; e0 < nEdges; ++e0) {
    if (used[e0] || !candidate(static_cast<int>(e0))) continue;
    // Back to the chain's start: a node that does not join, or round a closed run to e0.
    int start = static_cast<int>(e0), node = layout.edges[e0].from;
    for (std::size_t guard = 0; guard < nEdges && joins[node]; ++guard) {
      const int previous = otherEdge(node, start);
      if (previous == static_cast<int>(e0) || used[previous]) break;
      start = previous;
      node = otherEnd(previous, node);
    }
    std::vector<Eigen::Vector2d> points;
    std::vector<int> verts;
    std::vector<char> slides;
    const int startNode = node;
    for (int e = start; e >= 0;) {
      used[e] = 1;
      const LayoutEdge& edge = layout.edges[e];
      const bool reversed = edge.from != node;
      std::vector<Eigen::Vector2d> p = edge.polyline;
      std::vector<int> ev = disc.edgeVertices[e];
      std::vector<char> pin = pinned[e];
      if (reversed) {
        std::reverse(p.begin(), p.end());
        std::reverse(ev.begin(), ev.end());
        std::reverse(pin.begin(), pin.end());
      }
      const bool first = points.empty();
      points.insert(points.end(), p.begin() + (first ? 0 : 1), p.end());
      if (!first) slides.back() = 1;  // the joining node between the previous edge and this one
      for (std::size_t k = first ? 0 : 1; k < ev.size(); ++k) {
        verts.push_back(ev[k]);
        slides.push_back(k > 0 && k + 1 < ev.size() && !pin[k]);
      }
      node = otherEnd(e, node);
      const int next = joins[node] && node != startNode ? otherEdge(node, e) : -1;
      e = next >= 0 && !used[next] ? next : -1;
    }
    chainVertices.push_back(std::move(verts));
    chainSlides.push_back(std::move(slides));
    chainCurve.push_back(layout.edges[start].curve);
    chains.points.push_back(std::move(points));
  }
  for (std::size_t c = 0; c < chains.points.size(); ++c) {
    chains.arcs.push_back(std::make_unique<ArclengthPolyline>(chains.points[c]));
    const std::vector<int>& verts = chainVertices[c];
    for (std::size_t k = 1; k + 1 < verts.size(); ++k) {
      if (!chainSlides[c][k]) continue;
      chains.arcOf[verts[k]] = chains.arcs[c].get();
      chains.curveOf[verts[k]] = chainCurve[c];
    }
  }
  for (std::size_t n = 0; n < nNodes; ++n)
    if (joins[n] && disc.nodeVertex[n] >= 0 && chains.arcOf[disc.nodeVertex[n]]) ++chains.slidingNodes;
  return chains;
}

}  // namespace crossquad
