#include "quad/lbfgs_minimiser.hpp"

#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

namespace crossquad {

namespace {

struct CorrectionPair {
  Eigen::VectorXd s, y;  ///< step and change of gradient
  double rho = 0;        ///< 1 / (y . s)
};

/// The two-loop recursion: -H g for the inverse Hessian approximation H of the pairs.
Eigen::VectorXd descentDirection(const Eigen::VectorXd& g, const std::deque<CorrectionPair>& pairs) {
  Eigen::VectorXd q = g;
  std::vector<double> alpha(pairs.size());
  for (std::size_t k = pairs.size(); k-- > 0;) {
    alpha[k] = pairs[k].rho * pairs[k].s.dot(q);
    q -= alpha[k] * pairs[k].y;
  }
  if (!pairs.empty()) {
    const CorrectionPair& last = pairs.back();
    q *= last.s.dot(last.y) / last.y.squaredNorm();  // the usual initial scaling gamma I
  }
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const double beta = pairs[k].rho * pairs[k].y.dot(q);
    q += (alpha[k] - beta) * pairs[k].s;
  }
  return -q;
}

}  // namespace

LbfgsResult minimiseLbfgs(Eigen::VectorXd& x, const ValueAndGradient& f, const LbfgsOptions& options) {
  LbfgsResult result;
  Eigen::VectorXd g(x.size()), gNew(x.size());
  double value = f(x, g);
  result.evaluations = 1;
  result.value = value;
  if (x.size() == 0 || !std::isfinite(value)) return result;
  const double gradientStop = options.relativeGradientTolerance * g.norm();
  std::deque<CorrectionPair> pairs;
  bool restarted = false;
  for (int it = 0; it < options.maxIterations; ++it) {
    if (g.norm() <= gradientStop || g.norm() == 0) {
      result.converged = true;
      break;
    }
    Eigen::VectorXd d = descentDirection(g, pairs);
    double slope = g.dot(d);
    if (!(slope < 0)) {  // not a descent direction: forget the curvature pairs
      pairs.clear();
      d = -g;
      slope = -g.squaredNorm();
    }
    // Without curvature information the first step is one unit of length in x.
    double t = pairs.empty() ? std::min(1.0, 1.0 / d.norm()) : 1.0;
    bool accepted = false;
    Eigen::VectorXd xNew;
    double valueNew = value;
    for (int ls = 0; ls < options.lineSearchSteps; ++ls, t *= 0.5) {
      xNew = x + t * d;
      valueNew = f(xNew, gNew);
      ++result.evaluations;
      if (std::isfinite(valueNew) && valueNew <= value + options.armijo * t * slope) {
        accepted = true;
        break;
      }
    }
    result.iterations = it + 1;
    if (!accepted) {
      if (restarted || pairs.empty()) break;
      pairs.clear();  // one restart from steepest descent
      restarted = true;
      continue;
    }
    restarted = false;
    CorrectionPair pair{xNew - x, gNew - g, 0};
    const double sy = pair.s.dot(pair.y);
    if (sy > 1e-12 * pair.s.norm() * pair.y.norm()) {  // keep H positive definite
      pair.rho = 1.0 / sy;
      pairs.push_back(std::move(pair));
      if (static_cast<int>(pairs.size()) > options.history) pairs.pop_front();
    }
    const bool stalled = value - valueNew <= options.relativeValueTolerance * std::abs(value);
    x = xNew;
    g = gNew;
    value = valueNew;
    if (stalled) {
      result.converged = true;
      break;
    }
  }
  result.value = value;
  return result;
}

}  // namespace crossquad
