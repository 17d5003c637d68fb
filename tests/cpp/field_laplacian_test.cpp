// The P1 stiffness matrix and the boundary conditions.
#include <gtest/gtest.h>

#include <cmath>

#include "field/boundary_conditions.hpp"
#include "field/cotangent_laplacian.hpp"
#include "field/representation_vector.hpp"
#include "test_meshes.hpp"

namespace crossquad {
namespace {

using testing::disk;
using testing::plateWithHole;

TEST(CotangentLaplacian, KillsConstantsAndIsSymmetric) {
  for (const auto& in : {disk({0.3, -0.2}, 1, 0, 0.1), plateWithHole(0.1)}) {
    const TriangleMesh mesh(in);
    const Eigen::SparseMatrix<double> K = cotangentLaplacian(mesh);
    const Eigen::VectorXd ones = Eigen::VectorXd::Ones(mesh.vertexCount());
    EXPECT_LT((K * ones).cwiseAbs().maxCoeff(), 1e-12);
    const Eigen::SparseMatrix<double> Kt = K.transpose();
    EXPECT_LT((K - Kt).norm(), 1e-12 * K.norm());
  }
}

TEST(CotangentLaplacian, EnergyOfALinearFunctionIsAreaTimesGradient) {
  // u = 2x - 3y is in the P1 space: u^T K u = |grad u|^2 * area exactly.
  const TriangleMesh mesh(plateWithHole(0.1));
  const Eigen::SparseMatrix<double> K = cotangentLaplacian(mesh);
  Eigen::VectorXd u(mesh.vertexCount());
  for (int v = 0; v < mesh.vertexCount(); ++v) u[v] = 2 * mesh.point(v).x() - 3 * mesh.point(v).y();
  double area = 0;
  for (int t = 0; t < mesh.triangleCount(); ++t) area += mesh.triangleArea(t);
  EXPECT_NEAR(u.dot(K * u), 13 * area, 1e-9 * 13 * area);
}

TEST(CotangentLaplacian, TestMeshesHaveNonNegativeWeights) {
  // The energy argument of section 2.4 needs it (DESIGN.md); the generator promises it.
  for (const auto& in : {disk({0, 0}, 1, 0, 0.042), plateWithHole(0.05), testing::quarterCircleRectangle(0.032),
                         testing::lShape(0.045)}) {
    const TriangleMesh mesh(in);
    const Eigen::SparseMatrix<double> K = cotangentLaplacian(mesh);
    for (int c = 0; c < K.outerSize(); ++c)
      for (Eigen::SparseMatrix<double>::InnerIterator it(K, c); it; ++it)
        if (it.row() != it.col()) EXPECT_LE(it.value(), 1e-12);
  }
}

TEST(RepresentationVector, RoundTripAndCrossBranches) {
  for (double t : {-0.7, 0.0, 0.3, 1.2, 2.9}) {
    const Eigen::Vector2d u = representationFromAngle(t);
    const auto branches = crossDirections(u);
    // One of the branches is the direction t (mod pi/2).
    double best = 10;
    for (const auto& b : branches) best = std::min(best, (b - Eigen::Vector2d(std::cos(t), std::sin(t))).norm());
    EXPECT_LT(best, 1e-12);
    EXPECT_NEAR(branches[0].dot(branches[1]), 0, 1e-12);
  }
  // Tangent and normal, and both signs, give the same vector.
  const Eigen::Vector2d d(0.6, 0.8);
  EXPECT_LT((representationFromDirection(d) - representationFromDirection(-d)).norm(), 1e-12);
  EXPECT_LT((representationFromDirection(d) - representationFromDirection(perp(d))).norm(), 1e-12);
}

TEST(BoundaryConditions, RightAngleCornersImposeTheSideValueAndOthersAverage) {
  const TriangleMesh square(testing::unitSquare(0.1));
  const BoundaryConditions bc = boundaryConditions(square);
  EXPECT_TRUE(bc.freeCorners.empty());
  for (int v = 0; v < square.vertexCount(); ++v) {
    EXPECT_EQ(bc.isDirichlet[v], square.isConstrainedVertex(v));
    if (bc.isDirichlet[v]) EXPECT_LT((bc.value.row(v) - Eigen::RowVector2d(1, 0)).norm(), 1e-12);
  }
  // Equilateral triangle: the 60 degree corners average vectors 120 degrees apart
  // (norm 0.5 > threshold): imposed, pointing half-way.
  const TriangleMesh tri(testing::equilateralTriangle(0.1));
  const BoundaryConditions bt = boundaryConditions(tri);
  EXPECT_TRUE(bt.freeCorners.empty());
  for (int v = 0; v < tri.vertexCount(); ++v)
    if (tri.isCornerVertex(v)) EXPECT_TRUE(bt.isDirichlet[v]);
}

TEST(BoundaryConditions, A135DegreeCornerIsLeftFree) {
  // A trapezoid with two 135 degree corners (and two 45 degree ones).
  const auto in = testing::meshShape({testing::polygonLoop({{0, 0}, {3, 0}, {2, 1}, {1, 1}})}, 0.1);
  const TriangleMesh mesh(in);
  const BoundaryConditions bc = boundaryConditions(mesh);
  EXPECT_EQ(bc.freeCorners.size(), 4u);  // 45 and 135 degrees both average to zero
  for (int v : bc.freeCorners) EXPECT_FALSE(bc.isDirichlet[v]);
}

TEST(BoundaryConditions, DomainWithoutDirichletVertexThrowsNamingIt) {
  const TriangleMesh mesh(testing::unitSquare(0.25));
  BoundaryConditionOptions options;
  options.freeCornerThreshold = 2.0;  // frees everything
  try {
    boundaryConditions(mesh, options);
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("domain 0"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace crossquad
