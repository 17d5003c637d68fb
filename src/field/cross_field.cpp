#include "field/cross_field.hpp"

#include <chrono>
#include <cmath>

#include "field/cotangent_laplacian.hpp"

namespace crossquad {

CrossFieldResult computeCrossField(const TriangleMesh& mesh, const CrossFieldOptions& options) {
  using Clock = std::chrono::steady_clock;
  CrossFieldResult res;
  const auto t0 = Clock::now();
  const BoundaryConditions bc = boundaryConditions(mesh, options.boundary);
  const Eigen::SparseMatrix<double> K = cotangentLaplacian(mesh);
  const ReducedSystem sys = reduceToFreeVertices(K, bc);
  // The linear step on a large mesh runs CG + multigrid: its algebraic hierarchy is
  // then built here (part of the linear step's time) and handed on to the
  // normalisation, which otherwise builds its own (coarse-to-fine Newton).
  const bool linearMultigrid = chosenLinearSolver(options.linear, sys.Kff) == LinearSolver::Multigrid;
  std::vector<CoarseLevel> hierarchy;
  if (linearMultigrid) hierarchy = coarseHierarchy(sys.Kff, coarseningOptions(options.normalisation));
  const LinearFieldResult lin = linearField(sys, bc, options.linear, linearMultigrid ? &hierarchy : nullptr);
  const auto t1 = Clock::now();

  res.linearField = lin.field;
  res.energyLinear = dirichletEnergy(K, lin.field);
  res.freeCorners = bc.freeCorners;
  res.dirichletVertices = mesh.vertexCount() - static_cast<int>(sys.freeVertices.size());

  NormalisationResult norm =
      normaliseField(K, sys, lin.field, options.normalisation, linearMultigrid ? &hierarchy : nullptr);
  const auto t2 = Clock::now();

  res.field = std::move(norm.field);
  res.energyFinal = dirichletEnergy(K, res.field);
  res.iterations = norm.iterations;
  res.linearSolves = 1 + norm.linearSolves;
  res.converged = norm.converged;
  res.cancelled = norm.cancelled;
  res.finalMaxChange = norm.finalMaxChange;
  res.newtonSteps = norm.newtonSteps;
  res.shiftedSteps = norm.shiftedSteps;
  res.paperSteps = norm.paperSteps;
  res.fineIterations = norm.fineIterations;
  res.coarseIterations = norm.coarseIterations;
  res.coarseLinearSolves = norm.coarseLinearSolves;
  res.levelUnknowns = norm.levelUnknowns;
  res.energyHistory = std::move(norm.energyHistory);
  for (int v = 0; v < mesh.vertexCount(); ++v)
    res.maxNormDeviation = std::max(res.maxNormDeviation, std::abs(res.field.row(v).norm() - 1.0));
  res.solver = std::string(normalisationName(options.normalisation.method)) + "+" + linearSolverName(lin.solver);
  if (norm.iterativeFineLevel && lin.solver != LinearSolver::Multigrid) res.solver += "+CG+multigrid";
  res.cgIterations = lin.cgIterations + norm.cgIterations;
  res.directFallbacks = norm.directFallbacks;
  if (options.normalisation.method == Normalisation::PaperLagrange)
    res.solver += options.normalisation.saddleSolver == SaddleSolver::SparseLU ? "+SparseLU" : "+MINRES";
  res.secondsLinear = std::chrono::duration<double>(t1 - t0).count();
  res.secondsNormalisation = std::chrono::duration<double>(t2 - t1).count();
  return res;
}

}  // namespace crossquad
