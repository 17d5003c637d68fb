// Where separatrices begin (paper sections 3.2 and 3.3).
//
// Field singularities: the separatrices of a singular point S0 cross the boundary of
// its singular region (its triangle, or the triangles around it when S0 lies on an
// edge or a vertex) at the points P where a branch of the interpolated cross points
// along S0P (eq. 11). On each boundary edge the function
//   g(P) = arg u(P) - 4 arg(P - S0)   (reduced to (-pi, pi])
// vanishes exactly there; its zeros are found by sampling and bisection. By the
// degree argument there are at least `valence` of them (3 for index +1, 5 for -1);
// exactly that many for a generic piecewise-linear field.
//
// Concave corners (geometric singularities, 3.3): a corner of interior angle a starts
// round(a / 90) - 1 separatrices into the domain, splitting the angle into equal
// parts (right angles for 270 degrees); the tracer then follows the cross branch
// closest to each such direction, so the lines are aligned with the field.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "field/singularities.hpp"
#include "mesh/triangle_mesh.hpp"

namespace crossquad {

enum class SeparatrixSource { FieldSingularity, ConcaveCorner };

struct SeparatrixStart {
  SeparatrixSource source = SeparatrixSource::FieldSingularity;
  int sourceIndex = -1;          ///< index into singularities or concaveCorners
  Eigen::Vector2d origin{0, 0};  ///< the singular point or corner vertex
  /// Where tracing proceeds from: a point P on the singular region's boundary (eq. 11),
  /// or the corner vertex itself.
  Eigen::Vector2d point{0, 0};
  Eigen::Vector2d direction{1, 0};  ///< unit, pointing away from the origin
  int domain = 0;
  int vertex = -1;  ///< the corner vertex for a concave corner start
};

struct SeparatrixStartOptions {
  /// Samples per edge of the singular region boundary for the zero search of g;
  /// doubled (up to maxSamplesPerEdge) while the zero count differs from the valence.
  int samplesPerEdge = 64;
  int maxSamplesPerEdge = 4096;
  /// A singular point closer than this (relative to the triangle's shortest edge) to
  /// an edge or vertex of its triangle is treated as lying on it: the region then
  /// holds the neighbouring triangle(s) too (the paper's "latter case").
  double onEdgeTolerance = 1e-6;
};

struct SeparatrixStarts {
  std::vector<SeparatrixStart> starts;
  /// Per field singularity: its start indices (valence of them when all went well).
  std::vector<std::vector<int>> singularityStarts;
  /// Per concave corner: its start indices.
  std::vector<std::vector<int>> cornerStarts;
  /// Per field singularity: the triangles of its singular region.
  std::vector<std::vector<int>> singularRegion;
  /// Per triangle: the field singularity whose region holds it, or -1.
  std::vector<int> triangleSingularity;
  /// Singularities whose zero count differed from their valence, etc.
  struct Problem {
    std::string what;
    Eigen::Vector2d where{0, 0};
  };
  std::vector<Problem> problems;
};

/// field: n by 2 representation vectors (the converged unit field).
SeparatrixStarts computeSeparatrixStarts(const TriangleMesh& mesh, const Eigen::MatrixX2d& field,
                                         const SingularityResult& singularities,
                                         const SeparatrixStartOptions& options = {});

}  // namespace crossquad
