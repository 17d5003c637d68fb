// Algebraic coarsening of a symmetric positive definite mesh matrix (a P1 Laplacian
// restricted to the free vertices): a hierarchy of Galerkin operators A_{l+1} =
// P_l^T A_l P_l on maximal independent sets. Two users: the coarse-to-fine Newton of
// normalisation.cpp (solve the field problem first on the coarse levels) and the
// multigrid preconditioner of multigrid_preconditioner.hpp (the same levels as a
// V-cycle for conjugate gradients on large meshes).
#pragma once

#include <vector>

#include <Eigen/SparseCore>

namespace crossquad {

/// One level below a finer one.
struct CoarseLevel {
  /// Fine by coarse: C points (a maximal independent set of the strong couplings of
  /// the fine matrix) are the identity, an F point interpolates its C neighbours with
  /// weights max(-A_ij, 0), normalised; then one damped Jacobi sweep smooths P.
  Eigen::SparseMatrix<double> P;
  /// Coarse by coarse: P^T A P with negligible couplings lumped onto the diagonal.
  Eigen::SparseMatrix<double> A;
  std::vector<int> coarse;  ///< coarse index -> fine index (the C points)
};

struct CoarseningOptions {
  /// Stop coarsening at or below this many unknowns.
  int coarsestUnknowns = 400;
  int maxLevels = 12;
  /// Damping of the Jacobi sweep smoothing the interpolation (0: plain interpolation).
  double prolongationSmoothing = 2.0 / 3;
  /// Couplings of a Galerkin operator weaker than this fraction of the smaller of
  /// their two diagonals are lumped onto the diagonals (row sums kept).
  double dropCoupling = 0.02;
  /// A level below the first with at most this many unknowns is factorised once to
  /// check that it is positive definite (coarseHierarchy). 10,000: at most about 0.1 s
  /// (measured: 4,778 unknowns, 263,000 non-zeros, 76 ms; 28,836 unknowns, 1 million
  /// non-zeros, 1.2 s, on a mesh whose whole field takes 20 s).
  int checkDefiniteUpToUnknowns = 10000;
};

/// One coarsening step of A.
CoarseLevel coarsen(const Eigen::SparseMatrix<double>& A, double prolongationSmoothing, double dropCoupling);

/// Levels 1, 2, ... below A (level 0 is A itself), until a level has at most
/// coarsestUnknowns unknowns, maxLevels are built, or a step no longer halves the
/// unknowns (a stalled coarsening would add levels and no gain). Empty when A is
/// already at most coarsestUnknowns.
std::vector<CoarseLevel> coarseHierarchy(const Eigen::SparseMatrix<double>& A, const CoarseningOptions& options = {});

}  // namespace crossquad
