#include "quad/quad_mesh.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "layout/plane_geometry.hpp"
#include "quad/arclength_polyline.hpp"
#include "quad/block_pattern.hpp"
#include "quad/foldover_free_untangling.hpp"
#include "quad/interval_assignment.hpp"
#include "quad/pattern_block.hpp"
#include "quad/polyline_kinks.hpp"
#include "quad/sliding_chains.hpp"
#include "quad/transfinite_interpolation.hpp"

namespace crossquad {
namespace {

using Clock = std::chrono::steady_clock;
/// Rings of quads around the poor ones that the minimum pass may move (step 4b).
constexpr int kMinPassRings = 3;
/// Rounds of more segments for blocks whose discretised boundary comes out clockwise
/// (steps 1-2), and the most segments such a round asks of one edge: the fine counts
/// run across the mesh along the chords they are part of.
constexpr int kThinBlockRounds = 3;
constexpr int kThinBlockMaxSegments = 400;
/// Remeshes of folded blocks with their next pattern, at most (each moves one block
/// up its ladder, so a block is remeshed at most twice).
constexpr int kMaxFoldRemeshes = 6;

/// The polygon of a block's sides as the layout has them (its edges' polylines).
std::vector<Eigen::Vector2d> blockPolygon(const BlockLayout& layout, const Block& block) {
  std::vector<Eigen::Vector2d> poly;
  for (const BlockSide& side : block.sides)
    for (std::size_t k = 0; k < side.edges.size(); ++k) {
      const auto& p = layout.edges[side.edges[k]].polyline;
      const bool rev = k < side.reversed.size() && side.reversed[k];
      for (std::size_t q = 0; q + 1 < p.size(); ++q) poly.push_back(rev ? p[p.size() - 1 - q] : p[q]);
    }
  return poly;
}

/// The interior angle of a block at each corner (degrees), from the first and last
/// pieces of its sides' polylines.
std::vector<double> blockCornerAngles(const BlockLayout& layout, const Block& block) {
  // The first piece of side k (from corner k) or its last one (into corner k + 1),
  // in the side's direction.
  auto piece = [&](const BlockSide& side, bool last) -> Eigen::Vector2d {
    const std::size_t e = last ? side.edges.size() - 1 : 0;
    const auto& p = layout.edges[side.edges[e]].polyline;
    const std::size_t n = p.size();
    const bool rev = e < side.reversed.size() && side.reversed[e];
    if (last) return rev ? Eigen::Vector2d(p[0] - p[1]) : Eigen::Vector2d(p[n - 1] - p[n - 2]);
    return rev ? Eigen::Vector2d(p[n - 2] - p[n - 1]) : Eigen::Vector2d(p[1] - p[0]);
  };
  const std::size_t n = block.sides.size();
  std::vector<double> angle(n);
  for (std::size_t k = 0; k < n; ++k)  // 180 minus the turn from the piece into corner k to the one out of it
    angle[k] = 180.0 - plane::degrees(
                           plane::turnAngle(piece(block.sides[(k + n - 1) % n], true), piece(block.sides[k], false)));
  return angle;
}

/// Conflicting blocks tried per conversion step (each with its next patterns).
constexpr int kConversionCandidates = 6;

/// The two corners a ring lens of `block` runs between: those that cut its boundary
/// most nearly in half (by length), so that both lens sides are long.
std::pair<int, int> lensCorners(const BlockLayout& layout, const Block& block) {
  const int n = static_cast<int>(block.sides.size());
  std::vector<double> len(n, 0.0);
  double total = 0;
  for (int i = 0; i < n; ++i) {
    for (int e : block.sides[i].edges) len[i] += layout.edges[e].length();
    total += len[i];
  }
  std::pair<int, int> best{0, n / 2};
  double bestMiss = 1e300;
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      double chain = 0;
      for (int i = a; i < b; ++i) chain += len[i];
      const double miss = std::abs(2 * chain - total);
      if (miss < bestMiss - 1e-12 * total) {
        bestMiss = miss;
        best = {a, b};
      }
    }
  return best;
}

/// The conversion ladder: the patterns a block may take next, more permissive each
/// step. A grid or a midpoint polygon gets a corner cut (at any corner); anything
/// else but a ring lens becomes the ring lens, which accepts every even total. So a
/// block is converted at most twice.
std::vector<BlockPattern> nextPatterns(const BlockLayout& layout, int b, const BlockPattern& current) {
  std::vector<BlockPattern> next;
  if (current.kind == PatternKind::RingLens) return next;
  if (current.kind == PatternKind::Grid || current.kind == PatternKind::Midpoint) {
    for (int k = 0; k < current.corners; ++k) next.push_back(cornerCutPattern(current.corners, k));
    return next;
  }
  const auto [a, c] = lensCorners(layout, layout.blocks[b]);
  next.push_back(ringLensPattern(current.corners, a, c));
  return next;
}

/// The interval assignment, made feasible: while the solve is infeasible, one block
/// of the conflict it names takes its next pattern (nextPatterns), the (block,
/// pattern) that makes the solve feasible or else leaves the smallest conflict. This
/// ends: every step moves a block up its ladder, and a conflict always holds a block
/// below the top, since ring lenses alone always balance (block_pattern.hpp). A ring
/// closed through a T-junction, which no grid can balance, so gets one corner cut.
IntervalAssignment assignWithPatterns(const BlockLayout& layout, const IntervalAssignmentOptions& io,
                                      std::vector<BlockPattern>& patterns, int& conversions,
                                      std::vector<std::string>& warnings) {
  for (;;) {
    try {
      return assignIntervals(layout, io, patterns);
    } catch (const IntervalInfeasible& infeasible) {
      int tried = 0, bestBlock = -1;
      BlockPattern bestPattern;
      std::size_t bestConflict = static_cast<std::size_t>(-1);
      bool solved = false;
      for (int b : infeasible.blocks) {
        if (solved || tried >= kConversionCandidates) break;
        const std::vector<BlockPattern> options = nextPatterns(layout, b, patterns[b]);
        if (options.empty()) continue;
        ++tried;
        for (const BlockPattern& option : options) {
          std::vector<BlockPattern> trial = patterns;
          trial[b] = option;
          std::size_t conflict = 0;
          try {
            assignIntervals(layout, io, trial);
          } catch (const IntervalInfeasible& again) {
            conflict = again.blocks.size();
          }
          if (conflict < bestConflict) {
            bestConflict = conflict;
            bestBlock = b;
            bestPattern = option;
          }
          if (conflict == 0) {
            solved = true;
            break;
          }
        }
      }
      if (bestBlock < 0) throw;  // cannot happen: see above
      const Eigen::Vector2d& at = layout.nodes[layout.blocks[bestBlock].corners[0]].point;
      std::ostringstream m;
      m << "interval assignment: block " << bestBlock << " (corner (" << at.x() << ", " << at.y() << ")) meshed as a "
        << patternKindName(bestPattern.kind) << " pattern instead of a " << patternKindName(patterns[bestBlock].kind)
        << ": the " << infeasible.blocks.size() << " blocks of its conflict could not balance otherwise";
      warnings.push_back(m.str());
      patterns[bestBlock] = bestPattern;
      ++conversions;
    }
  }
}

/// Where a size field makes a sheet carry its fine spacing too far: a four-sided
/// block whose side gets, meshed as a grid, at least kTransitionCarried times its
/// target count (the integral of 1 / size) while the opposite side asks for at least
/// kTransitionAsked times as many becomes a 3-to-1 transition. The plate with a
/// hole, 0.015 at the hole and 0.12 away: as grids its sheets carry 28 to 33
/// segments to the middle of the outer edges where 5.7 to 6.4 are asked; with three
/// of its outer blocks transitions 1,918 quads, SJ 0.692 / 0.967 / 0.704 and 136
/// irregular vertices, against 1,910, 0.947 / 0.989 / 0.950 and 4 as grids: the
/// templates (at best 0.707) cost quality, what they buy is quads of the size asked.
constexpr double kTransitionCarried = 3.0;
constexpr double kTransitionAsked = 2.0;
/// Rounds of choosing: a fine count that changes size over a chain of blocks, each
/// asking less than three to one, is cut down block after block.
constexpr int kTransitionRounds = 4;
/// A transition's block has every corner between this and 180 minus this (degrees).
constexpr double kTransitionCornerDegrees = 60.0;

/// Step 1 with a size field: solved with the patterns as they are (grids, and the
/// conversions that solve makes), the grid blocks whose coarse side (targets T_c)
/// gets at least kTransitionCarried T_c segments while the opposite side's targets
/// are at least kTransitionAsked T_c become transitions with that side fine; solved
/// again with them, and so on for kTransitionRounds. Only blocks whose sides' targets
/// all come from the field (`fieldEdge`: not graded, not fixed) and that are at least
/// two fine cells high (a template row needs it). A round's transitions are kept
/// when the counts balance with them; when they do not, the blocks the conflict names
/// go back to grids and the rest are tried once more, else the round is dropped with a
/// warning. The grid solve's conversions are kept with them (counted in
/// `conversions`, their warnings in `warnings`). Returns how many were made.
int chooseTransitions(const BlockLayout& layout, const IntervalAssignmentOptions& io,
                      const std::vector<char>& fieldEdge, std::vector<BlockPattern>& patterns, int& conversions,
                      std::vector<std::string>& warnings) {
  int chosen = 0;
  for (int round = 0; round < kTransitionRounds; ++round) {
    std::vector<BlockPattern> solved = patterns;
    int converted = 0;
    std::vector<std::string> conversionWarnings;
    IntervalAssignment counts;
    try {
      counts = assignWithPatterns(layout, io, solved, converted, conversionWarnings);
    } catch (const std::runtime_error&) {
      break;  // the solve of step 1 says why
    }
    std::vector<BlockPattern> trial = solved;
    std::vector<int> made;
    for (std::size_t b = 0; b < layout.blocks.size(); ++b) {
      if (solved[b].kind != PatternKind::Grid) continue;
      const Block& block = layout.blocks[b];
      std::array<double, 4> target{0, 0, 0, 0}, length{0, 0, 0, 0};
      std::array<int, 4> count{0, 0, 0, 0};
      bool sized = true;
      for (int s = 0; s < 4; ++s)
        for (int e : block.sides[s].edges) {
          sized = sized && e < static_cast<int>(fieldEdge.size()) && fieldEdge[e];
          target[s] += e < static_cast<int>(io.edgeTargets.size()) ? io.edgeTargets[e] : 0.0;
          length[s] += layout.edges[e].length();
          count[s] += counts.edgeSegments[e];
        }
      if (!sized) continue;
      // A template row needs a block near a rectangle: in a wedge (icon android, a
      // corner of 20 degrees) its Coons rows fold.
      const std::vector<double> corners = blockCornerAngles(layout, block);
      if (std::any_of(corners.begin(), corners.end(),
                      [](double a) { return a < kTransitionCornerDegrees || a > 180 - kTransitionCornerDegrees; }))
        continue;
      const double area = plane::signedArea(blockPolygon(layout, block));
      int fine = -1;
      double best = 0;
      for (int s = 0; s < 4; ++s) {
        const int c = (s + 2) % 4;
        const double carried = count[c] / target[c], asked = target[s] / target[c];
        const double height = 2 * area / (length[s] + length[c]), cell = length[s] / std::max(1.0, target[s]);
        if (count[s] >= 3 && carried >= kTransitionCarried && asked >= kTransitionAsked && height >= 2 * cell &&
            carried > best) {
          best = carried;
          fine = s;
        }
      }
      if (fine < 0) continue;
      trial[b] = transitionPattern(fine);
      made.push_back(static_cast<int>(b));
    }
    if (made.empty()) break;
    bool balanced = false;
    for (int attempt = 0; attempt < 2 && !made.empty() && !balanced; ++attempt) {
      try {
        assignIntervals(layout, io, trial);
        balanced = true;
      } catch (const IntervalInfeasible& e) {
        if (attempt == 1) break;
        std::vector<int> kept;
        for (int b : made)
          if (std::find(e.blocks.begin(), e.blocks.end(), b) == e.blocks.end())
            kept.push_back(b);
          else
            trial[b] = solved[b];
        if (kept.size() == made.size()) break;  // the conflict holds none of them
        made = kept;
      } catch (const std::runtime_error&) {
        break;
      }
    }
    if (!balanced || made.empty()) {
      warnings.push_back("size field: the counts do not balance with the 3-to-1 transitions asked for in " +
                         std::to_string(made.size()) + " block(s); those are meshed as grids");
      break;
    }
    patterns = std::move(trial);
    chosen += static_cast<int>(made.size());
    conversions += converted;
    warnings.insert(warnings.end(), conversionWarnings.begin(), conversionWarnings.end());
  }
  return chosen;
}

double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

// Twice the signed area of the closed polygon through the block's side vertices.
double signedArea2(const std::vector<Eigen::Vector2d>& x, const std::vector<std::vector<int>>& sides) {
  double a = 0;
  for (const auto& side : sides)
    for (std::size_t k = 0; k + 1 < side.size(); ++k) {
      const Eigen::Vector2d& p = x[side[k]];
      const Eigen::Vector2d& q = x[side[k + 1]];
      a += p.x() * q.y() - p.y() * q.x();
    }
  return a;
}

/// When a curve edge cut into `segments` equal pieces has a piece whose chord is
/// farther from the edge's polyline than a chord turning by 27 degrees would be
/// (0.06 of its length; the background samples curves every 20 degrees), the mesh
/// boundary leaves the curve there: a message saying where, else empty. The interval
/// balancing can force such a count (a short opposite side in a thin wall).
std::string chordDeviation(const LayoutEdge& edge, int segments) {
  if (edge.curve < 0 || segments <= 0 || edge.polyline.size() < 3) return {};
  const auto& p = edge.polyline;
  std::vector<double> arc(p.size(), 0.0);
  for (std::size_t i = 1; i < p.size(); ++i) arc[i] = arc[i - 1] + (p[i] - p[i - 1]).norm();
  const double L = arc.back();
  auto at = [&](double s) {
    const std::size_t i = std::min<std::size_t>(
        p.size() - 1, std::max<std::size_t>(1, std::lower_bound(arc.begin(), arc.end(), s) - arc.begin()));
    const double len = arc[i] - arc[i - 1];
    return len > 0 ? Eigen::Vector2d(p[i - 1] + (s - arc[i - 1]) / len * (p[i] - p[i - 1])) : Eigen::Vector2d(p[i]);
  };
  double worst = 0;
  Eigen::Vector2d where(0, 0);
  double chord = 0;
  for (int k = 0; k < segments; ++k) {
    const double s0 = L * k / segments, s1 = L * (k + 1) / segments;
    const Eigen::Vector2d a = at(s0), b = at(s1), ab = b - a;
    const double len = ab.norm();
    if (!(len > 0)) continue;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (arc[i] <= s0 || arc[i] >= s1) continue;
      const double d = std::abs(ab.x() * (p[i] - a).y() - ab.y() * (p[i] - a).x()) / len;
      if (d / len > worst) {
        worst = d / len;
        where = p[i];
        chord = len;
      }
    }
  }
  if (worst <= 0.06) return {};
  std::ostringstream m;
  m << "(curve " << edge.curve << ") is cut into " << segments << " segment(s): a chord of length " << chord
    << " passes " << worst * chord << " from the curve near (" << where.x() << ", " << where.y()
    << "); the mesh boundary leaves the curve there (the blocks it bounds forced the count)";
  return m.str();
}

}  // namespace

namespace {

/// Per vertex of a curve edge (`ev`, its vertex indices): 1 where it sits on one of
/// the `kinks` of the edge's polyline (the discretisation put it there:
/// polyline_kinks.hpp). Such a vertex does not slide: a chord across the kink would
/// cut it off.
std::vector<char> onKinks(const LayoutEdge& edge, const std::vector<PolylineKink>& kinks, const std::vector<int>& ev,
                          const std::vector<Eigen::Vector2d>& x) {
  std::vector<char> pinned(ev.size(), 0);
  if (kinks.empty()) return pinned;
  const double tol = 1e-9 * std::max(1.0, edge.length());
  for (std::size_t k = 0; k < ev.size(); ++k)
    for (const PolylineKink& kink : kinks)
      if ((x[ev[k]] - edge.polyline[kink.index]).norm() <= tol) pinned[k] = 1;
  return pinned;
}

/// What the per-block Winslow pass compares before and after (winslowImproves).
struct BlockQualityStats {
  double min = 1, sum = 0;
  int inverted = 0, poor = 0;  ///< scaled Jacobian <= 0, and below the smoothing threshold
};

BlockQualityStats blockQualityStats(const std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 4>>& quads,
                                    int first, int count, double poorBelow) {
  BlockQualityStats s;
  for (int k = first; k < first + count; ++k) {
    const double q = quadScaledJacobian(x, quads[k]);
    s.min = std::min(s.min, q);
    s.sum += q;
    if (q <= 0) ++s.inverted;
    if (q < poorBelow) ++s.poor;
  }
  return s;
}

/// Winslow's result is kept when it unfolds quads (a folded block: fewer inverted,
/// the better start for untangling), or when it raises the block's minimum without
/// leaving more quads poor or lowering the sum: the minimum alone let it trade one
/// bad quad for seventy slightly less bad ones (icon soundcloud, a pattern block).
bool winslowImproves(const BlockQualityStats& before, const BlockQualityStats& after) {
  if (before.inverted > 0)
    return after.inverted < before.inverted || (after.inverted == before.inverted && after.min > before.min);
  return after.min > before.min && after.poor <= before.poor && after.sum >= before.sum;
}

/// Lexicographic: fewer inverted quads, then a higher minimum, then fewer poor quads.
bool betterBlock(const BlockQualityStats& a, const BlockQualityStats& b) {
  if (a.inverted != b.inverted) return a.inverted < b.inverted;
  if (a.min != b.min) return a.min > b.min;
  return a.poor < b.poor;
}

/// One block's smoothing as done (step 4 of meshBlocks).
struct BlockSmoothing {
  BlockQualityStats stats;
  int winslowIterations = 0, moves = 0;
  bool barrierUntangled = false;
};

/// Puts the vertices `slid` along their layout edges' polylines back onto the exact
/// curves (a polyline is a chord between its vertices); `curveOf` by vertex. Nothing
/// without the hook.
void snapSlidVertices(const QuadMeshOptions& options, std::vector<Eigen::Vector2d>& x, const std::vector<int>& slid,
                      const std::vector<int>& curveOf) {
  if (slid.empty() || !options.snapToCurves) return;
  std::vector<int> curves;
  std::vector<Eigen::Vector2d> points;
  for (int v : slid) {
    curves.push_back(curveOf[v]);
    points.push_back(x[v]);
  }
  options.snapToCurves(curves, points);
  for (std::size_t i = 0; i < slid.size(); ++i) x[slid[i]] = points[i];
}

/// Winslow smoothing over each structured grid of a block (a pattern block's
/// sub-grids in turn, their cuts and spokes fixed), the vertices inside its
/// single-block curve edges sliding along them (`slideArcOf`, by vertex) and then
/// snapped onto the exact curves. Each grid's result is kept only when the block gets
/// better (winslowImproves), else its vertices go back. Returns the iterations of
/// the kept grids.
int winslowBlockGrids(std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 4>>& quads,
                      const BlockGrid& grid, const std::vector<QuadPatch>& grids,
                      const std::vector<const ArclengthPolyline*>& slideArcOf, const std::vector<int>& slideCurveOf,
                      const QuadMeshOptions& options) {
  const SmoothingOptions& so = options.smoothing;
  BlockQualityStats before = blockQualityStats(x, quads, grid.firstQuad, grid.quads, so.smoothBelowScaledJacobian);
  int iterations = 0;
  for (const QuadPatch& p : grids) {
    std::vector<Eigen::Vector2d> pts(p.grid.size());
    std::vector<const ArclengthPolyline*> slide(pts.size(), nullptr);
    bool slides = false;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      pts[k] = x[p.grid[k]];
      if ((slide[k] = slideArcOf[p.grid[k]])) slides = true;
    }
    const int it = winslowSmooth(pts, p.M, p.N, so, slides ? slide : std::vector<const ArclengthPolyline*>{});
    std::vector<std::pair<int, Eigen::Vector2d>> saved;
    std::vector<int> slid;
    for (std::size_t k = 0; k < pts.size(); ++k) {
      if (pts[k] == x[p.grid[k]]) continue;
      saved.emplace_back(p.grid[k], x[p.grid[k]]);
      x[p.grid[k]] = pts[k];
      if (slide[k]) slid.push_back(p.grid[k]);
    }
    snapSlidVertices(options, x, slid, slideCurveOf);
    const BlockQualityStats after =
        blockQualityStats(x, quads, grid.firstQuad, grid.quads, so.smoothBelowScaledJacobian);
    if (winslowImproves(before, after)) {
      before = after;
      iterations += it;
    } else {
      for (auto r = saved.rbegin(); r != saved.rend(); ++r) x[r->first] = r->second;
    }
  }
  return iterations;
}

/// Step 4c: the corner-energy smoothing of the whole mesh (smoothByCornerEnergy) over
/// the vertices off the curves, those of the quads within cornerEnergyHoldBand of the
/// minimum and one ring round them held; then the minimum pass round the quads below
/// globalMinBelowScaledJacobian. Kept only when nothing inverts, the minimum does
/// not drop and the mean rises (else every vertex goes back). Returns the L-BFGS
/// iterations of a kept result, 0 otherwise.
int smoothCornersOfWholeMesh(std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 4>>& quads,
                             const std::vector<char>& onCurve, const SmoothingOptions& so) {
  if (so.cornerEnergyIterations <= 0 || quads.empty()) return 0;
  std::vector<double> sj(quads.size());
  double minBefore = 1, sumBefore = 0;
  for (std::size_t q = 0; q < quads.size(); ++q) {
    sj[q] = quadScaledJacobian(x, quads[q]);
    minBefore = std::min(minBefore, sj[q]);
    sumBefore += sj[q];
  }
  if (minBefore <= 0) return 0;
  std::vector<char> hold(x.size(), 0);
  for (std::size_t q = 0; q < quads.size(); ++q)
    if (sj[q] < minBefore + so.cornerEnergyHoldBand)
      for (int v : quads[q]) hold[v] = 1;
  std::vector<char> ring = hold;
  for (const auto& quad : quads)
    if (std::any_of(quad.begin(), quad.end(), [&](int v) { return hold[v] != 0; }))
      for (int v : quad) ring[v] = 1;
  std::vector<int> freeVertices;
  for (std::size_t v = 0; v < x.size(); ++v)
    if (!onCurve[v] && !ring[v]) freeVertices.push_back(static_cast<int>(v));
  if (freeVertices.empty()) return 0;
  const std::vector<Eigen::Vector2d> saved = x;
  const CornerEnergySmoothing r =
      smoothByCornerEnergy(x, quads, freeVertices, so.cornerEnergyIterations, so.cornerEnergyLegFloor);
  if (r.inverted == 0 && so.globalMinBelowScaledJacobian > 0)
    optimiseMinAcrossBlocks(x, quads, onCurve, so.globalMinBelowScaledJacobian, kMinPassRings, so.globalMinSweeps, so);
  double minAfter = 1, sumAfter = 0;
  for (const auto& quad : quads) {
    const double s = quadScaledJacobian(x, quad);
    minAfter = std::min(minAfter, s);
    sumAfter += s;
  }
  if (r.inverted > 0 || minAfter < minBefore || !(sumAfter > sumBefore)) {
    x = saved;
    return 0;
  }
  return r.iterations;
}

/// A block still folded after every smoothing pass (meshWithPatterns).
struct FoldedBlock : std::runtime_error {
  FoldedBlock(const std::string& what, int b, Eigen::Vector2d at) : std::runtime_error(what), block(b), where(at) {}
  int block;
  Eigen::Vector2d where;
};

/// Block b has an inverted quad: a FoldedBlock thrown when options refuse that,
/// else a warning saying where (`when`: after which passes).
void reportFoldedBlock(QuadMesh& mesh, const BlockLayout& layout, int b, const QuadMeshOptions& options,
                       const char* when) {
  const BlockGrid& grid = mesh.blockGrids[b];
  int inverted = 0, worst = grid.firstQuad;
  double worstQ = 1;
  for (int k = grid.firstQuad; k < grid.firstQuad + grid.quads; ++k) {
    const double s = quadScaledJacobian(mesh.vertices, mesh.quads[k]);
    if (s <= 0) ++inverted;
    if (s < worstQ) {
      worstQ = s;
      worst = k;
    }
  }
  Eigen::Vector2d at(0, 0);
  for (int v : mesh.quads[worst]) at += mesh.vertices[v] / 4.0;
  std::ostringstream m;
  m << "quad mesh: block " << b << " (domain " << layout.blocks[b].domain << ", " << grid.corners << " corners, "
    << patternKindName(grid.pattern) << " pattern) has " << inverted << " inverted quad(s) " << when
    << "; worst scaled Jacobian " << worstQ << " at (" << at.x() << ", " << at.y() << ")"
    << (options.smoothing.enabled ? "" : " (smoothing disabled)");
  if (options.refuseInverted) throw FoldedBlock(m.str(), b, at);
  mesh.warnings.push_back(m.str());
}

/// The quad stage with the blocks' patterns as given (conversions of the interval
/// assignment are made in `patterns` too). Throws FoldedBlock for a block left folded.
QuadMesh meshWithPatterns(const BlockLayout& layout, const QuadMeshOptions& options,
                          std::vector<BlockPattern>& patterns) {
  const auto start = Clock::now();
  QuadMesh mesh;

  // 1. Interval assignment.
  auto t = Clock::now();
  IntervalAssignmentOptions io;
  io.size = options.size;
  io.curveSizes = options.curveSizes;
  io.domainSizes = options.domainSizes;
  io.sizeTolerance = options.sizeTolerance;
  io.maxBranchNodes = options.maxBranchNodes;
  io.fixedSegments = options.fixedSegments;
  io.minimumSegments = options.minimumSegments;
  io.curveSegments = options.curveSegments;
  // A graded curve's edges: their share of its count (the curve's fixed count, else
  // its length over its size) as their targets.
  std::vector<int> everyEdge(layout.edges.size(), 1);
  const std::vector<GradedEdge> graded = gradedEdges(layout, everyEdge, options.curveGrading, options.curveStart);
  const bool sized = options.sizeField.active();
  // Points other than uniform on some edge: a graded curve or a size field.
  const bool nonUniform =
      sized || std::any_of(graded.begin(), graded.end(), [](const GradedEdge& g) { return g.graded; });
  // With a size field, every other edge's target is the integral of 1 / size over it.
  std::vector<SizeFieldProfile> profiles(sized ? layout.edges.size() : 0);
  if (sized) {
    io.edgeTargets.assign(layout.edges.size(), 0.0);
    for (std::size_t e = 0; e < layout.edges.size(); ++e) {
      if (graded[e].graded || onFixedCurve(layout, options.curveSegments, static_cast<int>(e))) continue;
      profiles[e] = sizeFieldProfile(layout.edges[e].polyline, options.sizeField);
      io.edgeTargets[e] = std::max(1e-3, profiles[e].total());
    }
  }
  if (nonUniform) {
    io.edgeTargets.resize(layout.edges.size(), 0.0);
    for (std::size_t e = 0; e < layout.edges.size(); ++e) {
      if (!graded[e].graded) continue;
      const int c = layout.edges[e].curve;
      double total = 0;
      if (c < static_cast<int>(options.curveSegments.size()) && options.curveSegments[c] > 0)
        total = options.curveSegments[c];
      else {
        const double h = c < static_cast<int>(options.curveSizes.size()) && options.curveSizes[c] > 0
                             ? options.curveSizes[c]
                             : options.size;
        total = std::max(1.0, graded[e].curveLength / h);
      }
      io.edgeTargets[e] = std::max(1e-3, gradedShare(graded[e], total));
    }
  }
  std::vector<std::string> thinWarnings;
  // 1-2. Interval assignment, then the points on the edges, once, snapped onto the
  // curves. A block whose discretised boundary comes out clockwise or of zero area
  // (a thin curved strip between two nearly parallel lines, the aerofoil's slots:
  // the chords of its two long sides cross) gets more segments on its edges, each
  // chord at most as long as the block is wide, and the counts are solved again.
  IntervalAssignment intervals;
  EdgeDiscretisation disc;
  std::vector<int> leastSegments(layout.edges.size(), 0);
  for (std::size_t e = 0; e < leastSegments.size() && e < options.minimumSegments.size(); ++e)
    leastSegments[e] = options.minimumSegments[e];
  // The caller's kinks when it gave them (the TypeScript front end knows its curves'
  // knots), else each polyline's own (tests and native tools).
  const std::unique_ptr<KnownKinks> knownKinks =
      options.kinkPoints ? std::make_unique<KnownKinks>(*options.kinkPoints) : nullptr;
  std::vector<std::vector<PolylineKink>> edgeKinks(layout.edges.size());
  for (std::size_t e = 0; e < layout.edges.size(); ++e)
    if (layout.edges[e].curve >= 0) edgeKinks[e] = polylineKinks(layout.edges[e].polyline, knownKinks.get());
  // Transitions once: a remesh after a fold (meshBlocks) keeps the patterns chosen.
  if (sized && options.sizeFieldTransitions &&
      std::none_of(patterns.begin(), patterns.end(),
                   [](const BlockPattern& p) { return p.kind == PatternKind::Transition; })) {
    io.minimumSegments = leastSegments;
    // The edges whose targets are the field's: those with a profile (not graded, not
    // on a curve of fixed count), less those whose own count is fixed.
    std::vector<char> fieldEdge(layout.edges.size(), 0);
    for (std::size_t e = 0; e < layout.edges.size(); ++e)
      fieldEdge[e] = !profiles[e].arc.empty() && !(e < options.fixedSegments.size() && options.fixedSegments[e] > 0);
    chooseTransitions(layout, io, fieldEdge, patterns, mesh.patternConversions, thinWarnings);
  }
  for (int round = 0;; ++round) {
    io.minimumSegments = leastSegments;
    std::vector<std::string> conversionWarnings;
    intervals = assignWithPatterns(layout, io, patterns, mesh.patternConversions, conversionWarnings);
    mesh.edgeSegments = intervals.edgeSegments;
    mesh.warnings = conversionWarnings;
    mesh.warnings.insert(mesh.warnings.end(), intervals.warnings.begin(), intervals.warnings.end());
    // A curved edge that balancing left far coarser than its target (its chords would
    // cut across the curve) gets at least its target count and the counts are solved
    // again (the pattern ladder absorbs what that unbalances); refused
    // only when it is still that coarse after the rounds.
    bool coarse = false;
    if (options.maxCoarsening > 0)
      for (std::size_t e = 0; e < layout.edges.size(); ++e) {
        const int n = intervals.edgeSegments[e];
        const double target = intervals.edgeTarget[e];
        if (n <= 0 || target < options.maxCoarsening || n * options.maxCoarsening >= target) continue;
        const auto& p = layout.edges[e].polyline;
        if (layout.edges[e].curve < 0 || layout.edges[e].tangentTurnDeg() <= 20.0) continue;
        if (onFixedCurve(layout, options.curveSegments, static_cast<int>(e))) continue;
        const Eigen::Vector2d mid = p[p.size() / 2];
        std::ostringstream m;
        m << "interval assignment: layout edge " << e << " near (" << mid.x() << ", " << mid.y() << ") gets " << n
          << " segment(s) for " << target << " at the target size: the blocks it bounds cannot balance without quads "
          << target / n << " times the size (more than " << options.maxCoarsening
          << "), and its chords would cut across curve " << layout.edges[e].curve;
        if (round == kThinBlockRounds) throw std::runtime_error(m.str() + "; the layout is refused");
        thinWarnings.push_back(m.str() + ": it gets at least its target count");
        leastSegments[e] =
            std::max(leastSegments[e], std::min(static_cast<int>(std::ceil(target)), kThinBlockMaxSegments));
        coarse = true;
      }
    // An edge along a polyline with kinks needs a point on each (the discretisation
    // pins the nearest to it; a chord across a kink cuts it off: fuzz short_edges-s1-
    // i6667, one segment of 21 h over a kink 0.2 h from it): one segment more than it
    // has kinks, up to its target count.
    for (std::size_t e = 0; e < layout.edges.size(); ++e) {
      const int n = intervals.edgeSegments[e];
      const int kinks = static_cast<int>(edgeKinks[e].size());
      if (n <= 0 || kinks == 0) continue;
      const int need = std::min(kinks + 1, std::max(1, static_cast<int>(std::ceil(intervals.edgeTarget[e]))));
      if (n >= need || leastSegments[e] >= need) continue;
      leastSegments[e] = need;
      coarse = true;
    }
    if (coarse) continue;
    std::vector<std::vector<double>> arcLengths;
    if (nonUniform) {
      std::vector<int> curveTotal(options.curveGrading.size(), 0);
      for (std::size_t e = 0; e < layout.edges.size(); ++e)
        if (graded[e].graded) curveTotal[layout.edges[e].curve] += intervals.edgeSegments[e];
      arcLengths.resize(layout.edges.size());
      for (std::size_t e = 0; e < layout.edges.size(); ++e) {
        if (intervals.edgeSegments[e] <= 0) continue;
        if (graded[e].graded)
          arcLengths[e] = gradedArcLengths(graded[e], intervals.edgeSegments[e], curveTotal[layout.edges[e].curve],
                                           layout.edges[e].length());
        else if (sized && !profiles[e].arc.empty()) {
          // Scaled to the polyline's own length (the profile sums the same pieces).
          arcLengths[e] = equidistributedArcLengths(profiles[e], intervals.edgeSegments[e]);
          arcLengths[e].back() = layout.edges[e].length();
        }
      }
    }
    disc = discretiseEdges(layout, intervals.edgeSegments, options.snapToCurves, knownKinks.get(),
                           nonUniform ? &arcLengths : nullptr);
    std::vector<int> flat;
    for (int b = 0; b < static_cast<int>(layout.blocks.size()); ++b) {
      std::vector<std::vector<int>> sides;
      for (int s = 0; s < static_cast<int>(layout.blocks[b].sides.size()); ++s)
        sides.push_back(blockSideVertices(layout, disc, b, s));
      if (!(signedArea2(disc.points, sides) > 0)) flat.push_back(b);
    }
    if (flat.empty()) break;
    for (int b : flat) {
      const std::vector<Eigen::Vector2d> poly = blockPolygon(layout, layout.blocks[b]);
      const double area = plane::signedArea(poly);
      double perimeter = 0;
      for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) perimeter += (poly[i] - poly[j]).norm();
      std::ostringstream m;
      m << "quad mesh: block " << b << " (domain " << layout.blocks[b].domain << ")";
      // Clockwise as given: a malformed layout (the caller's). Counter-clockwise but
      // still flat once discretised after the rounds: the partition's thin block.
      if (!(area > 0))
        throw std::invalid_argument(m.str() +
                                    " has its corners clockwise or zero area; blocks must be counter-clockwise");
      if (round == kThinBlockRounds)
        throw std::runtime_error(m.str() +
                                 " is a thin strip whose discretised sides cross whatever their counts (width " +
                                 std::to_string(perimeter > 0 ? 2 * area / perimeter : 0) + "): a layout defect");
      const double width = perimeter > 0 ? 2 * std::abs(area) / perimeter : 0;
      for (const BlockSide& side : layout.blocks[b].sides)
        for (int e : side.edges) {
          // Chords of a side bend in by their sagitta c^2 theta / (8 len) on an edge of
          // length len turning by theta; at most half the width keeps the two sides'
          // chords apart: c <= sqrt(4 w len / theta), sqrt(len theta / (4 w)) chords.
          // (Not len / w: for the aerofoil's slot, 0.07 long and 0.0005 wide, that is
          // 143 chords, which the chains of blocks carried across the whole far field:
          // 24,708 quads of mean quality 0.2 instead of 1,400.)
          const double len = layout.edges[e].length();
          const double turn = plane::radians(layout.edges[e].tangentTurnDeg());
          int need = 2 * intervals.edgeSegments[e];
          if (width > 0 && turn > 0)
            need = std::max(need, static_cast<int>(std::ceil(std::sqrt(len * turn / (4 * width)))));
          leastSegments[e] = std::max(leastSegments[e], std::min(need, kThinBlockMaxSegments));
        }
    }
    std::ostringstream m;
    m << "quad mesh: " << flat.size() << " thin block(s) (first: block " << flat.front()
      << ") came out clockwise with the counts of round " << round + 1 << "; their edges get more segments";
    thinWarnings.push_back(m.str());
  }
  mesh.warnings.insert(mesh.warnings.begin(), thinWarnings.begin(), thinWarnings.end());
  mesh.vertices = disc.points;
  mesh.timingsMs.intervals = msSince(t);
  for (std::size_t e = 0; e < layout.edges.size(); ++e) {
    const std::string w = chordDeviation(layout.edges[e], intervals.edgeSegments[e]);
    if (!w.empty()) mesh.warnings.push_back("layout edge " + std::to_string(e) + " " + w);
  }

  // 3. Blocks: Coons patches.
  t = Clock::now();
  const int nBlocks = static_cast<int>(layout.blocks.size());
  std::vector<std::vector<QuadPatch>> patches(nBlocks);  ///< each block's structured (sub-)grids
  std::vector<int> firstNewVertex(nBlocks + 1, 0);
  mesh.blockGrids.resize(nBlocks);
  for (int b = 0; b < nBlocks; ++b) {
    const Block& block = layout.blocks[b];
    BlockGrid& grid = mesh.blockGrids[b];
    grid.block = b;
    grid.domain = block.domain;
    grid.threeSided = block.threeSided();
    grid.pattern = patterns[b].kind;
    grid.corners = patterns[b].corners;
    grid.patternIrregular = patterns[b].irregularVertices();
    std::vector<std::vector<int>> sides;
    for (int s = 0; s < static_cast<int>(block.sides.size()); ++s)
      sides.push_back(blockSideVertices(layout, disc, b, s));
    if (!(signedArea2(mesh.vertices, sides) > 0)) {
      std::ostringstream m;
      m << "quad mesh: block " << b << " (domain " << block.domain
        << ") has its corners clockwise or zero area; blocks must be counter-clockwise";
      throw std::invalid_argument(m.str());
    }
    firstNewVertex[b] = static_cast<int>(mesh.vertices.size());
    grid.firstQuad = static_cast<int>(mesh.quads.size());
    if (patterns[b].kind == PatternKind::Grid) {
      patches[b] = {meshQuadPatch({sides[0], sides[1], sides[2], sides[3]}, mesh.vertices, mesh.quads)};
      grid.size = {patches[b][0].M, patches[b][0].N};
    } else {
      grid.spokes = intervals.spokeSegments[b];
      grid.patternIrregular =
          meshPatternBlock(patterns[b], sides, intervals.patternCounts[b], mesh.vertices, mesh.quads, &patches[b]);
    }
    grid.quads = static_cast<int>(mesh.quads.size()) - grid.firstQuad;
    mesh.quadBlock.insert(mesh.quadBlock.end(), grid.quads, b);
    mesh.quadDomain.insert(mesh.quadDomain.end(), grid.quads, block.domain);
  }
  firstNewVertex[nBlocks] = static_cast<int>(mesh.vertices.size());
  mesh.timingsMs.interpolate = msSince(t);

  // 4. Smoothing where the interpolation folds or is poor, then the inversion check.
  t = Clock::now();
  const SmoothingOptions& so = options.smoothing;
  // The vertices inside a layout edge on a curve that bounds one block side only (a
  // boundary, not an interface of the joint mesh) belong to that block alone: its
  // Winslow smoothing may slide them along the curve.
  const std::vector<int> sideUses = blockSideUses(layout);
  // Per curve edge, its vertices that never slide: those on kinks of the curve, and
  // every vertex of a graded curve (sliding would undo its spacing). Used by every
  // pass that slides (4, 4b, 4d).
  std::vector<std::vector<char>> pinnedOnCurve(layout.edges.size());
  for (std::size_t e = 0; e < layout.edges.size(); ++e)
    pinnedOnCurve[e] = graded[e].graded || sized
                           ? std::vector<char>(disc.edgeVertices[e].size(), 1)
                           : onKinks(layout.edges[e], edgeKinks[e], disc.edgeVertices[e], mesh.vertices);
  std::vector<std::unique_ptr<ArclengthPolyline>> edgeArcs(layout.edges.size());
  std::vector<const ArclengthPolyline*> slideArcOf(mesh.vertices.size(), nullptr);
  std::vector<int> slideCurveOf(mesh.vertices.size(), -1);
  if (so.slideAlongCurves)
    for (std::size_t e = 0; e < layout.edges.size(); ++e) {
      const std::vector<int>& ev = disc.edgeVertices[e];
      if (layout.edges[e].curve < 0 || sideUses[e] != 1 || ev.size() < 3) continue;
      edgeArcs[e] = std::make_unique<ArclengthPolyline>(layout.edges[e].polyline);
      const std::vector<char>& pinned = pinnedOnCurve[e];
      for (std::size_t k = 1; k + 1 < ev.size(); ++k) {
        if (pinned[k]) continue;
        slideArcOf[ev[k]] = edgeArcs[e].get();
        slideCurveOf[ev[k]] = layout.edges[e].curve;
      }
    }
  for (int b = 0; b < nBlocks; ++b) {
    BlockGrid& grid = mesh.blockGrids[b];
    double q = minQuadScaledJacobian(mesh.vertices, mesh.quads, grid.firstQuad, grid.quads);
    grid.minScaledJacobianInterpolated = q;
    if (so.enabled && q < so.smoothBelowScaledJacobian) {
      grid.smoothed = true;
      std::vector<int> freeVertices;
      for (int v = firstNewVertex[b]; v < firstNewVertex[b + 1]; ++v) freeVertices.push_back(v);
      const std::vector<std::array<int, 4>> blockQuads(mesh.quads.begin() + grid.firstQuad,
                                                       mesh.quads.begin() + grid.firstQuad + grid.quads);
      // The untangling and minimum optimisation after Winslow (or without it).
      auto optimise = [&]() {
        BlockSmoothing r;
        r.stats =
            blockQualityStats(mesh.vertices, mesh.quads, grid.firstQuad, grid.quads, so.smoothBelowScaledJacobian);
        if (r.stats.min < so.optimiseBelowScaledJacobian) {
          const PatchUntangling u = untangleThenOptimise(mesh.vertices, blockQuads, freeVertices, so);
          r.moves = u.moves;
          r.barrierUntangled = u.barrierApplied && u.barrierUntangled;
          r.stats =
              blockQualityStats(mesh.vertices, mesh.quads, grid.firstQuad, grid.quads, so.smoothBelowScaledJacobian);
        }
        return r;
      };
      std::vector<int> blockVertices;
      for (const auto& quad : blockQuads) blockVertices.insert(blockVertices.end(), quad.begin(), quad.end());
      std::sort(blockVertices.begin(), blockVertices.end());
      blockVertices.erase(std::unique(blockVertices.begin(), blockVertices.end()), blockVertices.end());
      auto positionsOf = [&]() {
        std::vector<Eigen::Vector2d> x;
        for (int v : blockVertices) x.push_back(mesh.vertices[v]);
        return x;
      };
      auto restore = [&](const std::vector<Eigen::Vector2d>& x) {
        for (std::size_t k = 0; k < blockVertices.size(); ++k) mesh.vertices[blockVertices[k]] = x[k];
      };
      const std::vector<Eigen::Vector2d> interpolated = positionsOf();
      const int iterations =
          winslowBlockGrids(mesh.vertices, mesh.quads, grid, patches[b], slideArcOf, slideCurveOf, options);
      BlockSmoothing chosen = optimise();
      chosen.winslowIterations = iterations;
      // A pattern block's sub-grids are smoothed each with its cuts and spokes fixed,
      // which the optimisation after it may then undo badly (icon soundcloud: 26 quads
      // below 0.3 with it, 5 without): there both are run and the better is kept.
      if (iterations > 0 && grid.pattern != PatternKind::Grid) {
        const std::vector<Eigen::Vector2d> withWinslow = positionsOf();
        restore(interpolated);
        const BlockSmoothing without = optimise();
        if (betterBlock(chosen.stats, without.stats))
          restore(withWinslow);
        else
          chosen = without;
      }
      q = chosen.stats.min;
      grid.winslowIterations = chosen.winslowIterations;
      grid.optimiserMoves = chosen.moves;
      grid.foldoverFreeUntangled = chosen.barrierUntangled;
    }
    grid.minScaledJacobian = q;
  }
  mesh.timingsMs.smoothBlocks = msSince(t);
  Clock::time_point tPart = Clock::now();
  // 4a. A block still folded after its own smoothing had only its interior to move;
  // its sides are often the trouble (a separatrix edge that bends into the block, a
  // corner node placed badly). Untangle again with the vertices off the curves within
  // a few rings of the inverted quads free, block sides and interior layout nodes
  // included (they are shared by the neighbouring blocks' quads, so the mesh stays
  // conforming); the curves stay fixed.
  std::vector<char> onCurve(mesh.vertices.size(), 0);
  for (std::size_t e = 0; e < layout.edges.size(); ++e)
    if (layout.edges[e].curve >= 0)
      for (int v : disc.edgeVertices[e]) onCurve[v] = 1;
  std::vector<int> offCurve;  // what the passes across block sides (4b, 4e) move freely
  for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
    if (!onCurve[v]) offCurve.push_back(static_cast<int>(v));
  if (so.enabled) {
    std::vector<int> folded;
    for (int b = 0; b < nBlocks; ++b)
      if (mesh.blockGrids[b].minScaledJacobian <= 0) folded.push_back(b);
    if (!folded.empty()) {
      const CrossBlockUntangling u = untangleAcrossBlocks(mesh.vertices, mesh.quads, onCurve, so);
      mesh.crossBlockUntangleMoves = u.moves;
      mesh.crossBlockFoldoverFreeRuns = u.foldoverFreeRuns;
      for (BlockGrid& grid : mesh.blockGrids)
        grid.minScaledJacobian = minQuadScaledJacobian(mesh.vertices, mesh.quads, grid.firstQuad, grid.quads);
      int rescued = 0;
      for (int b : folded)
        if (mesh.blockGrids[b].minScaledJacobian > 0) ++rescued;
      if (rescued > 0) {
        std::ostringstream m;
        m << "quad mesh: " << rescued << " block(s) folded after their own smoothing were untangled by moving "
          << u.freeVertices << " vertices of their sides and neighbours (" << u.rings << " rings, " << u.moves
          << " moves)";
        mesh.warnings.push_back(m.str());
      }
    }
  }
  // A block folded at the end of its pattern ladder (nextPatterns has nothing left)
  // is not refused yet: the passes across block sides below move its sides, the
  // worst-quad repair (4d) slides the curve vertices too (icon rust: a ring-lens
  // block whose cross-block untangling, curves fixed, left 4 folds). It is checked
  // again after them.
  std::vector<int> deferredFolds;
  for (int b = 0; b < nBlocks; ++b) {
    if (mesh.blockGrids[b].minScaledJacobian > 0) continue;
    if (so.enabled && options.refuseInverted && nextPatterns(layout, b, patterns[b]).empty()) {
      deferredFolds.push_back(b);
      continue;
    }
    reportFoldedBlock(mesh, layout, b, options, "after smoothing");
  }
  // 4b. Final global smoothing across block sides (never lowers the minimum).
  if (so.enabled && so.globalSweeps > 0) {
    // Layout nodes on curves (boundary corners, line ends) are in their edges' vertex
    // lists and stay. The other vertices of curve edges slide along their edge's
    // polyline (the background boundary, on the curve at its vertices): a grid line
    // may then meet a curve at a better angle than the interpolation gave it
    // (two_domains_shared_curve: the S-shaped interface).
    std::vector<int> freeVertices = offCurve;
    std::vector<const std::vector<Eigen::Vector2d>*> slideAlong;
    std::vector<int> slideCurve(mesh.vertices.size(), -1);
    slideAlong.assign(freeVertices.size(), nullptr);
    if (so.slideAlongCurves)
      for (std::size_t e = 0; e < layout.edges.size(); ++e) {
        const std::vector<int>& ev = disc.edgeVertices[e];
        if (layout.edges[e].curve < 0 || ev.size() < 3) continue;
        const std::vector<char>& pinned = pinnedOnCurve[e];
        for (std::size_t k = 1; k + 1 < ev.size(); ++k) {
          if (pinned[k]) continue;
          freeVertices.push_back(ev[k]);
          slideAlong.push_back(&layout.edges[e].polyline);
          slideCurve[ev[k]] = layout.edges[e].curve;
        }
      }
    // First the minimum, across block sides: the per-block optimiser (step 4) could
    // move only a block's interior, and only below optimiseBelowScaledJacobian; here
    // block sides and the layout nodes off the curves move too, around every quad
    // below globalMinBelowScaledJacobian (gear12: the minimum 0.68 -> 0.79, the
    // multi-hole plate 0.42 -> 0.87). The mean smoothing after it never lowers a
    // local minimum, so it keeps what this pass gained. Only within kMinPassRings
    // rings of those quads, so that neighbours can make room (with one ring the
    // two-domain example's mean fell from 0.980 to 0.977): set up over the whole mesh
    // it cost more than its moves (paper case at 9,000 quads: 12 ms native, against 1).
    if (so.globalMinBelowScaledJacobian > 0)
      mesh.globalMinMoves = optimiseMinAcrossBlocks(mesh.vertices, mesh.quads, onCurve, so.globalMinBelowScaledJacobian,
                                                    kMinPassRings, so.globalMinSweeps, so)
                                .moves;
    const std::vector<Eigen::Vector2d> before = mesh.vertices;
    const PatchOptimisation g = smoothMeanScaledJacobian(mesh.vertices, mesh.quads, freeVertices, so, slideAlong);
    std::vector<int> slid;
    for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
      if (slideCurve[v] >= 0 && mesh.vertices[v] != before[v]) slid.push_back(static_cast<int>(v));
    snapSlidVertices(options, mesh.vertices, slid, slideCurve);
    mesh.slidVertices = static_cast<int>(slid.size());
    // The snap moves a vertex by a chord's sagitta; should it fold a quad (never seen),
    // the smoothing is done again without sliding.
    if (!slid.empty() && minQuadScaledJacobian(mesh.vertices, mesh.quads, 0, mesh.quads.size()) <= 0 &&
        minQuadScaledJacobian(before, mesh.quads, 0, mesh.quads.size()) > 0) {
      mesh.vertices = before;
      freeVertices.resize(freeVertices.size() - std::count_if(slideAlong.begin(), slideAlong.end(),
                                                              [](const auto* p) { return p != nullptr; }));
      smoothMeanScaledJacobian(mesh.vertices, mesh.quads, freeVertices, so);
      mesh.slidVertices = 0;
      mesh.warnings.push_back(
          "quad mesh: snapping the vertices slid along curves folded a quad; smoothed again without sliding");
    }
    mesh.globalSmoothingMoves = g.moves;
    mesh.globalSmoothingSweeps = g.sweeps;
    mesh.timingsMs.smoothAcross = msSince(tPart);
    tPart = Clock::now();
    mesh.cornerEnergyIterations = smoothCornersOfWholeMesh(mesh.vertices, mesh.quads, onCurve, so);
    mesh.timingsMs.smoothCorners = msSince(tPart);
    tPart = Clock::now();
    // 4d. What is still poor, cluster by cluster, the boundary vertices and the
    // separatrix ends on smooth boundaries sliding (sliding_chains.hpp).
    const std::vector<std::vector<char>>& pinned = pinnedOnCurve;
    const SlidingChains chains = so.slideAlongCurves && so.worstQuadRepair.slideSeparatrixEnds
                                     ? slidingChains(layout, disc, sideUses, pinned, mesh.vertices.size())
                                     : SlidingChains{};
    const bool chained = !chains.arcOf.empty();
    mesh.worstQuadRepair = repairWorstQuads(
        mesh.vertices, mesh.quads, onCurve, chained ? chains.arcOf : slideArcOf, so.worstQuadRepair,
        [&](const std::vector<int>& slid, std::vector<Eigen::Vector2d>& x) {
          snapSlidVertices(options, x, slid, chained ? chains.curveOf : slideCurveOf);
        },
        [&](std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 4>>& q, const std::vector<int>& moving,
            const std::vector<const std::vector<Eigen::Vector2d>*>& along) {
          smoothMeanScaledJacobian(x, q, moving, so, along);
        });
    mesh.slidVertices += mesh.worstQuadRepair.slidVertices;
    for (BlockGrid& grid : mesh.blockGrids)
      grid.minScaledJacobian = minQuadScaledJacobian(mesh.vertices, mesh.quads, grid.firstQuad, grid.quads);
    mesh.timingsMs.smoothRepair = msSince(tPart);
  }
  // 4e. A fold the repair left (it moves the worst quads' clusters; on a narrow
  // passage a move may fold a neighbour: fuzz corners-s2-i537, one quad at -0.007):
  // the untangling across block sides once more, from where the smoothing left the
  // mesh, then the mean smoothing (it never lowers a quad's local minimum) over the
  // vertices off the curves.
  bool untangledAgain = false;
  if (so.enabled && std::any_of(deferredFolds.begin(), deferredFolds.end(),
                                [&](int b) { return mesh.blockGrids[b].minScaledJacobian <= 0; })) {
    const CrossBlockUntangling u = untangleAcrossBlocks(mesh.vertices, mesh.quads, onCurve, so);
    mesh.crossBlockUntangleMoves += u.moves;
    mesh.crossBlockFoldoverFreeRuns += u.foldoverFreeRuns;
    if (minQuadScaledJacobian(mesh.vertices, mesh.quads, 0, mesh.quads.size()) > 0)
      smoothMeanScaledJacobian(mesh.vertices, mesh.quads, offCurve, so);
    for (BlockGrid& grid : mesh.blockGrids)
      grid.minScaledJacobian = minQuadScaledJacobian(mesh.vertices, mesh.quads, grid.firstQuad, grid.quads);
    untangledAgain = true;
  }
  for (int b : deferredFolds) {
    if (mesh.blockGrids[b].minScaledJacobian > 0) {
      mesh.warnings.push_back("quad mesh: block " + std::to_string(b) + " (" +
                              patternKindName(mesh.blockGrids[b].pattern) +
                              " pattern), folded after its own smoothing and the untangling across block sides, was "
                              "untangled by the smoothing and the worst-quad repair across block sides" +
                              (untangledAgain ? std::string(" and a second untangling after them") : std::string()));
      continue;
    }
    reportFoldedBlock(mesh, layout, b, options, "after smoothing and the worst-quad repair");
  }
  mesh.timingsMs.smooth = msSince(t);
  for (int b = 0; b < nBlocks; ++b)
    for (const QuadPatch& patch : patches[b]) mesh.structuredGrids.push_back({b, patch.M, patch.N, patch.grid});

  // 5. Curve tags, boundary edges expected by the layout, quality.
  t = Clock::now();
  mesh.vertexCurve.assign(mesh.vertices.size(), -1);
  std::copy(disc.pointCurve.begin(), disc.pointCurve.end(), mesh.vertexCurve.begin());
  std::vector<std::array<int, 2>> expectedBoundary;
  for (std::size_t e = 0; e < layout.edges.size(); ++e) {
    const std::vector<int>& ev = disc.edgeVertices[e];
    if (ev.empty()) continue;
    if (sideUses[e] > 2)
      mesh.warnings.push_back("quad mesh: layout edge " + std::to_string(e) + " bounds " + std::to_string(sideUses[e]) +
                              " block sides (at most 2 expected)");
    for (std::size_t k = 0; k + 1 < ev.size(); ++k) {
      if (sideUses[e] == 1) expectedBoundary.push_back({ev[k], ev[k + 1]});
      if (layout.edges[e].curve >= 0)
        mesh.curveSegments.push_back({{ev[k], ev[k + 1]}, layout.edges[e].curve, static_cast<int>(e)});
    }
  }
  mesh.quality = measureQuadQuality(mesh.vertices, mesh.quads, mesh.quadDomain, expectedBoundary);
  mesh.timingsMs.quality = msSince(t);
  mesh.timingsMs.total = msSince(start);
  return mesh;
}

}  // namespace

QuadMesh meshBlocks(const BlockLayout& layout, const QuadMeshOptions& options) {
  // A block that stays folded whatever the smoothing does is meshed again with the
  // next pattern of its ladder (nextPatterns: a corner cut at the corner nearest the
  // fold, then the ring lens), the counts solved again: another topology puts its
  // irregular vertices elsewhere, often where the face has room for them.
  std::vector<BlockPattern> patterns;
  for (const Block& block : layout.blocks) patterns.push_back(defaultPattern(static_cast<int>(block.corners.size())));
  std::vector<std::string> remeshWarnings;
  for (int remesh = 0;; ++remesh) {
    try {
      QuadMesh mesh = meshWithPatterns(layout, options, patterns);
      mesh.foldRemeshes = remesh;
      mesh.warnings.insert(mesh.warnings.begin(), remeshWarnings.begin(), remeshWarnings.end());
      return mesh;
    } catch (const FoldedBlock& folded) {
      std::vector<BlockPattern> next = nextPatterns(layout, folded.block, patterns[folded.block]);
      if (next.empty() || remesh >= kMaxFoldRemeshes) throw std::runtime_error(folded.what());
      std::size_t pick = 0;  // a corner cut at the corner nearest the fold
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < next.size(); ++i) {
        if (next[i].kind != PatternKind::CornerCut) continue;
        const double d =
            (layout.nodes[layout.blocks[folded.block].corners[next[i].cutCorner]].point - folded.where).norm();
        if (d < nearest) {
          nearest = d;
          pick = i;
        }
      }
      remeshWarnings.push_back(std::string(folded.what()) + "; meshed again as a " + patternKindName(next[pick].kind) +
                               " pattern");
      patterns[folded.block] = next[pick];
    }
  }
}

std::vector<int> curvedEdgesToRefine(const BlockLayout& layout, const QuadMesh& mesh,
                                     const std::vector<int>& curveSegments) {
  std::vector<int> least;
  for (std::size_t e = 0; e < layout.edges.size() && e < mesh.edgeSegments.size(); ++e) {
    if (onFixedCurve(layout, curveSegments, static_cast<int>(e))) continue;
    if (chordDeviation(layout.edges[e], mesh.edgeSegments[e]).empty()) continue;
    if (least.empty()) least.assign(layout.edges.size(), 0);
    least[e] = 2 * mesh.edgeSegments[e];
  }
  return least;
}

}  // namespace crossquad
