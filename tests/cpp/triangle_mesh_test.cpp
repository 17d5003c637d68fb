// TriangleMesh: adjacency, boundary loops and the checks that reject bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "mesh/mesh_summary.hpp"
#include "mesh/triangle_mesh.hpp"

namespace crossquad {
namespace {

// An nx by ny grid on [0, nx] x [0, ny], each cell split into two triangles, one
// domain per half (x < split and x >= split) so there is an interface when split > 0.
TriangleMeshInput gridInput(int nx, int ny, int split = 0) {
  TriangleMeshInput in;
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (nx + 1) + i); };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      in.positions.push_back(i);
      in.positions.push_back(j);
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int domain = (split > 0 && i >= split) ? 1 : 0;
      in.triangles.insert(in.triangles.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      in.triangles.insert(in.triangles.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      in.triangleDomain.push_back(domain);
      in.triangleDomain.push_back(domain);
    }
  auto addEdge = [&](std::uint32_t a, std::uint32_t b, int curve) {
    in.constrainedEdges.push_back(a);
    in.constrainedEdges.push_back(b);
    in.constrainedEdgeCurve.push_back(curve);
  };
  for (int i = 0; i < nx; ++i) {
    addEdge(id(i, 0), id(i + 1, 0), 0);
    addEdge(id(i, ny), id(i + 1, ny), 2);
  }
  for (int j = 0; j < ny; ++j) {
    addEdge(id(0, j), id(0, j + 1), 3);
    addEdge(id(nx, j), id(nx, j + 1), 1);
    if (split > 0) addEdge(id(split, j), id(split, j + 1), 4);
  }
  in.domainCount = split > 0 ? 2 : 1;
  in.curveCount = 5;
  return in;
}

TEST(TriangleMesh, GridCountsAndAdjacency) {
  const TriangleMesh mesh(gridInput(4, 3));
  EXPECT_EQ(mesh.vertexCount(), 20);
  EXPECT_EQ(mesh.triangleCount(), 24);
  // Euler: V - E + F = 1 for a disk (F without the outer face).
  EXPECT_EQ(mesh.vertexCount() - mesh.edgeCount() + mesh.triangleCount(), 1);
  int boundaryEdges = 0;
  for (int e = 0; e < mesh.edgeCount(); ++e) {
    const auto& et = mesh.edgeTriangles(e);
    if (et[1] < 0) {
      ++boundaryEdges;
      EXPECT_TRUE(mesh.isConstrainedEdge(e));
    }
  }
  EXPECT_EQ(boundaryEdges, 14);
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    EXPECT_NEAR(mesh.triangleArea(t), 0.5, 1e-15);
    for (int i = 0; i < 3; ++i) {
      const int nb = mesh.neighbour(t, i);
      if (nb < 0) continue;
      bool back = false;
      for (int j = 0; j < 3; ++j) back = back || mesh.neighbour(nb, j) == t;
      EXPECT_TRUE(back) << "neighbour relation must be symmetric";
    }
  }
  EXPECT_EQ(mesh.findEdge(0, 1), mesh.findEdge(1, 0));
  EXPECT_EQ(mesh.findEdge(0, 19), -1);
  EXPECT_DOUBLE_EQ(mesh.minEdgeLength(), 1.0);
  EXPECT_NEAR(mesh.maxEdgeLength(), std::sqrt(2.0), 1e-15);
}

TEST(TriangleMesh, DomainLoopsRunCounterClockwise) {
  const TriangleMesh mesh(gridInput(4, 3, 2));
  ASSERT_EQ(mesh.domainCount(), 2);
  for (int d = 0; d < 2; ++d) {
    ASSERT_EQ(mesh.domainLoops(d).size(), 1u);
    const auto& loop = mesh.domainLoops(d)[0].vertices;
    EXPECT_EQ(loop.size(), 10u);  // 2 x 3 block: perimeter 10
    double area = 0;
    for (std::size_t i = 0; i < loop.size(); ++i) {
      const auto& p = mesh.point(loop[i]);
      const auto& q = mesh.point(loop[(i + 1) % loop.size()]);
      area += p.x() * q.y() - q.x() * p.y();
    }
    EXPECT_NEAR(0.5 * area, 6.0, 1e-12) << "domain on the left means positive signed area";
  }
}

TEST(TriangleMesh, RejectsClockwiseTriangle) {
  auto in = gridInput(2, 2);
  std::swap(in.triangles[1], in.triangles[2]);
  EXPECT_THROW({ TriangleMesh mesh(in); }, std::invalid_argument);
}

TEST(TriangleMesh, RejectsUntaggedBoundaryEdge) {
  auto in = gridInput(2, 2);
  in.constrainedEdges.resize(in.constrainedEdges.size() - 2);
  in.constrainedEdgeCurve.pop_back();
  try {
    TriangleMesh mesh(in);
    FAIL() << "an untagged boundary edge must be rejected";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not tagged"), std::string::npos) << e.what();
  }
}

TEST(TriangleMesh, RejectsUntaggedInterface) {
  auto in = gridInput(4, 2, 2);
  // Drop the interface edges (curve 4).
  TriangleMeshInput cut = in;
  cut.constrainedEdges.clear();
  cut.constrainedEdgeCurve.clear();
  for (std::size_t i = 0; i < in.constrainedEdgeCurve.size(); ++i) {
    if (in.constrainedEdgeCurve[i] == 4) continue;
    cut.constrainedEdges.push_back(in.constrainedEdges[2 * i]);
    cut.constrainedEdges.push_back(in.constrainedEdges[2 * i + 1]);
    cut.constrainedEdgeCurve.push_back(in.constrainedEdgeCurve[i]);
  }
  EXPECT_THROW({ TriangleMesh mesh(cut); }, std::invalid_argument);
}

TEST(TriangleMesh, RejectsOutOfRangeAndNonFinite) {
  auto in = gridInput(2, 2);
  in.triangles[4] = 99;
  EXPECT_THROW({ TriangleMesh mesh(in); }, std::invalid_argument);
  in = gridInput(2, 2);
  in.positions[3] = std::nan("");
  EXPECT_THROW({ TriangleMesh mesh(in); }, std::invalid_argument);
  in = gridInput(2, 2);
  in.triangleDomain[0] = 3;
  EXPECT_THROW({ TriangleMesh mesh(in); }, std::invalid_argument);
  in = gridInput(2, 2);
  in.constrainedEdges[0] = 0;
  in.constrainedEdges[1] = 8;  // a diagonal that is not an edge
  EXPECT_THROW({ TriangleMesh mesh(in); }, std::invalid_argument);
}

TEST(TriangleMesh, RejectsTripleEdge) {
  auto in = gridInput(1, 1);
  // A third triangle on the diagonal (0, 3), on the same side as one of the others.
  in.positions.insert(in.positions.end(), {2.0, 0.5});
  in.triangles.insert(in.triangles.end(), {0, 4, 3});
  in.triangleDomain.push_back(0);
  EXPECT_THROW({ TriangleMesh mesh(in); }, std::invalid_argument);
}

TEST(TriangleMesh, KeepsTangentsPerVertex) {
  auto in = gridInput(2, 2);
  in.tangentVertex = {0, 0, 1};
  in.tangentCurve = {0, 3, 0};
  in.tangentDirection = {2, 0, 0, 1, 1, 0};
  in.cornerVertices = {0};
  const TriangleMesh mesh(in);
  ASSERT_EQ(mesh.boundaryTangents(0).size(), 2u);
  EXPECT_NEAR(mesh.boundaryTangents(0)[0].direction.x(), 1.0, 1e-15) << "directions are normalised";
  EXPECT_TRUE(mesh.isCornerVertex(0));
  EXPECT_FALSE(mesh.isCornerVertex(1));
  EXPECT_TRUE(mesh.isConstrainedVertex(1));
  EXPECT_FALSE(mesh.isConstrainedVertex(4));
}

TEST(MeshSummary, GridFigures) {
  const TriangleMesh mesh(gridInput(4, 3, 2));
  const MeshSummary s = summarizeMesh(mesh);
  EXPECT_EQ(s.vertices, 20);
  EXPECT_EQ(s.triangles, 24);
  EXPECT_EQ(s.constrainedEdges, 17);
  EXPECT_EQ(s.interfaceEdges, 3);
  EXPECT_NEAR(s.minAngleDeg, 45.0, 1e-12);
  EXPECT_NEAR(s.maxAngleDeg, 90.0, 1e-12);
  EXPECT_EQ(s.obtuseOppositeConstrained, 0);
  ASSERT_EQ(s.areaPerDomain.size(), 2u);
  EXPECT_NEAR(s.areaPerDomain[0], 6.0, 1e-12);
  EXPECT_NEAR(s.areaPerDomain[1], 6.0, 1e-12);
  EXPECT_EQ(s.loopsPerDomain, (std::vector<int>{1, 1}));
}

TEST(MeshSummary, CountsObtuseAngleOppositeBoundary) {
  // One triangle with a 120 degree angle opposite its (boundary) base.
  TriangleMeshInput in;
  in.positions = {0, 0, 2, 0, 1, 0.57735026919};
  in.triangles = {0, 1, 2};
  in.triangleDomain = {0};
  in.constrainedEdges = {0, 1, 1, 2, 2, 0};
  in.constrainedEdgeCurve = {0, 0, 0};
  const MeshSummary s = summarizeMesh(TriangleMesh(in));
  EXPECT_EQ(s.obtuseOppositeConstrained, 1);
  EXPECT_NEAR(s.maxAngleDeg, 120.0, 1e-6);
}

TEST(MeshSummary, FindsPassagesWithNoVertexAcross) {
  // A strip one cell high: every free edge joins the two long sides, far apart
  // along the boundary loop.
  const MeshSummary strip = summarizeMesh(TriangleMesh(gridInput(6, 1)));
  EXPECT_GT(strip.narrowPassageEdges, 0);
  EXPECT_NEAR(strip.narrowestPassage, 1.0, 1e-12) << "the vertical edges";
  EXPECT_GT(strip.narrowestPassageAt.x(), 0.0);
  EXPECT_LT(strip.narrowestPassageAt.x(), 6.0);
  // Three cells high: edges between boundary vertices only cut the corners.
  const MeshSummary block = summarizeMesh(TriangleMesh(gridInput(6, 3)));
  EXPECT_EQ(block.narrowPassageEdges, 0);
  EXPECT_EQ(block.narrowestPassage, 0.0);
}

}  // namespace
}  // namespace crossquad
