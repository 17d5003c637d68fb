// The linear step (paper section 2.3): the P1 Laplace problem with the Dirichlet
// values of boundary_conditions, i.e. the minimiser of J (eq. 3) without the norm
// constraint. Both components share the matrix, so one factorisation (or one
// preconditioner) serves the two right-hand sides.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "field/boundary_conditions.hpp"

namespace crossquad {

/// How the SPD reduced system K_FF x = b is solved.
enum class LinearSolver {
  /// Sparse Cholesky (Eigen::SimplicialLDLT, AMD ordering). The default: measured
  /// faster than IC-preconditioned CG for the two right-hand sides at every size in
  /// bench/native/field_bench.cpp, and the normalisation reuses its pattern.
  SimplicialLDLT,
  /// Conjugate gradients with an incomplete Cholesky preconditioner (the paper's
  /// choice, section 2.3).
  ConjugateGradient,
};

const char* linearSolverName(LinearSolver s);

/// The free (non-Dirichlet) unknowns and the matrix restricted to them.
struct ReducedSystem {
  std::vector<int> freeVertices;  ///< free index -> vertex
  std::vector<int> freeIndex;     ///< vertex -> free index, -1 for a Dirichlet vertex
  Eigen::SparseMatrix<double> Kff;  ///< f by f, symmetric positive definite
  Eigen::MatrixX2d rhs;             ///< f by 2: -K_FD u_D (eq. 5's right-hand side)
};

ReducedSystem reduceToFreeVertices(const Eigen::SparseMatrix<double>& K,
                                   const BoundaryConditions& bc);

struct LinearFieldOptions {
  LinearSolver solver = LinearSolver::SimplicialLDLT;
  double cgTolerance = 1e-12;  ///< relative residual, ConjugateGradient only
  int cgMaxIterations = 10000;
};

struct LinearFieldResult {
  Eigen::MatrixX2d field;  ///< n by 2, Dirichlet values on constrained vertices
  int cgIterations = 0;    ///< summed over both components (CG only)
};

/// Throws std::runtime_error("cross field: ...") if the solve fails or gives NaN.
LinearFieldResult linearField(const ReducedSystem& system, const BoundaryConditions& bc,
                              const LinearFieldOptions& options = {});

/// u^T K u summed over both components: the P1 Dirichlet energy J.
double dirichletEnergy(const Eigen::SparseMatrix<double>& K, const Eigen::MatrixX2d& u);

}  // namespace crossquad
