// Limited-memory BFGS (Nocedal and Wright, "Numerical optimization", algorithm 7.4,
// the two-loop recursion) with a backtracking Armijo line search. Small on purpose:
// the foldover-free untangler (foldover_free_untangling.hpp) is its only user, its
// objective is smooth and finite everywhere (the regularised barrier), and every
// bound is a count so that a hard case ends, never hangs.
#pragma once

#include <functional>

#include <Eigen/Core>

namespace crossquad {

struct LbfgsOptions {
  int maxIterations = 300;
  int history = 7;  ///< correction pairs kept
  /// Stops when the gradient norm falls below this times its norm at the start.
  double relativeGradientTolerance = 1e-6;
  int lineSearchSteps = 40;  ///< backtracking halvings per iteration
  double armijo = 1e-4;      ///< sufficient decrease constant
  /// Also stops when an iteration lowers the value by less than this times |value|.
  double relativeValueTolerance = 1e-10;
};

struct LbfgsResult {
  int iterations = 0;
  int evaluations = 0;
  double value = 0;
  bool converged = false;  ///< a tolerance was met (not only a count bound)
};

/// f(x, gradient) returns the value at x and writes the gradient (same size as x).
using ValueAndGradient = std::function<double(const Eigen::VectorXd& x, Eigen::VectorXd& gradient)>;

/// Minimises f from x (updated in place). A line search that finds no decrease
/// restarts from steepest descent once, then stops: x is always the best point seen.
LbfgsResult minimiseLbfgs(Eigen::VectorXd& x, const ValueAndGradient& f, const LbfgsOptions& options = {});

}  // namespace crossquad
