// Figures of a checked background triangulation, computed in the core so that the
// front end's own quality report can be cross-checked independently.
#pragma once

#include <array>
#include <vector>

#include "mesh/triangle_mesh.hpp"

namespace crossquad {

struct MeshSummary {
  int vertices = 0;
  int triangles = 0;
  int edges = 0;
  int constrainedEdges = 0;  ///< boundary + interface edges
  int interfaceEdges = 0;    ///< constrained edges with triangles of two domains
  int constrainedVertices = 0;
  std::vector<int> loopsPerDomain;  ///< boundary loops of each domain (1 + holes)
  std::vector<double> areaPerDomain;
  double minEdgeLength = 0;
  double maxEdgeLength = 0;
  double minAngleDeg = 0;
  double maxAngleDeg = 0;
  /// Triangles whose angle opposite a constrained edge exceeds 90 degrees: these
  /// give negative cotangent weights on the boundary (DESIGN.md, energy argument).
  int obtuseOppositeConstrained = 0;
  /// Free edges joining two boundary (or interface) vertices that are not close
  /// along the boundary: a passage of the domain (a gap between two loops, a thin
  /// slot, a strip between a curve and an interface) with no vertex across it. The
  /// field cannot turn inside such a passage, so separatrices and blocks there are
  /// not resolved; the remedy is a finer background triangulation.
  int narrowPassageEdges = 0;
  double narrowestPassage = 0;               ///< length of the shortest such edge (0 if none)
  Eigen::Vector2d narrowestPassageAt{0, 0};  ///< its midpoint
  /// The narrowest gap of the domain below twice the mean edge length: the shortest
  /// distance between two boundary vertices on different loops of one domain (a hole
  /// near the outer boundary or near another hole). 0 if none. The layout merges lines closer
  /// than about half the mean edge, so a gap narrower than the mean edge loses the
  /// lines inside it. Thin parts of one loop (a slot, a sharp wedge) are not counted:
  /// near a sharp corner every pair of sides is close.
  double narrowestGap = 0;
  Eigen::Vector2d narrowestGapAt{0, 0};  ///< the midpoint of the two vertices
  double meanEdgeLength = 0;
};

/// Counts, angles and per-domain loops/areas of `mesh`.
MeshSummary summarizeMesh(const TriangleMesh& mesh);

/// The three corner angles of triangle t in radians, angle i at vertex i.
std::array<double, 3> triangleAngles(const TriangleMesh& mesh, int t);

}  // namespace crossquad
