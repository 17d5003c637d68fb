#include "quad/lbfgs_minimiser.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace crossquad {

namespace {

/// The last `history` correction pairs (step s, change of gradient y, 1 / (y . s);
/// with none, steepest descent) in storage allocated once: the whole-mesh smoothing
/// runs on 20,000 unknowns and more, where a vector allocated per iteration is a fresh
/// mapping of pages each time.
class CorrectionPairs {
 public:
  CorrectionPairs(int history, Eigen::Index n)
      : s_(history, Eigen::VectorXd(n)), y_(history, Eigen::VectorXd(n)), rho_(history), alpha_(history) {}

  int size() const { return count_; }
  void clear() { count_ = 0; }
  /// Keeps s and y when y . s > 0 (H stays positive definite), the oldest pair dropped.
  void push(const Eigen::VectorXd& s, const Eigen::VectorXd& y) {
    const double sy = s.dot(y);
    if (capacity() == 0 || !(sy > 1e-12 * s.norm() * y.norm())) return;
    const int slot = (first_ + count_) % capacity();
    if (count_ == capacity())
      first_ = (first_ + 1) % capacity();
    else
      ++count_;
    s_[slot] = s;
    y_[slot] = y;
    rho_[slot] = 1.0 / sy;
  }

  /// The two-loop recursion: d = -H g for the inverse Hessian approximation H.
  void descentDirection(const Eigen::VectorXd& g, Eigen::VectorXd& d) {
    d = g;
    for (int k = count_; k-- > 0;) {
      const int j = slot(k);
      alpha_[j] = rho_[j] * s_[j].dot(d);
      d -= alpha_[j] * y_[j];
    }
    if (count_ > 0) {
      const int last = slot(count_ - 1);
      d *= s_[last].dot(y_[last]) / y_[last].squaredNorm();  // the usual initial scaling gamma I
    }
    for (int k = 0; k < count_; ++k) {
      const int j = slot(k);
      const double beta = rho_[j] * y_[j].dot(d);
      d += (alpha_[j] - beta) * s_[j];
    }
    d = -d;
  }

 private:
  int capacity() const { return static_cast<int>(rho_.size()); }
  int slot(int k) const { return (first_ + k) % capacity(); }

  // Vectors of their own, not the columns of one matrix: a column's alignment would
  // change how Eigen sums a dot product, and with it the last bits of every step.
  std::vector<Eigen::VectorXd> s_, y_;
  std::vector<double> rho_, alpha_;
  int first_ = 0, count_ = 0;
};

}  // namespace

LbfgsResult minimiseLbfgs(Eigen::VectorXd& x, const ValueAndGradient& f, const LbfgsOptions& options) {
  LbfgsResult result;
  Eigen::VectorXd g(x.size()), gNew(x.size());
  double value = f(x, g);
  result.evaluations = 1;
  result.value = value;
  if (x.size() == 0 || !std::isfinite(value)) return result;
  const double gradientStop = options.relativeGradientTolerance * g.norm();
  CorrectionPairs pairs(std::max(0, options.history), x.size());
  Eigen::VectorXd d(x.size()), xNew(x.size()), step(x.size()), gradientChange(x.size());
  bool restarted = false;
  for (int it = 0; it < options.maxIterations; ++it) {
    if (g.norm() <= gradientStop || g.norm() == 0) {
      result.converged = true;
      break;
    }
    pairs.descentDirection(g, d);
    double slope = g.dot(d);
    if (!(slope < 0)) {  // not a descent direction: forget the curvature pairs
      pairs.clear();
      d = -g;
      slope = -g.squaredNorm();
    }
    // Without curvature information the first step is one unit of length in x.
    double t = pairs.size() == 0 ? std::min(1.0, 1.0 / d.norm()) : 1.0;
    bool accepted = false;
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
      if (restarted || pairs.size() == 0) break;
      pairs.clear();  // one restart from steepest descent
      restarted = true;
      continue;
    }
    restarted = false;
    step = xNew - x;
    gradientChange = gNew - g;
    pairs.push(step, gradientChange);
    const bool stalled = value - valueNew <= options.relativeValueTolerance * std::abs(value);
    x.swap(xNew);
    g.swap(gNew);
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
