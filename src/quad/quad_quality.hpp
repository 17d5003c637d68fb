// Quality and topology of a quad mesh, exactly as ../shared/CONTRACT.md section 3
// defines them (binding):
//   scaled Jacobian of a quad: min over its 4 corners of cross(e1, e2) / (|e1| |e2|),
//     e1 = p[k+1] - p[k], e2 = p[k-1] - p[k] (the two edges leaving corner k in
//     counter-clockwise order); 1 for a square, <= 0 inverted; 0 for a corner with a
//     zero-length edge;
//   minAngleDeg of a quad: its smallest corner angle, the unsigned angle between e1
//     and e2 in [0, 180] degrees;
//   min, mean and p5 (5th percentile, linear interpolation between order statistics
//     at rank 0.05 (n - 1)) over the quads;
//   inverted: quads with a corner of scaled Jacobian <= 0;
//   valence: the number of mesh edges at a vertex; irregularInterior: vertices not on
//     the mesh boundary whose valence is not 4;
//   conforming: every edge used by at most two quads, in opposite directions when two
//     (consistent orientation), and, when the expected boundary edges are given,
//     the edges used once are exactly those (so a hanging node or an interface
//     discretised twice shows as a boundary edge that should not be one).
// Totals over the whole mesh, and per domain (each domain's quads on their own).
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace crossquad {

/// cross(e1, e2) / (|e1| |e2|) at `at`, e1 = next - at, e2 = prev - at; 0 if an edge has length 0.
double cornerScaledJacobian(const Eigen::Vector2d& prev, const Eigen::Vector2d& at, const Eigen::Vector2d& next);
/// Corners counter-clockwise.
double quadScaledJacobian(const std::array<Eigen::Vector2d, 4>& p) noexcept;
/// Quad `q` given as vertex indices into `x`.
double quadScaledJacobian(const std::vector<Eigen::Vector2d>& x, const std::array<int, 4>& q) noexcept;
/// The smallest scaled Jacobian of quads[first, first + count) (1 for none).
double minQuadScaledJacobian(const std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 4>>& quads,
                             std::size_t first, std::size_t count);
double quadMinAngleDeg(const std::array<Eigen::Vector2d, 4>& p);

struct QualityStats {
  double min = 0, mean = 0, p5 = 0;
};
QualityStats qualityStats(std::vector<double> values);

struct DomainQuadQuality {
  int domain = 0;
  int quads = 0, vertices = 0, irregularInterior = 0, inverted = 0;
  QualityStats minAngleDeg, scaledJacobian;
};

struct QuadQuality {
  int quads = 0;
  int triangles = 0;  ///< always 0: all-quad
  int vertices = 0;   ///< vertices used by a quad
  int boundaryVertices = 0;
  int irregularInterior = 0;
  int inverted = 0;
  bool conforming = true;
  int nonConformingEdges = 0;
  std::vector<std::string> conformityProblems;  ///< the first few, with vertex indices
  QualityStats minAngleDeg, scaledJacobian;
  std::vector<int> valence;                                 ///< per vertex (0 for an unused vertex)
  std::vector<char> boundaryVertex;                         ///< per vertex: on an edge used by one quad
  std::vector<double> quadScaledJacobian, quadMinAngleDeg;  ///< per quad
  std::vector<DomainQuadQuality> domains;                   ///< per domain index present in quadDomain
};

/// `quads` counter-clockwise vertex indices; `quadDomain` one per quad (may be
/// empty: all domain 0); `expectedBoundaryEdges` the mesh edges that must be used by
/// exactly one quad (empty: not checked).
QuadQuality measureQuadQuality(const std::vector<Eigen::Vector2d>& vertices,
                               const std::vector<std::array<int, 4>>& quads, const std::vector<int>& quadDomain = {},
                               const std::vector<std::array<int, 2>>& expectedBoundaryEdges = {});

}  // namespace crossquad
