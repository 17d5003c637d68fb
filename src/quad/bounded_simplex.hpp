// A small dense linear-programming solver: the primal simplex method with bounded
// variables (two phases), for the LP relaxations of the interval assignment
// (interval_assignment.hpp). Problems there have a few hundred columns at most per
// connected component, so a dense tableau is simple and fast enough.
//
//   minimise c^T x  subject to  A x (<=, =, >=) b  and  lower <= x <= upper
//
// Every lower bound must be finite; an upper bound may be +infinity. Degenerate
// cycling is prevented by switching from Dantzig's rule to Bland's rule after a run
// of degenerate pivots.
#pragma once

#include <limits>
#include <vector>

namespace crossquad {

enum class RowSense { LessEqual, Equal, GreaterEqual };
enum class LpStatus { Optimal, Infeasible, Unbounded, IterationLimit };

struct LinearProgram {
  int columns = 0;
  std::vector<double> cost;                               ///< columns entries
  std::vector<double> lower, upper;                       ///< columns entries; upper may be +inf
  std::vector<std::vector<std::pair<int, double>>> rows;  ///< sparse rows: (column, coefficient)
  std::vector<RowSense> sense;                            ///< one per row
  std::vector<double> rhs;                                ///< one per row
  static constexpr double infinity = std::numeric_limits<double>::infinity();
};

struct LpOptions {
  double tolerance = 1e-9;     ///< pivot, reduced-cost and feasibility tolerance
  int maxIterations = 100000;  ///< pivots and bound flips, both phases
};

struct LpResult {
  LpStatus status = LpStatus::Infeasible;
  std::vector<double> x;  ///< columns entries when Optimal
  double objective = 0;
  int iterations = 0;
};

LpResult solveLinearProgram(const LinearProgram& lp, const LpOptions& options = {});

}  // namespace crossquad
