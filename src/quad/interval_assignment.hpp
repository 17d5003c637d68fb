// Interval assignment (paper section 4; DESIGN.md "Conformity"): an integer number
// of segments n_e >= 1 for every layout edge, such that every block can be meshed as
// a structured grid and the blocks conform, each n_e as close as it can be to its
// target t_e = length_e / h_e.
//
// Constraints, per block, by its pattern (block_pattern.hpp):
//   grid (four sides):  sum(side 0) = sum(side 2),  sum(side 1) = sum(side 3)
//   midpoint (N = 3, 5, 6 sides, meshed as N quad patches around a centre point):
//                N spoke counts w_i >= 1 with  side i = w_{i-1} + w_{i+1};
//                for N = 3 the "triangle primitive" of Mitchell's interval
//                assignment (a + b + c even, each side shorter than the two others
//                together), written with integer spokes so that it stays linear
//   lens, corner cut: a side split into two parts (side = part 0 + part 1), a cut
//                between split points, and the rows of their sub-polygons, each a
//                grid or a midpoint polygon over parts, cuts and whole sides.
// A ring of grid blocks that closes on itself with unequal ends has no solution; the
// quad stage then cuts a corner of one of the conflicting blocks (IntervalInfeasible
// names them) and solves again.
//
// Objective: minimise sum_k (n_k - t_k)^2 over the counts (edges and spokes),
// unweighted, so that a chord of the mesh (edges tied by opposite block sides) takes
// a count close to length / h for the chord as a whole, the mean of its edges'
// targets. (A relative L1 deviation, |n - t| / t, made every chord take the count of
// its SHORTEST edge: coarser than asked.)
//
// Solved exactly: edges tied by plain equalities (opposite sides of one edge each)
// are merged into one class variable first (presolve), then every connected
// component of the remaining constraints is an integer program, solved by branch and
// bound over its LP relaxation (bounded_simplex.hpp). Each class's cost, convex, is
// encoded exactly at the integers by unit pieces around its target (see the .cpp),
// so a branch n <= k or n >= k is only a change of bounds. When every block side is
// one edge nothing remains after the presolve; T-junctions (sides of several edges)
// and three-sided blocks may need a few branches.
#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <vector>

#include "layout/block_layout.hpp"
#include "quad/block_pattern.hpp"

namespace crossquad {

struct IntervalAssignmentOptions {
  double size = 0;                  ///< global target edge length (> 0)
  std::vector<double> curveSizes;   ///< by input curve index; 0 or absent = unset
  std::vector<double> domainSizes;  ///< by domain index; 0 or absent = unset
  /// An edge whose count misses its target by more than this fraction of the target
  /// (and by more than one segment) is reported in the warnings.
  double sizeTolerance = 0.3;
  int maxBranchNodes = 20000;  ///< per component; past it, the best balanced solution + a warning
  /// A boundary or interface edge gets at least as many segments as its tangent
  /// turn divided by this (degrees), so curved boundaries stay resolved at coarse
  /// sizes (20 degrees: a circle gets at least 18 segments; the limit the background
  /// triangulation samples curves with, so the quad mesh's area error stays within
  /// the same chord bound; 30 let balancing coarsen a hole below it, fuzz thin-s1-i5036).
  /// 0 disables it.
  double maxTurnPerSegmentDeg = 20.0;
  /// By layout edge: a segment count the edge must keep exactly (0 or absent: free).
  std::vector<int> fixedSegments;
  /// By layout edge: a least segment count beside the turn bound (0 or absent: none).
  std::vector<int> minimumSegments;
  /// By input curve: the segments the whole curve must get, over all its layout edges
  /// (0 or absent: free). A row sum(edges of the curve) = N; the turn bound and the
  /// least counts do not apply to those edges (the user's count wins). The rows of the
  /// blocks are homogeneous and these are not, so a fixed count can make the solve
  /// infeasible (an odd total round a domain, opposite sides that conflict):
  /// IntervalInfeasible then names the curves as "curve #c".
  std::vector<int> curveSegments;
  /// By layout edge: a target count that replaces length / size (0 or absent: by
  /// size); a graded curve's edges get their share of its count (curve_grading.hpp).
  std::vector<double> edgeTargets;
};

/// Whether layout edge `e` lies on a curve with a fixed segment count.
bool onFixedCurve(const BlockLayout& layout, const std::vector<int>& curveSegments, int e);

struct IntervalAssignment {
  std::vector<int> edgeSegments;   ///< per layout edge, >= 1 (0 for an edge no block uses)
  std::vector<double> edgeTarget;  ///< per layout edge: length / size
  std::vector<double> edgeSize;    ///< per layout edge: the size it was asked to have
  /// Per block: the spoke counts {s_a, s_b, s_c} of a three-sided midpoint block
  /// (spoke i runs from the centre to the split point of side i), else {0, 0, 0}.
  std::vector<std::array<int, 3>> spokeSegments;
  /// Per block: the counts of its pattern's variables (block_pattern.hpp), in order.
  std::vector<std::vector<int>> patternCounts;
  double objective = 0;  ///< sum of (n_k - t_k)^2 over edges and spokes
  int components = 0;    ///< independent integer programs solved
  int branchNodes = 0;   ///< LP relaxations solved, all components
  std::vector<std::string> warnings;
};

/// Side totals of block `block` under `segments` (as many as the block's sides).
std::vector<int> blockSideTotals(const BlockLayout& layout, int block, const std::vector<int>& segments);

/// No balanced assignment exists: `blocks` is a smallest set found whose constraints
/// conflict (a deletion filter), what a caller changes to make it feasible.
struct IntervalInfeasible : std::runtime_error {
  IntervalInfeasible(const std::string& what, std::vector<int> conflict)
      : std::runtime_error(what), blocks(std::move(conflict)) {}
  std::vector<int> blocks;
};

/// `patterns`: one per block (empty: defaultPattern of each block's corner count).
/// Throws std::invalid_argument for a size <= 0 or a malformed block (no sides, an
/// edge index out of range, a corner count without a pattern), IntervalInfeasible
/// naming the blocks when no balanced assignment with every count >= 1 exists, and
/// std::runtime_error when the branch and bound cannot decide.
IntervalAssignment assignIntervals(const BlockLayout& layout, const IntervalAssignmentOptions& options,
                                   const std::vector<BlockPattern>& patterns = {});

}  // namespace crossquad
