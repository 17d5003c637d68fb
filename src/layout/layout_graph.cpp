#include "layout/layout_graph.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "layout/polyline_distance.hpp"

namespace crossquad {

namespace {

constexpr double kPi = 3.14159265358979323846;
/// The most corners a block may have: the patterns of the quad stage mesh 2 to 6.
constexpr std::size_t kMaxBlockCorners = 6;
/// A block side whose tangent turns by more than this (net, radians) is split by a
/// field line across its face: a Coons patch of a side turning 225 degrees or more
/// folds (a half annulus, 180 degrees, still meshes well).
constexpr double kMaxSideTurn = 1.25 * kPi;

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double polylineLength(const std::vector<Eigen::Vector2d>& p) {
  double s = 0;
  for (std::size_t i = 1; i < p.size(); ++i) s += (p[i] - p[i - 1]).norm();
  return s;
}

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

std::string pointText(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s.precision(4);
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

bool pointInPolygon(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& poly) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Eigen::Vector2d &a = poly[i], &b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (x > p.x()) in = !in;
    }
  }
  return in;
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

void LayoutGraph::addEdge(int from, int to, std::vector<Eigen::Vector2d> polyline, int curve, int separatrix,
                          int left, int right) {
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
  struct Seg {
    int line, index;
  };
  std::vector<Seg> segs;
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (std::size_t l = 0; l < lines.size(); ++l)
    for (std::size_t i = 0; i + 1 < lines[l].points.size(); ++i) {
      segs.push_back({static_cast<int>(l), static_cast<int>(i)});
      lo = lo.cwiseMin(lines[l].points[i]);
      hi = hi.cwiseMax(lines[l].points[i]);
    }
  if (segs.empty()) return;
  // Uniform grid of cells 2h: a segment is shorter than a triangle, so it touches few.
  const double cell = 2 * h_;
  const int nx = std::max(1, std::min(4096, static_cast<int>((hi.x() - lo.x()) / cell) + 1));
  const int ny = std::max(1, std::min(4096, static_cast<int>((hi.y() - lo.y()) / cell) + 1));
  std::unordered_map<long long, std::vector<int>> grid;
  auto cellOf = [&](double v, double o, int n) { return std::clamp(static_cast<int>((v - o) / cell), 0, n - 1); };
  for (std::size_t s = 0; s < segs.size(); ++s) {
    const Eigen::Vector2d a = lines[segs[s].line].points[segs[s].index];
    const Eigen::Vector2d b = lines[segs[s].line].points[segs[s].index + 1];
    for (int i = cellOf(std::min(a.x(), b.x()), lo.x(), nx); i <= cellOf(std::max(a.x(), b.x()), lo.x(), nx); ++i)
      for (int j = cellOf(std::min(a.y(), b.y()), lo.y(), ny); j <= cellOf(std::max(a.y(), b.y()), lo.y(), ny); ++j)
        grid[static_cast<long long>(i) * ny + j].push_back(static_cast<int>(s));
  }
  const double same = 1e-7 * h_;  // points this close are the same point (rounding only)
  std::set<std::pair<int, int>> tested;
  std::map<std::pair<int, int>, std::vector<Eigen::Vector2d>> found;  // line pair -> crossing points
  auto isEnd = [&](const Line& l, const Eigen::Vector2d& x, int& node) {
    if ((x - l.points.front()).norm() < same) {
      node = l.startNode;
      return true;
    }
    if ((x - l.points.back()).norm() < same) {
      node = l.endNode;
      return true;
    }
    return false;
  };
  for (const auto& [key, list] : grid) {
    (void)key;
    for (std::size_t p = 0; p < list.size(); ++p)
      for (std::size_t q = p + 1; q < list.size(); ++q) {
        int sa = list[p], sb = list[q];
        if (sa > sb) std::swap(sa, sb);
        const Seg A = segs[sa], B = segs[sb];
        if (A.line == B.line && std::abs(A.index - B.index) <= 1) continue;
        if (!tested.insert({sa, sb}).second) continue;
        Line& LA = lines[A.line];
        Line& LB = lines[B.line];
        // Pieces in different domains never cross: on a curved interface the chords of
        // two lines on either side can overlap by a little (the polyline of the curve
        // cuts the arc), and a crossing there would join two domains in one face.
        if (A.index < static_cast<int>(LA.segmentDomain.size()) && B.index < static_cast<int>(LB.segmentDomain.size()) &&
            LA.segmentDomain[A.index] != LB.segmentDomain[B.index])
          continue;
        const Eigen::Vector2d a0 = LA.points[A.index], a1 = LA.points[A.index + 1];
        const Eigen::Vector2d b0 = LB.points[B.index], b1 = LB.points[B.index + 1];
        const Eigen::Vector2d r = a1 - a0, s = b1 - b0;
        const double den = cross2(r, s);
        // Parallel (or overlapping) pieces: no transversal crossing; nearly coincident
        // lines are taken care of by the sliver clean-up.
        if (std::abs(den) <= 1e-12 * r.norm() * s.norm()) continue;
        const double t = cross2(b0 - a0, s) / den, u = cross2(b0 - a0, r) / den;
        const double eps = 1e-9;
        if (t < -eps || t > 1 + eps || u < -eps || u > 1 + eps) continue;
        const double tc = std::clamp(t, 0.0, 1.0), uc = std::clamp(u, 0.0, 1.0);
        const Eigen::Vector2d x = a0 + tc * r;
        int nodeA = -1, nodeB = -1;
        const bool endA = isEnd(LA, x, nodeA), endB = isEnd(LB, x, nodeB);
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
    if (c.node == from && polylineLength(cur) == 0) {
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

namespace {
bool onCurve(LayoutNodeKind k) {
  return k == LayoutNodeKind::BoundaryCorner || k == LayoutNodeKind::BoundaryEnd || k == LayoutNodeKind::InterfaceCrossing;
}
}  // namespace

void LayoutGraph::contract(double nodeMerge) {
  for (std::size_t round = 0; round <= edges_.size(); ++round) {
    int best = -1;
    double bestRatio = 1;
    for (std::size_t k = 0; k < edges_.size(); ++k) {
      const Edge& e = edges_[k];
      if (!e.alive) continue;
      const int a = find(e.from), b = find(e.to);
      if (a == b) continue;
      if (nodes_[a].kind == LayoutNodeKind::BoundaryCorner && nodes_[b].kind == LayoutNodeKind::BoundaryCorner) continue;
      if (nodes_[a].kind == LayoutNodeKind::FieldSingularity && nodes_[b].kind == LayoutNodeKind::FieldSingularity) continue;
      // A short separatrix edge between two points on curves joins two places of the
      // boundary that are close in the plane but not along it (across a spike or a
      // notch): merging its ends would reroute the boundary and cut the spike off the
      // domain (fuzz short_edges-s1-i7180: 0.003 across, the spike lost with its
      // area). It is left for the sliver removal, which deletes the edge instead.
      if (e.curve < 0 && onCurve(nodes_[a].kind) && onCurve(nodes_[b].kind)) continue;
      // Relative to the local size (the smaller of the two ends: a graded mesh).
      const double len = polylineLength(e.pts) / (nodeMerge * std::min(size(a), size(b)));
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
  // Tiny loops left by the contraction.
  for (Edge& e : edges_) {
    if (!e.alive) continue;
    e.from = find(e.from);
    e.to = find(e.to);
    if (e.from != e.to) continue;
    double extent = 0;
    for (const auto& p : e.pts) extent = std::max(extent, (p - nodes_[e.from].point).norm());
    if (extent < nodeMerge * size(e.from)) e.alive = false;
  }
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
          const double l = polylineLength(e->pts);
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
        defects.push_back({"dangling end of separatrix " + std::to_string(e.separatrix) + " at " +
                               pointText(nodes_[end].point) + " removed back to its last junction",
                           nodes_[end].point, true});
    }
    if (!changed) break;
  }
}

Eigen::Vector2d LayoutGraph::halfDirection(int half) const {
  const double reach = opt_.tangentReach * size(halfOrigin(half));
  const Edge& e = edges_[half / 2];
  const bool forward = half % 2 == 0;
  const std::size_t n = e.pts.size();
  auto at = [&](std::size_t i) -> const Eigen::Vector2d& { return forward ? e.pts[i] : e.pts[n - 1 - i]; };
  const double r = std::min(reach, 0.5 * polylineLength(e.pts));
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

std::vector<LayoutGraph::Face> LayoutGraph::faces() const {
  const int H = static_cast<int>(edges_.size()) * 2;
  std::vector<std::vector<std::pair<double, int>>> out(nodes_.size());
  std::vector<Eigen::Vector2d> dir(H);
  for (int hh = 0; hh < H; ++hh) {
    if (!edges_[hh / 2].alive) continue;
    dir[hh] = halfDirection(hh);
    const int origin = hh % 2 == 0 ? edges_[hh / 2].from : edges_[hh / 2].to;
    out[origin].push_back({std::atan2(dir[hh].y(), dir[hh].x()), hh});
  }
  std::vector<int> pos(H, -1);
  for (auto& list : out) {
    std::sort(list.begin(), list.end());
    for (std::size_t i = 0; i < list.size(); ++i) pos[list[i].second] = static_cast<int>(i);
  }
  auto head = [&](int hh) { return hh % 2 == 0 ? edges_[hh / 2].to : edges_[hh / 2].from; };
  auto next = [&](int hh) {
    const int v = head(hh), twin = hh ^ 1;
    const auto& list = out[v];
    const int p = pos[twin];
    return list[(p + static_cast<int>(list.size()) - 1) % list.size()].second;
  };
  std::vector<bool> seen(H, false);
  std::vector<Face> result;
  for (int start = 0; start < H; ++start) {
    if (!edges_[start / 2].alive || seen[start]) continue;
    Face f;
    int hh = start;
    for (int guard = 0; guard <= H && !seen[hh]; ++guard) {
      seen[hh] = true;
      f.half.push_back(hh);
      hh = next(hh);
    }
    std::set<int> doms;
    std::set<int> used;
    for (int x : f.half) {
      const Edge& e = edges_[x / 2];
      const int dom = x % 2 == 0 ? e.left : e.right;
      doms.insert(dom);
      if (!used.insert(x / 2).second) f.usesBothSides = true;
      const std::size_t n = e.pts.size();
      for (std::size_t i = 0; i + 1 < n; ++i) f.polygon.push_back(x % 2 == 0 ? e.pts[i] : e.pts[n - 1 - i]);
      f.perimeter += polylineLength(e.pts);
    }
    for (std::size_t i = 0, j = f.polygon.size() - 1; i < f.polygon.size(); j = i++)
      f.area += 0.5 * cross2(f.polygon[j], f.polygon[i]);
    f.exterior = doms.count(-1) > 0;
    f.mixedDomains = doms.size() > 1;
    f.domain = *doms.rbegin();
    result.push_back(std::move(f));
  }
  return result;
}

LayoutGraph::Corners LayoutGraph::faceCorners(const Face& f, bool lastResort) const {
  Corners c;
  const std::size_t m = f.half.size();
  c.corner.assign(m, false);
  c.angle.assign(m, kPi);
  for (std::size_t k = 0; k < m; ++k) {
    const int hin = f.half[(k + m - 1) % m], hout = f.half[k];
    const Eigen::Vector2d a = halfDirection(hout);
    const Eigen::Vector2d b = halfDirection(hin ^ 1);
    double th = std::atan2(cross2(a, b), a.dot(b));
    if (th <= 0) th += 2 * kPi;
    if (hin == (hout ^ 1)) th = 2 * kPi;
    c.angle[k] = th;
    c.corner[k] = std::abs(th - kPi) > opt_.cornerAngle;
  }
  for (std::size_t k = 0; k < m; ++k)
    if (c.corner[k]) c.at.push_back(k);
  // A small step of a curve (a reflex corner next to a convex one, the side between
  // them shorter than the local size) is one convex corner at the scale of the
  // mesh: as a block corner the reflex end would be a quad that no smoothing can
  // unfold (its corner angle is the curve's), so it is taken back as a kink of a side.
  // When the two turn back to about straight (their angles sum to 360 degrees within
  // cornerAngle: a step in a side, fuzz holes-s1-i3989), the face has more than 4
  // corners and no repair line is left to try (`lastResort`: a line from the reflex
  // corner gives far better quads, aerofoil p5 0.89 against 0.55), both are kinks of
  // one side.
  if (c.at.size() > 3) {
    const std::size_t na = c.at.size();
    // The scale of the face: the local size weighted by edge length along it.
    double weighted = 0, perimeter = 0;
    for (int hh : f.half) {
      const Edge& e = edges_[hh / 2];
      const double l = polylineLength(e.pts);
      weighted += l * 0.5 * (size(e.from) + size(e.to));
      perimeter += l;
    }
    // At least the mean background edge length: around a step far below the mesh
    // size the background mesh is refined to the step itself.
    const double local = std::max(perimeter > 0 ? weighted / perimeter : h_, h_);
    std::vector<bool> drop(na, false);
    std::size_t remaining = na;
    for (std::size_t i = 0; i < na; ++i) {
      const std::size_t k = c.at[i];
      if (c.angle[k] < kPi + opt_.cornerAngle) continue;
      for (const std::size_t j : {(i + na - 1) % na, (i + 1) % na}) {
        const std::size_t kj = c.at[j];
        if (drop[j] || c.angle[kj] > kPi - opt_.cornerAngle) continue;
        const std::size_t from = j == (i + 1) % na ? k : kj, to = j == (i + 1) % na ? kj : k;
        double len = 0;
        for (std::size_t q = from; q != to; q = (q + 1) % m) len += polylineLength(edges_[f.half[q] / 2].pts);
        const double merged = c.angle[k] + c.angle[kj] - kPi;
        if (len < 1.0 * local && merged < kPi - opt_.cornerAngle) {
          drop[i] = true;
          --remaining;
          break;
        }
        // Two fewer corners must leave four at least (with five, the weak-corner
        // repair below takes one back instead: aerofoil, a 238 degree corner).
        if (lastResort && len < 1.0 * local && remaining >= 6 && std::abs(merged - kPi) < opt_.cornerAngle) {
          drop[i] = drop[j] = true;
          remaining -= 2;
          break;
        }
      }
    }
    std::vector<std::size_t> kept;
    for (std::size_t i = 0; i < na; ++i) {
      if (drop[i]) {
        c.corner[c.at[i]] = false;
        std::ostringstream what;
        if (c.angle[c.at[i]] > kPi)
          what << "had a reflex corner (" << std::lround(c.angle[c.at[i]] * 180 / kPi)
               << " deg) at a step of a curve shorter than the local size: taken as a kink of a side";
        else
          what << "had a corner (" << std::lround(c.angle[c.at[i]] * 180 / kPi)
               << " deg) at the end of a step shorter than the local size: taken as a kink of a side";
        c.weakRepair += (c.weakRepair.empty() ? "" : "; ") + what.str();
      } else {
        kept.push_back(c.at[i]);
      }
    }
    c.at = kept;
  }
  // Repair of a face with 5 or more corners when the extra ones are weak: the
  // corners turning least are taken back as T-junctions (a slightly kinked side)
  // while they turn by less than repairCornerAngle; reported as repaired.
  if (c.at.size() > 4) {
    std::vector<std::size_t> byTurn = c.at;
    std::sort(byTurn.begin(), byTurn.end(), [&](std::size_t x, std::size_t y) {
      return std::abs(c.angle[x] - kPi) < std::abs(c.angle[y] - kPi);
    });
    const std::size_t extra = c.at.size() - 4;
    bool weak = true;
    for (std::size_t k = 0; k < extra; ++k) weak &= std::abs(c.angle[byTurn[k]] - kPi) < opt_.repairCornerAngle;
    if (weak) {
      std::ostringstream what;
      what << "had " << c.at.size() << " corners; the " << extra << " turning least (";
      for (std::size_t k = 0; k < extra; ++k) {
        c.corner[byTurn[k]] = false;
        what << (k ? ", " : "") << std::lround(c.angle[byTurn[k]] * 180 / kPi) << " deg";
      }
      what << ") taken as T-junctions";
      c.weakRepair = what.str();
      c.at.clear();
      for (std::size_t k = 0; k < m; ++k)
        if (c.corner[k]) c.at.push_back(k);
    }
  }
  // A face with 5 convex corners two of which are joined by a side shorter than the
  // local size: a singularity (or crossing) lying within about h of a curve, its
  // short line to the curve being the fifth side. No line can split such a face
  // into quads (no reflex corner to start one from); the end of the short side that
  // turns less is taken back as a T-junction when it is no right angle (turn below
  // repairCornerAngle + 20 degrees), so the short side becomes part of a longer one.
  if (c.at.size() == 5) {
    bool reflex = false;
    for (std::size_t k : c.at) reflex |= c.angle[k] > kPi + opt_.cornerAngle;
    double shortest = 1e300;
    std::size_t si = 0;
    for (std::size_t i = 0; i < 5; ++i) {
      double len = 0;
      for (std::size_t k = c.at[i]; k != c.at[(i + 1) % 5]; k = (k + 1) % m) len += polylineLength(edges_[f.half[k] / 2].pts);
      if (len < shortest) {
        shortest = len;
        si = i;
      }
    }
    const std::size_t k0 = c.at[si], k1 = c.at[(si + 1) % 5];
    const double local = std::min(size(halfOrigin(f.half[k0])), size(halfOrigin(f.half[k1])));
    const std::size_t weaker = std::abs(c.angle[k0] - kPi) < std::abs(c.angle[k1] - kPi) ? k0 : k1;
    const double turn = std::abs(c.angle[weaker] - kPi);
    if (!reflex && shortest < local && turn < opt_.repairCornerAngle + 20 * kPi / 180) {
      c.corner[weaker] = false;
      std::ostringstream what;
      what << "had 5 corners, two of them " << shortest / local << " h apart; the one turning less ("
           << std::lround(c.angle[weaker] * 180 / kPi) << " deg) taken as a T-junction";
      c.weakRepair = what.str();
      c.at.clear();
      for (std::size_t k = 0; k < m; ++k)
        if (c.corner[k]) c.at.push_back(k);
    }
  }
  // Corners closer together than nodeMerge local h along the face (a cluster of
  // crossings and singularities that the contraction kept apart: two singularities
  // are never merged) are one corner at the scale of the mesh: while the face has
  // more than 4 corners, the end turning less of the shortest such side is taken
  // back as a T-junction. A block side that short would be a sliver anyway; sides
  // between two boundary corners (input features) and reflex corners are kept.
  for (int guard = 0; c.at.size() > 4 && guard < 64; ++guard) {
    const std::size_t na = c.at.size();
    double shortest = 1e300;
    std::size_t drop = m;
    for (std::size_t i = 0; i < na; ++i) {
      const std::size_t k0 = c.at[i], k1 = c.at[(i + 1) % na];
      const int n0 = halfOrigin(f.half[k0]), n1 = halfOrigin(f.half[k1]);
      if (nodes_[n0].kind == LayoutNodeKind::BoundaryCorner && nodes_[n1].kind == LayoutNodeKind::BoundaryCorner) continue;
      double len = 0;
      for (std::size_t k = k0; k != k1; k = (k + 1) % m) len += polylineLength(edges_[f.half[k] / 2].pts);
      // At least the mean background edge: the background mesh is refined around
      // small features, far below the scale of the blocks.
      const double local = opt_.nodeMerge * std::max(std::min(size(n0), size(n1)), h_);
      if (len >= local || len >= shortest) continue;
      const bool reflex0 = c.angle[k0] > kPi + opt_.cornerAngle, reflex1 = c.angle[k1] > kPi + opt_.cornerAngle;
      std::size_t weaker = std::abs(c.angle[k0] - kPi) < std::abs(c.angle[k1] - kPi) ? k0 : k1;
      if ((weaker == k0 && reflex0) || (weaker == k1 && reflex1)) weaker = weaker == k0 ? k1 : k0;
      if ((weaker == k0 && reflex0) || (weaker == k1 && reflex1)) continue;
      shortest = len;
      drop = weaker;
    }
    if (drop == m) break;
    c.corner[drop] = false;
    std::ostringstream what;
    what << "had " << c.at.size() << " corners, two of them " << shortest / h_
         << " h apart; the one turning less (" << std::lround(c.angle[drop] * 180 / kPi) << " deg) taken as a T-junction";
    c.weakRepair = what.str();
    c.at.clear();
    for (std::size_t k = 0; k < m; ++k)
      if (c.corner[k]) c.at.push_back(k);
  }
  return c;
}

std::vector<LayoutGraph::Seed> LayoutGraph::runSeeds(const std::vector<int>& run, int count) const {
  // The run's points with where they come from (edge, polyline index), in walk order.
  struct P {
    Eigen::Vector2d p;
    int edge, index;
    double arc;
  };
  std::vector<P> pts;
  double arc = 0;
  for (int hh : run) {
    const Edge& e = edges_[hh / 2];
    const int n = static_cast<int>(e.pts.size());
    for (int i = 0; i + 1 < n; ++i) {
      const int idx = hh % 2 == 0 ? i : n - 1 - i;
      if (!pts.empty()) arc += (e.pts[idx] - pts.back().p).norm();
      pts.push_back({e.pts[idx], hh / 2, idx, arc});
    }
  }
  std::vector<Seed> seeds;
  if (pts.size() < 3) return seeds;
  const double total = arc + (pts.front().p - pts.back().p).norm();
  const int m = static_cast<int>(pts.size());
  std::set<int> used;
  for (int c = 0; c < count; ++c) {
    const double target = total * (c + 0.5) / count;
    int best = 0;
    for (int i = 0; i < m; ++i)
      if (std::abs(pts[i].arc - target) < std::abs(pts[best].arc - target)) best = i;
    if (!used.insert(best).second) continue;
    const Eigen::Vector2d t = pts[(best + 1) % m].p - pts[(best + m - 1) % m].p;
    if (!(t.norm() > 0)) continue;
    Seed s;
    s.point = pts[best].p;
    s.direction = Eigen::Vector2d(-t.y(), t.x()).normalized();  // the face is on the left
    const Edge& e = edges_[pts[best].edge];
    if (pts[best].index == 0) s.node = e.from;
    else if (pts[best].index + 1 == static_cast<int>(e.pts.size())) s.node = e.to;
    else {
      s.edge = pts[best].edge;
      s.edgeIndex = pts[best].index;
    }
    seeds.push_back(s);
  }
  return seeds;
}

LayoutGraph::Hit LayoutGraph::firstHit(const std::vector<Eigen::Vector2d>& line, const std::set<int>& ignoreNear,
                                      double ignoreArc) const {
  Hit hit;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> box(edges_.size());
  for (std::size_t k = 0; k < edges_.size(); ++k) {
    if (!edges_[k].alive) continue;
    Eigen::Vector2d lo = edges_[k].pts.front(), hi = lo;
    for (const auto& p : edges_[k].pts) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    box[k] = {lo, hi};
  }
  const double startSkip = 1e-9 * h_;
  double arc = 0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Eigen::Vector2d a0 = line[i], a1 = line[i + 1], r = a1 - a0;
    const double len = r.norm();
    if (!(len > 0)) continue;
    const Eigen::Vector2d lo = a0.cwiseMin(a1), hi = a0.cwiseMax(a1);
    double bestT = 2;
    for (std::size_t k = 0; k < edges_.size(); ++k) {
      const Edge& e = edges_[k];
      if (!e.alive) continue;
      if ((box[k].first.array() > hi.array() + 1e-12).any() || (box[k].second.array() < lo.array() - 1e-12).any())
        continue;
      for (std::size_t j = 0; j + 1 < e.pts.size(); ++j) {
        const Eigen::Vector2d b0 = e.pts[j], s = e.pts[j + 1] - b0;
        const double den = cross2(r, s);
        if (std::abs(den) <= 1e-12 * len * s.norm()) continue;
        const double t = cross2(b0 - a0, s) / den, u = cross2(b0 - a0, r) / den;
        const double eps = 1e-7;
        if (t < -eps || t > 1 + eps || u < -eps || u > 1 + eps) continue;
        const double tc = std::clamp(t, 0.0, 1.0);
        const double at = arc + tc * len;
        if (at <= startSkip) continue;
        if (ignoreNear.count(static_cast<int>(k)) && at < ignoreArc) continue;
        if (tc < bestT) {
          bestT = tc;
          hit.found = true;
          hit.arc = at;
          hit.segment = static_cast<int>(i);
          hit.edge = static_cast<int>(k);
          hit.edgeSegment = static_cast<int>(j);
          hit.edgeParam = std::clamp(u, 0.0, 1.0);
          hit.point = a0 + tc * r;
        }
      }
    }
    if (hit.found) return hit;
    arc += len;
  }
  // No edge met: a line ending exactly at a node (a singularity) ends there.
  for (std::size_t n = 0; n < nodes_.size(); ++n)
    if (find(static_cast<int>(n)) == static_cast<int>(n) && (nodes_[n].point - line.back()).norm() < 1e-7 * h_) {
      hit.found = true;
      hit.arc = arc;
      hit.segment = static_cast<int>(line.size()) - 2;
      hit.node = static_cast<int>(n);
      hit.point = nodes_[n].point;
      return hit;
    }
  return hit;
}

int LayoutGraph::splitEdgeAtPoint(int e, int index) {
  const int n = static_cast<int>(edges_[e].pts.size());
  if (index <= 0) return edges_[e].from;
  if (index >= n - 1) return edges_[e].to;
  const int node = addNode(edges_[e].pts[index],
                           edges_[e].curve >= 0 ? LayoutNodeKind::BoundaryEnd : LayoutNodeKind::Crossing, 4, -1);
  Edge second = edges_[e];
  second.from = node;
  second.pts.assign(edges_[e].pts.begin() + index, edges_[e].pts.end());
  edges_[e].pts.resize(index + 1);
  edges_[e].to = node;
  edges_.push_back(std::move(second));
  return node;
}

int LayoutGraph::splitEdgeInSegment(int e, int k, double t, const Eigen::Vector2d& p) {
  if (t <= 1e-9) return splitEdgeAtPoint(e, k);
  if (t >= 1 - 1e-9) return splitEdgeAtPoint(e, k + 1);
  edges_[e].pts.insert(edges_[e].pts.begin() + k + 1, p);
  return splitEdgeAtPoint(e, k + 1);
}

std::vector<LayoutGraph::Seed> LayoutGraph::windingSideSeeds(const Face& f, std::set<int>& reject) const {
  std::vector<Seed> seeds;
  const Corners c = faceCorners(f);
  const std::size_t m = f.half.size(), nc = c.at.size();
  if (nc < 2) return seeds;
  for (std::size_t ci = 0; ci < nc && seeds.empty(); ++ci) {
    std::vector<int> run;
    for (std::size_t k = c.at[ci]; k != c.at[(ci + 1) % nc]; k = (k + 1) % m) run.push_back(f.half[k]);
    std::vector<Eigen::Vector2d> pts;
    for (int hh : run) {
      const Edge& e = edges_[hh / 2];
      const std::size_t n = e.pts.size();
      for (std::size_t i = pts.empty() ? 0 : 1; i < n; ++i) pts.push_back(hh % 2 == 0 ? e.pts[i] : e.pts[n - 1 - i]);
    }
    double turn = 0;
    for (std::size_t i = 2; i < pts.size(); ++i) {
      const Eigen::Vector2d a = pts[i - 1] - pts[i - 2], b = pts[i] - pts[i - 1];
      if (a.squaredNorm() > 0 && b.squaredNorm() > 0) turn += std::atan2(cross2(a, b), a.dot(b));
    }
    if (std::abs(turn) <= kMaxSideTurn) continue;
    seeds = runSeeds(run, opt_.repairCandidates);
    // Only seeds in the middle half of the side: a line from near a corner would cut
    // the corner off instead of the winding.
    if (seeds.size() > 4) seeds = std::vector<Seed>(seeds.begin() + seeds.size() / 4, seeds.end() - seeds.size() / 4);
    for (int hh : run) reject.insert(hh / 2);
  }
  return seeds;
}

bool LayoutGraph::repairWith(const std::vector<Seed>& seeds, int domain, const std::set<int>& reject,
                             const std::string& what, std::vector<LayoutDefect>& defects, bool /*preferFar*/,
                             const std::vector<Eigen::Vector2d>& /*farFrom*/) {
  if (!streamline_) return false;
  int bestSeed = -1;
  Hit best;
  std::vector<Eigen::Vector2d> bestLine;
  for (std::size_t si = 0; si < seeds.size(); ++si) {
    const Seed& seed = seeds[si];
    std::vector<Eigen::Vector2d> line = streamline_(seed.point, seed.direction, domain);
    if (line.size() < 2) continue;
    line.front() = seed.point;
    std::set<int> near;
    if (seed.edge >= 0) near.insert(seed.edge);
    for (std::size_t k = 0; k < edges_.size(); ++k)
      if (edges_[k].alive && seed.node >= 0 && (edges_[k].from == seed.node || edges_[k].to == seed.node))
        near.insert(static_cast<int>(k));
    const Hit hit = firstHit(line, near, 0.5 * sizeAt(seed.point));
    if (!hit.found) continue;
    // A line along one already at the seed node (from a singularity: a separatrix
    // that is there already) adds nothing but a lens: skipped.
    {
      std::vector<Eigen::Vector2d> run(line.begin(), line.begin() + hit.segment + 1);
      run.push_back(hit.point);
      const double tol = 0.25 * sizeAt(seed.point);
      bool along = false;
      for (int k : near) {
        if (seed.node < 0 || k == seed.edge) continue;
        along |= polylineDistance(run, edges_[k].pts) < tol;
      }
      if (along) continue;
    }
    if (hit.edge >= 0 && (reject.count(hit.edge) || hit.edge == seed.edge)) continue;
    if (hit.node >= 0 && hit.node == seed.node) continue;
    if (bestSeed < 0 || hit.arc < best.arc) {
      bestSeed = static_cast<int>(si);
      best = hit;
      bestLine = std::move(line);
    }
  }
  if (bestSeed < 0) return false;
  const Seed& seed = seeds[bestSeed];
  const int start = seed.node >= 0 ? seed.node : splitEdgeAtPoint(seed.edge, seed.edgeIndex);
  const int end = best.node >= 0 ? best.node : splitEdgeInSegment(best.edge, best.edgeSegment, best.edgeParam, best.point);
  std::vector<Eigen::Vector2d> poly(bestLine.begin(), bestLine.begin() + best.segment + 1);
  poly.push_back(best.point);
  addEdge(start, end, poly, -1, nextSeparatrix_++, domain, domain);
  Separatrix s;
  s.polyline = poly;
  s.endReason = "repair";
  repairLines_.push_back(std::move(s));
  repairEnds_.push_back({start, end});
  defects.push_back({what + ": added a field line from " + pointText(poly.front()) + " to " + pointText(poly.back()) +
                         " (length " + std::to_string(best.arc / sizeAt(seed.point)) + " h)",
                     seed.point, true});
  return true;
}

void LayoutGraph::removeSlivers(std::vector<LayoutDefect>& defects) {
  // Slivers between nearly coincident lines (or a line and a curve): remove the
  // longest separatrix edge of the sliver, so the two lines become one there.
  for (int round = 0; round < opt_.maxRepairRounds; ++round) {
    const std::vector<Face> fs = faces();
    int victim = -1;
    Eigen::Vector2d where(0, 0);
    for (const Face& f : fs) {
      if (f.exterior || f.area <= 0) continue;
      // The local size along the face, weighted by edge length.
      double weighted = 0;
      for (int hh : f.half) {
        const Edge& e = edges_[hh / 2];
        weighted += polylineLength(e.pts) * 0.5 * (size(e.from) + size(e.to));
      }
      const double local = f.perimeter > 0 ? weighted / f.perimeter : h_;
      // A tiny three-sided face (every side shorter than 1.5 local h: three lines
      // crossing almost at one point near a singularity) is no block either: meshed,
      // it is a corner of one or two quads that adds an irregular vertex and a bad
      // quad. It goes like a sliver (its longest separatrix edge).
      bool tiny = false;
      if (f.perimeter < 4.5 * local && opt_.cornerAngle > 0) {
        const Corners c = faceCorners(f);
        tiny = c.at.size() == 3;
      }
      if (!tiny && 2 * f.area / f.perimeter >= opt_.sliverWidth * local) continue;
      double bestLen = -1;
      for (int hh : f.half) {
        const Edge& e = edges_[hh / 2];
        if (e.separatrix < 0) continue;
        const double len = polylineLength(e.pts);
        if (len > bestLen + 1e-12 || (std::abs(len - bestLen) <= 1e-12 && victim >= 0 && e.separatrix > edges_[victim].separatrix)) {
          bestLen = len;
          victim = hh / 2;
        }
      }
      if (victim >= 0) {
        where = f.polygon.front();
        break;
      }
    }
    if (victim < 0) break;
    edges_[victim].alive = false;
    defects.push_back({"sliver face at " + pointText(where) + ": separatrix edge removed (nearly coincident lines merged)",
                       where, true});
    contract(opt_.nodeMerge);
    pruneDangling(defects);
  }
}

BlockLayout LayoutGraph::finish(const FaceOptions& opt, std::vector<LayoutDefect>& defects) {
  opt_ = opt;
  contract(opt.nodeMerge);
  pruneDangling(defects);
  removeSlivers(defects);

  // Repairs that add a field line (setStreamline): a curve no line reaches (a face
  // with a hole), a face that a line runs into and back (a cycle hanging by one
  // bridge: the hole side is cut again), a face with 5+ (or 2) corners with a reflex
  // corner (a line from there along the continuation of one of its sides).
  std::set<std::pair<int, int>> hopeless;  // faces no seed repairs: (first half, size)
  // The extra-corner repair is bounded: one line per reflex corner at most, and never
  // on a face bounded by one of its own lines (a line that leaves a face with 5+
  // corners again would otherwise be answered by another line, without end).
  std::set<int> cornerUsed;     // nodes (find()) that already got a corner line
  std::set<int> cornerLineSeps;  // separatrix ids of the corner lines
  for (int added = 0; streamline_ && added < opt.maxRepairLines;) {
    const std::vector<Face> fs = faces();
    bool done = false;
    for (int pass = 0; pass < 5 && !done; ++pass)
      for (const Face& f : fs) {
        if (f.exterior || f.polygon.empty() || f.mixedDomains) continue;
        const std::pair<int, int> key{*std::min_element(f.half.begin(), f.half.end()), static_cast<int>(f.half.size())};
        if (hopeless.count(key)) continue;
        std::vector<Seed> seeds;
        std::set<int> reject;
        std::string what;
        if (pass == 0 && f.area < 0) {
          seeds = runSeeds(f.half, opt.repairCandidates);
          for (int hh : f.half) reject.insert(hh / 2);
          what = "face of domain " + std::to_string(f.domain) + " around " + pointText(f.polygon.front()) +
                 " was not simply connected (no line reaches this curve)";
        } else if (pass == 1 && f.area > 0 && f.usesBothSides) {
          std::map<int, int> count;
          for (int hh : f.half) ++count[hh / 2];
          const std::size_t m = f.half.size();
          std::size_t first = 0;
          while (first < m && count[f.half[first] / 2] < 2) ++first;
          std::vector<int> run;
          auto flush = [&]() {
            if (run.empty()) return;
            double area = 0;
            std::vector<Eigen::Vector2d> poly;
            for (int hh : run) {
              const Edge& e = edges_[hh / 2];
              const std::size_t n = e.pts.size();
              for (std::size_t i = 0; i + 1 < n; ++i) poly.push_back(hh % 2 == 0 ? e.pts[i] : e.pts[n - 1 - i]);
            }
            for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) area += 0.5 * cross2(poly[j], poly[i]);
            if (area < 0 && seeds.empty()) {
              seeds = runSeeds(run, opt.repairCandidates);
              for (int hh : run) reject.insert(hh / 2);
            }
            run.clear();
          };
          for (std::size_t k = 0; k < m; ++k) {
            const int hh = f.half[(first + 1 + k) % m];
            if (count[hh / 2] >= 2) flush();
            else run.push_back(hh);
          }
          flush();
          for (const auto& [e, c] : count)
            if (c >= 2) reject.insert(e);
          what = "face at " + pointText(f.polygon.front()) + " was not simply connected (a line runs into it and back)";
        } else if (pass == 2 && f.area > 0 && !f.usesBothSides) {
          bool own = false;
          for (int hh : f.half) own |= cornerLineSeps.count(edges_[hh / 2].separatrix) > 0;
          if (own) continue;
          const Corners c = faceCorners(f);
          const std::size_t nc = c.at.size();
          // A face with 3 or 4 corners is a block unless one of them is reflex: the
          // grid cell at a block corner takes the whole corner angle, so a reflex
          // block corner is an inverted quad whatever the smoothing does.
          bool reflexCorner = false;
          for (std::size_t k : c.at) reflexCorner |= c.angle[k] >= kPi + opt.cornerAngle;
          if ((nc == 3 || nc == 4) && !reflexCorner) continue;
          const std::size_t m = f.half.size();
          for (std::size_t k : c.at) {
            if (c.angle[k] < kPi + opt.cornerAngle) continue;
            const int hin = f.half[(k + m - 1) % m], hout = f.half[k];
            if (cornerUsed.count(find(halfOrigin(hout)))) continue;
            for (const Eigen::Vector2d& d : {Eigen::Vector2d(-halfDirection(hin ^ 1)), Eigen::Vector2d(-halfDirection(hout))}) {
              Seed s;
              s.node = halfOrigin(hout);
              s.point = nodes_[s.node].point;
              s.direction = d;
              seeds.push_back(s);
            }
          }
          what = "face of domain " + std::to_string(f.domain) + " at " + pointText(f.polygon.front()) + " had " +
                 std::to_string(nc) + " corners";
        }
        if (pass == 3 && f.area > 0 && !f.usesBothSides) {
          // A lens (2 corners, or fewer): two lines between the same two points, a
          // separatrix traced from both ends that did not meet its twin. The longer
          // separatrix edge goes (the two lines become one).
          if (faceCorners(f).at.size() > 2) continue;
          int victim = -1;
          double bestLen = -1;
          for (int hh : f.half) {
            const Edge& e = edges_[hh / 2];
            if (e.separatrix < 0) continue;
            const double len = polylineLength(e.pts);
            if (len > bestLen) {
              bestLen = len;
              victim = hh / 2;
            }
          }
          if (victim < 0) continue;
          edges_[victim].alive = false;
          defects.push_back({"face of domain " + std::to_string(f.domain) + " at " + pointText(f.polygon.front()) +
                                 " had 2 corners (a lens between two lines): the longer separatrix edge removed",
                             f.polygon.front(), true});
          done = true;
          break;
        }
        if (pass == 4 && f.area > 0 && !f.usesBothSides) {
          // A side that winds round (a spiral separatrix round a hole, a band round a
          // glyph's bowl): no pattern's straight spokes or Coons patch can follow it,
          // so a field line across the face from the middle of that side splits it.
          seeds = windingSideSeeds(f, reject);
          if (seeds.empty()) continue;
          what = "face of domain " + std::to_string(f.domain) + " at " + pointText(f.polygon.front()) +
                 " had a side turning by more than " + std::to_string(std::lround(kMaxSideTurn * 180 / kPi)) + " degrees";
        }
        if (seeds.empty()) continue;
        if (repairWith(seeds, f.domain, reject, what, defects, false, {})) {
          if (pass == 2) {
            cornerUsed.insert(find(repairEnds_.back().first));
            cornerLineSeps.insert(nextSeparatrix_ - 1);
          }
          done = true;
          break;
        }
        hopeless.insert(key);
      }
    if (!done) break;
    ++added;
    contract(opt.nodeMerge);
    pruneDangling(defects);
    removeSlivers(defects);
  }

  // Final faces -> blocks.
  const std::vector<Face> fs = faces();
  BlockLayout layout;
  finalIndex_.assign(nodes_.size(), -1);
  std::vector<int> edgeIndex(edges_.size(), -1);
  for (std::size_t k = 0; k < edges_.size(); ++k) {
    Edge& e = edges_[k];
    if (!e.alive) continue;
    for (int n : {e.from, e.to})
      if (finalIndex_[n] < 0) {
        finalIndex_[n] = static_cast<int>(layout.nodes.size());
        layout.nodes.push_back(nodes_[n]);
      }
    LayoutEdge le;
    le.from = finalIndex_[e.from];
    le.to = finalIndex_[e.to];
    le.polyline = e.pts;
    le.curve = e.curve;
    le.separatrix = e.separatrix;
    edgeIndex[k] = static_cast<int>(layout.edges.size());
    layout.edges.push_back(std::move(le));
  }
  // Isolated nodes worth keeping (a singularity all of whose lines were removed).
  for (std::size_t n = 0; n < nodes_.size(); ++n)
    if (find(static_cast<int>(n)) == static_cast<int>(n) && finalIndex_[n] < 0 &&
        nodes_[n].kind == LayoutNodeKind::FieldSingularity) {
      // Its lines merged with others (slivers, twins): the face around it is meshed by
      // its pattern, whose own irregular vertex stands for it.
      defects.push_back({"singularity at " + pointText(nodes_[n].point) + " has no separatrix left: the face around it is meshed without it",
                         nodes_[n].point, true});
    }

  // Holes left: cycles of a domain running clockwise. The face around one is not
  // simply connected: refused.
  std::vector<bool> refused(fs.size(), false);
  for (std::size_t i = 0; i < fs.size(); ++i) {
    const Face& f = fs[i];
    if (f.exterior || f.area > 0 || f.polygon.empty()) continue;
    int around = -1;
    double aroundArea = 1e300;
    for (std::size_t j = 0; j < fs.size(); ++j) {
      const Face& g = fs[j];
      if (g.exterior || g.area <= 0 || g.domain != f.domain) continue;
      if (g.area < aroundArea && pointInPolygon(f.polygon.front(), g.polygon)) {
        aroundArea = g.area;
        around = static_cast<int>(j);
      }
    }
    defects.push_back({"face of domain " + std::to_string(f.domain) + " around " + pointText(f.polygon.front()) +
                           " is not simply connected (no separatrix reaches this curve), refused",
                       f.polygon.front(), false});
    if (around >= 0) refused[around] = true;
  }

  for (std::size_t i = 0; i < fs.size(); ++i) {
    const Face& f = fs[i];
    if (f.exterior || f.area <= 0) continue;
    const Eigen::Vector2d where = f.polygon.front();
    if (f.mixedDomains) {
      defects.push_back({"face at " + pointText(where) + " spans several domains, refused", where, false});
      continue;
    }
    if (f.usesBothSides) {
      // A line runs into the face and back (a bridge to a hole no other line
      // reaches): cut open along it, the face is a disk whose boundary runs the line
      // twice, once each way, and meshes as one (an annulus cut along a radius is a
      // grid; the line's points are shared by the quads on its two sides).
      defects.push_back({"face at " + pointText(where) + " is not simply connected (a line runs into it and back): meshed cut open along that line",
                         where, true});
    }
    if (refused[i]) continue;
    const Corners c = faceCorners(f, true);
    const std::size_t m = f.half.size();
    if (!c.weakRepair.empty())
      defects.push_back({"face of domain " + std::to_string(f.domain) + " at " + pointText(where) + " " + c.weakRepair, where, true});
    // Faces of 2 to 6 corners are blocks: the quad stage meshes each by its pattern
    // (quad/block_pattern.hpp: a grid for 4, the midpoint subdivision for 3, 5 and 6,
    // two triangles for a lens of 2). A face of more corners gives back its flattest
    // ones (|angle - 180| smallest; they become kinks of a side, as a T-junction does)
    // until 6 are left: a hexagon's centre of valence 6 is the worst vertex a pattern
    // adds, and the taken-back corners keep two quads each.
    std::vector<std::size_t> at = c.at;
    if (at.size() > kMaxBlockCorners) {
      std::vector<std::size_t> byTurn = at;
      std::sort(byTurn.begin(), byTurn.end(), [&](std::size_t x, std::size_t y) {
        return std::abs(c.angle[x] - kPi) < std::abs(c.angle[y] - kPi);
      });
      byTurn.resize(at.size() - kMaxBlockCorners);
      std::ostringstream what;
      what << "had " << at.size() << " corners; the " << byTurn.size() << " flattest (";
      for (std::size_t i = 0; i < byTurn.size(); ++i)
        what << (i ? ", " : "") << std::lround(c.angle[byTurn[i]] * 180 / kPi) << " degrees";
      what << ") taken back as kinks of a side, meshed as a hexagon";
      defects.push_back({"face of domain " + std::to_string(f.domain) + " at " + pointText(where) + " " + what.str(),
                         where, true});
      std::vector<std::size_t> kept;
      for (std::size_t k : at)
        if (std::find(byTurn.begin(), byTurn.end(), k) == byTurn.end()) kept.push_back(k);
      at = std::move(kept);
    }
    const int nc = static_cast<int>(at.size());
    if (nc < 2) {
      defects.push_back({"face of domain " + std::to_string(f.domain) + " at " + pointText(where) + " has " +
                             std::to_string(nc) + " corner(s) (width " + std::to_string(2 * f.area / f.perimeter / size(halfOrigin(f.half[0]))) +
                             " h, " + std::to_string(f.half.size()) + " edges), refused",
                         where, false});
      continue;
    }
    Block b;
    b.domain = f.domain;
    for (int ci = 0; ci < nc; ++ci) {
      const std::size_t k0 = at[ci], k1 = at[(ci + 1) % nc];
      const int h0 = f.half[k0];
      b.corners.push_back(finalIndex_[halfOrigin(h0)]);
      BlockSide side;
      std::size_t k = k0;
      do {
        side.edges.push_back(edgeIndex[f.half[k] / 2]);
        side.reversed.push_back(f.half[k] % 2 == 1);
        k = (k + 1) % m;
      } while (k != k1);
      b.sides.push_back(std::move(side));
    }
    // Slivers are reported (the clean-up above should have left none): a side shorter
    // than half the local size that is not itself an input feature (one curve edge).
    for (std::size_t si = 0; si < b.sides.size(); ++si) {
      const BlockSide& side = b.sides[si];
      double len = 0;
      bool feature = side.edges.size() == 1 && layout.edges[side.edges[0]].curve >= 0;
      for (int e : side.edges) len += layout.edges[e].length();
      const double local = std::min(size(halfOrigin(f.half[at[si]])), size(halfOrigin(f.half[at[(si + 1) % nc]])));
      if (len < 0.5 * local && !feature) {
        defects.push_back({"block at " + pointText(where) + " has a side of length " + std::to_string(len / local) +
                               " local h (sliver)",
                           where, false});
        break;
      }
    }
    layout.blocks.push_back(std::move(b));
  }
  layout.defects = defects;
  return layout;
}

int LayoutGraph::finalNode(int n) const {
  if (n < 0 || finalIndex_.empty()) return -1;
  return finalIndex_[find(n)];
}

}  // namespace crossquad
