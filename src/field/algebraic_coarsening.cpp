#include "field/algebraic_coarsening.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <Eigen/SparseCholesky>

#include "field/ldlt_pivots.hpp"

namespace crossquad {

using SpMat = Eigen::SparseMatrix<double>;

namespace {

/// A with the off-diagonal entries smaller than `drop` times the smaller diagonal of
/// their row and column removed and added to both diagonals (row sums kept: a
/// constant field keeps its energy). Keeps the Galerkin operators of the hierarchy
/// about as sparse as a mesh Laplacian, and their factorisations cheap.
SpMat sparsified(const SpMat& A, double drop) {
  const Eigen::VectorXd d = A.diagonal();
  Eigen::VectorXd extra = Eigen::VectorXd::Zero(A.rows());
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(A.nonZeros()));
  for (int col = 0; col < A.outerSize(); ++col)
    for (SpMat::InnerIterator it(A, col); it; ++it) {
      const Eigen::Index i = it.row(), j = it.col();
      if (i == j) continue;
      if (std::abs(it.value()) < drop * std::min(d[i], d[j]))
        extra[i] += it.value();
      else
        t.emplace_back(static_cast<int>(i), static_cast<int>(j), it.value());
    }
  for (Eigen::Index i = 0; i < A.rows(); ++i) t.emplace_back(static_cast<int>(i), static_cast<int>(i), d[i] + extra[i]);
  SpMat out(A.rows(), A.cols());
  out.setFromTriplets(t.begin(), t.end());
  out.makeCompressed();
  return out;
}

/// Whether A is positive definite, by its LDLT pivots.
bool isPositiveDefinite(const SpMat& A) {
  const Eigen::SimplicialLDLT<SpMat> ldlt(A);
  return ldlt.info() == Eigen::Success && pivotsPositive(ldlt.vectorD());
}

}  // namespace

/// The Galerkin problem A_c = P^T A P on a maximal independent set C of the graph of A (C/F splitting: the
/// rows of P for C points are the identity, an F point interpolates its C neighbours
/// with weights max(-A_ij, 0), normalised). In 2D a maximal independent set keeps
/// about a quarter of the unknowns: one level doubles the mesh spacing.
CoarseLevel coarsen(const SpMat& A, double smoothing, double drop) {
  const int f = static_cast<int>(A.rows());
  CoarseLevel lvl;
  std::vector<int> state(static_cast<std::size_t>(f), 0);  // 0 undecided, 1 C, 2 F
  std::vector<int> coarseIndex(static_cast<std::size_t>(f), -1);
  for (int i = 0; i < f; ++i) {
    if (state[i] != 0) continue;
    state[i] = 1;
    coarseIndex[i] = static_cast<int>(lvl.coarse.size());
    lvl.coarse.push_back(i);
    // Strong connections only (classical AMG: -a_ij >= 0.25 max_k -a_ik), so that a
    // Galerkin operator's long weak couplings do not over-coarsen the next level.
    double strongest = 0;
    for (SpMat::InnerIterator it(A, i); it; ++it)
      if (it.row() != i) strongest = std::max(strongest, -it.value());
    for (SpMat::InnerIterator it(A, i); it; ++it)
      if (it.row() != i && state[it.row()] == 0 && -it.value() >= 0.25 * strongest) state[it.row()] = 2;
  }
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(static_cast<std::size_t>(A.nonZeros()));
  std::vector<std::pair<int, double>> weights;
  for (int i = 0; i < f; ++i) {
    if (state[i] == 1) {
      t.emplace_back(i, coarseIndex[i], 1.0);
      continue;
    }
    weights.clear();
    double sum = 0;
    for (SpMat::InnerIterator it(A, i); it; ++it) {
      const int j = static_cast<int>(it.row());
      if (j == i || state[j] != 1) continue;
      const double w = std::max(-it.value(), 0.0);
      weights.emplace_back(coarseIndex[j], w);
      sum += w;
    }
    // Maximality: an F point has a C neighbour. Positive couplings only (A is an
    // M-matrix but for non-Delaunay edges): equal weights if none is negative.
    for (const auto& [j, w] : weights)
      t.emplace_back(i, j, sum > 0 ? w / sum : 1.0 / static_cast<double>(weights.size()));
  }
  const int c = static_cast<int>(lvl.coarse.size());
  lvl.P.resize(f, c);
  lvl.P.setFromTriplets(t.begin(), t.end());
  lvl.P.makeCompressed();
  if (smoothing > 0) {
    // Smoothed prolongation (one damped Jacobi sweep): P <- (I - w D^-1 A) P.
    Eigen::VectorXd invD = A.diagonal().cwiseInverse();
    SpMat DA = invD.asDiagonal() * A;
    SpMat S = DA * lvl.P;
    lvl.P = (lvl.P - smoothing * S).pruned(1e-12);
    lvl.P.makeCompressed();
  }
  const SpMat Pt = lvl.P.transpose();
  lvl.A = sparsified(SpMat(Pt * A * lvl.P), drop);
  return lvl;
}

std::vector<CoarseLevel> coarseHierarchy(const SpMat& A, const CoarseningOptions& options) {
  std::vector<CoarseLevel> levels;
  const SpMat* fine = &A;
  double smoothing = options.prolongationSmoothing;
  while (static_cast<int>(fine->rows()) > options.coarsestUnknowns &&
         static_cast<int>(levels.size()) < options.maxLevels) {
    CoarseLevel lvl = coarsen(*fine, smoothing, options.dropCoupling);
    // The lumping of sparsified() moves a dropped negative coupling a_ij onto the
    // diagonals, which lowers the energy by |a_ij| |x_i - x_j|^2. The smoothed
    // prolongation widens the stencils level by level (5, 14, 21, 33, 73 entries per
    // row of P), and on those dense operators the dropped couplings can add up to an
    // indefinite operator (measured: the three deepest levels of a 644,000-triangle
    // plate with a hole, the deepest of a 145,000-triangle disk), on which the coarse
    // field problem has no minimum: its steps oscillated for the whole iteration bound
    // and the finer levels inherited a wrong start. Such a level is rebuilt, and the
    // deeper ones built, with plain interpolation (sparse operators, few couplings to
    // drop); if that too is indefinite the hierarchy ends above it. Checked from the
    // second level down where a factorisation is cheap (checkDefiniteUpToUnknowns):
    // the first level, the Galerkin operator of the mesh matrix itself (about 16
    // entries per row), was positive definite on every mesh measured (the 13 examples,
    // the disk, the plate and the aerofoil from 9,000 to 1.2 million triangles), and
    // factorising it only to check cost 3 ms of the paper case's 30 ms field. The
    // larger levels (on meshes of more than about 150,000 triangles) are not solved by
    // Newton (NormalisationOptions::newtonCoarseUnknowns), only smoothed in V-cycles,
    // whose conjugate gradients would meet a direction of negative curvature.
    const bool check = !levels.empty() && lvl.A.rows() <= options.checkDefiniteUpToUnknowns;
    bool definite = !check || isPositiveDefinite(lvl.A);  // one factorisation per level built
    if (!definite && smoothing > 0) {
      smoothing = 0;
      lvl = coarsen(*fine, smoothing, options.dropCoupling);
      definite = isPositiveDefinite(lvl.A);
    }
    if (lvl.A.rows() < 2 || lvl.A.rows() > 0.7 * static_cast<double>(fine->rows())) break;
    if (!definite) break;
    levels.push_back(std::move(lvl));
    fine = &levels.back().A;
  }
  return levels;
}

}  // namespace crossquad
