#include "quad/bounded_simplex.hpp"

#include <cmath>
#include <stdexcept>

namespace crossquad {
namespace {

enum class VarState : unsigned char { Basic, AtLower, AtUpper };

// Dense tableau over the shifted variables y = x - lower, 0 <= y <= span, each row
// an equality after adding a slack (inequalities) and an artificial (phase 1).
struct Tableau {
  int m = 0, n = 0;             // rows, all variables
  std::vector<double> t;        // m by n, row major: B^-1 A
  std::vector<double> beta;     // values of the basic variables
  std::vector<double> span;     // upper bound of each shifted variable
  std::vector<double> reduced;  // reduced costs of the current phase
  std::vector<int> basis;       // basic variable of each row
  std::vector<VarState> state;
  double& at(int i, int j) { return t[static_cast<std::size_t>(i) * n + j]; }

  double value(int j) const {
    if (state[j] == VarState::AtUpper) return span[j];
    return 0;  // basic values are read from beta
  }

  void pricing(const std::vector<double>& cost) {
    reduced = cost;
    for (int i = 0; i < m; ++i) {
      const double cb = cost[basis[i]];
      if (cb == 0) continue;
      const double* row = &t[static_cast<std::size_t>(i) * n];
      for (int j = 0; j < n; ++j) reduced[j] -= cb * row[j];
    }
  }

  void pivot(int r, int j) {
    double* pr = &t[static_cast<std::size_t>(r) * n];
    const double inv = 1.0 / pr[j];
    for (int k = 0; k < n; ++k) pr[k] *= inv;
    pr[j] = 1.0;
    for (int i = 0; i < m; ++i) {
      if (i == r) continue;
      double* pi = &t[static_cast<std::size_t>(i) * n];
      const double f = pi[j];
      if (f == 0) continue;
      for (int k = 0; k < n; ++k) pi[k] -= f * pr[k];
      pi[j] = 0.0;
    }
    const double f = reduced[j];
    if (f != 0) {
      for (int k = 0; k < n; ++k) reduced[k] -= f * pr[k];
      reduced[j] = 0.0;
    }
    basis[r] = j;
    state[j] = VarState::Basic;
  }

  // One simplex phase on the current reduced costs. Returns Optimal, Unbounded or
  // IterationLimit.
  LpStatus run(const LpOptions& options, int& iterations, int firstFrozen) {
    const double tol = options.tolerance;
    int degenerateRun = 0;
    while (true) {
      if (iterations >= options.maxIterations) return LpStatus::IterationLimit;
      const bool bland = degenerateRun > 50;
      int enter = -1;
      double best = 0;
      for (int j = 0; j < n; ++j) {
        if (state[j] == VarState::Basic || j >= firstFrozen || span[j] <= 0) continue;
        const double d = reduced[j];
        const bool eligible = (state[j] == VarState::AtLower && d < -tol) || (state[j] == VarState::AtUpper && d > tol);
        if (!eligible) continue;
        if (bland) {
          enter = j;
          break;
        }
        if (std::abs(d) > best) {
          best = std::abs(d);
          enter = j;
        }
      }
      if (enter < 0) return LpStatus::Optimal;
      const double dir = state[enter] == VarState::AtLower ? 1.0 : -1.0;

      double theta = span[enter];  // a bound flip of the entering variable
      int leave = -1;
      double leaveAlpha = 0;
      for (int i = 0; i < m; ++i) {
        const double alpha = at(i, enter) * dir;  // basic i changes by -alpha * theta
        double limit;
        if (alpha > tol) {
          limit = beta[i] / alpha;
        } else if (alpha < -tol && std::isfinite(span[basis[i]])) {
          limit = (span[basis[i]] - beta[i]) / -alpha;
        } else {
          continue;
        }
        if (limit < 0) limit = 0;
        const bool tieBetter = leave >= 0 && limit <= theta + tol &&
                               (bland ? basis[i] < basis[leave] : std::abs(alpha) > std::abs(leaveAlpha));
        if (limit < theta - tol || tieBetter) {
          theta = std::min(theta, limit);
          leave = i;
          leaveAlpha = alpha;
        }
      }
      if (!std::isfinite(theta)) return LpStatus::Unbounded;
      ++iterations;
      degenerateRun = theta <= tol ? degenerateRun + 1 : 0;
      for (int i = 0; i < m; ++i) beta[i] -= at(i, enter) * dir * theta;
      if (leave < 0) {  // bound flip, no basis change
        state[enter] = state[enter] == VarState::AtLower ? VarState::AtUpper : VarState::AtLower;
        continue;
      }
      const int out = basis[leave];
      const double enteringValue = dir > 0 ? theta : span[enter] - theta;
      pivot(leave, enter);
      beta[leave] = enteringValue;
      state[out] = leaveAlpha > 0 ? VarState::AtLower : VarState::AtUpper;
    }
  }
};

}  // namespace

LpResult solveLinearProgram(const LinearProgram& lp, const LpOptions& options) {
  const int nx = lp.columns;
  const int m = static_cast<int>(lp.rows.size());
  if (static_cast<int>(lp.cost.size()) != nx || static_cast<int>(lp.lower.size()) != nx ||
      static_cast<int>(lp.upper.size()) != nx || static_cast<int>(lp.sense.size()) != m ||
      static_cast<int>(lp.rhs.size()) != m)
    throw std::invalid_argument("solveLinearProgram: inconsistent sizes");
  LpResult result;
  for (int j = 0; j < nx; ++j) {
    if (!std::isfinite(lp.lower[j])) throw std::invalid_argument("solveLinearProgram: infinite lower bound");
    if (lp.upper[j] < lp.lower[j] - options.tolerance) return result;  // empty box: infeasible
  }

  int slacks = 0;
  for (RowSense s : lp.sense) slacks += s != RowSense::Equal;
  Tableau tab;
  tab.m = m;
  tab.n = nx + slacks + m;
  const int firstArtificial = nx + slacks;
  tab.t.assign(static_cast<std::size_t>(m) * tab.n, 0.0);
  tab.beta.assign(m, 0.0);
  tab.span.assign(tab.n, LinearProgram::infinity);
  tab.state.assign(tab.n, VarState::AtLower);
  tab.basis.resize(m);
  for (int j = 0; j < nx; ++j) tab.span[j] = std::max(0.0, lp.upper[j] - lp.lower[j]);

  int slack = nx;
  for (int i = 0; i < m; ++i) {
    double b = lp.rhs[i];
    for (auto [j, a] : lp.rows[i]) {
      tab.at(i, j) += a;
      b -= a * lp.lower[j];
    }
    if (lp.sense[i] != RowSense::Equal) tab.at(i, slack++) = lp.sense[i] == RowSense::LessEqual ? 1.0 : -1.0;
    if (b < 0) {
      for (int j = 0; j < firstArtificial; ++j) tab.at(i, j) = -tab.at(i, j);
      b = -b;
    }
    tab.at(i, firstArtificial + i) = 1.0;
    tab.basis[i] = firstArtificial + i;
    tab.state[firstArtificial + i] = VarState::Basic;
    tab.beta[i] = b;
  }

  // Phase 1: minimise the sum of the artificials.
  std::vector<double> cost(tab.n, 0.0);
  for (int i = 0; i < m; ++i) cost[firstArtificial + i] = 1.0;
  tab.pricing(cost);
  LpStatus status = tab.run(options, result.iterations, tab.n);
  if (status == LpStatus::IterationLimit) {
    result.status = status;
    return result;
  }
  double infeasibility = 0, scale = 1;
  for (int i = 0; i < m; ++i) {
    if (tab.basis[i] >= firstArtificial) infeasibility += tab.beta[i];
    scale = std::max(scale, std::abs(lp.rhs[i]));
  }
  if (infeasibility > 1e-7 * scale) {
    result.status = LpStatus::Infeasible;
    return result;
  }
  // Drive the artificials left in the basis (at zero) out where the row allows it.
  for (int i = 0; i < m; ++i) {
    if (tab.basis[i] < firstArtificial) continue;
    for (int j = 0; j < firstArtificial; ++j) {
      if (tab.state[j] == VarState::Basic || std::abs(tab.at(i, j)) <= 1e-7) continue;
      const double v = tab.value(j);
      tab.pivot(i, j);
      tab.beta[i] = v;
      break;
    }
  }
  for (int i = 0; i < m; ++i) {
    tab.span[firstArtificial + i] = 0.0;  // artificials are fixed at zero from now on
    if (tab.basis[i] >= firstArtificial) tab.beta[i] = 0.0;
  }

  // Phase 2: the real objective, artificials frozen.
  std::fill(cost.begin(), cost.end(), 0.0);
  for (int j = 0; j < nx; ++j) cost[j] = lp.cost[j];
  tab.pricing(cost);
  status = tab.run(options, result.iterations, firstArtificial);
  result.status = status;
  if (status != LpStatus::Optimal) return result;

  std::vector<double> y(tab.n, 0.0);
  for (int j = 0; j < tab.n; ++j) y[j] = tab.value(j);
  for (int i = 0; i < m; ++i) y[tab.basis[i]] = tab.beta[i];
  result.x.resize(nx);
  result.objective = 0;
  for (int j = 0; j < nx; ++j) {
    result.x[j] = lp.lower[j] + y[j];
    result.objective += lp.cost[j] * result.x[j];
  }
  return result;
}

}  // namespace crossquad
