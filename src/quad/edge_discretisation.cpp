#include "quad/edge_discretisation.hpp"

#include "quad/polyline_kinks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace crossquad {
namespace {

/// A snap onto the exact curve may move a point by at most this share of its spacing.
constexpr double kMaxSnapShare = 0.25;

/// A point moved onto a kink keeps at least this share of a segment from its neighbours.
constexpr double kMinPinnedGap = 0.25;

// n - 1 points strictly inside the polyline at arc lengths k L / n, k = 1..n-1; with
// `pinKinks` (an edge on a curve), the point nearest each kink of the polyline moves
// onto it (the other neighbour of the kink when that one is taken; never closer than
// kMinPinnedGap of a segment to the points beside it): a chord across a kink cuts
// it off, and the mesh lost that area (fuzz multi_domain-s1-i9499: a 0.65 chord over
// an interface's 3.7 degree kink, 0.0034 of the domain's area moved to its neighbour;
// short_edges-s1-i8494 and -i6667 likewise on the outer boundary).
void interiorPoints(const std::vector<Eigen::Vector2d>& poly, int n, bool pinKinks, const KnownKinks* known,
                    const std::vector<double>* given, std::vector<Eigen::Vector2d>& out) {
  double total = 0;
  for (std::size_t q = 1; q < poly.size(); ++q) total += (poly[q] - poly[q - 1]).norm();
  std::vector<double> s(n + 1);
  for (int k = 0; k <= n; ++k) s[k] = total * k / n;
  const bool graded = given && static_cast<int>(given->size()) == n + 1;
  if (graded) s = *given;
  if (pinKinks && n > 1 && !graded) {
    std::vector<char> pinned(n + 1, 0);
    pinned[0] = pinned[n] = 1;
    for (const PolylineKink& pk : polylineKinks(poly, known)) {
      const double kink = pk.arcLength;
      const int k = std::clamp(static_cast<int>(std::floor(kink / total * n)), 0, n - 1);  // s[k] <= kink <= s[k + 1]
      if ((k >= 1 && s[k] == kink) || (k + 1 <= n - 1 && s[k + 1] == kink)) continue;      // a point is there
      int pick = kink - s[k] <= s[k + 1] - kink ? k : k + 1;
      if (pinned[pick]) pick = pick == k ? k + 1 : k;
      // Not so close to a neighbour that the segment between them all but vanishes
      // (a kink next to the edge's end cuts off next to nothing).
      const double gap = kMinPinnedGap * total / n;
      if (pinned[pick] || !(s[pick - 1] + gap <= kink && kink + gap <= s[pick + 1])) continue;
      s[pick] = kink;
      pinned[pick] = 1;
    }
  }
  // The points at those arc lengths, in one walk along the polyline (s ascends).
  std::size_t seg = 1;
  double segStart = 0;
  for (int k = 1; k < n; ++k) {
    while (seg + 1 < poly.size() && segStart + (poly[seg] - poly[seg - 1]).norm() < s[k]) {
      segStart += (poly[seg] - poly[seg - 1]).norm();
      ++seg;
    }
    const double len = (poly[seg] - poly[seg - 1]).norm();
    const double t = len > 0 ? std::clamp((s[k] - segStart) / len, 0.0, 1.0) : 0.0;
    out.push_back(poly[seg - 1] + t * (poly[seg] - poly[seg - 1]));
  }
}

}  // namespace

EdgeDiscretisation discretiseEdges(const BlockLayout& layout, const std::vector<int>& segments,
                                   const SnapToCurves& snapToCurves, const KnownKinks* knownKinks,
                                   const std::vector<std::vector<double>>* arcLengths) {
  const int nNodes = static_cast<int>(layout.nodes.size());
  const int nEdges = static_cast<int>(layout.edges.size());
  if (static_cast<int>(segments.size()) != nEdges)
    throw std::invalid_argument("edge discretisation: one segment count per layout edge expected");
  EdgeDiscretisation d;
  d.nodeVertex.assign(nNodes, -1);
  d.edgeVertices.resize(nEdges);

  // Nodes first; a node's curve is the one curve of its meshed incident curve edges
  // (-1 for a corner between two curves, or a node on none).
  std::vector<int> nodeCurve(nNodes, -1);
  std::vector<char> nodeOnSeveral(nNodes, 0);
  for (int e = 0; e < nEdges; ++e) {
    if (segments[e] <= 0) continue;
    const LayoutEdge& edge = layout.edges[e];
    if (edge.from < 0 || edge.from >= nNodes || edge.to < 0 || edge.to >= nNodes || edge.polyline.size() < 2)
      throw std::invalid_argument("edge discretisation: edge " + std::to_string(e) +
                                  " has a bad node index or fewer than 2 polyline points");
    for (int node : {edge.from, edge.to}) {
      if (d.nodeVertex[node] < 0) {
        d.nodeVertex[node] = static_cast<int>(d.points.size());
        d.points.push_back(layout.nodes[node].point);
      }
      if (edge.curve < 0) continue;
      if (nodeCurve[node] < 0)
        nodeCurve[node] = edge.curve;
      else if (nodeCurve[node] != edge.curve)
        nodeOnSeveral[node] = 1;
    }
  }
  d.pointCurve.assign(d.points.size(), -1);
  for (int node = 0; node < nNodes; ++node)
    if (d.nodeVertex[node] >= 0 && !nodeOnSeveral[node]) d.pointCurve[d.nodeVertex[node]] = nodeCurve[node];

  std::vector<Eigen::Vector2d> inner;
  for (int e = 0; e < nEdges; ++e) {
    const int n = segments[e];
    if (n <= 0) continue;
    const LayoutEdge& edge = layout.edges[e];
    inner.clear();
    const std::vector<double>* given =
        arcLengths && e < static_cast<int>(arcLengths->size()) && !(*arcLengths)[e].empty() ? &(*arcLengths)[e]
                                                                                            : nullptr;
    interiorPoints(edge.polyline, n, edge.curve >= 0, knownKinks, given, inner);
    std::vector<int>& ids = d.edgeVertices[e];
    ids.reserve(n + 1);
    ids.push_back(d.nodeVertex[edge.from]);
    for (const Eigen::Vector2d& p : inner) {
      ids.push_back(static_cast<int>(d.points.size()));
      d.points.push_back(p);
      d.pointCurve.push_back(edge.curve);
    }
    ids.push_back(d.nodeVertex[edge.to]);
  }

  if (snapToCurves) {
    // The spacing at each point: its shortest segment along the edges it is on. A
    // point of a chord of the background's curve samples lies within the chord's
    // sagitta of its curve (under 2% of a chord turning 20 degrees), so a snap that
    // moves it by more than kMaxSnapShare of that spacing found another part of the
    // curve (the far side of a tight bend or a thin neck, which the closest point of
    // the whole curve can be): such a snap is refused and the point stays on the
    // chord, where it cannot fold a quad.
    // The reference is the larger of that spacing and the longest background chord
    // of the edge: a legitimate snap moves a point by a fraction of the chord it lies
    // on, however short its mesh segments (a tiny layout edge next to a corner).
    std::vector<double> spacing(d.points.size(), std::numeric_limits<double>::infinity());
    std::vector<double> chord(d.points.size(), 0.0);
    for (int e = 0; e < nEdges; ++e) {
      const std::vector<int>& ids = d.edgeVertices[e];
      double longest = 0;
      const auto& poly = layout.edges[e].polyline;
      for (std::size_t q = 1; q < poly.size(); ++q) longest = std::max(longest, (poly[q] - poly[q - 1]).norm());
      for (std::size_t k = 0; k + 1 < ids.size(); ++k) {
        const double len = (d.points[ids[k + 1]] - d.points[ids[k]]).norm();
        spacing[ids[k]] = std::min(spacing[ids[k]], len);
        spacing[ids[k + 1]] = std::min(spacing[ids[k + 1]], len);
      }
      for (int v : ids) chord[v] = std::max(chord[v], longest);
    }
    // And never below the median segment of the whole mesh: a point by a tiny layout
    // edge (a corner's neighbour, 1e-4 long) may move by a sagitta of its curve's
    // chords, which is no jump; a jump across a bend or a neck is a background edge
    // or more.
    std::vector<double> all;
    for (int e = 0; e < nEdges; ++e)
      for (std::size_t k = 0; k + 1 < d.edgeVertices[e].size(); ++k)
        all.push_back((d.points[d.edgeVertices[e][k + 1]] - d.points[d.edgeVertices[e][k]]).norm());
    double median = 0;
    if (!all.empty()) {
      std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
      median = all[all.size() / 2];
    }
    for (std::size_t v = 0; v < spacing.size(); ++v) spacing[v] = std::max({spacing[v], chord[v], median});
    std::vector<int> which, curveOfPoint;
    std::vector<Eigen::Vector2d> pts;
    for (std::size_t v = 0; v < d.points.size(); ++v) {
      if (d.pointCurve[v] < 0) continue;
      which.push_back(static_cast<int>(v));
      curveOfPoint.push_back(d.pointCurve[v]);
      pts.push_back(d.points[v]);
    }
    if (!pts.empty()) {
      snapToCurves(curveOfPoint, pts);
      if (pts.size() != which.size())
        throw std::runtime_error("edge discretisation: snapToCurves changed the number of points");
      for (std::size_t k = 0; k < which.size(); ++k) {
        if (!std::isfinite(pts[k].x()) || !std::isfinite(pts[k].y()))
          throw std::runtime_error("edge discretisation: snapToCurves returned a non-finite point on curve " +
                                   std::to_string(curveOfPoint[k]));
        if ((pts[k] - d.points[which[k]]).norm() > kMaxSnapShare * spacing[which[k]]) {
          ++d.refusedSnaps;
          continue;
        }
        d.points[which[k]] = pts[k];
      }
    }
    d.snappedPoints = static_cast<int>(pts.size());
  }
  return d;
}

std::vector<int> blockSideVertices(const BlockLayout& layout, const EdgeDiscretisation& d, int block, int side) {
  const Block& b = layout.blocks[block];
  const BlockSide& s = b.sides[side];
  const int nc = static_cast<int>(b.corners.size());
  std::vector<int> ids;
  int at = b.corners[side];
  for (std::size_t k = 0; k < s.edges.size(); ++k) {
    const int e = s.edges[k];
    const LayoutEdge& edge = layout.edges[e];
    const bool rev = k < s.reversed.size() && s.reversed[k];
    const int start = rev ? edge.to : edge.from;
    const int end = rev ? edge.from : edge.to;
    if (start != at) {
      std::ostringstream m;
      m << "block " << block << " side " << side << ": edge " << e << " starts at node " << start
        << " but the side is at node " << at << " (edges must chain from corner to corner)";
      throw std::runtime_error(m.str());
    }
    const std::vector<int>& ev = d.edgeVertices[e];
    if (ev.empty())
      throw std::runtime_error("block " + std::to_string(block) + ": edge " + std::to_string(e) + " not discretised");
    const std::size_t skip = ids.empty() ? 0 : 1;
    if (rev)
      for (std::size_t q = skip; q < ev.size(); ++q) ids.push_back(ev[ev.size() - 1 - q]);
    else
      for (std::size_t q = skip; q < ev.size(); ++q) ids.push_back(ev[q]);
    at = end;
  }
  if (at != b.corners[(side + 1) % nc]) {
    std::ostringstream m;
    m << "block " << block << " side " << side << " ends at node " << at << ", not at corner node "
      << b.corners[(side + 1) % nc];
    throw std::runtime_error(m.str());
  }
  return ids;
}

}  // namespace crossquad
