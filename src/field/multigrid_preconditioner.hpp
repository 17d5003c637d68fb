// One algebraic multigrid V-cycle as a preconditioner: z = M^-1 r for a symmetric
// positive definite mesh matrix A and the levels algebraic_coarsening built below it.
// Symmetric Gauss-Seidel before (forward) and after (backward) the coarse correction,
// a direct solve on the coarsest level: M is then symmetric positive definite, as
// conjugate gradients need. Used where a direct factorisation grows too fast (large
// meshes): a V-cycle costs a few matrix-vector products, and the number of CG
// iterations it leaves does not grow with the mesh.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include "field/algebraic_coarsening.hpp"

namespace crossquad {

/// Above this many non-zeros a matrix of the field's solves defaults to CG +
/// multigrid, below it to a sparse LDLT. Measured on the disk (native): the Laplacian
/// of the background mesh (7 non-zeros per row) breaks even near 40,000 unknowns; the
/// Galerkin operators of the coarse levels are denser (17 to 50 per row) and their
/// factorisations fill more, so the same count of non-zeros is the better switch
/// (the first coarse level of a 145k-triangle disk, 19,853 unknowns and 330,000
/// non-zeros: 0.42 s per LDLT solve, 0.15 s per CG + multigrid solve).
constexpr long kIterativeAboveNonZeros = 280000;

class MultigridPreconditioner {
 public:
  /// The V-cycle of `A` with levels[first], levels[first + 1], ... below it
  /// (levels[first].P prolongates from its level to A). `A` and `levels` must outlive
  /// this object. Throws std::runtime_error("cross field: ...") if the coarsest matrix
  /// cannot be factorised.
  MultigridPreconditioner(const Eigen::SparseMatrix<double>& A, const std::vector<CoarseLevel>& levels,
                          std::size_t first = 0, int smoothingSweeps = 1);

  /// z = M^-1 r (one V-cycle from z = 0).
  Eigen::VectorXd apply(const Eigen::VectorXd& r) const;

  int levels() const { return static_cast<int>(matrices_.size()); }

 private:
  void cycle(std::size_t level, const Eigen::VectorXd& b, Eigen::VectorXd& x) const;

  std::vector<const Eigen::SparseMatrix<double>*> matrices_;       ///< level 0 = A
  std::vector<const Eigen::SparseMatrix<double>*> prolongations_;  ///< level l to l+1's P
  std::vector<Eigen::VectorXd> inverseDiagonal_;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> coarsest_;
  int sweeps_;
};

}  // namespace crossquad
