// The field on the real background triangulations the TypeScript front end makes at
// the default size (tests/data/*.cqmesh, scripts/dump_mesh.mjs): concave corners are
// true C0 corners of the geometry, the default solver converges, the counts of issue 3.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "field/cross_field.hpp"
#include "field/singularities.hpp"
#include "io/mesh_input_file.hpp"
#include "test_meshes.hpp"

namespace crossquad {
namespace {

using namespace crossquad::testing;

TriangleMesh example(const std::string& name) {
  return TriangleMesh(readMeshInputFile(std::string(CROSSQUAD_SOURCE_DIR) + "/tests/data/" + name + ".cqmesh"));
}

struct Solved {
  CrossFieldResult field;
  SingularityResult sing;
};

Solved solve(const TriangleMesh& mesh) {
  Solved s{computeCrossField(mesh), {}};
  s.sing = computeSingularities(mesh, s.field.field);
  return s;
}

TEST(FieldExamples, TheStartOfAClosedHoleIsNotAConcaveCorner) {
  const TriangleMesh mesh = example("plate_with_hole");
  // The hole's start vertex is a corner vertex (a curve end) with one exact tangent;
  // the domain's angle summed from its triangles there is above 180 degrees.
  int holeStart = -1;
  for (int v = 0; v < mesh.vertexCount(); ++v)
    if (mesh.isCornerVertex(v) && mesh.boundaryTangents(v).size() == 1) holeStart = v;
  ASSERT_GE(holeStart, 0);
  double angle = 0;
  for (int t : mesh.vertexTriangles(holeStart)) {
    const auto& tri = mesh.triangle(t);
    int i = 0;
    while (tri[i] != holeStart) ++i;
    const Eigen::Vector2d a = mesh.point(tri[(i + 1) % 3]) - mesh.point(holeStart);
    const Eigen::Vector2d b = mesh.point(tri[(i + 2) % 3]) - mesh.point(holeStart);
    angle += std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
  }
  EXPECT_GT(angle * 180 / 3.14159265358979323846, 182);  // what the old rule tripped on

  const Solved s = solve(mesh);
  EXPECT_TRUE(s.field.converged);
  EXPECT_EQ(s.sing.concaveCorners.size(), 0u);
  EXPECT_EQ(s.sing.valence5, 4);
  EXPECT_EQ(s.sing.valence3, 0);
  EXPECT_TRUE(s.sing.boundaryResolved);
}

TEST(FieldExamples, DiskQuarterCirclesAndAerofoilCounts) {
  struct Case {
    const char* name;
    int v3, v5, indexSum, concave;
  };
  for (const Case& c : {Case{"disk", 4, 0, 4, 0}, Case{"rect_two_quarter_circles_sym", 0, 2, -2, 0},
                        Case{"aerofoil_3element", 0, 6, -6, 3}, Case{"symmetric_holes", 4, 20, -16, 0}}) {
    const TriangleMesh mesh = example(c.name);
    const Solved s = solve(mesh);
    EXPECT_TRUE(s.field.converged) << c.name << ": " << s.field.iterations << " iterations";
    EXPECT_EQ(s.sing.valence3, c.v3) << c.name;
    EXPECT_EQ(s.sing.valence5, c.v5) << c.name;
    EXPECT_EQ(s.sing.domainIndexSum[0], c.indexSum) << c.name;
    EXPECT_TRUE(s.sing.boundaryResolved) << c.name;
    // The aerofoil's three sharp trailing edges are the only true corners of its
    // holes (the leading edges join two splines with one tangent); the plate's and
    // the holes' circles have none.
    EXPECT_EQ(static_cast<int>(s.sing.concaveCorners.size()), c.concave) << c.name;
    for (const auto& k : s.sing.concaveCorners) EXPECT_GT(k.angleDeg, 270) << c.name;
  }
}

TEST(FieldExamples, NewtonConvergesAtTheDefaultSizeAndTheBoundIsReported) {
  // Before the coarse-to-fine hierarchy the disk at the default size (4567 vertices)
  // hit the bound of 200 Newton iterations with a max change of 0.2.
  const TriangleMesh mesh = example("disk");
  const CrossFieldResult r = computeCrossField(mesh);
  EXPECT_TRUE(r.converged);
  EXPECT_LT(r.finalMaxChange, 1e-6);
  EXPECT_LT(r.fineIterations, 40);
  EXPECT_GE(r.levelUnknowns.size(), 3u);
  EXPECT_EQ(r.iterations, r.fineIterations + r.coarseIterations);

  CrossFieldOptions bounded;
  bounded.normalisation.maxNewtonIterations = 3;
  const CrossFieldResult b = computeCrossField(mesh, bounded);
  EXPECT_FALSE(b.converged);
  EXPECT_EQ(b.fineIterations, 3);
  EXPECT_GT(b.finalMaxChange, 1e-6);
}

}  // namespace
}  // namespace crossquad
