// Preconditioned conjugate gradients that also say when the matrix is not positive
// definite: a search direction p with p^T A p <= 0 stops the iteration (as in
// Steihaug's truncated CG). The Newton steps of normalisation.cpp need that test,
// which a direct LDLT gives by its pivots, to know when to shift the Hessian.
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace crossquad {

struct ConjugateGradientResult {
  int iterations = 0;
  double relativeResidual = 0;  ///< |b - A x| / |b| at the end
  bool converged = false;
  bool negativeCurvature = false;  ///< stopped at a direction with p^T A p <= 0
};

/// Solves A x = b from the x given (a start), to |b - A x| <= tolerance |b|.
/// `multiply(v)` returns A v, `precondition(r)` returns M^-1 r (M symmetric
/// positive definite).
template <class Multiply, class Precondition>
ConjugateGradientResult conjugateGradient(const Multiply& multiply, const Precondition& precondition,
                                          const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance,
                                          int maxIterations) {
  ConjugateGradientResult out;
  const double bNorm = b.norm();
  if (bNorm == 0) {
    x.setZero();
    out.converged = true;
    return out;
  }
  Eigen::VectorXd r = b - multiply(x);
  Eigen::VectorXd z = precondition(r);
  Eigen::VectorXd p = z;
  double rz = r.dot(z);
  out.relativeResidual = r.norm() / bNorm;
  for (int it = 0; it < maxIterations; ++it) {
    if (out.relativeResidual <= tolerance) break;
    const Eigen::VectorXd Ap = multiply(p);
    const double curvature = p.dot(Ap);
    if (!(curvature > 0)) {
      out.negativeCurvature = true;
      return out;
    }
    const double alpha = rz / curvature;
    x += alpha * p;
    r -= alpha * Ap;
    ++out.iterations;
    out.relativeResidual = r.norm() / bNorm;
    if (out.relativeResidual <= tolerance) break;
    z = precondition(r);
    const double rzNext = r.dot(z);
    p = z + (rzNext / rz) * p;
    rz = rzNext;
  }
  out.converged = out.relativeResidual <= tolerance;
  return out;
}

}  // namespace crossquad
