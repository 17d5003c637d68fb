// Singularities of the directionality field (paper section 3.1): the zeros of the
// piecewise-linear interpolant of the representation field, with their Poincare
// index (Prop. 1: -1 or +1 per triangle) and the cross-field valence 4 - index, plus
// the geometric singularities (concave corners) and a per-loop check that the
// boundary is resolved finely enough for the discrete field to wind as the geometry
// says it must.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "mesh/triangle_mesh.hpp"

namespace crossquad {

struct SingularityOptions {
  /// A corner vertex is a true C0 corner when the exact tangents of the curves meeting
  /// there (TriangleMesh::boundaryTangents) turn by more than this (degrees); a
  /// concave corner is a C0 corner whose interior angle in a domain exceeds 180
  /// degrees by more than this. A corner vertex with a single tangent (the start of a
  /// closed curve) or two tangents continuing each other within it is smooth, whatever
  /// the angle summed from its triangles (180 + 360 / N at the start of a circle of N
  /// samples). The same rule decides which vertices the winding check counts as corners.
  double concaveToleranceDeg = 2.0;
  /// As BoundaryConditionOptions::freeCornerThreshold: corners whose two tangents
  /// average to less than this were left free and may add or take one unit of
  /// boundary winding (the field chooses which way it turns there).
  double freeCornerThreshold = 0.3;
  /// A vertex vector shorter than this is a zero of the field at that vertex.
  double zeroNorm = 1e-14;
};

struct FieldSingularity {
  int triangle = -1;  ///< the triangle holding the zero (the owner if on an edge)
  int vertex = -1;    ///< >= 0 when the zero is exactly at this vertex
  double x = 0, y = 0;
  int index = 0;    ///< +1 or -1 (Prop. 1); any integer for a zero at a vertex
  int valence = 4;  ///< 4 - index: 3 or 5
  int domain = 0;
};

struct ConcaveCorner {
  int vertex = -1;
  double x = 0, y = 0;
  double angleDeg = 0;  ///< interior angle in `domain`, from the exact tangents
  int domain = 0;
};

/// One boundary loop of one domain (TriangleMesh::domainLoops, domain on the left).
struct LoopWindingCheck {
  int domain = 0;
  int loop = 0;
  /// Turns of the representation field along the loop (edge angles in (-pi, pi]).
  int discreteWinding = 0;
  /// 4 x (turning of the loop: +1 outer, -1 hole) minus, per corner of turn tau,
  /// (4 tau - reduce(4 tau)) / 2 pi: what a resolved boundary must give.
  int geometricWinding = 0;
  int ambiguousCorners = 0;  ///< free corners: each may shift the winding by one
  bool resolved = true;      ///< discrete winding matches the geometry
};

struct SingularityResult {
  std::vector<FieldSingularity> singularities;
  std::vector<ConcaveCorner> concaveCorners;
  std::vector<LoopWindingCheck> loops;
  std::vector<int> domainIndexSum;  ///< per domain: sum of the indices inside
  /// false if any loop is under-resolved (the field cannot be trusted there).
  bool boundaryResolved = true;
  int valence3 = 0, valence5 = 0;
};

/// field: n by 2 representation vectors (need not be unit; zeros at vertices are
/// handled). Each zero of the PL field is reported once: a zero on an edge belongs to
/// the triangle in which that edge runs from its larger to its smaller vertex index.
SingularityResult computeSingularities(const TriangleMesh& mesh, const Eigen::MatrixX2d& field,
                                       const SingularityOptions& options = {});

}  // namespace crossquad
