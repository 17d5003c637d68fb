// The linear step (paper section 2.3): the P1 Laplace problem with the Dirichlet
// values of boundary_conditions, i.e. the minimiser of J (eq. 3) without the norm
// constraint. Both components share the matrix, so one factorisation (or one
// preconditioner) serves the two right-hand sides.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include "field/algebraic_coarsening.hpp"
#include "field/boundary_conditions.hpp"
#include "field/multigrid_preconditioner.hpp"

namespace crossquad {

/// How the SPD reduced system K_FF x = b is solved.
enum class LinearSolver {
  /// The default: SimplicialLDLT up to LinearFieldOptions::iterativeAboveNonZeros
  /// non-zeros of K_FF, Multigrid above.
  Auto,
  /// Sparse Cholesky (Eigen::SimplicialLDLT, AMD ordering). Measured faster than
  /// IC-preconditioned CG for the two right-hand sides at every size, and faster than
  /// CG + multigrid below about 40,000 unknowns (bench/native/field_bench.cpp).
  SimplicialLDLT,
  /// Conjugate gradients with an incomplete Cholesky preconditioner (the paper's
  /// choice, section 2.3).
  ConjugateGradient,
  /// Conjugate gradients preconditioned by an algebraic multigrid V-cycle
  /// (multigrid_preconditioner.hpp): about 13 iterations per component whatever the
  /// size, where the factorisation grows like n^1.4-1.8.
  Multigrid,
};

const char* linearSolverName(LinearSolver s);

/// The free (non-Dirichlet) unknowns and the matrix restricted to them.
struct ReducedSystem {
  std::vector<int> freeVertices;    ///< free index -> vertex
  std::vector<int> freeIndex;       ///< vertex -> free index, -1 for a Dirichlet vertex
  Eigen::SparseMatrix<double> Kff;  ///< f by f, symmetric positive definite
  Eigen::MatrixX2d rhs;             ///< f by 2: -K_FD u_D (eq. 5's right-hand side)
};

ReducedSystem reduceToFreeVertices(const Eigen::SparseMatrix<double>& K, const BoundaryConditions& bc);

struct LinearFieldOptions {
  LinearSolver solver = LinearSolver::Auto;
  long iterativeAboveNonZeros = kIterativeAboveNonZeros;  ///< Auto's switch
  double cgTolerance = 1e-12;                             ///< relative residual, ConjugateGradient and Multigrid
  int cgMaxIterations = 10000;
};

struct LinearFieldResult {
  Eigen::MatrixX2d field;                              ///< n by 2, Dirichlet values on constrained vertices
  int cgIterations = 0;                                ///< summed over both components (CG only)
  LinearSolver solver = LinearSolver::SimplicialLDLT;  ///< the one used (Auto resolved)
};

/// The solver `options` ask for on K_FF (Auto resolved).
LinearSolver chosenLinearSolver(const LinearFieldOptions& options, const Eigen::SparseMatrix<double>& Kff);

/// Throws std::runtime_error("cross field: ...") if the solve fails or gives NaN.
/// `hierarchy`: the levels below system.Kff for Multigrid (built here when null).
LinearFieldResult linearField(const ReducedSystem& system, const BoundaryConditions& bc,
                              const LinearFieldOptions& options = {},
                              const std::vector<CoarseLevel>* hierarchy = nullptr);

/// u^T K u summed over both components: the P1 Dirichlet energy J.
double dirichletEnergy(const Eigen::SparseMatrix<double>& K, const Eigen::MatrixX2d& u);

}  // namespace crossquad
