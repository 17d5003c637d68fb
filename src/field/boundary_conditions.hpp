// Dirichlet values of the representation field (paper section 2.2): on every
// constrained vertex the representation vector of the exact curve tangent there; at a
// corner (or an interface T-junction) the normalised average of the vectors of all
// curves meeting there.
//
// Separate and joint modes: interfaces are constrained edges of T_h, so their
// vertices get Dirichlet values here in both modes and the field of one domain never
// sees the field of its neighbour: the two modes differ upstream (one triangulation
// of all domains or one per domain), not in this stage. The one exception is a corner
// left free (below) that lies on an interface: there the two domains share an
// unknown, as they share the vertex.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "mesh/triangle_mesh.hpp"

namespace crossquad {

struct BoundaryConditionOptions {
  /// A corner whose averaged representation vector is shorter than this has no
  /// defined direction (a 135 or 225 degree corner averages two opposite vectors) and
  /// is left free instead of imposing a meaningless value. 0.3 keeps the 120 degree
  /// corner of an equilateral triangle (norm 0.5) and frees corners within about
  /// 10 degrees of 135 / 225 (norm cos(2 * angle) < 0.3).
  double freeCornerThreshold = 0.3;
};

struct BoundaryConditions {
  /// Per vertex: true where the field is imposed (Dirichlet).
  std::vector<bool> isDirichlet;
  /// n by 2: the imposed unit representation vector (zero where free).
  Eigen::MatrixX2d value;
  /// Constrained vertices left free because their tangents cancel (see the option).
  std::vector<int> freeCorners;
  /// Constrained vertices without any exact tangent, whose value was taken from the
  /// polyline of their constrained edges instead (a front-end fault worth reporting).
  std::vector<int> polylineFallback;
};

/// Throws std::invalid_argument naming the domain if some domain ends up with no
/// Dirichlet vertex at all (its field would be undetermined).
BoundaryConditions boundaryConditions(const TriangleMesh& mesh, const BoundaryConditionOptions& options = {});

}  // namespace crossquad
