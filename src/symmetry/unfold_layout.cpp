#include "symmetry/unfold_layout.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "layout/plane_geometry.hpp"

namespace crossquad {
namespace {

std::vector<Eigen::Vector2d> reflected(const std::vector<Eigen::Vector2d>& pts, const MirrorAxis& axis) {
  std::vector<Eigen::Vector2d> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.push_back(axis.reflect(p));
  return out;
}

/// The points of a side in the order the side runs.
std::vector<Eigen::Vector2d> sidePoints(const BlockLayout& l, const BlockSide& side) {
  std::vector<Eigen::Vector2d> pts;
  for (std::size_t i = 0; i < side.edges.size(); ++i) {
    std::vector<Eigen::Vector2d> p = l.edges[side.edges[i]].polyline;
    if (side.reversed[i]) std::reverse(p.begin(), p.end());
    pts.insert(pts.end(), p.begin() + (pts.empty() ? 0 : 1), p.end());
  }
  return pts;
}

/// Unit direction into a polyline from its first point, measured `reach` along it
/// (or at its far end when shorter): past the first tiny segments of a trace.
Eigen::Vector2d directionInto(const std::vector<Eigen::Vector2d>& pts, double reach) {
  for (std::size_t j = 1; j < pts.size(); ++j)
    if ((pts[j] - pts[0]).norm() >= reach || j + 1 == pts.size()) return (pts[j] - pts[0]).normalized();
  return {0, 0};
}

BlockSide imageSide(const BlockSide& side, const std::vector<int>& edgeImage) {
  // The image runs the other way round the image block (a reflection reverses orientation).
  BlockSide r;
  for (std::size_t i = side.edges.size(); i-- > 0;) {
    r.edges.push_back(edgeImage[side.edges[i]]);
    r.reversed.push_back(!side.reversed[i]);
  }
  return r;
}

BlockSide concatenated(const BlockSide& a, const BlockSide& b) {
  BlockSide r = a;
  r.edges.insert(r.edges.end(), b.edges.begin(), b.edges.end());
  r.reversed.insert(r.reversed.end(), b.reversed.begin(), b.reversed.end());
  return r;
}

/// Joins the two edges left at each node of `candidates` that has exactly two (of one
/// curve, or both interior) and is no block corner; then drops the dead edges and the
/// nodes no edge, block or separatrix uses. Indices are renumbered throughout.
/// finalEdge: per edge given, its index afterwards (the joined edge for both parts;
/// -1 for an edge that was dead already).
void joinPassThroughNodes(BlockLayout& l, std::vector<bool>& deadEdge, const std::vector<bool>& candidates,
                          std::vector<int>& finalEdge) {
  const int nNodes = static_cast<int>(l.nodes.size());
  std::vector<bool> corner(nNodes, false);
  for (const Block& b : l.blocks)
    for (int c : b.corners) corner[c] = true;
  std::vector<std::vector<int>> incident(nNodes);
  for (std::size_t e = 0; e < l.edges.size(); ++e) {
    if (deadEdge[e]) continue;
    incident[l.edges[e].from].push_back(static_cast<int>(e));
    if (l.edges[e].to != l.edges[e].from) incident[l.edges[e].to].push_back(static_cast<int>(e));
  }
  std::vector<int> joinedInto(l.edges.size(), -1);  // e2 -> e1: e2 is now part of e1
  for (int n = 0; n < nNodes; ++n) {
    if (!candidates[n] || corner[n] || incident[n].size() != 2) continue;
    const int e1 = incident[n][0], e2 = incident[n][1];
    LayoutEdge& a = l.edges[e1];
    LayoutEdge& b = l.edges[e2];
    if (a.curve != b.curve || a.from == a.to || b.from == b.to) continue;
    // J runs A -> n -> B (A, B the far ends), stored in e1.
    std::vector<Eigen::Vector2d> pa = a.polyline, pb = b.polyline;
    const bool aForward = a.to == n, bForward = b.from == n;
    if (!aForward) std::reverse(pa.begin(), pa.end());
    if (!bForward) std::reverse(pb.begin(), pb.end());
    const int farA = aForward ? a.from : a.to, farB = bForward ? b.to : b.from;
    pa.insert(pa.end(), pb.begin() + 1, pb.end());
    // Every side through n runs e1 then e2 or e2 then e1: replace the pair by J.
    for (Block& blk : l.blocks)
      for (BlockSide& side : blk.sides) {
        for (std::size_t i = 0; i + 1 < side.edges.size(); ++i) {
          const int x = side.edges[i], y = side.edges[i + 1];
          if (!((x == e1 && y == e2) || (x == e2 && y == e1))) continue;
          // Forward along J when the side meets A first, i.e. takes e1 first (from A).
          const bool forward = x == e1;
          side.edges[i] = e1;
          side.reversed[i] = !forward;
          side.edges.erase(side.edges.begin() + static_cast<long>(i) + 1);
          side.reversed.erase(side.reversed.begin() + static_cast<long>(i) + 1);
          break;
        }
      }
    // Far ends were found before `a` is rewritten; fix the incidence of B.
    a.from = farA;
    a.to = farB;
    a.polyline = std::move(pa);
    if (a.separatrix < 0) a.separatrix = b.separatrix;
    deadEdge[e2] = true;
    joinedInto[e2] = e1;
    std::replace(incident[farB].begin(), incident[farB].end(), e2, e1);
    incident[n].clear();
  }
  // Renumber edges, then nodes.
  std::vector<int> edgeIndex(l.edges.size(), -1);
  std::vector<LayoutEdge> edges;
  for (std::size_t e = 0; e < l.edges.size(); ++e)
    if (!deadEdge[e]) {
      edgeIndex[e] = static_cast<int>(edges.size());
      edges.push_back(std::move(l.edges[e]));
    }
  finalEdge.assign(l.edges.size(), -1);
  for (std::size_t e = 0; e < l.edges.size(); ++e) {
    int x = static_cast<int>(e);
    while (joinedInto[x] >= 0) x = joinedInto[x];
    finalEdge[e] = edgeIndex[x];
  }
  std::vector<bool> used(nNodes, false);
  for (const LayoutEdge& e : edges) used[e.from] = used[e.to] = true;
  for (const Block& b : l.blocks)
    for (int c : b.corners) used[c] = true;
  for (const Separatrix& s : l.separatrices) {
    if (s.startNode >= 0) used[s.startNode] = true;
    if (s.endNode >= 0) used[s.endNode] = true;
  }
  std::vector<int> nodeIndex(nNodes, -1);
  std::vector<LayoutNode> nodes;
  for (int n = 0; n < nNodes; ++n)
    if (used[n]) {
      nodeIndex[n] = static_cast<int>(nodes.size());
      nodes.push_back(l.nodes[n]);
    }
  for (LayoutEdge& e : edges) {
    e.from = nodeIndex[e.from];
    e.to = nodeIndex[e.to];
  }
  for (Block& b : l.blocks) {
    for (int& c : b.corners) c = nodeIndex[c];
    for (BlockSide& side : b.sides)
      for (int& e : side.edges) {
        if (edgeIndex[e] < 0) throw std::logic_error("mirror layout: a block side uses a removed edge");
        e = edgeIndex[e];
      }
  }
  for (Separatrix& s : l.separatrices) {
    if (s.startNode >= 0) s.startNode = nodeIndex[s.startNode];
    if (s.endNode >= 0) s.endNode = nodeIndex[s.endNode];
  }
  l.nodes = std::move(nodes);
  l.edges = std::move(edges);
}

BlockLayout reflectLayoutOnce(const BlockLayout& l, const MirrorStep& step, const LayoutUnfoldOptions& o,
                              LayoutUnfoldStep& map) {
  const MirrorAxis& axis = step.axis;
  const int nNodes = static_cast<int>(l.nodes.size()), nEdges = static_cast<int>(l.edges.size());
  std::vector<bool> axisEdge(nEdges, false), axisNode(nNodes, false);
  for (int e = 0; e < nEdges; ++e)
    if (l.edges[e].curve == axis.curve) axisEdge[e] = axisNode[l.edges[e].from] = axisNode[l.edges[e].to] = true;

  BlockLayout r;
  r.nodes = l.nodes;
  std::vector<int> nodeImage(nNodes);
  for (int n = 0; n < nNodes; ++n) {
    if (axisNode[n]) {
      nodeImage[n] = n;
      continue;
    }
    LayoutNode m = l.nodes[n];
    m.point = axis.reflect(m.point);
    if (m.meshVertex >= 0) m.meshVertex = step.vertexImage.at(m.meshVertex);
    nodeImage[n] = static_cast<int>(r.nodes.size());
    r.nodes.push_back(m);
  }
  auto image = [&](int n) { return n >= 0 ? nodeImage[n] : -1; };

  // Separatrices: one ending on the axis continues into its image (one line from a
  // singularity or concave corner to its mirror image).
  const int nSep = static_cast<int>(l.separatrices.size());
  std::vector<int> sepImage(nSep, -1);
  r.separatrices = l.separatrices;
  for (int i = 0; i < nSep; ++i) {
    const Separatrix& x = l.separatrices[i];
    Separatrix m;
    m.polyline = reflected(x.polyline, axis);
    m.startNode = image(x.startNode);
    m.endNode = image(x.endNode);
    m.endReason = x.endReason;
    const bool startOn = x.startNode >= 0 && axisNode[x.startNode], endOn = x.endNode >= 0 && axisNode[x.endNode];
    if (endOn != startOn && !x.polyline.empty()) {
      Separatrix& j = r.separatrices[i];
      if (endOn) {  // x then the image backwards: from x's start to its image
        j.polyline.insert(j.polyline.end(), m.polyline.rbegin() + 1, m.polyline.rend());
        j.endNode = image(x.startNode);
        const LayoutNodeKind k = x.startNode >= 0 ? l.nodes[x.startNode].kind : LayoutNodeKind::Crossing;
        j.endReason = k == LayoutNodeKind::FieldSingularity ? "singularity"
                      : k == LayoutNodeKind::BoundaryCorner ? "corner"
                                                            : "mirror";
      } else {  // the image backwards then x: from x's end's image to x's end
        std::vector<Eigen::Vector2d> p(m.polyline.rbegin(), m.polyline.rend());
        p.insert(p.end(), x.polyline.begin() + 1, x.polyline.end());
        j.polyline = std::move(p);
        j.startNode = image(x.endNode);
      }
      sepImage[i] = i;
    } else {
      sepImage[i] = static_cast<int>(r.separatrices.size());
      r.separatrices.push_back(std::move(m));
    }
  }

  r.edges = l.edges;
  std::vector<int> edgeImage(nEdges);
  for (int e = 0; e < nEdges; ++e) {
    if (axisEdge[e]) {
      edgeImage[e] = e;
      continue;
    }
    LayoutEdge m = l.edges[e];
    m.from = image(m.from);
    m.to = image(m.to);
    m.polyline = reflected(m.polyline, axis);
    m.curve = m.curve >= 0 ? axis.mirrorCurve(m.curve) : -1;
    m.separatrix = m.separatrix >= 0 ? sepImage[m.separatrix] : -1;
    edgeImage[e] = static_cast<int>(r.edges.size());
    r.edges.push_back(std::move(m));
  }

  // Blocks: merged with their image across a right-angled axis side, else both kept.
  const double sinTol = std::sin(plane::radians(o.rightAngleToleranceDeg));
  std::vector<bool> deadEdge(r.edges.size(), false);
  auto imageBlock = [&](const Block& b) {
    const std::size_t n = b.corners.size();
    Block m;
    m.domain = b.domain;
    for (std::size_t j = 0; j < n; ++j) {
      m.corners.push_back(image(b.corners[(n - j) % n]));
      m.sides.push_back(imageSide(b.sides[(2 * n - j - 1) % n], edgeImage));
    }
    return m;
  };
  map.block.clear();
  for (const Block& b : l.blocks) {
    int axisSide = -1, axisSides = 0;
    for (std::size_t k = 0; k < b.sides.size(); ++k) {
      bool all = !b.sides[k].edges.empty();
      for (int e : b.sides[k].edges) all = all && axisEdge[e];
      if (all) {
        axisSide = static_cast<int>(k);
        ++axisSides;
      }
    }
    bool merge = axisSides == 1 && b.corners.size() == 4;
    if (merge) {
      // Both ends of the axis side must meet the axis at a right angle, so that the
      // merged block has no corner there.
      const BlockSide& before = b.sides[(axisSide + 3) % 4];
      const BlockSide& after = b.sides[(axisSide + 1) % 4];
      std::vector<Eigen::Vector2d> pb = sidePoints(l, before), pa = sidePoints(l, after);
      std::reverse(pb.begin(), pb.end());
      const double reach = o.reach > 0 ? o.reach : 0;
      const Eigen::Vector2d db = directionInto(pb, reach), da = directionInto(pa, reach);
      merge = std::abs(db.dot(axis.direction)) <= sinTol && std::abs(da.dot(axis.direction)) <= sinTol &&
              db.squaredNorm() > 0 && da.squaredNorm() > 0;
    }
    if (!merge) {
      const int i = static_cast<int>(r.blocks.size());
      map.block.push_back({i, i + 1});
      r.blocks.push_back(b);
      r.blocks.push_back(imageBlock(b));
      continue;
    }
    const int k = axisSide;
    auto S = [&](int i) -> const BlockSide& { return b.sides[(k + i) % 4]; };
    auto C = [&](int i) { return b.corners[(k + i) % 4]; };
    Block m;
    m.domain = b.domain;
    m.corners = {C(2), C(3), image(C(3)), image(C(2))};
    m.sides = {S(2), concatenated(S(3), imageSide(S(3), edgeImage)), imageSide(S(2), edgeImage),
               concatenated(imageSide(S(1), edgeImage), S(1))};
    for (int e : S(0).edges) deadEdge[e] = true;
    map.block.push_back({static_cast<int>(r.blocks.size()), static_cast<int>(r.blocks.size())});
    r.blocks.push_back(std::move(m));
  }
  // An axis edge that is left (between two blocks that were not merged, or next to a
  // refused face) is an interior line of the full layout now.
  for (int e = 0; e < nEdges; ++e)
    if (axisEdge[e] && !deadEdge[e]) r.edges[e].curve = -1;

  r.defects = l.defects;
  for (const LayoutDefect& d : l.defects) {
    LayoutDefect m = d;
    m.where = axis.reflect(d.where);
    r.defects.push_back(m);
  }
  std::vector<bool> candidates(r.nodes.size(), false);
  for (int n = 0; n < nNodes; ++n) candidates[n] = axisNode[n];
  std::vector<int> finalEdge;
  joinPassThroughNodes(r, deadEdge, candidates, finalEdge);
  map.axisEdge = axisEdge;
  map.edge.assign(nEdges, {-1, -1});
  for (int e = 0; e < nEdges; ++e) map.edge[e] = {finalEdge[e], finalEdge[edgeImage[e]]};
  map.layout = r;
  return r;
}

}  // namespace

BlockLayout unfoldBlockLayout(const BlockLayout& fundamental, const MirrorUnfolding& unfolding,
                              const LayoutUnfoldOptions& options, std::vector<LayoutUnfoldStep>* steps) {
  BlockLayout l = fundamental;
  if (steps) steps->clear();
  for (const MirrorStep& s : unfolding.steps) {
    LayoutUnfoldStep map;
    l = reflectLayoutOnce(l, s, options, map);
    if (steps) steps->push_back(std::move(map));
  }
  return l;
}

}  // namespace crossquad
