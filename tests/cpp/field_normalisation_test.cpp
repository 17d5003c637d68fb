// The normalisation of section 2.4: the paper's step in its two forms, the energy,
// the fast solver against the reference, the bounds and the failure modes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "field/cotangent_laplacian.hpp"
#include "field/cross_field.hpp"
#include "field/linear_field.hpp"
#include "field/normalisation.hpp"
#include "field/singularities.hpp"
#include "test_meshes.hpp"

namespace crossquad {
namespace {

using namespace crossquad::testing;

struct FieldProblem {
  explicit FieldProblem(const TriangleMeshInput& in)
      : mesh(in),
        bc(boundaryConditions(mesh)),
        K(cotangentLaplacian(mesh)),
        sys(reduceToFreeVertices(K, bc)),
        linear(linearField(sys, bc).field) {}
  TriangleMesh mesh;
  BoundaryConditions bc;
  Eigen::SparseMatrix<double> K;
  ReducedSystem sys;
  Eigen::MatrixX2d linear;
};

TEST(FieldNormalisation, LagrangeAndTangentFormsOfThePaperStepAgree) {
  const FieldProblem s(plateWithHole(0.1));
  Eigen::MatrixX2d v = s.linear;
  for (int p : s.sys.freeVertices) v.row(p).normalize();
  for (int step = 0; step < 3; ++step) {
    const Eigen::MatrixX2d tangent = paperStep(s.K, s.sys, v, Normalisation::PaperTangent);
    const Eigen::MatrixX2d lagrange = paperStep(s.K, s.sys, v, Normalisation::PaperLagrange);
    NormalisationOptions minresOptions;
    minresOptions.saddleSolver = SaddleSolver::Minres;
    const Eigen::MatrixX2d minres = paperStep(s.K, s.sys, v, Normalisation::PaperLagrange, minresOptions);
    EXPECT_LT((tangent - lagrange).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT((tangent - minres).cwiseAbs().maxCoeff(), 1e-7);
    // Eq. 6: v_new . v_old = 1 at every free vertex.
    for (int p : s.sys.freeVertices) EXPECT_NEAR(tangent.row(p).dot(v.row(p)), 1, 1e-12);
    v = tangent;
    for (int p : s.sys.freeVertices) v.row(p).normalize();
  }
}

TEST(FieldNormalisation, BothPaperModesRunToTheSameField) {
  const FieldProblem s(quarterCircleRectangle(0.08));
  NormalisationOptions a, b;
  a.method = Normalisation::PaperTangent;
  b.method = Normalisation::PaperLagrange;
  const NormalisationResult ra = normaliseField(s.K, s.sys, s.linear, a);
  const NormalisationResult rb = normaliseField(s.K, s.sys, s.linear, b);
  EXPECT_TRUE(ra.converged);
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_LT((ra.field - rb.field).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(FieldNormalisation, EnergyNeverIncreasesAfterTheFirstNormalisation) {
  for (const auto& in : {disk({0, 0}, 1, 0, 0.06), plateWithHole(0.05), quarterCircleRectangle(0.032)}) {
    const FieldProblem s(in);
    for (Normalisation m : {Normalisation::PaperTangent, Normalisation::Newton}) {
      NormalisationOptions o;
      o.method = m;
      const NormalisationResult r = normaliseField(s.K, s.sys, s.linear, o);
      EXPECT_TRUE(r.converged);
      // The first normalisation raises J above the linear minimum.
      EXPECT_GT(r.energyHistory.front(), dirichletEnergy(s.K, s.linear));
      for (std::size_t i = 1; i < r.energyHistory.size(); ++i)
        EXPECT_LE(r.energyHistory[i], r.energyHistory[i - 1] * (1 + 1e-12)) << normalisationName(m) << " at " << i;
      for (int v = 0; v < s.mesh.vertexCount(); ++v) EXPECT_NEAR(r.field.row(v).norm(), 1, 1e-12);
    }
  }
}

// Newton on the full mesh and the paper's iteration minimise the same J from the same
// start: they must end at the same singularities (within one edge length).
TEST(FieldNormalisation, NewtonAndThePaperIterationFindTheSameSingularities) {
  struct Case {
    TriangleMeshInput in;
    double h;
  };
  const std::vector<Case> cases = {
      {disk({0, 0}, 1, 0, 0.045), 0.045}, {plateWithHole(0.05), 0.05}, {quarterCircleRectangle(0.032), 0.032}};
  for (const Case& c : cases) {
    const SolvedField newton = solveField(c.in, Normalisation::Newton, /*multilevel=*/false);
    const SolvedField paper = solveField(c.in, Normalisation::PaperTangent);
    EXPECT_TRUE(newton.field.converged);
    EXPECT_TRUE(paper.field.converged);
    EXPECT_LT(newton.field.linearSolves, paper.field.linearSolves);
    EXPECT_EQ(newton.singularities.valence3, paper.singularities.valence3);
    EXPECT_EQ(newton.singularities.valence5, paper.singularities.valence5);
    EXPECT_LT(hausdorffOneWay(singularPoints(newton.singularities), singularPoints(paper.singularities)), c.h)
        << "J newton " << newton.field.energyFinal << " paper " << paper.field.energyFinal;
    EXPECT_LT(hausdorffOneWay(singularPoints(paper.singularities), singularPoints(newton.singularities)), c.h);
  }
}

// The default, coarse-to-fine Newton, starts the fine mesh from a prolongated coarse
// minimum: on shapes whose singularities the mesh pins at many nearby minima (the disk
// is rotation invariant) it may end at another one than the paper's iteration, but
// never a worse one, and with the same singularities.
TEST(FieldNormalisation, MultilevelNewtonReachesAnEnergyAtLeastAsLowAsThePaperIteration) {
  const std::vector<TriangleMeshInput> cases = {disk({0, 0}, 1, 0, 0.045), plateWithHole(0.05),
                                                quarterCircleRectangle(0.032)};
  for (const TriangleMeshInput& in : cases) {
    const SolvedField multilevel = solveField(in, Normalisation::Newton);
    const SolvedField paper = solveField(in, Normalisation::PaperTangent);
    EXPECT_TRUE(multilevel.field.converged);
    EXPECT_EQ(multilevel.singularities.valence3, paper.singularities.valence3);
    EXPECT_EQ(multilevel.singularities.valence5, paper.singularities.valence5);
    EXPECT_LE(multilevel.field.energyFinal, paper.field.energyFinal * (1 + 1e-9));
    EXPECT_LT(multilevel.field.linearSolves, paper.field.linearSolves);
  }
}

// Nonlinear Gauss-Seidel sweeps on the field prolongated to each coarse level
// (levelStartSweeps) remove the interpolation's small-scale error before that level's
// Newton steps: fewer linear solves in all, the same singularities. Measured with 20
// sweeps against none: disk 67 -> 59 solves, plate 38 -> 30, quarter circles 33 -> 22
// (J 48.09 against 48.00 there: a nearby minimum; the disk's is lower, 97.48 against
// 97.62). On the examples: paper case 36 -> 31, aerofoil 86 -> 63, disk 66 -> 49.
TEST(FieldNormalisation, SweepsOnTheProlongatedFieldSaveLinearSolves) {
  const std::vector<TriangleMeshInput> cases = {disk({0, 0}, 1, 0, 0.045), plateWithHole(0.05),
                                                quarterCircleRectangle(0.032)};
  int withSweeps = 0, without = 0;
  for (const TriangleMeshInput& in : cases) {
    TriangleMesh mesh(in);
    CrossFieldOptions options;
    const CrossFieldResult swept = computeCrossField(mesh, options);
    options.normalisation.levelStartSweeps = 0;
    const CrossFieldResult plain = computeCrossField(mesh, options);
    EXPECT_TRUE(swept.converged);
    const SingularityResult a = computeSingularities(mesh, swept.field), b = computeSingularities(mesh, plain.field);
    EXPECT_EQ(a.valence3, b.valence3);
    EXPECT_EQ(a.valence5, b.valence5);
    std::printf("[figures] %d vertices: %d linear solves with the sweeps, %d without; J %.6f, %.6f\n",
                mesh.vertexCount(), swept.linearSolves, plain.linearSolves, swept.energyFinal, plain.energyFinal);
    withSweeps += swept.linearSolves;
    without += plain.linearSolves;
  }
  EXPECT_LT(withSweeps, without);
}

// At a stationary point the Newton step has no descent; when it is below the tolerance
// the field is converged as it stands, with the one solve of that step and no paper step
// after it. Made exact here: the constant field (1, 0) with the second components of the
// Dirichlet data set to 0 has a gradient whose tangential part is exactly 0 (the
// rectangle's own data carry sin(2 pi) = -2.4e-16).
TEST(FieldNormalisation, ANewtonStepWithoutDescentAtAStationaryPointEndsTheIteration) {
  const FieldProblem s(rectangle(2, 1, 0.1));
  ReducedSystem sys = s.sys;
  sys.rhs.col(1).setZero();
  Eigen::MatrixX2d start(s.linear.rows(), 2);
  start.col(0).setOnes();
  start.col(1).setZero();
  NormalisationOptions o;
  o.multilevel = false;
  o.newtonWarmupPaperSteps = 0;
  const NormalisationResult r = normaliseField(s.K, sys, start, o);
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(r.linearSolves, 1);
  EXPECT_EQ(r.paperSteps, 0);
  EXPECT_EQ(r.iterations, 0);
  EXPECT_LT(r.finalMaxChange, o.tolerance);
  EXPECT_EQ((r.field - start).cwiseAbs().maxCoeff(), 0.0);
}

TEST(FieldNormalisation, IterationBoundIsReportedAndTheCallbackCanCancel) {
  const TriangleMesh mesh(disk({0, 0}, 1, 0, 0.08));
  CrossFieldOptions o;
  o.normalisation.method = Normalisation::PaperTangent;
  o.normalisation.maxPaperIterations = 7;
  const CrossFieldResult bounded = computeCrossField(mesh, o);
  EXPECT_FALSE(bounded.converged);
  EXPECT_EQ(bounded.iterations, 7);
  EXPECT_EQ(bounded.linearSolves, 8);
  EXPECT_EQ(bounded.energyHistory.size(), 8u);

  int calls = 0;
  o.normalisation.maxPaperIterations = 5000;
  o.normalisation.onIteration = [&](const IterationInfo& info) {
    ++calls;
    EXPECT_EQ(info.iteration, calls);
    EXPECT_GT(info.maxChange, 0);
    return info.iteration < 3;
  };
  const CrossFieldResult cancelled = computeCrossField(mesh, o);
  EXPECT_TRUE(cancelled.cancelled);
  EXPECT_FALSE(cancelled.converged);
  EXPECT_EQ(cancelled.iterations, 3);
  EXPECT_EQ(calls, 3);
}

TEST(FieldNormalisation, ConjugateGradientGivesTheSameLinearField) {
  const FieldProblem s(disk({0, 0}, 1, 0, 0.06));
  LinearFieldOptions cg;
  cg.solver = LinearSolver::ConjugateGradient;
  const LinearFieldResult r = linearField(s.sys, s.bc, cg);
  EXPECT_GT(r.cgIterations, 0);
  EXPECT_LT((r.field - s.linear).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(FieldNormalisation, ReportFieldsAreFilled) {
  const TriangleMesh mesh(plateWithHole(0.1));
  const CrossFieldResult r = computeCrossField(mesh);
  EXPECT_EQ(r.solver, "newton+SimplicialLDLT");
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.maxNormDeviation, 1e-12);
  EXPECT_LT(r.energyLinear, r.energyFinal);
  EXPECT_EQ(r.field.rows(), mesh.vertexCount());
  EXPECT_TRUE(r.field.allFinite());
  EXPECT_GE(r.linearSolves, 1 + r.iterations);
}

}  // namespace
}  // namespace crossquad
