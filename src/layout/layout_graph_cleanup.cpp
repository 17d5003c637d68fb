// LayoutGraph, clean-up: nodes closer than the merge distance become one (short
// edges contracted, the tiny loops and doubled edges that leaves dropped), separatrix
// pieces that end at no junction are removed, and so are the separatrix edges of
// sliver faces between nearly coincident lines.
#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include "layout/layout_graph.hpp"
#include "layout/layout_tolerances.hpp"
#include "layout/plane_geometry.hpp"
#include "layout/point_text.hpp"
#include "layout/polyline_distance.hpp"

namespace crossquad {

namespace {

/// Which node survives a merge: nodes on curves stay on them (corners where the
/// geometry has them, then interface crossings, then line ends), so that no edge is
/// pulled off a boundary or across an interface; off the curves a singularity stays
/// where the field has it, a crossing moves. A singularity within the merge distance
/// of a curve thus moves onto the curve (it is on the boundary at the scale of h).
int priority(LayoutNodeKind k) {
  switch (k) {
    case LayoutNodeKind::BoundaryCorner: return 5;
    case LayoutNodeKind::InterfaceCrossing: return 4;
    case LayoutNodeKind::BoundaryEnd: return 3;
    case LayoutNodeKind::FieldSingularity: return 2;
    case LayoutNodeKind::Crossing: return 1;
  }
  return 0;
}

}  // namespace

void LayoutGraph::cleanUp(std::vector<LayoutDefect>& defects) {
  contract(opt_.nodeMerge);
  // The contraction moves the ends of edges, which can make two of them cross: nodes
  // there, merged again where they are close to one (which moves ends again: a few
  // rounds).
  for (int round = 0; round < layout_tol::kPlanariseRounds && planarise(defects) > 0; ++round) contract(opt_.nodeMerge);
  relabelLinesBetweenCurves(nullptr, defects);
  pruneDangling(defects);
  removeSlivers(defects);
}

void LayoutGraph::contract(double nodeMerge) {
  contractShortEdges(nodeMerge);
  dropTinyLoops(nodeMerge);
  dropDoubledEdges(nodeMerge);
}

void LayoutGraph::contractShortEdges(double nodeMerge) {
  // Shortest first (relative to the merge distance), one at a time: a merge moves a
  // crossing, which changes the lengths of the edges at it.
  for (std::size_t round = 0; round <= edges_.size(); ++round) {
    int best = -1;
    double bestRatio = 1;
    for (std::size_t k = 0; k < edges_.size(); ++k) {
      const Edge& e = edges_[k];
      if (!e.alive) continue;
      const int a = find(e.from), b = find(e.to);
      if (a == b) continue;
      if (nodes_[a].kind == LayoutNodeKind::BoundaryCorner && nodes_[b].kind == LayoutNodeKind::BoundaryCorner)
        continue;
      if (nodes_[a].kind == LayoutNodeKind::FieldSingularity && nodes_[b].kind == LayoutNodeKind::FieldSingularity)
        continue;
      // A short separatrix edge between two points on curves joins two places of the
      // boundary that are close in the plane but not along it (across a spike or a
      // notch): merging its ends would reroute the boundary and cut the spike off the
      // domain (fuzz short_edges-s1-i7180: 0.003 across, the spike lost with its
      // area). It is left for the sliver removal, which deletes the edge instead.
      if (e.curve < 0 && isOnCurve(nodes_[a].kind) && isOnCurve(nodes_[b].kind)) continue;
      // Relative to the local size (the smaller of the two ends: a graded mesh).
      const double len = plane::polylineLength(e.pts) / (nodeMerge * std::min(size(a), size(b)));
      if (len < bestRatio) {
        bestRatio = len;
        best = static_cast<int>(k);
      }
    }
    if (best < 0) break;
    int a = find(edges_[best].from), b = find(edges_[best].to);
    const int pa = priority(nodes_[a].kind), pb = priority(nodes_[b].kind);
    if (pb > pa || (pb == pa && b < a)) std::swap(a, b);
    if (pa == pb && nodes_[a].kind == LayoutNodeKind::Crossing)
      nodes_[a].point = 0.5 * (nodes_[a].point + nodes_[b].point);
    if (nodes_[b].kind == LayoutNodeKind::FieldSingularity) nodes_[a].valence = nodes_[b].valence;
    parent_[b] = a;
    edges_[best].alive = false;
    for (Edge& e : edges_) {
      if (!e.alive) continue;
      e.from = find(e.from);
      e.to = find(e.to);
      e.pts.front() = nodes_[e.from].point;
      e.pts.back() = nodes_[e.to].point;
    }
  }
}

void LayoutGraph::dropTinyLoops(double nodeMerge) {
  // Tiny loops left by the contraction; and a line's loop that encloses nothing (out
  // to a point and back along the same chord, [A, B, A]: the contraction of the two
  // ends of a line traced out and back), whatever its length. Its inside is a face of
  // no area, which extraction took for a hole no line reaches and refused (fuzz seed
  // 1 at the first background size: 11 cases, holes-s1-i5555 among them).
  for (Edge& e : edges_) {
    if (!e.alive) continue;
    e.from = find(e.from);
    e.to = find(e.to);
    if (e.from != e.to) continue;
    double extent = 0;
    for (const auto& p : e.pts) extent = std::max(extent, (p - nodes_[e.from].point).norm());
    if (extent < nodeMerge * size(e.from)) e.alive = false;
    const bool enclosesNothing = std::abs(plane::signedArea(e.pts)) <= layout_tol::kFlatLoopArea * extent * extent;
    if (e.curve < 0 && enclosesNothing) e.alive = false;
  }
}

void LayoutGraph::dropDoubledEdges(double nodeMerge) {
  // Two edges from one node whose other ends are within nodeMerge of each other (the
  // same node, or two singularities that are never merged) and that run within
  // nodeMerge of each other all along are one line traced twice (or a line on top of
  // a curve): the pair would bound a face of no area, which the face walk cannot
  // orient (it shows up as a refused hole or a face that runs into a line and back).
  // Keep one, a curve edge before a separatrix edge, else the earlier separatrix.
  std::vector<std::vector<int>> incident(nodes_.size());
  for (std::size_t k = 0; k < edges_.size(); ++k) {
    const Edge& e = edges_[k];
    if (!e.alive || e.from == e.to) continue;
    incident[e.from].push_back(static_cast<int>(k));
    incident[e.to].push_back(static_cast<int>(k));
  }
  for (std::size_t n = 0; n < nodes_.size(); ++n) {
    const std::vector<int>& list = incident[n];
    for (std::size_t i = 0; i < list.size(); ++i)
      for (std::size_t j = i + 1; j < list.size(); ++j) {
        Edge& a = edges_[list[i]];
        Edge& b = edges_[list[j]];
        if (!a.alive || !b.alive || (a.separatrix < 0 && b.separatrix < 0)) continue;
        const int fa = a.from == static_cast<int>(n) ? a.to : a.from;
        const int fb = b.from == static_cast<int>(n) ? b.to : b.from;
        // The local size along the two edges (their ends may sit in a refined part,
        // the edges run through a coarse one: aerofoil, two valence-5 singularities
        // 0.7 local sizes apart at the slat, whose lines run parallel 72 h to the far
        // wall and bound a face that the walk cannot orient).
        double weighted = 0, length = 0;
        for (const Edge* e : {&a, &b}) {
          const double l = plane::polylineLength(e->pts);
          weighted += l * 0.5 * (size(e->from) + size(e->to));
          length += l;
        }
        const double alongSize = length > 0 ? weighted / length : size(static_cast<int>(n));
        const double tol = nodeMerge * std::max(std::min({size(static_cast<int>(n)), size(fa), size(fb)}),
                                                std::min(alongSize, size(static_cast<int>(n))));
        if ((nodes_[fa].point - nodes_[fb].point).norm() > tol) continue;
        if (polylineDistance(a.pts, b.pts) > tol || polylineDistance(b.pts, a.pts) > tol) continue;
        Edge& victim = a.separatrix < 0 ? b : b.separatrix < 0 ? a : a.separatrix < b.separatrix ? b : a;
        victim.alive = false;
      }
  }
}

void LayoutGraph::pruneDangling(std::vector<LayoutDefect>& defects) {
  std::set<int> reported;
  for (std::size_t round = 0; round <= edges_.size(); ++round) {
    std::vector<int> degree(nodes_.size(), 0);
    for (const Edge& e : edges_)
      if (e.alive) {
        ++degree[e.from];
        ++degree[e.to];
      }
    bool changed = false;
    for (Edge& e : edges_) {
      if (!e.alive || e.separatrix < 0) continue;
      const int end = degree[e.from] == 1 ? e.from : degree[e.to] == 1 ? e.to : -1;
      if (end < 0) continue;
      e.alive = false;
      changed = true;
      if (reported.insert(e.separatrix).second)
        defects.push_back({LayoutDefectKind::DanglingEnd,
                           "dangling end of separatrix " + std::to_string(e.separatrix) + " at " +
                               pointText(nodes_[end].point) + " removed back to its last junction",
                           nodes_[end].point, true});
    }
    if (!changed) break;
  }
}

void LayoutGraph::removeSlivers(std::vector<LayoutDefect>& defects) {
  // Slivers between nearly coincident lines (or a line and a curve): remove the
  // longest separatrix edge of the sliver, so the two lines become one there.
  for (int round = 0; round < opt_.maxRepairRounds; ++round) {
    Eigen::Vector2d where(0, 0);
    SliverKind kind = SliverKind::Thin;
    const int victim = sliverEdge(faces(), where, kind);
    if (victim < 0) break;
    edges_[victim].alive = false;
    std::string what;
    switch (kind) {
      case SliverKind::Thin:
        what = "sliver face at " + pointText(where) + ": separatrix edge removed (nearly coincident lines merged)";
        break;
      case SliverKind::InsideOut:
        what = "face at " + pointText(where) +
               " runs clockwise, outside the domain (a line cuts across a notch of the boundary): separatrix edge "
               "removed";
        break;
      case SliverKind::OverlappingLoop:
        what = "separatrix " + std::to_string(edges_[victim].separatrix) + " returns to its node at " +
               pointText(nodes_[edges_[victim].from].point) +
               " along lines it overlaps (the face runs on both its sides): the loop removed";
        break;
    }
    defects.push_back({LayoutDefectKind::Sliver, what, where, true});
    contract(opt_.nodeMerge);
    pruneDangling(defects);
  }
}

int LayoutGraph::sliverEdge(const std::vector<Face>& fs, Eigen::Vector2d& where, SliverKind& kind) const {
  for (const Face& f : fs) {
    if (f.exterior || f.area == 0) continue;
    // A closed loop of a separatrix (from a node back to it) separates the plane, so a
    // face on both of its sides means the loop overlaps other lines with no node where
    // they meet (icon rust: a concave corner's line curling back to the corner along
    // the corner's other line). It bounds nothing: it goes first.
    if (f.usesBothSides)
      for (int hh : f.half) {
        const Edge& e = edges_[hh / 2];
        if (e.separatrix < 0 || e.from != e.to) continue;
        if (std::count(f.half.begin(), f.half.end(), hh ^ 1) == 0) continue;
        where = nodes_[e.from].point;
        kind = SliverKind::OverlappingLoop;
        return hh / 2;
      }
    // A clockwise face with a separatrix edge is no hole but a line whose polyline
    // cuts across a notch of the boundary, outside the domain (a coarse line close
    // along a coast): it goes like a sliver, else the face around it is refused.
    const bool insideOut = f.area < 0;
    const double local = meanSizeAlong(f);
    // A tiny three-sided face (three lines crossing almost at one point near a
    // singularity) is no block either (layout_tol::kTinyFacePerimeter): it goes like
    // a sliver (its longest separatrix edge).
    bool tiny = false;
    if (!insideOut && f.perimeter < layout_tol::kTinyFacePerimeter * local && opt_.cornerAngle > 0) {
      const Corners c = faceCorners(f);
      tiny = c.at.size() == 3;
    }
    if (!insideOut && !tiny && 2 * f.area / f.perimeter >= opt_.sliverWidth * local) continue;
    // The longest separatrix edge; of two as long (within kLengthTie), the later separatrix.
    int victim = -1;
    double bestLen = -1;
    for (int hh : f.half) {
      const Edge& e = edges_[hh / 2];
      if (e.separatrix < 0) continue;
      const double len = plane::polylineLength(e.pts);
      const double tie = layout_tol::kLengthTie;
      if (len > bestLen + tie ||
          (std::abs(len - bestLen) <= tie && victim >= 0 && e.separatrix > edges_[victim].separatrix)) {
        bestLen = len;
        victim = hh / 2;
      }
    }
    if (victim >= 0) {
      where = f.polygon.front();
      kind = insideOut ? SliverKind::InsideOut : SliverKind::Thin;
      return victim;
    }
  }
  return -1;
}

}  // namespace crossquad
