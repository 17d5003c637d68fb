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
    commonReach = std::min(commonReach, layout_tol::kTangentReachMaxFraction * plane::polylineLength(edges_[entry.second / 2].pts));
  double scale = 1;
  for (;; scale *= 2) {
    for (auto& [angle, hh] : list) {
      const Eigen::Vector2d d = halfDirection(hh, scale, scale > 1 ? commonReach : std::numeric_limits<double>::infinity());
      angle = std::atan2(d.y(), d.x());
    }
    std::sort(list.begin(), list.end());
    if (list.size() < 2 || scale >= layout_tol::kTangentReachMaxScale) break;
    double smallestGap = 2 * plane::kPi - (list.back().first - list.front().first);
    for (std::size_t i = 1; i < list.size(); ++i) smallestGap = std::min(smallestGap, list[i].first - list[i - 1].first);
    if (smallestGap >= layout_tol::kDirectionTieRad) break;
  }
  swapLinesThatCrossNearTheNode(list, scale, scale > 1 ? commonReach : std::numeric_limits<double>::infinity());
  keepLinesOutOfExteriorSectors(list);
}

void LayoutGraph::swapLinesThatCrossNearTheNode(std::vector<std::pair<double, int>>& list, double scale,
                                                 double maxReach) const {
  // Two lines from a node that cross each other just after it, with no node at the
  // crossing (it was within the merge distance of this node and contracted onto it):
  // measured before the crossing their order is the wrong one for the rest of their
  // length, and the face walk winds through the node several times (fuzz
  // holes-s1-i1784: two lines from a hole's concave corner, 26 degrees apart at the
  // node, crossing 0.0015 from it, just past where they were measured; a six-cornered
  // face visiting the corner three times, folded ring-lens quads). Their first halves
  // are compared: an odd number of proper crossings, all beyond the points where both
  // directions were measured, swaps the two. (A crossing before those points is
  // already in the measured order: gear12's two lines crossing on their first legs.)
  const std::size_t n = list.size();
  if (n < 3) return;  // two lines have one cyclic order
  struct Half {
    std::vector<Eigen::Vector2d> pts;  ///< from the node to half the edge's length
    std::vector<double> at;            ///< arc length at each point
    double measuredAt = 0;             ///< where the sort measured its direction
  };
  auto firstHalf = [&](int hh) {
    const Edge& e = edges_[hh / 2];
    const std::size_t m = e.pts.size();
    Half h;
    const double length = plane::polylineLength(e.pts);
    h.measuredAt = std::min({scale * opt_.tangentReach * size(halfOrigin(hh)), maxReach,
                             layout_tol::kTangentReachMaxFraction * length});
    double s = 0;
    for (std::size_t i = 0; i < m; ++i) {
      const Eigen::Vector2d& q = hh % 2 == 0 ? e.pts[i] : e.pts[m - 1 - i];
      if (!h.pts.empty()) s += (q - h.pts.back()).norm();
      h.pts.push_back(q);
      h.at.push_back(s);
      if (s >= 0.5 * length) break;
    }
    return h;
  };
  // True for an odd number of crossings, all past both measuring points.
  auto crossedAfterMeasuring = [&](int h1, int h2) {
    const Half a = firstHalf(h1), b = firstHalf(h2);
    int crossings = 0;
    bool allAfter = true;
    for (std::size_t i = 0; i + 1 < a.pts.size(); ++i)
      for (std::size_t j = 0; j + 1 < b.pts.size(); ++j) {
        if (!plane::segmentsCrossProperly(a.pts[i], a.pts[i + 1], b.pts[j], b.pts[j + 1])) continue;
        ++crossings;
        const Eigen::Vector2d ra = a.pts[i + 1] - a.pts[i], rb = b.pts[j + 1] - b.pts[j];
        double ta = 0, tb = 0;
        plane::lineIntersection(a.pts[i], ra, b.pts[j], rb, 0.0, ta, tb);  // not parallel: they cross properly
        const double sa = a.at[i] + ta * ra.norm(), sb = b.at[j] + tb * rb.norm();
        if (sa <= a.measuredAt || sb <= b.measuredAt) allAfter = false;
      }
    return crossings % 2 == 1 && allAfter;
  };
  // One pass over the measured order (the parity is a property of the two lines,
  // whatever their order: checking again after a swap would swap them back); a line
  // swapped with its clockwise neighbour is not swapped again with the next.
  std::vector<char> done(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    if (done[i] || done[j]) continue;
    // Lines only: a line along a curved boundary may cross the boundary's chords
    // back and forth by rounding, which says nothing about their order.
    if (edges_[list[i].second / 2].curve >= 0 || edges_[list[j].second / 2].curve >= 0) continue;
    // The two ends of one loop (a line round a rim back to its start) are one line.
    if (list[i].second / 2 == list[j].second / 2) continue;
    if (!crossedAfterMeasuring(list[i].second, list[j].second)) continue;
    std::swap(list[i].second, list[j].second);
    done[i] = done[j] = 1;
  }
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
