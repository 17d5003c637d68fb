#include "field/multigrid_preconditioner.hpp"

#include <stdexcept>

namespace crossquad {

using SpMat = Eigen::SparseMatrix<double>;

namespace {

/// One Gauss-Seidel sweep on A x = b, forward or backward. A is symmetric and
/// column-major, so column i holds row i.
void gaussSeidel(const SpMat& A, const Eigen::VectorXd& invDiag, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                 bool forward) {
  const Eigen::Index n = A.cols();
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  const double* value = A.valuePtr();
  for (Eigen::Index k = 0; k < n; ++k) {
    const Eigen::Index i = forward ? k : n - 1 - k;
    double sum = b[i];
    for (int p = outer[i]; p < outer[i + 1]; ++p)
      if (inner[p] != i) sum -= value[p] * x[inner[p]];
    x[i] = sum * invDiag[i];
  }
}

}  // namespace

MultigridPreconditioner::MultigridPreconditioner(const SpMat& A, const std::vector<CoarseLevel>& levels,
                                                 std::size_t first, int smoothingSweeps)
    : sweeps_(smoothingSweeps) {
  matrices_.push_back(&A);
  for (std::size_t l = first; l < levels.size(); ++l) {
    prolongations_.push_back(&levels[l].P);
    matrices_.push_back(&levels[l].A);
  }
  for (std::size_t l = 0; l + 1 < matrices_.size(); ++l) {
    if (!matrices_[l]->isCompressed()) throw std::runtime_error("cross field: multigrid needs compressed matrices");
    inverseDiagonal_.push_back(matrices_[l]->diagonal().cwiseInverse());
  }
  coarsest_.compute(*matrices_.back());
  if (coarsest_.info() != Eigen::Success)
    throw std::runtime_error("cross field: the coarsest multigrid matrix could not be factorised");
}

Eigen::VectorXd MultigridPreconditioner::apply(const Eigen::VectorXd& r) const {
  Eigen::VectorXd z = Eigen::VectorXd::Zero(r.size());
  cycle(0, r, z);
  return z;
}

void MultigridPreconditioner::cycle(std::size_t level, const Eigen::VectorXd& b, Eigen::VectorXd& x) const {
  if (level + 1 == matrices_.size()) {
    x = coarsest_.solve(b);
    return;
  }
  const SpMat& A = *matrices_[level];
  const SpMat& P = *prolongations_[level];
  for (int s = 0; s < sweeps_; ++s) gaussSeidel(A, inverseDiagonal_[level], b, x, true);
  const Eigen::VectorXd residual = b - A * x;
  const Eigen::VectorXd coarseB = P.transpose() * residual;
  Eigen::VectorXd coarseX = Eigen::VectorXd::Zero(coarseB.size());
  cycle(level + 1, coarseB, coarseX);
  x += P * coarseX;
  for (int s = 0; s < sweeps_; ++s) gaussSeidel(A, inverseDiagonal_[level], b, x, false);
}

}  // namespace crossquad
