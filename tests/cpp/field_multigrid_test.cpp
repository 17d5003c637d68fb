// The iterative solves for large meshes: algebraic coarsening, the multigrid V-cycle,
// CG with its curvature test, and the field computed with them against the direct
// solves. The defaults switch to them only above kIterativeAboveNonZeros (about
// 40,000 unknowns); these tests force them on small meshes so that they run quickly.
#include <gtest/gtest.h>

#include <cmath>

#include <Eigen/SparseCholesky>

#include "field/algebraic_coarsening.hpp"
#include "field/conjugate_gradient.hpp"
#include "field/cotangent_laplacian.hpp"
#include "field/cross_field.hpp"
#include "field/linear_field.hpp"
#include "field/multigrid_preconditioner.hpp"
#include "field/singularities.hpp"
#include "test_meshes.hpp"

namespace crossquad {
namespace {

using namespace crossquad::testing;

ReducedSystem diskSystem(double h) {
  const TriangleMesh mesh(disk({0, 0}, 1, 0, h));
  return reduceToFreeVertices(cotangentLaplacian(mesh), boundaryConditions(mesh));
}

TEST(Multigrid, CoarseningQuartersTheUnknownsDownToTheCoarsest) {
  const ReducedSystem sys = diskSystem(0.03);
  CoarseningOptions o;
  o.coarsestUnknowns = 100;
  const std::vector<CoarseLevel> levels = coarseHierarchy(sys.Kff, o);
  ASSERT_GE(levels.size(), 2u);
  Eigen::Index fine = sys.Kff.rows();
  for (const CoarseLevel& l : levels) {
    EXPECT_EQ(l.P.rows(), fine);
    EXPECT_EQ(l.P.cols(), l.A.rows());
    EXPECT_LT(l.A.rows(), 0.5 * static_cast<double>(fine));
    const Eigen::SparseMatrix<double> At = l.A.transpose();
    EXPECT_LT((l.A - At).norm(), 1e-12 * l.A.norm());
    fine = l.A.rows();
  }
  EXPECT_LE(levels.back().A.rows(), 100);
}

int nonPositivePivots(const Eigen::SparseMatrix<double>& A) {
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
  const Eigen::VectorXd& D = ldlt.vectorD();
  return static_cast<int>((D.array() <= 0).count());
}

// Lumping the dropped couplings onto the diagonal can make a Galerkin operator
// indefinite (forced here by a stronger dropping than the default: 0.048 on the default
// disk; at the default 0.02 it happened on the deepest levels of meshes of 145,000
// triangles and more). Every level the hierarchy keeps below the first (which is not
// checked: see coarseHierarchy) is positive definite.
TEST(Multigrid, EveryLevelOfTheHierarchyIsPositiveDefinite) {
  const ReducedSystem sys = diskSystem(0.03);
  CoarseningOptions o;
  o.coarsestUnknowns = 50;
  o.dropCoupling = 0.048;
  const std::vector<CoarseLevel> levels = coarseHierarchy(sys.Kff, o);
  ASSERT_GE(levels.size(), 3u);
  for (std::size_t k = 1; k < levels.size(); ++k)
    EXPECT_EQ(nonPositivePivots(levels[k].A), 0) << levels[k].A.rows() << " unknowns";
  // Without the check (the hierarchy before it) the same levels are indefinite.
  o.checkDefiniteUpToUnknowns = 0;
  const std::vector<CoarseLevel> unchecked = coarseHierarchy(sys.Kff, o);
  int indefinite = 0;
  for (std::size_t k = 1; k < unchecked.size(); ++k) indefinite += nonPositivePivots(unchecked[k].A) > 0;
  EXPECT_GT(indefinite, 0);
}

TEST(Multigrid, VCycleIsSymmetricPositiveDefinite) {
  const ReducedSystem sys = diskSystem(0.05);
  const std::vector<CoarseLevel> levels = coarseHierarchy(sys.Kff);
  const MultigridPreconditioner mg(sys.Kff, levels);
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(sys.Kff.rows(), -1, 2);
  Eigen::VectorXd y = x.array().sin();
  const double xMy = x.dot(mg.apply(y)), yMx = y.dot(mg.apply(x));
  EXPECT_NEAR(xMy, yMx, 1e-10 * std::abs(xMy));  // symmetric (GS forward before, backward after)
  EXPECT_GT(x.dot(mg.apply(x)), 0);
  EXPECT_GT(y.dot(mg.apply(y)), 0);
}

TEST(Multigrid, ConjugateGradientIterationsDoNotGrowWithTheMesh) {
  std::vector<int> iterations;
  for (double h : {0.06, 0.03, 0.015}) {
    const ReducedSystem sys = diskSystem(h);
    const std::vector<CoarseLevel> levels = coarseHierarchy(sys.Kff);
    const MultigridPreconditioner mg(sys.Kff, levels);
    Eigen::VectorXd x = Eigen::VectorXd::Zero(sys.Kff.rows());
    const Eigen::VectorXd b = sys.rhs.col(0);
    const ConjugateGradientResult r =
        conjugateGradient([&](const Eigen::VectorXd& v) { return Eigen::VectorXd(sys.Kff * v); },
                          [&](const Eigen::VectorXd& v) { return mg.apply(v); }, b, x, 1e-10, 200);
    EXPECT_TRUE(r.converged);
    EXPECT_LT((sys.Kff * x - b).norm(), 1e-9 * b.norm());
    iterations.push_back(r.iterations);
  }
  // Unknowns grow 16-fold from the first to the last; the iterations stay bounded.
  EXPECT_LE(iterations.back(), iterations.front() + 6) << iterations[0] << " " << iterations[1] << " " << iterations[2];
  EXPECT_LE(iterations.back(), 30);
}

TEST(Multigrid, ConjugateGradientReportsNegativeCurvature) {
  Eigen::MatrixXd D = Eigen::MatrixXd::Zero(3, 3);
  D.diagonal() << 2, 1, -1;
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(3);
  Eigen::VectorXd x = Eigen::VectorXd::Zero(3);
  const ConjugateGradientResult r = conjugateGradient([&](const Eigen::VectorXd& v) { return Eigen::VectorXd(D * v); },
                                                      [](const Eigen::VectorXd& v) { return v; }, b, x, 1e-12, 10);
  EXPECT_TRUE(r.negativeCurvature);
  EXPECT_FALSE(r.converged);
}

TEST(Multigrid, LinearFieldAgreesWithTheDirectSolve) {
  const TriangleMesh mesh(disk({0, 0}, 1, 0, 0.04));
  const BoundaryConditions bc = boundaryConditions(mesh);
  const ReducedSystem sys = reduceToFreeVertices(cotangentLaplacian(mesh), bc);
  LinearFieldOptions direct, mg, automatic;
  direct.solver = LinearSolver::SimplicialLDLT;
  mg.solver = LinearSolver::Multigrid;
  automatic.iterativeAboveNonZeros = 0;  // Auto picks multigrid for any size
  const LinearFieldResult a = linearField(sys, bc, direct), b = linearField(sys, bc, mg),
                          c = linearField(sys, bc, automatic);
  EXPECT_EQ(b.solver, LinearSolver::Multigrid);
  EXPECT_EQ(c.solver, LinearSolver::Multigrid);
  EXPECT_EQ(linearField(sys, bc).solver, LinearSolver::SimplicialLDLT);  // small: Auto stays direct
  EXPECT_GT(b.cgIterations, 0);
  EXPECT_LT((a.field - b.field).cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT((a.field - c.field).cwiseAbs().maxCoeff(), 1e-8);
}

// Every level solved by CG + multigrid (the switch forced to 0 non-zeros): the same
// singularities and energy as the direct solves, J never increasing.
TEST(Multigrid, IterativeNewtonFindsTheSameFieldAsTheDirectOne) {
  for (const TriangleMeshInput& in : {disk({0, 0}, 1, 0, 0.03), plateWithHole(0.04), quarterCircleRectangle(0.03)}) {
    const TriangleMesh mesh(in);
    CrossFieldOptions direct, iterative;
    iterative.linear.iterativeAboveNonZeros = 0;
    iterative.normalisation.iterativeAboveNonZeros = 0;
    // The same steps as the direct run, only solved by CG.
    const CrossFieldResult a = computeCrossField(mesh, direct), b = computeCrossField(mesh, iterative);
    EXPECT_TRUE(b.converged);
    EXPECT_EQ(b.solver, "newton+CG+multigrid");
    EXPECT_GT(b.cgIterations, 0);
    EXPECT_NEAR(b.energyFinal, a.energyFinal, 1e-6 * a.energyFinal);
    for (std::size_t k = 2; k < b.energyHistory.size(); ++k)
      EXPECT_LE(b.energyHistory[k], b.energyHistory[k - 1] * (1 + 1e-12));
    const SingularityResult sa = computeSingularities(mesh, a.field), sb = computeSingularities(mesh, b.field);
    EXPECT_EQ(sa.valence3, sb.valence3);
    EXPECT_EQ(sa.valence5, sb.valence5);
    EXPECT_LT(hausdorffOneWay(singularPoints(sa), singularPoints(sb)), mesh.meanEdgeLength());
  }
}

// A coarse level above NormalisationOptions::newtonCoarseUnknowns (forced low here) is
// passed through with Gauss-Seidel sweeps and no Newton steps: fewer coarse solves,
// the same singularities, J still decreasing on the background mesh. Solved by CG as
// on the large meshes where this happens by default.
TEST(Multigrid, LargeCoarseLevelsArePassedThrough) {
  for (const TriangleMeshInput& in : {disk({0, 0}, 1, 0, 0.03), plateWithHole(0.04)}) {
    const TriangleMesh mesh(in);
    CrossFieldOptions passed, stepped;
    passed.linear.iterativeAboveNonZeros = stepped.linear.iterativeAboveNonZeros = 0;
    passed.normalisation.iterativeAboveNonZeros = stepped.normalisation.iterativeAboveNonZeros = 0;
    passed.normalisation.newtonCoarseUnknowns = stepped.normalisation.newtonCoarseUnknowns = 500;
    stepped.normalisation.largeCoarseLevelSteps = stepped.normalisation.maxNewtonIterations;
    const CrossFieldResult a = computeCrossField(mesh, passed), b = computeCrossField(mesh, stepped);
    ASSERT_GE(a.levelUnknowns.size(), 3u);
    ASSERT_GT(a.levelUnknowns[1], 500);  // a level to pass through
    EXPECT_TRUE(a.converged);
    EXPECT_LT(a.coarseLinearSolves, b.coarseLinearSolves);
    for (std::size_t k = 2; k < a.energyHistory.size(); ++k)
      EXPECT_LE(a.energyHistory[k], a.energyHistory[k - 1] * (1 + 1e-12));
    EXPECT_NEAR(a.energyFinal, b.energyFinal, 0.01 * b.energyFinal);
    const SingularityResult sa = computeSingularities(mesh, a.field), sb = computeSingularities(mesh, b.field);
    EXPECT_EQ(sa.valence3, sb.valence3);
    EXPECT_EQ(sa.valence5, sb.valence5);
  }
}

TEST(Multigrid, IterativePaperStepsRunTooAndAgree) {
  const TriangleMesh mesh(plateWithHole(0.08));
  CrossFieldOptions direct, iterative;
  direct.normalisation.method = iterative.normalisation.method = Normalisation::PaperTangent;
  iterative.normalisation.iterativeAboveNonZeros = 0;
  const CrossFieldResult a = computeCrossField(mesh, direct), b = computeCrossField(mesh, iterative);
  EXPECT_TRUE(b.converged);
  EXPECT_GT(b.cgIterations, 0);
  EXPECT_LT((a.field - b.field).cwiseAbs().maxCoeff(), 1e-5);
}

// A paper step whose CG does not converge (forced: one iteration allowed) is solved by
// LDLT instead of failing the run (found at a million triangles, bench/scaling.mjs);
// a Newton step whose CG does not converge counts as not positive definite.
TEST(Multigrid, APaperStepWhoseConjugateGradientsFailIsSolvedDirectly) {
  const TriangleMesh mesh(plateWithHole(0.08));
  CrossFieldOptions direct, starved;
  direct.normalisation.method = starved.normalisation.method = Normalisation::PaperTangent;
  starved.normalisation.iterativeAboveNonZeros = 0;
  starved.normalisation.iterativeMaxIterations = 1;
  const CrossFieldResult a = computeCrossField(mesh, direct), b = computeCrossField(mesh, starved);
  EXPECT_TRUE(b.converged);
  EXPECT_GT(b.directFallbacks, 0);
  EXPECT_LT((a.field - b.field).cwiseAbs().maxCoeff(), 1e-9);

  CrossFieldOptions newton;
  newton.normalisation.iterativeAboveNonZeros = 0;
  newton.normalisation.iterativeMaxIterations = 1;
  const CrossFieldResult c = computeCrossField(mesh, newton);
  EXPECT_TRUE(c.converged);
  EXPECT_GT(c.directFallbacks, 0);  // every Newton attempt fails, the paper steps do the work
}

}  // namespace
}  // namespace crossquad
