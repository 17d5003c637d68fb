// LayoutGraph, faces: the direction of each half-edge at its origin, the faces as
// the cycles of half-edges that turn most clockwise at every node (the face on the
// left of each), and their measures.
#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "layout/layout_graph.hpp"
#include "layout/layout_tolerances.hpp"
#include "layout/plane_geometry.hpp"

namespace crossquad {

Eigen::Vector2d LayoutGraph::halfDirection(int half, double reachScale, double maxReach) const {
  const double reach = std::min(reachScale * opt_.tangentReach * size(halfOrigin(half)), maxReach);
  const Edge& e = edges_[half / 2];
  const bool forward = half % 2 == 0;
  const std::size_t n = e.pts.size();
  auto at = [&](std::size_t i) -> const Eigen::Vector2d& { return forward ? e.pts[i] : e.pts[n - 1 - i]; };
  const double r = std::min(reach, layout_tol::kTangentReachMaxFraction * plane::polylineLength(e.pts));
  const Eigen::Vector2d o = at(0);
  double s = 0;
  for (std::size_t i = 1; i < n; ++i) {
    const double len = (at(i) - at(i - 1)).norm();
    if (s + len >= r && len > 0) {
      const Eigen::Vector2d p = at(i - 1) + (r - s) / len * (at(i) - at(i - 1));
      const Eigen::Vector2d d = p - o;
      if (d.norm() > 0) return d.normalized();
    }
    s += len;
  }
  const Eigen::Vector2d d = at(n - 1) - o;
  return d.norm() > 0 ? Eigen::Vector2d(d.normalized()) : Eigen::Vector2d(1, 0);
}

void LayoutGraph::sortByDirection(std::vector<std::pair<double, int>>& list) const {
  // Two lines that leave a node almost along each other (a singularity merged onto a
  // boundary node a fraction of h away: every line's first leg runs back to where the
  // singularity was) are told apart further along, where they have separated; an
  // order taken from nearly equal angles would swap them and wind the face walk
  // round the wrong faces.
  //
  // All at one reach: each line's capped at half its own length, a short edge would be
  // measured near the node and a long one far out, where it may have turned (fuzz
  // holes-s1-i191: a line along a hole's side and a 0.013 edge to the hole's corner, 7
  // degrees apart at the node; at 8 times the reach the long line's chord had turned
  // past the short edge, the two swapped and a face ran round both sides of them).
  double commonReach = std::numeric_limits<double>::infinity();
  for (const auto& entry : list)
    commonReach = std::min(commonReach,
                           layout_tol::kTangentReachMaxFraction * plane::polylineLength(edges_[entry.second / 2].pts));
  double scale = 1;
  for (;; scale *= 2) {
    for (auto& [angle, hh] : list) {
      const Eigen::Vector2d d =
          halfDirection(hh, scale, scale > 1 ? commonReach : std::numeric_limits<double>::infinity());
      angle = std::atan2(d.y(), d.x());
    }
    std::sort(list.begin(), list.end());
    if (list.size() < 2 || scale >= layout_tol::kTangentReachMaxScale) break;
    double smallestGap = 2 * plane::kPi - (list.back().first - list.front().first);
    for (std::size_t i = 1; i < list.size(); ++i)
      smallestGap = std::min(smallestGap, list[i].first - list[i - 1].first);
    if (smallestGap >= layout_tol::kDirectionTieRad) break;
  }
  // Not nearer than the sort measured (which told nearly coincident lines apart).
  if (list.size() >= 3)
    orderBeyondCrossings(list, std::min(scale * opt_.tangentReach * size(halfOrigin(list.front().second)),
                                        scale > 1 ? commonReach : std::numeric_limits<double>::infinity()));
  keepLinesOutOfExteriorSectors(list);
}

void LayoutGraph::orderBeyondCrossings(std::vector<std::pair<double, int>>& list, double minRadius) const {
  // Lines from a node that cross each other near it, with no node at the crossing
  // (it was within the merge distance and contracted onto this node; or a line's
  // first leg runs back to where its start was before a merge and hooks across its
  // neighbours), are in the wrong order where the sort measured them: the face walk
  // then winds through the node several times, a face that uses a line on both sides
  // (fuzz holes-s1-i1784: two lines 26 degrees apart crossing 0.0015 from the node;
  // holes-s1-i9821: a line whose first leg hooks back 0.005 across two others, a face
  // cut open along a bridge, folded quads). The order the rest of the graph sees is
  // the one beyond the crossings: every half-edge is measured again where it first
  // leaves the disk round the node just past the farthest crossing of two lines' first
  // halves, and not nearer than `minRadius`. (Two lines crossing twice keep their
  // order; crossing once, they swap.)
  const std::size_t n = list.size();
  if (n < 3) return;  // two lines have one cyclic order
  const Eigen::Vector2d o = nodes_[halfOrigin(list.front().second)].point;
  auto firstHalf = [&](int hh) {
    const Edge& e = edges_[hh / 2];
    const std::size_t m = e.pts.size();
    const double length = plane::polylineLength(e.pts);
    std::vector<Eigen::Vector2d> pts;
    double s = 0;
    for (std::size_t i = 0; i < m; ++i) {
      const Eigen::Vector2d& q = hh % 2 == 0 ? e.pts[i] : e.pts[m - 1 - i];
      if (!pts.empty()) s += (q - pts.back()).norm();
      pts.push_back(q);
      if (s >= 0.5 * length) break;
    }
    return pts;
  };
  std::vector<std::vector<Eigen::Vector2d>> halves(n);
  for (std::size_t i = 0; i < n; ++i) halves[i] = firstHalf(list[i].second);
  double farthest = 0;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      // Lines only: a line along a curved boundary may cross the boundary's chords
      // back and forth by rounding, which says nothing about their order. The two ends
      // of one loop (a line round a rim back to its start) are one line.
      if (edges_[list[i].second / 2].curve >= 0 || edges_[list[j].second / 2].curve >= 0) continue;
      if (list[i].second / 2 == list[j].second / 2) continue;
      const auto& a = halves[i];
      const auto& b = halves[j];
      for (std::size_t p = 0; p + 1 < a.size(); ++p)
        for (std::size_t q = 0; q + 1 < b.size(); ++q) {
          if (!plane::segmentsCrossProperly(a[p], a[p + 1], b[q], b[q + 1])) continue;
          double t = 0, u = 0;
          plane::lineIntersection(a[p], a[p + 1] - a[p], b[q], b[q + 1] - b[q], 0.0, t, u);  // they cross properly
          farthest = std::max(farthest, (a[p] + t * (a[p + 1] - a[p]) - o).norm());
        }
    }
  if (!(farthest > 0)) return;
  const double radius = std::max(layout_tol::kBeyondCrossings * farthest, minRadius);
  for (std::size_t i = 0; i < n; ++i) {
    const auto& a = halves[i];
    Eigen::Vector2d exit = a.back();
    for (std::size_t p = 0; p + 1 < a.size(); ++p) {
      const double d0 = (a[p] - o).norm(), d1 = (a[p + 1] - o).norm();
      if (d1 < radius) continue;
      exit = a[p] + (d1 > d0 ? std::clamp((radius - d0) / (d1 - d0), 0.0, 1.0) : 0.0) * (a[p + 1] - a[p]);
      break;
    }
    const Eigen::Vector2d d = exit - o;
    if (d.norm() > 0) list[i].first = std::atan2(d.y(), d.x());
  }
  std::sort(list.begin(), list.end());
}

void LayoutGraph::keepLinesOutOfExteriorSectors(std::vector<std::pair<double, int>>& list) const {
  // At a node on a boundary curve, the sector from a boundary half-edge with the
  // outside on its left, counter-clockwise to the next boundary half-edge, is outside
  // the domains: no line can leave the node into it. One measured there had its last
  // leg cut the corner of the node it was merged onto (a singularity snapped onto a
  // boundary node, the leg running along a boundary chord, a hair outside it): it
  // belongs on the domain side of the nearer of the two boundary half-edges.
  const std::size_t n = list.size();
  if (n < 3) return;
  auto onCurve = [&](int hh) { return edges_[hh / 2].curve >= 0; };
  auto ccw = [](double from, double to) { return std::fmod(to - from + 4 * plane::kPi, 2 * plane::kPi); };
  std::vector<char> moved(n, 0);
  std::vector<std::vector<std::pair<double, int>>> before(n), after(n);  // placed just CW of / CCW of entry i
  bool any = false;
  for (std::size_t i = 0; i < n; ++i) {
    const int start = list[i].second;
    if (!onCurve(start) || halfLeftDomain(start) != -1) continue;
    std::size_t end = i;
    std::vector<std::size_t> inside;
    for (std::size_t k = 1; k < n; ++k) {
      const std::size_t j = (i + k) % n;
      if (onCurve(list[j].second)) {
        end = j;
        break;
      }
      inside.push_back(j);
    }
    if (end == i || inside.empty() || halfLeftDomain(list[end].second ^ 1) != -1) continue;
    const double gap = ccw(list[i].first, list[end].first);
    for (std::size_t j : inside) {
      const double d = ccw(list[i].first, list[j].first);
      (d < 0.5 * gap ? before[i] : after[end]).push_back({d, list[j].second});
      moved[j] = 1;
      any = true;
    }
  }
  if (!any) return;
  std::vector<std::pair<double, int>> order;
  auto byDistanceFromStartDescending = [](auto& v) {
    std::sort(v.begin(), v.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (moved[i]) continue;
    byDistanceFromStartDescending(before[i]);
    for (const auto& m : before[i]) order.push_back({list[i].first, m.second});
    order.push_back(list[i]);
    byDistanceFromStartDescending(after[i]);
    for (const auto& m : after[i]) order.push_back({list[i].first, m.second});
  }
  list.swap(order);
}

std::vector<LayoutGraph::Face> LayoutGraph::faces() const {
  std::vector<Face> result;
  for (std::vector<int>& cycle : faceCycles()) result.push_back(measureFace(std::move(cycle)));
  return result;
}

std::vector<std::vector<int>> LayoutGraph::faceCycles() const {
  const int H = static_cast<int>(edges_.size()) * 2;
  // The half-edges leaving each node, sorted by angle.
  std::vector<std::vector<std::pair<double, int>>> out(nodes_.size());
  for (int hh = 0; hh < H; ++hh) {
    if (!edges_[hh / 2].alive) continue;
    const int origin = hh % 2 == 0 ? edges_[hh / 2].from : edges_[hh / 2].to;
    out[origin].push_back({0.0, hh});
  }
  std::vector<int> pos(H, -1);
  for (auto& list : out) {
    sortByDirection(list);
    for (std::size_t i = 0; i < list.size(); ++i) pos[list[i].second] = static_cast<int>(i);
  }
  auto head = [&](int hh) { return hh % 2 == 0 ? edges_[hh / 2].to : edges_[hh / 2].from; };
  // After arriving at a node, leave by the half-edge next clockwise from the way back.
  auto next = [&](int hh) {
    const int v = head(hh), twin = hh ^ 1;
    const auto& list = out[v];
    const int p = pos[twin];
    return list[(p + static_cast<int>(list.size()) - 1) % list.size()].second;
  };
  std::vector<bool> seen(H, false);
  std::vector<std::vector<int>> cycles;
  for (int start = 0; start < H; ++start) {
    if (!edges_[start / 2].alive || seen[start]) continue;
    std::vector<int> half;
    int hh = start;
    for (int guard = 0; guard <= H && !seen[hh]; ++guard) {
      seen[hh] = true;
      half.push_back(hh);
      hh = next(hh);
    }
    cycles.push_back(std::move(half));
  }
  return cycles;
}

LayoutGraph::Face LayoutGraph::measureFace(std::vector<int> half) const {
  Face f;
  f.half = std::move(half);
  std::set<int> doms;
  std::set<int> used;
  for (int x : f.half) {
    const Edge& e = edges_[x / 2];
    doms.insert(halfLeftDomain(x));
    if (!used.insert(x / 2).second) f.usesBothSides = true;
    const std::size_t n = e.pts.size();
    for (std::size_t i = 0; i + 1 < n; ++i) f.polygon.push_back(x % 2 == 0 ? e.pts[i] : e.pts[n - 1 - i]);
    f.perimeter += plane::polylineLength(e.pts);
  }
  f.area = plane::signedArea(f.polygon);
  f.exterior = doms.count(-1) > 0;
  f.mixedDomains = doms.size() > 1;
  f.domain = *doms.rbegin();
  return f;
}

double LayoutGraph::meanSizeAlong(const Face& f) const {
  double weighted = 0, perimeter = 0;
  for (int hh : f.half) {
    const Edge& e = edges_[hh / 2];
    const double l = plane::polylineLength(e.pts);
    weighted += l * 0.5 * (size(e.from) + size(e.to));
    perimeter += l;
  }
  return perimeter > 0 ? weighted / perimeter : h_;
}

double LayoutGraph::runLength(const Face& f, std::size_t k0, std::size_t k1) const {
  const std::size_t m = f.half.size();
  double len = 0;
  for (std::size_t k = k0; k != k1; k = (k + 1) % m) len += plane::polylineLength(edges_[f.half[k] / 2].pts);
  return len;
}

}  // namespace crossquad
