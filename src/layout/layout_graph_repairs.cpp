// LayoutGraph, repairs that add a field line (setStreamline): a curve no line
// reaches (a face with a hole), a face that a line runs into and back (a cycle
// hanging by one bridge: the hole side is cut again), a face with 5+ (or 2) corners
// with a reflex corner (a line from there along the continuation of one of its
// sides), a side that winds round, a face of fewer than 2 corners (a line across
// it); and a lens, whose longer line is removed instead. One repair per round, then
// the clean-up again, until no face asks for one.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>

#include "layout/layout_graph.hpp"
#include "layout/layout_tolerances.hpp"
#include "layout/plane_geometry.hpp"
#include "layout/point_text.hpp"
#include "layout/polyline_distance.hpp"

namespace crossquad {

namespace {

using plane::kPi;

}  // namespace

void LayoutGraph::addRepairLines(std::vector<LayoutDefect>& defects) {
  // The extra-corner repair is bounded: one line per reflex corner at most, and never
  // on a face bounded by one of its own lines (a line that leaves a face with 5+
  // corners again would otherwise be answered by another line, without end).
  RepairState state;
  for (int added = 0; streamline_ && added < opt_.maxRepairLines; ++added) {
    if (!repairOneFace(state, defects)) break;
    cleanUp(defects);
  }
}

bool LayoutGraph::repairOneFace(RepairState& state, std::vector<LayoutDefect>& defects) {
  const std::vector<Face> fs = faces();
  for (const RepairPass pass : {RepairPass::Hole, RepairPass::Bridge, RepairPass::ReflexCorner, RepairPass::Lens,
                                RepairPass::WindingSide, RepairPass::FewCorners})
    for (const Face& f : fs) {
      if (f.exterior || f.polygon.empty() || f.mixedDomains) continue;
      const std::pair<int, int> key{*std::min_element(f.half.begin(), f.half.end()), static_cast<int>(f.half.size())};
      if (state.hopeless.count(key)) continue;
      if (pass == RepairPass::Lens) {
        if (removeLens(f, state, defects)) return true;
        continue;
      }
      RepairAttempt attempt;
      bool applies = false;
      switch (pass) {
        case RepairPass::Hole: applies = holeRepair(f, attempt); break;
        case RepairPass::Bridge: applies = bridgeRepair(f, attempt); break;
        case RepairPass::ReflexCorner: applies = reflexCornerRepair(f, state, attempt); break;
        case RepairPass::WindingSide: applies = windingSideRepair(f, attempt); break;
        case RepairPass::FewCorners: applies = fewCornersRepair(f, attempt); break;
        case RepairPass::Lens: break;
      }
      if (!applies || attempt.seeds.empty()) continue;
      if (repairWith(attempt.seeds, f.domain, attempt.reject, attempt.what, defects)) {
        if (pass == RepairPass::ReflexCorner) {
          state.cornerUsed.insert(find(repairEnds_.back().first));
          state.cornerLineSeps.insert(nextSeparatrix_ - 1);
        }
        if (pass == RepairPass::FewCorners) state.cutLineSeps.insert(nextSeparatrix_ - 1);
        return true;
      }
      state.hopeless.insert(key);
    }
  return false;
}

bool LayoutGraph::holeRepair(const Face& f, RepairAttempt& a) const {
  // A clockwise face: a curve no line reaches. A line from it to the face around.
  if (!(f.area < 0)) return false;
  a.seeds = runSeeds(f.half, opt_.repairCandidates);
  for (int hh : f.half) a.reject.insert(hh / 2);
  a.what = "face of domain " + std::to_string(f.domain) + " around " + pointText(f.polygon.front()) +
           " was not simply connected (no line reaches this curve)";
  return true;
}

bool LayoutGraph::bridgeRepair(const Face& f, RepairAttempt& a) const {
  // A face that runs a line into it and back: the runs between the line's two sides
  // are the outer boundary and the hole's (clockwise); a line from the first
  // clockwise run cuts the hole side again.
  if (!(f.area > 0 && f.usesBothSides)) return false;
  std::map<int, int> count;
  for (int hh : f.half) ++count[hh / 2];
  const std::size_t m = f.half.size();
  std::size_t first = 0;
  while (first < m && count[f.half[first] / 2] < 2) ++first;
  std::vector<int> run;
  auto flush = [&]() {
    if (run.empty()) return;
    std::vector<Eigen::Vector2d> poly;
    for (int hh : run) {
      const Edge& e = edges_[hh / 2];
      const std::size_t n = e.pts.size();
      for (std::size_t i = 0; i + 1 < n; ++i) poly.push_back(hh % 2 == 0 ? e.pts[i] : e.pts[n - 1 - i]);
    }
    if (plane::signedArea(poly) < 0 && a.seeds.empty()) {
      a.seeds = runSeeds(run, opt_.repairCandidates);
      for (int hh : run) a.reject.insert(hh / 2);
    }
    run.clear();
  };
  for (std::size_t k = 0; k < m; ++k) {
    const int hh = f.half[(first + 1 + k) % m];
    if (count[hh / 2] >= 2)
      flush();
    else
      run.push_back(hh);
  }
  flush();
  for (const auto& [e, c] : count)
    if (c >= 2) a.reject.insert(e);
  a.what = "face at " + pointText(f.polygon.front()) + " was not simply connected (a line runs into it and back)";
  return true;
}

bool LayoutGraph::reflexCornerRepair(const Face& f, const RepairState& state, RepairAttempt& a) const {
  if (!(f.area > 0 && !f.usesBothSides)) return false;
  bool own = false;
  for (int hh : f.half) own |= state.cornerLineSeps.count(edges_[hh / 2].separatrix) > 0;
  if (own) return false;
  const Corners c = faceCorners(f);
  const std::size_t nc = c.at.size();
  // A face with 3 or 4 corners is a block unless one of them is reflex: the
  // grid cell at a block corner takes the whole corner angle, so a reflex
  // block corner is an inverted quad whatever the smoothing does.
  bool reflexCorner = false;
  for (std::size_t k : c.at) reflexCorner |= c.angle[k] >= kPi + opt_.cornerAngle;
  if ((nc == 3 || nc == 4) && !reflexCorner) return false;
  // From each reflex corner not used yet, two seeds: along the continuation of either side.
  const std::size_t m = f.half.size();
  for (std::size_t k : c.at) {
    if (c.angle[k] < kPi + opt_.cornerAngle) continue;
    const int hin = f.half[(k + m - 1) % m], hout = f.half[k];
    if (state.cornerUsed.count(find(halfOrigin(hout)))) continue;
    for (const Eigen::Vector2d& d : {Eigen::Vector2d(-halfDirection(hin ^ 1)), Eigen::Vector2d(-halfDirection(hout))}) {
      Seed s;
      s.node = halfOrigin(hout);
      s.point = nodes_[s.node].point;
      s.direction = d;
      a.seeds.push_back(s);
    }
  }
  a.what = "face of domain " + std::to_string(f.domain) + " at " + pointText(f.polygon.front()) + " had " +
           std::to_string(nc) + " corners";
  return true;
}

bool LayoutGraph::removeLens(const Face& f, const RepairState& state, std::vector<LayoutDefect>& defects) {
  // A lens (2 corners, or fewer): two lines between the same two points, a
  // separatrix traced from both ends that did not meet its twin. The longer
  // separatrix edge goes (the two lines become one). A line that cut a face of
  // fewer than 2 corners stays: its halves are lenses by design.
  if (!(f.area > 0 && !f.usesBothSides)) return false;
  if (faceCorners(f).at.size() > 2) return false;
  int victim = -1;
  double bestLen = -1;
  for (int hh : f.half) {
    const Edge& e = edges_[hh / 2];
    if (e.separatrix < 0 || state.cutLineSeps.count(e.separatrix)) continue;
    const double len = plane::polylineLength(e.pts);
    if (len > bestLen) {
      bestLen = len;
      victim = hh / 2;
    }
  }
  if (victim < 0) return false;
  edges_[victim].alive = false;
  defects.push_back({LayoutDefectKind::Lens,
                     "face of domain " + std::to_string(f.domain) + " at " + pointText(f.polygon.front()) +
                         " had 2 corners (a lens between two lines): the longer separatrix edge removed",
                     f.polygon.front(), true});
  return true;
}

bool LayoutGraph::fewCornersRepair(const Face& f, RepairAttempt& a) const {
  // A face of 0 or 1 corners (a rounded domain whose singularities' lines all went as
  // lenses, a teardrop): no pattern meshes it, but a field line across it leaves two
  // faces with a corner of about 90 degrees at each end of the line (an O-grid's
  // four valence-3 vertices come back as the lens patterns' centres).
  if (!(f.area > 0 && !f.usesBothSides)) return false;
  if (faceCorners(f).at.size() >= 2) return false;
  a.seeds = runSeeds(f.half, opt_.repairCandidates);
  a.what = "face of domain " + std::to_string(f.domain) + " at " + pointText(f.polygon.front()) + " had " +
           std::to_string(faceCorners(f).at.size()) + " corner(s)";
  return true;
}

bool LayoutGraph::windingSideRepair(const Face& f, RepairAttempt& a) const {
  // A side that winds round (a spiral separatrix round a hole, a band round a
  // glyph's bowl): no pattern's straight spokes or Coons patch can follow it,
  // so a field line across the face from the middle of that side splits it.
  if (!(f.area > 0 && !f.usesBothSides)) return false;
  a.seeds = windingSideSeeds(f, a.reject);
  if (a.seeds.empty()) return false;
  a.what = "face of domain " + std::to_string(f.domain) + " at " + pointText(f.polygon.front()) +
           " had a side turning by more than " + std::to_string(std::lround(plane::degrees(layout_tol::kMaxSideTurn))) +
           " degrees";
  return true;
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
      if (a.squaredNorm() > 0 && b.squaredNorm() > 0) turn += plane::turnAngle(a, b);
    }
    if (std::abs(turn) <= layout_tol::kMaxSideTurn) continue;
    seeds = runSeeds(run, opt_.repairCandidates);
    // Only seeds in the middle half of the side: a line from near a corner would cut
    // the corner off instead of the winding.
    if (seeds.size() > 4) seeds = std::vector<Seed>(seeds.begin() + seeds.size() / 4, seeds.end() - seeds.size() / 4);
    for (int hh : run) reject.insert(hh / 2);
  }
  return seeds;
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
  // `count` points evenly spaced by arc length, the middles of `count` equal parts.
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
    if (pts[best].index == 0)
      s.node = e.from;
    else if (pts[best].index + 1 == static_cast<int>(e.pts.size()))
      s.node = e.to;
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
  const double startSkip = layout_tol::kRepairStartSkip * h_;
  const double boxSlack = layout_tol::kBoxSlack, eps = layout_tol::kRepairHitSlack;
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
      if ((box[k].first.array() > hi.array() + boxSlack).any() || (box[k].second.array() < lo.array() - boxSlack).any())
        continue;
      for (std::size_t j = 0; j + 1 < e.pts.size(); ++j) {
        const Eigen::Vector2d b0 = e.pts[j], s = e.pts[j + 1] - b0;
        double t = 0, u = 0;
        if (!plane::lineIntersection(a0, r, b0, s, layout_tol::kParallel, t, u)) continue;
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
    if (find(static_cast<int>(n)) == static_cast<int>(n) &&
        (nodes_[n].point - line.back()).norm() < layout_tol::kSamePoint * h_) {
      hit.found = true;
      hit.arc = arc;
      hit.segment = static_cast<int>(line.size()) - 2;
      hit.node = static_cast<int>(n);
      hit.point = nodes_[n].point;
      return hit;
    }
  return hit;
}

int LayoutGraph::splitEdgeAtPoint(int e, int index, int node) {
  const int n = static_cast<int>(edges_[e].pts.size());
  if (index <= 0) return edges_[e].from;
  if (index >= n - 1) return edges_[e].to;
  if (node < 0)
    node = addNode(edges_[e].pts[index], edges_[e].curve >= 0 ? LayoutNodeKind::BoundaryEnd : LayoutNodeKind::Crossing,
                   4, -1);
  Edge second = edges_[e];
  second.from = node;
  second.pts.assign(edges_[e].pts.begin() + index, edges_[e].pts.end());
  edges_[e].pts.resize(index + 1);
  // A given node may sit a rounding away from the point: both parts end exactly on it.
  second.pts.front() = edges_[e].pts.back() = nodes_[node].point;
  edges_[e].to = node;
  edges_.push_back(std::move(second));
  return node;
}

int LayoutGraph::splitEdgeInSegment(int e, int k, double t, const Eigen::Vector2d& p, int node) {
  if (t <= layout_tol::kSplitSnap) return splitEdgeAtPoint(e, k, node);
  if (t >= 1 - layout_tol::kSplitSnap) return splitEdgeAtPoint(e, k + 1, node);
  edges_[e].pts.insert(edges_[e].pts.begin() + k + 1, p);
  return splitEdgeAtPoint(e, k + 1, node);
}

int LayoutGraph::bestRepairSeed(const std::vector<Seed>& seeds, int domain, const std::set<int>& reject, Hit& best,
                                std::vector<Eigen::Vector2d>& bestLine) const {
  int bestSeed = -1;
  for (std::size_t si = 0; si < seeds.size(); ++si) {
    const Seed& seed = seeds[si];
    std::vector<Eigen::Vector2d> line = streamline_(seed.point, seed.direction, domain);
    if (line.size() < 2) continue;
    line.front() = seed.point;
    // The edges at the seed, which the line leaves from.
    std::set<int> near;
    if (seed.edge >= 0) near.insert(seed.edge);
    for (std::size_t k = 0; k < edges_.size(); ++k)
      if (edges_[k].alive && seed.node >= 0 && (edges_[k].from == seed.node || edges_[k].to == seed.node))
        near.insert(static_cast<int>(k));
    const Hit hit = firstHit(line, near, layout_tol::kRepairSeedReach * sizeAt(seed.point));
    if (!hit.found) continue;
    // A line along one already at the seed node (from a singularity: a separatrix
    // that is there already) adds nothing but a lens: skipped.
    {
      std::vector<Eigen::Vector2d> run(line.begin(), line.begin() + hit.segment + 1);
      run.push_back(hit.point);
      const double tol = layout_tol::kRepairAlongLine * sizeAt(seed.point);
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
  return bestSeed;
}

bool LayoutGraph::repairWith(const std::vector<Seed>& seeds, int domain, const std::set<int>& reject,
                             const std::string& what, std::vector<LayoutDefect>& defects) {
  if (!streamline_) return false;
  Hit best;
  std::vector<Eigen::Vector2d> bestLine;
  const int bestSeed = bestRepairSeed(seeds, domain, reject, best, bestLine);
  if (bestSeed < 0) return false;
  // The line from the seed up to where it meets the graph, as an edge of its own.
  const Seed& seed = seeds[bestSeed];
  const int start = seed.node >= 0 ? seed.node : splitEdgeAtPoint(seed.edge, seed.edgeIndex);
  const int end =
      best.node >= 0 ? best.node : splitEdgeInSegment(best.edge, best.edgeSegment, best.edgeParam, best.point);
  std::vector<Eigen::Vector2d> poly(bestLine.begin(), bestLine.begin() + best.segment + 1);
  poly.push_back(best.point);
  addEdge(start, end, poly, -1, nextSeparatrix_++, domain, domain);
  Separatrix s;
  s.polyline = poly;
  s.endReason = "repair";
  repairLines_.push_back(std::move(s));
  repairEnds_.push_back({start, end});
  defects.push_back({LayoutDefectKind::RepairLine,
                     what + ": added a field line from " + pointText(poly.front()) + " to " + pointText(poly.back()) +
                         " (length " + std::to_string(best.arc / sizeAt(seed.point)) + " h)",
                     seed.point, true});
  return true;
}

}  // namespace crossquad
