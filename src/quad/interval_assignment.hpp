// Interval assignment (paper section 4; DESIGN.md "Conformity"): an integer number
// of segments n_e >= 1 for every layout edge, such that every block can be meshed as
// a structured grid and the blocks conform, each n_e as close as it can be to its
// target t_e = length_e / h_e.
//
// Constraints, per block:
//   four-sided:  sum(side 0) = sum(side 2),  sum(side 1) = sum(side 3)
//   three-sided (sides a, b, c, meshed as three quad patches around a centre point,
//   three_sided_block.hpp): three spoke counts s_a, s_b, s_c >= 1 with
//                a = s_b + s_c,  b = s_c + s_a,  c = s_a + s_b
//   which is the "triangle primitive" of Mitchell's interval assignment (a + b + c
//   even, each side shorter than the two others together), written with integer
//   spokes so that it stays linear.
//
// Objective: minimise sum_e w_e g_e(n_e) with g_e the piecewise-linear interpolation
// at the integers of |n - t_e| (convex, exact at every integer) and w_e = 1 / max(t_e, 1)
// (a relative deviation, so a short edge is not sacrificed to a long one). Spokes
// count as edges with the estimated spoke length as target.
//
// Solved exactly: every connected component of the constraint graph is an integer
// program, solved by branch and bound over its LP relaxation (bounded_simplex.hpp).
// Each g_e is encoded by three bounded columns (see the .cpp), so a branch n_e <= k
// or n_e >= k is only a change of bounds. When every block side is one edge the
// constraint matrix is a network matrix and the first relaxation is already
// integral; T-junctions (sides of several edges) may need a few branches.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "layout/block_layout.hpp"

namespace crossquad {

struct IntervalAssignmentOptions {
  double size = 0;                  ///< global target edge length (> 0)
  std::vector<double> curveSizes;   ///< by input curve index; 0 or absent = unset
  std::vector<double> domainSizes;  ///< by domain index; 0 or absent = unset
  /// An edge whose count misses its target by more than this fraction of the target
  /// (and by more than one segment) is reported in the warnings.
  double sizeTolerance = 0.3;
  int maxBranchNodes = 20000;  ///< per component; past it, the best balanced solution + a warning
};

struct IntervalAssignment {
  std::vector<int> edgeSegments;   ///< per layout edge, >= 1 (0 for an edge no block uses)
  std::vector<double> edgeTarget;  ///< per layout edge: length / size
  std::vector<double> edgeSize;    ///< per layout edge: the size it was asked to have
  /// Per block: the spoke counts {s_a, s_b, s_c} of a three-sided block (spoke i
  /// runs from the centre to the split point of side i), {0, 0, 0} for four sides.
  std::vector<std::array<int, 3>> spokeSegments;
  double objective = 0;  ///< sum of w_e g_e(n_e)
  int components = 0;    ///< independent integer programs solved
  int branchNodes = 0;   ///< LP relaxations solved, all components
  std::vector<std::string> warnings;
};

/// Side totals of block `block` under `segments` (as many as the block's sides).
std::vector<int> blockSideTotals(const BlockLayout& layout, int block, const std::vector<int>& segments);

/// Throws std::invalid_argument for a size <= 0 or a malformed block (no sides, an
/// edge index out of range) and std::runtime_error naming the blocks when no
/// balanced assignment with every count >= 1 exists.
IntervalAssignment assignIntervals(const BlockLayout& layout, const IntervalAssignmentOptions& options);

}  // namespace crossquad
