// The positive-definiteness test read off an LDLT factorisation, shared by the Newton
// solves (normalisation.cpp) and the check of the coarse operators
// (algebraic_coarsening.cpp).
#pragma once

#include <Eigen/Core>

namespace crossquad {

/// Whether the pivots D of an LDLT factorisation are all positive, relative to the
/// largest (Sylvester: D has the inertia of the matrix, which is then positive
/// definite). True for no pivots; false when one is NaN.
inline bool pivotsPositive(const Eigen::VectorXd& D) {
  return D.size() == 0 || D.minCoeff() > 1e-12 * D.cwiseAbs().maxCoeff();
}

}  // namespace crossquad
