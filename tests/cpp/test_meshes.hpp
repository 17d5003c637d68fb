// Background triangulations of the shapes whose cross fields are known without the
// code, for the native tests: boundary sampled at spacing h on the exact curves (with
// the exact tangents), the interior filled with a hexagonal lattice kept at least
// 0.6 h from the boundary, and a Delaunay triangulation of all points (Bowyer-Watson).
// Keeping the lattice off the boundary's diametral circles makes every boundary
// segment a Delaunay edge and no angle opposite a boundary edge obtuse, so the
// cotangent weights are non-negative (the energy argument of DESIGN.md needs it).
#pragma once

#include <algorithm>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mesh/triangle_mesh.hpp"

namespace crossquad::testing {

/// A boundary curve, oriented along its loop: a segment a -> b, or the arc of centre
/// c and radius r from angle t0 to t1 (t1 < t0 runs clockwise).
struct TestCurve {
  bool arc = false;
  Eigen::Vector2d a{0, 0}, b{0, 0};
  Eigen::Vector2d c{0, 0};
  double r = 0, t0 = 0, t1 = 0;

  static TestCurve line(Eigen::Vector2d from, Eigen::Vector2d to);
  static TestCurve circleArc(Eigen::Vector2d centre, double radius, double from, double to);
  Eigen::Vector2d at(double s) const;       ///< s in [0, 1]
  Eigen::Vector2d tangent(double s) const;  ///< unit
  double length() const;
};

/// One domain bounded by loops of curves, each loop closed (end of the last curve =
/// start of the first). Every joint between two curves is a corner vertex.
using TestLoop = std::vector<TestCurve>;
TriangleMeshInput meshShape(const std::vector<TestLoop>& loops, double h);

/// A closed polygon (counter-clockwise or not) as a loop of lines.
TestLoop polygonLoop(const std::vector<Eigen::Vector2d>& corners);

TriangleMeshInput unitSquare(double h);
TriangleMeshInput rectangle(double width, double height, double h);
/// [0,2]^2 minus [1,2]x[1,2]: one concave corner at (1, 1).
TriangleMeshInput lShape(double h);
/// [0,3]x[0,2] minus [1,2]x[1,2]: concave corners at (1, 1) and (2, 1).
TriangleMeshInput uShape(double h);
/// The disk as one full arc starting at startAngle.
TriangleMeshInput disk(Eigen::Vector2d centre, double radius, double startAngle, double h);
/// Equilateral triangle of side 1 with its lower left corner at the origin; centroid
/// (0.5, sqrt(3)/6).
TriangleMeshInput equilateralTriangle(double h);
/// [0,2]^2 with a hole of radius 0.4 at (1, 1).
TriangleMeshInput plateWithHole(double h);
/// [0,2]x[0,1] without the quarter disks of radius 0.5 centred at (0,0) and (2,0);
/// mirror-symmetric about x = 1.
TriangleMeshInput quarterCircleRectangle(double h);

/// The input rotated by angle (radians) about centre: positions and tangents.
TriangleMeshInput rotatedInput(const TriangleMeshInput& in, double angle, Eigen::Vector2d centre);

}  // namespace crossquad::testing

// ---- A field and its singularities in one call, for the tests --------------------
#include "field/cross_field.hpp"
#include "field/singularities.hpp"

namespace crossquad::testing {

struct SolvedField {
  TriangleMesh mesh;
  CrossFieldResult field;
  SingularityResult singularities;
};

inline SolvedField solveField(const TriangleMeshInput& in, Normalisation method = Normalisation::Newton,
                              bool multilevel = true) {
  TriangleMesh mesh(in);
  CrossFieldOptions options;
  options.normalisation.method = method;
  options.normalisation.multilevel = multilevel;
  CrossFieldResult field = computeCrossField(mesh, options);
  SingularityResult sing = computeSingularities(mesh, field.field);
  return {std::move(mesh), std::move(field), std::move(sing)};
}

/// Largest distance from a point of `a` to the nearest point of `b` (inf if b is empty).
inline double hausdorffOneWay(const std::vector<Eigen::Vector2d>& a, const std::vector<Eigen::Vector2d>& b) {
  double worst = 0;
  for (const auto& p : a) {
    double best = 1e300;
    for (const auto& q : b) best = std::min(best, (p - q).norm());
    worst = std::max(worst, best);
  }
  return worst;
}

inline std::vector<Eigen::Vector2d> singularPoints(const SingularityResult& s) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& x : s.singularities) out.emplace_back(x.x, x.y);
  return out;
}

}  // namespace crossquad::testing
