#include "quad/smoothing.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "layout/polyline_distance.hpp"
#include "quad/arclength_polyline.hpp"
#include "quad/corner_gradient.hpp"
#include "quad/foldover_free_untangling.hpp"
#include "quad/quad_quality.hpp"
#include "quad/vertex_star.hpp"

namespace crossquad {

namespace {
/// Polyline turns sharper than this are features a sliding node does not pass.
constexpr double kSlideSharpTurnDeg = 30;
}  // namespace

int winslowSmooth(std::vector<Eigen::Vector2d>& grid, int M, int N, const SmoothingOptions& options,
                  const std::vector<const ArclengthPolyline*>& slideAlong) {
  if (M < 2 || N < 2) return 0;
  auto index = [&](int i, int j) { return static_cast<std::size_t>(j) * (M + 1) + i; };
  auto at = [&](int i, int j) -> Eigen::Vector2d& { return grid[index(i, j)]; };
  double spacing = 0;
  for (int i = 0; i < M; ++i) spacing += (at(i + 1, 0) - at(i, 0)).norm() + (at(i + 1, N) - at(i, N)).norm();
  for (int j = 0; j < N; ++j) spacing += (at(0, j + 1) - at(0, j)).norm() + (at(M, j + 1) - at(M, j)).norm();
  spacing /= 2.0 * (M + N);
  const double stop = options.winslowTolerance * spacing;

  // The sliding boundary nodes: each with the node one step inside (whose foot on the
  // curve it moves towards: grid lines meet the curve at right angles) and its two
  // neighbours along the side (it stays in the middle of the arc between them, so the
  // order along the curve never changes and no side segment shrinks below a quarter
  // of the arc it shares with its neighbour).
  struct Slider {
    std::size_t node, inward, prev, next;
    const ArclengthPolyline* along;
    double s;
    double low = -std::numeric_limits<double>::infinity(), high = std::numeric_limits<double>::infinity();
    double allowedDeviation = 0;  ///< the largest chord deviation from its curve it may leave
  };
  std::vector<Slider> sliders;
  if (!slideAlong.empty()) {
    auto add = [&](int i, int j, int ii, int ij, int pi, int pj, int ni, int nj) {
      const ArclengthPolyline* along = slideAlong[index(i, j)];
      if (along)
        sliders.push_back(
            {index(i, j), index(ii, ij), index(pi, pj), index(ni, nj), along, along->closestLength(at(i, j))});
    };
    for (int i = 1; i < M; ++i) {
      add(i, 0, i, 1, i - 1, 0, i + 1, 0);
      add(i, N, i, N - 1, i - 1, N, i + 1, N);
    }
    for (int j = 1; j < N; ++j) {
      add(0, j, 1, j, 0, j - 1, 0, j + 1);
      add(M, j, M - 1, j, M, j - 1, M, j + 1);
    }
  }
  // A neighbour of a slider on the same curve slides too (its arc length is its
  // slider's); any other is a fixed node, an end of the slider's edge, measured once.
  std::vector<int> sliderAt(grid.size(), -1);
  for (std::size_t k = 0; k < sliders.size(); ++k) sliderAt[sliders[k].node] = static_cast<int>(k);
  auto slidesWith = [&](const Slider& sl, std::size_t neighbour) {
    return sliderAt[neighbour] >= 0 && sliders[sliderAt[neighbour]].along == sl.along;
  };
  // On a closed edge (a loop from a node back to it: a ring of an icon) both ends are
  // the same point, at arc length 0 and at the full length: the one on the slider's
  // side is meant (taking 0 for both sent the last vertex before the end back across
  // the whole loop: icon audi, an interior vertex on top of a curve vertex, scaled
  // Jacobian 0.017).
  auto endLength = [&](const Slider& sl, std::size_t neighbour) {
    const double s = sl.along->closestLength(grid[neighbour]);
    const double length = sl.along->length();
    const bool closed = (sl.along->at(0) - sl.along->at(length)).norm() <= 1e-12 * std::max(1.0, length);
    if (!closed || std::min(s, length - s) > 1e-9 * length) return s;
    return sl.s > 0.5 * length ? length : 0.0;
  };
  std::vector<std::array<double, 2>> fixedEnds(sliders.size());
  for (std::size_t k = 0; k < sliders.size(); ++k) {
    const Slider& sl = sliders[k];
    fixedEnds[k] = {slidesWith(sl, sl.prev) ? 0.0 : endLength(sl, sl.prev),
                    slidesWith(sl, sl.next) ? 0.0 : endLength(sl, sl.next)};
  }
  // Arc lengths of slider k's two neighbours along its curve, as they are now.
  auto neighbourLengths = [&](std::size_t k) -> std::array<double, 2> {
    const Slider& sl = sliders[k];
    return {slidesWith(sl, sl.prev) ? sliders[sliderAt[sl.prev]].s : fixedEnds[k][0],
            slidesWith(sl, sl.next) ? sliders[sliderAt[sl.next]].s : fixedEnds[k][1]};
  };
  // A slide may not take the mesh boundary further from the curve than it was: the
  // chords next to a sliding node stay within the largest deviation of the chords of
  // its curve before smoothing (else the nodes bunch where the grid lines meet a
  // curved side and the long chords left elsewhere cut into the domain: fuzz
  // short_edges-s1-i3508 lost 0.8% of its area).
  // Nor may a node pass a sharp turn of its polyline (a step of a stepped outline,
  // below the corner threshold but a feature of the curve): the chord across it would
  // cut the step off (fuzz short_edges-s1-i8494, 0.5% of the area). A node on one
  // stays.
  std::map<const ArclengthPolyline*, std::vector<double>> sharp;
  std::map<const ArclengthPolyline*, double> deviationOf;
  for (std::size_t k = 0; k < sliders.size(); ++k) {
    Slider& sl = sliders[k];
    auto it = sharp.find(sl.along);
    if (it == sharp.end()) it = sharp.emplace(sl.along, sl.along->sharpTurns(kSlideSharpTurnDeg)).first;
    const double tol = 1e-9 * std::max(1.0, sl.along->length());
    for (double t : it->second) {
      if (t <= sl.s + tol) sl.low = std::max(sl.low, t);
      if (t >= sl.s - tol) sl.high = std::min(sl.high, t);
    }
    const auto [sp, sn] = neighbourLengths(k);
    double& deviation = deviationOf[sl.along];
    deviation = std::max(deviation, sl.along->chordDeviation(sp, sl.s));
    if (!slidesWith(sl, sl.next)) deviation = std::max(deviation, sl.along->chordDeviation(sl.s, sn));
  }
  for (Slider& sl : sliders) sl.allowedDeviation = deviationOf[sl.along] * (1 + 1e-9);

  int it = 0;
  for (; it < options.winslowIterations; ++it) {
    double maxMove = 0;
    for (int j = 1; j < N; ++j)
      for (int i = 1; i < M; ++i) {
        const Eigen::Vector2d xi = 0.5 * (at(i + 1, j) - at(i - 1, j));
        const Eigen::Vector2d eta = 0.5 * (at(i, j + 1) - at(i, j - 1));
        const double alpha = eta.squaredNorm(), beta = xi.dot(eta), gamma = xi.squaredNorm();
        const double denom = 2.0 * (alpha + gamma);
        if (!(denom > 0)) continue;
        const Eigen::Vector2d cross =
            0.25 * (at(i + 1, j + 1) - at(i + 1, j - 1) - at(i - 1, j + 1) + at(i - 1, j - 1));
        const Eigen::Vector2d next =
            (alpha * (at(i + 1, j) + at(i - 1, j)) + gamma * (at(i, j + 1) + at(i, j - 1)) - 2.0 * beta * cross) /
            denom;
        maxMove = std::max(maxMove, (next - at(i, j)).norm());
        at(i, j) = next;
      }
    for (std::size_t k = 0; k < sliders.size(); ++k) {
      Slider& sl = sliders[k];
      const auto [sp, sn] = neighbourLengths(k);
      const double lo = std::min(sp, sn), hi = std::max(sp, sn), margin = 0.25 * (hi - lo);
      double target = std::clamp(sl.along->closestLength(grid[sl.inward]), lo + margin, hi - margin);
      target = std::clamp(target, sl.low, sl.high);
      // Half a step: the interior follows the boundary over the next sweep, and a full
      // step overshoots where the inward node itself moves towards the foot.
      const double step = sl.s + 0.5 * (target - sl.s);
      if (sl.along->chordDeviation(sp, step) > sl.allowedDeviation ||
          sl.along->chordDeviation(step, sn) > sl.allowedDeviation)
        continue;
      sl.s = step;
      const Eigen::Vector2d p = sl.along->at(sl.s);
      maxMove = std::max(maxMove, (p - grid[sl.node]).norm());
      grid[sl.node] = p;
    }
    if (maxMove < stop) {
      ++it;
      break;
    }
  }
  return it;
}

namespace {

/// A run of indices in a flat array (one row of a compressed list of lists).
struct IndexRange {
  const int* first;
  const int* last;
  const int* begin() const { return first; }
  const int* end() const { return last; }
  std::size_t size() const { return static_cast<std::size_t>(last - first); }
  bool empty() const { return first == last; }
  int operator[](std::size_t i) const { return first[i]; }
};

/// Rows of indices stored back to back (compressed sparse rows): built once per
/// patch, where vectors of vectors cost more in allocation than the optimisers' work
/// on small patches.
class CompressedLists {
 public:
  /// rows[k] = the values of the (row, value) pairs with that row, in the order of
  /// `pairs`, or sorted and each once when `unique`. Bucketed by row (linear time:
  /// the rows are short).
  CompressedLists(std::size_t rows, const std::vector<std::pair<int, int>>& pairs, bool unique) : start_(rows + 1, 0) {
    for (const auto& pr : pairs) ++start_[static_cast<std::size_t>(pr.first) + 1];
    for (std::size_t r = 0; r < rows; ++r) start_[r + 1] += start_[r];
    values_.resize(pairs.size());
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (const auto& [row, value] : pairs)
      values_[static_cast<std::size_t>(fill[static_cast<std::size_t>(row)]++)] = value;
    if (!unique) return;
    int out = 0;
    for (std::size_t r = 0; r < rows; ++r) {
      const auto first = values_.begin() + start_[r], last = values_.begin() + start_[r + 1];
      std::sort(first, last);
      const auto end = std::unique(first, last);
      start_[r] = out;
      for (auto it = first; it != end; ++it) values_[static_cast<std::size_t>(out++)] = *it;
    }
    start_[rows] = out;
    values_.resize(static_cast<std::size_t>(out));
  }
  IndexRange operator[](std::size_t row) const {
    return {values_.data() + start_[row], values_.data() + start_[row + 1]};
  }

 private:
  std::vector<int> start_, values_;
};

// Local structure shared by the vertex optimisers: for each free vertex, its quads
// (in the order of `quads`), its edge neighbours and the free vertices that share a
// quad with it (both ascending, each once).
struct PatchAdjacency {
  CompressedLists incident, neighbours, touching;
  PatchAdjacency(const std::vector<std::array<int, 4>>& quads, const std::vector<int>& freeVertices)
      : PatchAdjacency(quads, freeVertices, localIndex(freeVertices)) {}

 private:
  struct Local {
    int offset = 0;
    std::vector<int> index;  ///< vertex - offset -> free index, or -1
    int operator()(int v) const {
      const int i = v - offset;
      return i >= 0 && i < static_cast<int>(index.size()) ? index[static_cast<std::size_t>(i)] : -1;
    }
  };
  static Local localIndex(const std::vector<int>& freeVertices) {
    Local l;
    if (freeVertices.empty()) return l;
    const auto [lo, hi] = std::minmax_element(freeVertices.begin(), freeVertices.end());
    l.offset = *lo;
    l.index.assign(static_cast<std::size_t>(*hi - *lo + 1), -1);
    for (std::size_t k = 0; k < freeVertices.size(); ++k)
      l.index[static_cast<std::size_t>(freeVertices[k] - l.offset)] = static_cast<int>(k);
    return l;
  }
  enum List { kIncident, kNeighbours, kTouching };
  /// (free index, value) for one of the three lists.
  static std::vector<std::pair<int, int>> pairs(const std::vector<std::array<int, 4>>& quads, const Local& local,
                                                List what) {
    std::vector<std::pair<int, int>> out;
    for (std::size_t q = 0; q < quads.size(); ++q)
      for (int c = 0; c < 4; ++c) {
        const int k = local(quads[q][c]);
        if (k < 0) continue;
        if (what == kIncident) {
          out.emplace_back(k, static_cast<int>(q));
        } else if (what == kNeighbours) {
          out.emplace_back(k, quads[q][(c + 1) % 4]);
          out.emplace_back(k, quads[q][(c + 3) % 4]);
        } else {
          for (int v : quads[q]) {
            const int n = local(v);
            if (n >= 0 && n != k) out.emplace_back(k, n);
          }
        }
      }
    return out;
  }
  PatchAdjacency(const std::vector<std::array<int, 4>>& quads, const std::vector<int>& freeVertices, const Local& local)
      : incident(freeVertices.size(), pairs(quads, local, kIncident), false),
        neighbours(freeVertices.size(), pairs(quads, local, kNeighbours), true),
        touching(freeVertices.size(), pairs(quads, local, kTouching), true) {}
};

/// The mean length of the edges from x0 to its (non-empty) `neighbours`, and their
/// centroid (the Laplacian position).
std::pair<double, Eigen::Vector2d> meanEdgeAndCentroid(const std::vector<Eigen::Vector2d>& positions,
                                                       const IndexRange& neighbours, const Eigen::Vector2d& x0) {
  double edge = 0;
  Eigen::Vector2d centroid(0, 0);
  for (int n : neighbours) {
    edge += (positions[n] - x0).norm();
    centroid += positions[n];
  }
  const double count = static_cast<double>(neighbours.size());
  return {edge / count, centroid / count};
}

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Per free vertex, the squared length below which no edge at it may shrink in this
/// pass (SmoothingOptions::minEdgeFraction of its shortest edge now). Each endpoint's
/// move checks its own floor, so an edge ends at least the fraction of the shorter
/// of its two ends' floors: the collapse is bounded per pass, not compounded by
/// moves (it can compound over the passes of the pipeline, each of which sets its
/// floors anew: not seen to matter).
std::vector<double> collapseFloors(const std::vector<Eigen::Vector2d>& positions, const std::vector<int>& freeVertices,
                                   const CompressedLists& neighbours, const SmoothingOptions& options) {
  std::vector<double> floor2(freeVertices.size(), 0.0);
  const double f2 = options.minEdgeFraction * options.minEdgeFraction;
  for (std::size_t k = 0; k < freeVertices.size(); ++k) {
    double shortest = std::numeric_limits<double>::infinity();
    for (int n : neighbours[k])
      shortest = std::min(shortest, (positions[n] - positions[freeVertices[k]]).squaredNorm());
    floor2[k] = std::isfinite(shortest) ? f2 * shortest : 0.0;
  }
  return floor2;
}

/// The smallest scaled Jacobian over `quads` (1 for none).
double minScaledJacobian(const std::vector<Eigen::Vector2d>& positions, const std::vector<std::array<int, 4>>& quads) {
  return minQuadScaledJacobian(positions, quads, 0, quads.size());
}

}  // namespace

PatchOptimisation untangleAndSmooth(std::vector<Eigen::Vector2d>& positions,
                                    const std::vector<std::array<int, 4>>& quads, const std::vector<int>& freeVertices,
                                    const SmoothingOptions& options) {
  PatchOptimisation result;
  auto quadQuality = [&](int q) { return quadScaledJacobian(positions, quads[q]); };
  const double before = minScaledJacobian(positions, quads);
  result.minBefore = result.minAfter = before;
  if (freeVertices.empty() || quads.empty()) return result;
  const PatchAdjacency adj(quads, freeVertices);
  const std::size_t nf = freeVertices.size();

  // Sum over the corners of the quads around vertex k of (|e1|^2 + |e2|^2) / (2 h(a)),
  // a = cross(e1, e2), h(a) = (a + sqrt(a^2 + 4 delta^2)) / 2: the inverse mean ratio
  // of the corner, a barrier at a = 0 when delta = 0 (+inf for a <= 0).
  auto objective = [&](std::size_t k, double delta) {
    double f = 0;
    for (int q : adj.incident[k]) {
      const auto& v = quads[q];
      for (int c = 0; c < 4; ++c) {
        const Eigen::Vector2d& p = positions[v[c]];
        const Eigen::Vector2d e1 = positions[v[(c + 1) % 4]] - p, e2 = positions[v[(c + 3) % 4]] - p;
        const double a = cross2(e1, e2);
        const double h = 0.5 * (a + std::sqrt(a * a + 4 * delta * delta));
        if (!(h > 0)) return std::numeric_limits<double>::infinity();
        f += (e1.squaredNorm() + e2.squaredNorm()) / (2 * h);
      }
    }
    return f;
  };

  std::vector<char> active(nf, 1), nextActive(nf, 0);
  for (int sweep = 0; sweep < options.untangleSweeps; ++sweep) {
    int moved = 0;
    std::fill(nextActive.begin(), nextActive.end(), 0);
    for (std::size_t k = 0; k < nf; ++k) {
      if (!active[k] || adj.neighbours[k].empty()) continue;
      const int v = freeVertices[k];
      const Eigen::Vector2d x0 = positions[v];
      double edge = 0, minCross = std::numeric_limits<double>::infinity();
      for (int n : adj.neighbours[k]) edge += (positions[n] - x0).norm();
      edge /= adj.neighbours[k].size();
      if (!(edge > 0)) continue;
      std::vector<char> wasValid(adj.incident[k].size());
      for (std::size_t i = 0; i < adj.incident[k].size(); ++i) {
        const auto& qv = quads[adj.incident[k][i]];
        for (int c = 0; c < 4; ++c)
          minCross = std::min(minCross, cross2(positions[qv[(c + 1) % 4]] - positions[qv[c]],
                                               positions[qv[(c + 3) % 4]] - positions[qv[c]]));
        wasValid[i] = quadQuality(adj.incident[k][i]) > 0;
      }
      // Regularise only where a corner is inverted or flat (Escobar et al. 2003).
      const double eps = 1e-3 * edge * edge;
      const double delta = minCross < eps ? std::sqrt(eps * (eps - minCross)) : 0.0;
      const double f0 = objective(k, delta);
      if (!std::isfinite(f0)) continue;

      // Newton step on the 2 x 2 problem, derivatives by central differences.
      const double hstep = 1e-4 * edge;
      auto fAt = [&](double dx, double dy) {
        positions[v] = x0 + Eigen::Vector2d(dx, dy);
        return objective(k, delta);
      };
      const double fxp = fAt(hstep, 0), fxm = fAt(-hstep, 0), fyp = fAt(0, hstep), fym = fAt(0, -hstep);
      const double fpp = fAt(hstep, hstep), fpm = fAt(hstep, -hstep), fmp = fAt(-hstep, hstep),
                   fmm = fAt(-hstep, -hstep);
      positions[v] = x0;
      Eigen::Vector2d g((fxp - fxm) / (2 * hstep), (fyp - fym) / (2 * hstep));
      if (!g.allFinite() || g.norm() == 0) continue;
      const double hxx = (fxp - 2 * f0 + fxm) / (hstep * hstep), hyy = (fyp - 2 * f0 + fym) / (hstep * hstep);
      const double hxy = (fpp - fpm - fmp + fmm) / (4 * hstep * hstep);
      const double det = hxx * hyy - hxy * hxy;
      Eigen::Vector2d step;
      if (std::isfinite(det) && hxx > 0 && det > 0)
        step = -Eigen::Vector2d(hyy * g.x() - hxy * g.y(), hxx * g.y() - hxy * g.x()) / det;
      else
        step = -g * (0.1 * edge / g.norm());
      if (step.norm() > edge) step *= edge / step.norm();  // a trust region of one edge

      bool accepted = false;
      double t = 1;
      for (int ls = 0; ls < options.lineSearchSteps; ++ls, t *= 0.5) {
        positions[v] = x0 + t * step;
        const double f = objective(k, delta);
        if (!(f < f0)) continue;
        // Guard: a quad that was valid must stay valid.
        bool ok = true;
        for (std::size_t i = 0; i < adj.incident[k].size() && ok; ++i)
          if (wasValid[i] && !(quadQuality(adj.incident[k][i]) > 0)) ok = false;
        if (ok) {
          accepted = true;
          break;
        }
      }
      if (!accepted) {
        positions[v] = x0;
        continue;
      }
      ++result.moves;
      if ((positions[v] - x0).norm() > options.untangleTolerance * edge) {
        ++moved;
        nextActive[k] = 1;
        for (int n : adj.touching[k]) nextActive[n] = 1;
      }
    }
    result.sweeps = sweep + 1;
    active.swap(nextActive);
    if (moved == 0) break;
  }
  result.minAfter = minScaledJacobian(positions, quads);
  return result;
}

PatchUntangling untangleThenOptimise(std::vector<Eigen::Vector2d>& positions,
                                     const std::vector<std::array<int, 4>>& quads, const std::vector<int>& freeVertices,
                                     const SmoothingOptions& options) {
  PatchUntangling result;
  const PatchOptimisation u = untangleAndSmooth(positions, quads, freeVertices, options);
  result.moves = u.moves;
  result.minAfter = u.minAfter;
  if (result.minAfter <= 0) {
    const FoldoverFreeResult g = untangleFoldoverFree(positions, quads, freeVertices);
    if (g.applied) {
      result.barrierApplied = true;
      result.barrierUntangled = g.untangled;
      result.minAfter = minScaledJacobian(positions, quads);
    }
  }
  if (result.minAfter < options.optimiseBelowScaledJacobian) {
    const PatchOptimisation r = optimiseMinScaledJacobian(positions, quads, freeVertices, options);
    result.moves += r.moves;
    result.minAfter = r.minAfter;
  }
  return result;
}

PatchOptimisation optimiseMinScaledJacobian(std::vector<Eigen::Vector2d>& positions,
                                            const std::vector<std::array<int, 4>>& quads,
                                            const std::vector<int>& freeVertices, const SmoothingOptions& options) {
  PatchOptimisation result;
  const double before = minScaledJacobian(positions, quads);
  result.minBefore = result.minAfter = before;
  if (freeVertices.empty() || quads.empty()) return result;

  const PatchAdjacency adj(quads, freeVertices);
  const std::size_t nf = freeVertices.size();
  const auto& neighbours = adj.neighbours;
  const auto& touching = adj.touching;
  std::vector<CornerPiece> pieces;
  std::vector<Eigen::Vector2d> activeGradients;
  // The scaled Jacobian of every quad, kept up to date as vertices move: most visits
  // find every quad around the vertex above the bound and stop there.
  std::vector<double> cached(quads.size());
  for (std::size_t q = 0; q < quads.size(); ++q) cached[q] = quadScaledJacobian(positions, quads[q]);
  const std::vector<double> edgeFloor2 = collapseFloors(positions, freeVertices, adj.neighbours, options);

  // One move of free vertex k, if one raises the minimum around it.
  auto tryMove = [&](std::size_t k) -> bool {
    const int v = freeVertices[k];
    double worstQuad = 1;
    for (int q : adj.incident[k]) worstQuad = std::min(worstQuad, cached[q]);
    if (worstQuad >= options.optimiseBelowScaledJacobian) return false;
    // The corners around v (those that do not move with it have gradient 0).
    pieces.clear();
    for (int q : adj.incident[k])
      for (const CornerPiece& c : quadCornersAround(positions, quads[q], v)) pieces.push_back(c);
    const CornerPiece& worst = worstCorner(pieces);
    const double q0 = std::min(1.0, worst.value);
    if (q0 >= options.optimiseBelowScaledJacobian) return false;
    const Eigen::Vector2d x0 = positions[v];
    const auto [edge, centroid] = meanEdgeAndCentroid(positions, neighbours[k], x0);
    if (!(edge > 0)) return false;

    // A move must raise the local minimum by at least minImprovement.
    double bestQ = q0 + options.minImprovement;
    Eigen::Vector2d bestX = x0;
    bool improved = false;
    const VertexStar star(positions, quads, adj.incident[k], v);
    auto collapses = [&](double shortest2) { return shortest2 < edgeFloor2[k]; };
    auto search = [&](const Eigen::Vector2d& step) {
      double s = 1;
      for (int t = 0; t < options.lineSearchSteps; ++t, s *= 0.5) {
        if (collapses(star.shortestEdge2(x0 + s * step))) continue;
        const double q = star.min(x0 + s * step);
        if (q > bestQ) {
          bestQ = q;
          bestX = x0 + s * step;
          improved = true;
          break;
        }
      }
    };
    search(centroid - x0);
    // The gradient of the worst corner alone.
    if (worst.gradient.squaredNorm() > 0) search(0.5 * edge * worst.gradient.normalized());

    // Steepest ascent of the minimum: the smallest vector in the hull of the
    // gradients of the corners within optimiserActiveBand of it, so that the step
    // raises all of them together (the gradient of the worst corner alone makes
    // the next one the worst after a tiny step: the minimum then creeps over many
    // sweeps). A corner that does not move with v and is the minimum cannot be
    // raised from here.
    bool fixedWorst = false;
    activeGradients.clear();
    for (const CornerPiece& c : pieces) {
      if (c.value > q0 + options.optimiserActiveBand) continue;
      if (c.gradient.squaredNorm() > 0)
        activeGradients.push_back(c.gradient);
      else if (c.value <= q0)
        fixedWorst = true;
    }
    if (!fixedWorst && !activeGradients.empty()) {
      const Eigen::Vector2d d = minimumNormInHull(activeGradients);
      const double rate = d.squaredNorm();  // every active corner rises at least this fast
      if (rate > 0) {
        // Up to where the linear model of a corner outside the band meets the
        // minimum's, within a trust region of half an edge.
        double alpha = 0.5 * edge / std::sqrt(rate);
        for (const CornerPiece& c : pieces) {
          if (c.value <= q0 + options.optimiserActiveBand) continue;
          const double closing = rate - c.gradient.dot(d);
          if (closing > 0) alpha = std::min(alpha, (c.value - q0) / closing);
        }
        search(alpha * d);
      }
    }
    if (!improved) return false;
    positions[v] = bestX;
    for (int q : adj.incident[k]) cached[q] = quadScaledJacobian(positions, quads[q]);
    ++result.moves;
    return true;
  };

  std::vector<char> active(nf, 1), nextActive(nf, 0);
  for (int sweep = 0; sweep < options.optimiserSweeps; ++sweep) {
    int moved = 0;
    std::fill(nextActive.begin(), nextActive.end(), 0);
    for (std::size_t k = 0; k < nf; ++k) {
      if (!active[k] || neighbours[k].empty()) continue;
      if (tryMove(k)) {
        ++moved;
        nextActive[k] = 1;
        for (int n : touching[k]) nextActive[n] = 1;
      }
    }
    result.sweeps = sweep + 1;
    active.swap(nextActive);
    if (moved == 0) break;
  }
  result.minAfter = minScaledJacobian(positions, quads);
  return result;
}

namespace {

/// The closest point to p on the polyline q, searching the segments within `reach` of
/// `segment` (updated to the segment found): the vertices move little per trial.
Eigen::Vector2d closestOnPolyline(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& q, int& segment,
                                  int reach = 8) {
  const int n = static_cast<int>(q.size()) - 1;
  if (n < 1) return q.empty() ? p : q.front();
  Eigen::Vector2d best = q.front();
  double bestD = std::numeric_limits<double>::infinity();
  int bestS = segment;
  for (int i = std::max(0, segment - reach); i <= std::min(n - 1, segment + reach); ++i) {
    const Eigen::Vector2d c = closestOnSegment(p, q[i], q[i + 1]);
    const double d = (p - c).squaredNorm();
    if (d < bestD) {
      bestD = d;
      best = c;
      bestS = i;
    }
  }
  segment = bestS;
  return best;
}

int nearestSegment(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& q) {
  int s = 0;
  closestOnPolyline(p, q, s, static_cast<int>(q.size()));
  return s;
}

}  // namespace

PatchOptimisation smoothMeanScaledJacobian(std::vector<Eigen::Vector2d>& positions,
                                           const std::vector<std::array<int, 4>>& quads,
                                           const std::vector<int>& freeVertices, const SmoothingOptions& options,
                                           const std::vector<const std::vector<Eigen::Vector2d>*>& slideAlong) {
  PatchOptimisation result;
  auto quadQuality = [&](int q) { return quadScaledJacobian(positions, quads[q]); };
  const double before = minScaledJacobian(positions, quads);
  result.minBefore = result.minAfter = before;
  if (freeVertices.empty() || quads.empty() || options.globalSweeps <= 0) return result;
  const PatchAdjacency adj(quads, freeVertices);
  const std::size_t nf = freeVertices.size();
  // The scaled Jacobian of every quad, kept up to date as vertices move: a vertex's
  // starting (min, sum) is then read, not recomputed (the trial positions are).
  std::vector<double> cached(quads.size());
  for (std::size_t q = 0; q < quads.size(); ++q) cached[q] = quadQuality(static_cast<int>(q));
  const std::vector<double> edgeFloor2 = collapseFloors(positions, freeVertices, adj.neighbours, options);
  const bool sliding = slideAlong.size() == nf;
  std::vector<int> slideSegment(sliding ? nf : 0, 0);
  for (std::size_t k = 0; k < slideSegment.size(); ++k)
    if (slideAlong[k]) slideSegment[k] = nearestSegment(positions[freeVertices[k]], *slideAlong[k]);
  std::vector<char> active(nf, 1), nextActive(nf, 0);
  for (int sweep = 0; sweep < options.globalSweeps; ++sweep) {
    int moved = 0;
    double sweepGain = 0;  // the rise of the sum of the scaled Jacobians in this sweep
    std::fill(nextActive.begin(), nextActive.end(), 0);
    for (std::size_t k = 0; k < nf; ++k) {
      if (!active[k] || adj.neighbours[k].empty()) continue;
      const std::vector<Eigen::Vector2d>* along = sliding ? slideAlong[k] : nullptr;
      // A trial position: on the vertex's curve when it slides.
      int segment = along ? slideSegment[k] : 0;
      auto place = [&](const Eigen::Vector2d& x) {
        if (!along) return x;
        segment = slideSegment[k];
        return closestOnPolyline(x, *along, segment);
      };
      double m0 = 1, s0 = 0;
      for (int q : adj.incident[k]) {
        m0 = std::min(m0, cached[q]);
        s0 += cached[q];
      }
      if (m0 >= options.globalBelowScaledJacobian) continue;
      const int v = freeVertices[k];
      const Eigen::Vector2d x0 = positions[v];
      const auto [edge, centroid] = meanEdgeAndCentroid(positions, adj.neighbours[k], x0);
      if (!(edge > 0)) continue;
      double bestS = s0 + options.globalTolerance;
      Eigen::Vector2d bestX = x0;
      int bestSegment = segment;
      const VertexStar star(positions, quads, adj.incident[k], v);
      // Returns true when a step along `step` (halved up to globalLineSearchSteps times)
      // keeps the minimum and raises the sum past the best so far.
      auto search = [&](const Eigen::Vector2d& step) {
        double t = 1;
        for (int ls = 0; ls < options.globalLineSearchSteps; ++ls, t *= 0.5) {
          const Eigen::Vector2d trial = place(x0 + t * step);
          if (star.shortestEdge2(trial) < edgeFloor2[k]) continue;
          const std::pair<double, double> ms = star.minAndSum(trial);
          if (ms.first >= m0 && ms.second > bestS) {
            bestS = ms.second;
            bestX = trial;
            bestSegment = segment;
            return true;
          }
        }
        return false;
      };
      // The centroid of the neighbours first (a Laplacian step: cheap, and where the
      // grid is smooth all it takes); the gradient of the sum only where it fails.
      if (!search(centroid - x0) && m0 < options.globalGradientBelowScaledJacobian) {
        // The gradient of the sum: of each quad's worst corner (0 when that corner
        // does not move with v).
        Eigen::Vector2d grad(0, 0);
        for (int q : adj.incident[k]) grad += worstCorner(quadCornersAround(positions, quads[q], v)).gradient;
        if (grad.norm() > 0) search(0.25 * edge * grad.normalized());
      }
      if (bestX != x0) {
        sweepGain += bestS - s0;
        positions[v] = bestX;
        if (along) slideSegment[k] = bestSegment;
        for (int q : adj.incident[k]) cached[q] = quadQuality(q);
        ++moved;
        ++result.moves;
        nextActive[k] = 1;
        for (int n : adj.touching[k]) nextActive[n] = 1;
      }
    }
    result.sweeps = sweep + 1;
    active.swap(nextActive);
    // Diminishing returns: on a mesh already near its optimum the sweeps after the
    // first few raise the mean by 1e-5 to 5e-5 each (paper case at 9,000 quads: 11
    // sweeps instead of 20, mean 0.9937 -> 0.9935; the two-domain example gains more
    // than 1e-4 per sweep to the end and keeps all 20).
    if (sweepGain < options.globalStopMeanGain * static_cast<double>(quads.size())) break;
    if (moved == 0) break;
  }
  result.minAfter = minScaledJacobian(positions, quads);
  return result;
}

namespace {

/// Per vertex, the quads it belongs to.
std::vector<std::vector<int>> quadsOfVertices(std::size_t vertexCount, const std::vector<std::array<int, 4>>& quads) {
  std::vector<std::vector<int>> out(vertexCount);
  for (std::size_t q = 0; q < quads.size(); ++q)
    for (int v : quads[q]) out[v].push_back(static_cast<int>(q));
  return out;
}

/// The vertices within `rings` quad rings of the `seeds` quads that are not `fixed`
/// (ascending), and the quads around them (each once, in the order met).
struct Neighbourhood {
  std::vector<int> freeVertices;
  std::vector<std::array<int, 4>> quads;
};

Neighbourhood neighbourhood(const std::vector<std::array<int, 4>>& quads,
                            const std::vector<std::vector<int>>& vertexQuads, const std::vector<int>& seeds, int rings,
                            const std::vector<char>& fixed) {
  std::vector<char> inSet(vertexQuads.size(), 0);
  std::vector<int> frontier;
  for (int q : seeds)
    for (int v : quads[q])
      if (!inSet[v]) {
        inSet[v] = 1;
        frontier.push_back(v);
      }
  for (int r = 0; r < rings; ++r) {
    std::vector<int> next;
    for (int v : frontier)
      for (int q : vertexQuads[v])
        for (int w : quads[q])
          if (!inSet[w]) {
            inSet[w] = 1;
            next.push_back(w);
          }
    frontier.swap(next);
  }
  Neighbourhood out;
  std::vector<char> quadTaken(quads.size(), 0);
  for (std::size_t v = 0; v < vertexQuads.size(); ++v) {
    if (!inSet[v] || fixed[v]) continue;
    out.freeVertices.push_back(static_cast<int>(v));
    for (int q : vertexQuads[v])
      if (!quadTaken[q]) {
        quadTaken[q] = 1;
        out.quads.push_back(quads[q]);
      }
  }
  return out;
}

/// The quads whose scaled Jacobian is at most (`inclusive`) or below `bound`.
std::vector<int> quadsBelow(const std::vector<Eigen::Vector2d>& positions, const std::vector<std::array<int, 4>>& quads,
                            double bound, bool inclusive) {
  std::vector<int> out;
  for (std::size_t q = 0; q < quads.size(); ++q) {
    const double s = quadScaledJacobian(positions, quads[q]);
    if (inclusive ? s <= bound : s < bound) out.push_back(static_cast<int>(q));
  }
  return out;
}

}  // namespace

CrossBlockUntangling untangleAcrossBlocks(std::vector<Eigen::Vector2d>& positions,
                                          const std::vector<std::array<int, 4>>& quads, const std::vector<char>& fixed,
                                          const SmoothingOptions& options) {
  CrossBlockUntangling result;
  const std::vector<std::vector<int>> vertexQuads = quadsOfVertices(positions.size(), quads);
  std::vector<int> inverted = quadsBelow(positions, quads, 0.0, true);
  result.invertedBefore = result.invertedAfter = static_cast<int>(inverted.size());
  for (int rings : {2, 4, 8}) {
    if (inverted.empty()) break;
    result.rings = rings;
    const Neighbourhood around = neighbourhood(quads, vertexQuads, inverted, rings, fixed);
    if (around.freeVertices.empty()) break;
    result.freeVertices = static_cast<int>(around.freeVertices.size());
    const PatchUntangling u = untangleThenOptimise(positions, around.quads, around.freeVertices, options);
    result.moves += u.moves;
    result.foldoverFreeRuns += u.barrierApplied;
    inverted = quadsBelow(positions, quads, 0.0, true);
    result.invertedAfter = static_cast<int>(inverted.size());
  }
  return result;
}

PatchOptimisation optimiseMinAcrossBlocks(std::vector<Eigen::Vector2d>& positions,
                                          const std::vector<std::array<int, 4>>& quads, const std::vector<char>& fixed,
                                          double below, int rings, int sweeps, const SmoothingOptions& options) {
  SmoothingOptions mo = options;
  mo.optimiseBelowScaledJacobian = below;
  mo.optimiserSweeps = sweeps;
  const Neighbourhood around = neighbourhood(quads, quadsOfVertices(positions.size(), quads),
                                             quadsBelow(positions, quads, below, false), rings, fixed);
  return optimiseMinScaledJacobian(positions, around.quads, around.freeVertices, mo);
}

}  // namespace crossquad
