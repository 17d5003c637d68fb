// The background triangulation T_h as the core sees it: flat arrays in (exactly what
// crosses the WebAssembly bridge), a checked mesh with adjacency out.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>

namespace crossquad {

/// What the front end (or a native test) hands to the core. All arrays are flat.
struct TriangleMeshInput {
  std::vector<double> positions;                   ///< 2n: x0, y0, x1, y1, ...
  std::vector<std::uint32_t> triangles;            ///< 3m: counter-clockwise (y up)
  std::vector<std::int32_t> triangleDomain;        ///< m: domain index of each triangle
  std::vector<std::uint32_t> constrainedEdges;     ///< 2k: boundary and interface edges
  std::vector<std::int32_t> constrainedEdgeCurve;  ///< k: curve index of each edge
  /// Exact boundary tangents: entry i says that curve tangentCurve[i] passes
  /// through vertex tangentVertex[i] with unit direction tangentDirection[2i..2i+1]
  /// (sign arbitrary). One entry at a smooth point, one per curve piece at a corner.
  std::vector<std::uint32_t> tangentVertex;
  std::vector<std::int32_t> tangentCurve;
  std::vector<double> tangentDirection;
  /// Vertices that are geometric corners or curve ends (kept from the geometry).
  std::vector<std::uint32_t> cornerVertices;
  int domainCount = 1;
  int curveCount = 0;
};

/// An exact boundary tangent at a vertex (see TriangleMeshInput).
struct BoundaryTangent {
  int curve;
  Eigen::Vector2d direction;  ///< unit length, sign arbitrary
};

/// A closed loop of boundary vertices of one domain.
struct BoundaryLoop {
  std::vector<int> vertices;  ///< in order; the first is not repeated at the end
};

/// A checked triangle mesh with the adjacency every later stage needs.
/// Invariants after construction (else std::invalid_argument with the reason):
/// every triangle has positive area, every edge has at most two triangles, every
/// edge with one triangle (the mesh boundary) is a constrained edge, every index is
/// in range, every domain tag is in [0, domainCount).
class TriangleMesh {
 public:
  explicit TriangleMesh(const TriangleMeshInput& input);

  int vertexCount() const { return static_cast<int>(points_.size()); }
  int triangleCount() const { return static_cast<int>(triangles_.size()); }
  int edgeCount() const { return static_cast<int>(edges_.size()); }
  int domainCount() const { return domainCount_; }
  int curveCount() const { return curveCount_; }

  const Eigen::Vector2d& point(int v) const { return points_[v]; }
  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  /// Vertex indices of triangle t, counter-clockwise.
  const std::array<int, 3>& triangle(int t) const { return triangles_[t]; }
  int triangleDomain(int t) const { return triangleDomain_[t]; }
  double triangleArea(int t) const;

  /// Unique undirected edges, (smaller vertex, larger vertex).
  const std::array<int, 2>& edge(int e) const { return edges_[e]; }
  /// The one or two triangles on edge e (-1 where there is none).
  const std::array<int, 2>& edgeTriangles(int e) const { return edgeTriangles_[e]; }
  /// Edge opposite vertex i (0, 1, 2) of triangle t: the edge (t[i+1], t[i+2]).
  int triangleEdge(int t, int i) const { return triangleEdges_[t][i]; }
  /// Triangle across the edge opposite vertex i of t, or -1 on the mesh boundary.
  int neighbour(int t, int i) const;
  /// Edge index of (a, b), or -1 if a and b are not joined.
  int findEdge(int a, int b) const;

  /// Curve index of a constrained (boundary or interface) edge, or -1 for a free edge.
  int edgeCurve(int e) const { return edgeCurve_[e]; }
  bool isConstrainedEdge(int e) const { return edgeCurve_[e] >= 0; }
  /// True for vertices on a constrained edge (boundary or interface).
  bool isConstrainedVertex(int v) const { return constrainedVertex_[v]; }
  bool isCornerVertex(int v) const { return cornerVertex_[v]; }

  const std::vector<BoundaryTangent>& boundaryTangents(int v) const { return tangents_[v]; }
  /// Triangles around vertex v (any order).
  const std::vector<int>& vertexTriangles(int v) const { return vertexTriangles_[v]; }

  /// The boundary of domain d as closed loops of vertices, each running with the
  /// domain on its left (outer boundary counter-clockwise, holes clockwise). Built
  /// from the edges that have exactly one triangle of domain d.
  const std::vector<BoundaryLoop>& domainLoops(int d) const { return domainLoops_[d]; }

  /// Shortest and longest edge length.
  double minEdgeLength() const;
  double maxEdgeLength() const;
  /// Mean edge length (0 without edges): the background size h the layout works in.
  double meanEdgeLength() const;

 private:
  void buildDomainLoops();

  std::vector<Eigen::Vector2d> points_;
  std::vector<std::array<int, 3>> triangles_;
  std::vector<int> triangleDomain_;
  std::vector<std::array<int, 2>> edges_;
  std::vector<std::array<int, 2>> edgeTriangles_;
  std::vector<std::array<int, 3>> triangleEdges_;
  std::vector<int> edgeCurve_;
  std::vector<bool> constrainedVertex_;
  std::vector<bool> cornerVertex_;
  std::vector<std::vector<BoundaryTangent>> tangents_;
  std::vector<std::vector<int>> vertexTriangles_;
  std::vector<std::vector<int>> vertexEdges_;
  std::unordered_map<std::uint64_t, int> findEdgeMap_;
  std::vector<std::vector<BoundaryLoop>> domainLoops_;
  int domainCount_ = 1;
  int curveCount_ = 0;
};

}  // namespace crossquad
