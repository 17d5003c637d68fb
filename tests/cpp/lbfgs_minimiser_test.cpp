// minimiseLbfgs on textbook functions: it must reach the minimiser, within its counts.
#include <gtest/gtest.h>

#include <cmath>

#include "quad/lbfgs_minimiser.hpp"

using namespace crossquad;

TEST(LbfgsMinimiser, ReachesTheRosenbrockMinimum) {
  // f = (1 - x)^2 + 100 (y - x^2)^2, minimum 0 at (1, 1), a curved narrow valley.
  const ValueAndGradient f = [](const Eigen::VectorXd& v, Eigen::VectorXd& g) {
    const double x = v[0], y = v[1];
    g.resize(2);
    g[0] = -2 * (1 - x) - 400 * x * (y - x * x);
    g[1] = 200 * (y - x * x);
    return (1 - x) * (1 - x) + 100 * (y - x * x) * (y - x * x);
  };
  Eigen::VectorXd x(2);
  x << -1.2, 1.0;
  LbfgsOptions o;
  o.relativeGradientTolerance = 1e-10;
  const LbfgsResult r = minimiseLbfgs(x, f, o);
  EXPECT_TRUE(r.converged);
  EXPECT_LE(r.iterations, o.maxIterations);
  EXPECT_NEAR(x[0], 1.0, 1e-5);
  EXPECT_NEAR(x[1], 1.0, 1e-5);
  EXPECT_LT(r.value, 1e-10);
}

TEST(LbfgsMinimiser, StopsAtTheIterationBound) {
  // An ill-conditioned quadratic in 50 unknowns, stopped after 3 iterations: the count
  // is kept, and the value only went down.
  const ValueAndGradient f = [](const Eigen::VectorXd& v, Eigen::VectorXd& g) {
    g.resize(v.size());
    double s = 0;
    for (int i = 0; i < v.size(); ++i) {
      const double w = std::pow(10.0, i % 5);
      g[i] = w * v[i];
      s += 0.5 * w * v[i] * v[i];
    }
    return s;
  };
  Eigen::VectorXd x = Eigen::VectorXd::Ones(50), g;
  const double start = f(x, g);
  LbfgsOptions o;
  o.maxIterations = 3;
  const LbfgsResult r = minimiseLbfgs(x, f, o);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_FALSE(r.converged);
  EXPECT_LT(r.value, start);
  EXPECT_DOUBLE_EQ(r.value, f(x, g));  // x is the point whose value is reported
}
