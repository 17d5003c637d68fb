// The corner scaled Jacobians of the quads around one vertex, with their gradients
// with respect to that vertex's position: the smooth pieces of the vertex optimisers'
// nonsmooth objectives (the minimum of the pieces, the sum of each quad's minimum).
//
// A corner k of a counter-clockwise quad p has e1 = p[k+1] - p[k], e2 = p[k-1] - p[k]
// and s = cross(e1, e2) / (|e1| |e2|) (quad_quality.hpp), so
//   ds/de1 = (e2.y, -e2.x) / (|e1| |e2|) - s e1 / |e1|^2,
//   ds/de2 = (-e1.y, e1.x) / (|e1| |e2|) - s e2 / |e2|^2,
// and the vertex p[k] moves both edges (gradient -(ds/de1 + ds/de2)), p[k+1] only e1,
// p[k-1] only e2, the opposite corner p[k+2] neither (gradient 0).
#pragma once

#include <array>
#include <iterator>
#include <vector>

#include <Eigen/Core>

namespace crossquad {

struct CornerPiece {
  double value = 0;          ///< the corner's scaled Jacobian
  Eigen::Vector2d gradient;  ///< d value / d (position of the vertex)
};

/// The 4 corners of `quad` (vertex indices into x, counter-clockwise) with their
/// gradients with respect to vertex `v`, which is one of its corners. A corner with
/// an edge of length 0 has value 0 and gradient 0 (as quadScaledJacobian).
std::array<CornerPiece, 4> quadCornersAround(const std::vector<Eigen::Vector2d>& x, const std::array<int, 4>& quad,
                                             int v);

/// The worst (smallest value) of a non-empty range of corner pieces, the first of
/// equal ones.
template <class Pieces>
const CornerPiece& worstCorner(const Pieces& pieces) {
  const CornerPiece* worst = &*std::begin(pieces);
  for (const CornerPiece& c : pieces)
    if (c.value < worst->value) worst = &c;
  return *worst;
}

/// The point of smallest norm in the convex hull of `points` (2D; (0, 0) when the
/// hull contains the origin or `points` is empty). For the gradients of the active
/// pieces of min_i f_i it is the steepest ascent direction (Freitag, Plassmann,
/// "Local optimization-based simplicial mesh untangling and improvement", 2000):
/// every active piece rises at rate at least |d|^2 along it, and d = 0 says no
/// direction raises all of them.
Eigen::Vector2d minimumNormInHull(const std::vector<Eigen::Vector2d>& points);

}  // namespace crossquad
