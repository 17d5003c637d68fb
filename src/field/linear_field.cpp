#include "field/linear_field.hpp"

#include <stdexcept>
#include <string>

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>

#include "field/conjugate_gradient.hpp"

namespace crossquad {

const char* linearSolverName(LinearSolver s) {
  switch (s) {
    case LinearSolver::Auto: return "auto";
    case LinearSolver::SimplicialLDLT: return "SimplicialLDLT";
    case LinearSolver::ConjugateGradient: return "ConjugateGradient+IncompleteCholesky";
    case LinearSolver::Multigrid: return "CG+multigrid";
  }
  return "?";
}

ReducedSystem reduceToFreeVertices(const Eigen::SparseMatrix<double>& K, const BoundaryConditions& bc) {
  const int n = static_cast<int>(K.rows());
  ReducedSystem sys;
  sys.freeIndex.assign(n, -1);
  for (int v = 0; v < n; ++v)
    if (!bc.isDirichlet[v]) {
      sys.freeIndex[v] = static_cast<int>(sys.freeVertices.size());
      sys.freeVertices.push_back(v);
    }
  const int f = static_cast<int>(sys.freeVertices.size());
  std::vector<Eigen::Triplet<double>> entries;
  sys.rhs = Eigen::MatrixX2d::Zero(f, 2);
  for (int col = 0; col < K.outerSize(); ++col)
    for (Eigen::SparseMatrix<double>::InnerIterator it(K, col); it; ++it) {
      const int i = sys.freeIndex[it.row()];
      if (i < 0) continue;
      const int j = sys.freeIndex[it.col()];
      if (j >= 0)
        entries.emplace_back(i, j, it.value());
      else
        sys.rhs.row(i) -= it.value() * bc.value.row(it.col());
    }
  sys.Kff.resize(f, f);
  sys.Kff.setFromTriplets(entries.begin(), entries.end());
  sys.Kff.makeCompressed();
  return sys;
}

LinearSolver chosenLinearSolver(const LinearFieldOptions& options, const Eigen::SparseMatrix<double>& Kff) {
  if (options.solver != LinearSolver::Auto) return options.solver;
  return Kff.nonZeros() > options.iterativeAboveNonZeros ? LinearSolver::Multigrid : LinearSolver::SimplicialLDLT;
}

LinearFieldResult linearField(const ReducedSystem& sys, const BoundaryConditions& bc, const LinearFieldOptions& options,
                              const std::vector<CoarseLevel>* hierarchy) {
  LinearFieldResult out;
  out.solver = chosenLinearSolver(options, sys.Kff);
  Eigen::MatrixX2d x;
  if (sys.freeVertices.empty()) {
    x.resize(0, 2);
  } else if (out.solver == LinearSolver::Multigrid) {
    std::vector<CoarseLevel> own;
    if (!hierarchy) own = coarseHierarchy(sys.Kff);
    const MultigridPreconditioner mg(sys.Kff, hierarchy ? *hierarchy : own);
    x = Eigen::MatrixX2d::Zero(sys.rhs.rows(), 2);
    for (int c = 0; c < 2; ++c) {
      Eigen::VectorXd xc = Eigen::VectorXd::Zero(sys.rhs.rows());
      const ConjugateGradientResult r =
          conjugateGradient([&](const Eigen::VectorXd& v) { return Eigen::VectorXd(sys.Kff * v); },
                            [&](const Eigen::VectorXd& v) { return mg.apply(v); }, sys.rhs.col(c), xc,
                            options.cgTolerance, options.cgMaxIterations);
      out.cgIterations += r.iterations;
      if (!r.converged)
        throw std::runtime_error("cross field: conjugate gradients (multigrid) did not converge in the linear step");
      x.col(c) = xc;
    }
  } else if (out.solver == LinearSolver::SimplicialLDLT) {
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(sys.Kff);
    if (ldlt.info() != Eigen::Success)
      throw std::runtime_error("cross field: the Laplace matrix could not be factorised");
    x = ldlt.solve(sys.rhs);
  } else {
    Eigen::ConjugateGradient<Eigen::SparseMatrix<double>, Eigen::Lower | Eigen::Upper,
                             Eigen::IncompleteCholesky<double>>
        cg;
    cg.setTolerance(options.cgTolerance);
    cg.setMaxIterations(options.cgMaxIterations);
    cg.compute(sys.Kff);
    if (cg.info() != Eigen::Success) throw std::runtime_error("cross field: the CG preconditioner could not be built");
    x.resize(sys.rhs.rows(), 2);
    for (int c = 0; c < 2; ++c) {
      x.col(c) = cg.solve(sys.rhs.col(c));
      out.cgIterations += static_cast<int>(cg.iterations());
      if (cg.info() != Eigen::Success) throw std::runtime_error("cross field: conjugate gradients did not converge");
    }
  }
  if (!x.allFinite()) throw std::runtime_error("cross field: the linear solve gave NaN");
  out.field = bc.value;
  for (std::size_t i = 0; i < sys.freeVertices.size(); ++i)
    out.field.row(sys.freeVertices[i]) = x.row(static_cast<Eigen::Index>(i));
  return out;
}

double dirichletEnergy(const Eigen::SparseMatrix<double>& K, const Eigen::MatrixX2d& u) {
  const Eigen::MatrixX2d Ku = K * u;
  return (u.array() * Ku.array()).sum();
}

}  // namespace crossquad
