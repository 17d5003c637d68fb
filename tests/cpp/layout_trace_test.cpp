// Separatrix starts (eq. 11, concave corners) and tracing (section 3.2).
#include <gtest/gtest.h>

#include <cmath>

#include "field/cross_field.hpp"
#include "field/singularities.hpp"
#include "test_meshes.hpp"
#include "topology/separatrix_starts.hpp"
#include "topology/trace_separatrix.hpp"

namespace crossquad {
namespace {

struct Traced {
  TriangleMesh mesh;
  CrossFieldResult field;
  SingularityResult sing;
  SeparatrixStarts starts;
  TracedSeparatrices lines;
  double h = 0;
};

Traced traceShape(const TriangleMeshInput& input) {
  Traced r{TriangleMesh(input), {}, {}, {}, {}, 0};
  r.field = computeCrossField(r.mesh);
  r.sing = computeSingularities(r.mesh, r.field.field);
  r.starts = computeSeparatrixStarts(r.mesh, r.field.field, r.sing);
  double sum = 0;
  for (int e = 0; e < r.mesh.edgeCount(); ++e)
    sum += (r.mesh.point(r.mesh.edge(e)[0]) - r.mesh.point(r.mesh.edge(e)[1])).norm();
  r.h = sum / r.mesh.edgeCount();
  TraceOptions opt;
  opt.singularitySnap = r.h;
  opt.cornerSnap = 0.5 * r.h;
  r.lines = traceAllSeparatrices(r.mesh, r.field.field, r.sing, r.starts, opt);
  return r;
}

TEST(LayoutTrace, SquareHasNoStarts) {
  Traced r = traceShape(testing::unitSquare(0.1));
  EXPECT_TRUE(r.starts.starts.empty());
  EXPECT_TRUE(r.lines.lines.empty());
}

TEST(LayoutTrace, DiskValenceThreeHasThreeExits) {
  Traced r = traceShape(testing::disk({0, 0}, 1.0, 0.0, 0.08));
  ASSERT_EQ(r.sing.singularities.size(), 4u);
  for (std::size_t s = 0; s < r.sing.singularities.size(); ++s) {
    EXPECT_EQ(r.sing.singularities[s].valence, 3);
    EXPECT_EQ(r.starts.singularityStarts[s].size(), 3u);
  }
  EXPECT_TRUE(r.starts.problems.empty());
  // 12 starts; the four lines joining neighbouring singularities are traced once.
  int toSingularity = 0, toBoundary = 0;
  for (const auto& l : r.lines.lines) {
    if (l.end == TraceEnd::Singularity) ++toSingularity;
    if (l.end == TraceEnd::Boundary) ++toBoundary;
    for (const auto& p : l.polyline) EXPECT_LE(p.norm(), 1.0 + 1e-9);
  }
  EXPECT_EQ(toBoundary, 4);
  EXPECT_EQ(toSingularity, 4);
  EXPECT_EQ(r.lines.lines.size(), 8u);
}

TEST(LayoutTrace, LShapeCornerLinesReachTheFarBoundary) {
  Traced r = traceShape(testing::lShape(0.1));
  EXPECT_TRUE(r.sing.singularities.empty());
  ASSERT_EQ(r.sing.concaveCorners.size(), 1u);
  ASSERT_EQ(r.starts.cornerStarts[0].size(), 2u);
  ASSERT_EQ(r.lines.lines.size(), 2u);
  bool down = false, left = false;
  for (const auto& l : r.lines.lines) {
    EXPECT_EQ(l.end, TraceEnd::Boundary) << traceEndName(l.end);
    const Eigen::Vector2d e = l.polyline.back();
    if (std::abs(e.y()) < 1e-9 && std::abs(e.x() - 1) < 0.02) down = true;
    if (std::abs(e.x()) < 1e-9 && std::abs(e.y() - 1) < 0.02) left = true;
  }
  EXPECT_TRUE(down);
  EXPECT_TRUE(left);
}

TEST(LayoutTrace, EveryLineEndsWithABoundOnAnnulus) {
  Traced r = traceShape(testing::plateWithHole(0.1));
  for (const auto& l : r.lines.lines) {
    EXPECT_NE(l.end, TraceEnd::Degenerate);
    for (const auto& p : l.polyline) EXPECT_TRUE(p.allFinite());
  }
  TraceOptions tight;
  tight.maxLength = 0.3;  // shorter than any line: every one stops on the bound
  tight.singularitySnap = r.h;
  for (int s = 0; s < static_cast<int>(r.starts.starts.size()); ++s) {
    TracedSeparatrix l = traceSeparatrix(r.mesh, r.field.field, r.sing, r.starts, s, tight);
    EXPECT_LE(l.length, 0.3 + 0.2);
  }
}

}  // namespace
}  // namespace crossquad
