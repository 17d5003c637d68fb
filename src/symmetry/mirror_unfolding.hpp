// Meshing a mirror-symmetric input on its fundamental domain (the half, or the
// quarter for two perpendicular axes) and unfolding the results by reflection.
//
// Why: a converged cross field is pinned by the background mesh only to about one
// edge length, and the layout amplifies that (a separatrix that leaves a singularity a
// fraction of h off its mirror position ends on another hole a few h off). Solved on
// the fundamental domain, with each axis a boundary curve along which the cross is
// aligned (the symmetric field of a domain that the axis crosses at right angles), and
// reflected, the field, singularities, layout and quads are mirror images exactly.
//
// The front end (web/lib/geometry/mirror_symmetry.ts) finds the axes and triangulates
// the fundamental domain; the core unfolds the mesh here (vertices on an axis shared,
// triangles reflected with their orientation restored, the axis edges no longer
// constrained) and every later result in unfold_results / unfold_layout.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "layout/plane_geometry.hpp"
#include "mesh/triangle_mesh.hpp"

namespace crossquad {

/// A mirror axis of the input and how the reflection maps its curves.
struct MirrorAxis {
  Eigen::Vector2d point{0, 0};
  Eigen::Vector2d direction{0, 1};  ///< unit
  /// The curve index the fundamental mesh gives the segments of this axis (its
  /// constrained edges on the axis); >= the input's curve count.
  int curve = -1;
  /// curveMirror[c]: the curve the reflection maps curve c onto (c itself for a curve
  /// the axis crosses), for every input curve. Axis curves map to themselves.
  std::vector<int> curveMirror;

  Eigen::Vector2d reflect(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d r = p - point;
    return point + 2 * r.dot(direction) * direction - r;
  }
  Eigen::Vector2d reflectDirection(const Eigen::Vector2d& d) const { return 2 * d.dot(direction) * direction - d; }
  /// Signed distance of p from the axis (positive on the left of `direction`).
  double offset(const Eigen::Vector2d& p) const { return plane::cross2(direction, p - point); }
  /// The foot of p on the axis.
  Eigen::Vector2d project(const Eigen::Vector2d& p) const { return point + (p - point).dot(direction) * direction; }
  /// The representation vector (cos 4t, sin 4t) of the reflected cross: a direction
  /// at angle t maps to 2a - t (a the axis angle), so u -> e^{8ia} conj(u).
  Eigen::Vector2d reflectRepresentation(const Eigen::Vector2d& u) const;
  int mirrorCurve(int c) const { return c >= 0 && c < static_cast<int>(curveMirror.size()) ? curveMirror[c] : c; }
};

/// One reflection of the unfolding: the mesh before it had `vertices` vertices and
/// `triangles` triangles; vertex v maps to vertexImage[v] (v itself on the axis) and
/// triangle t to triangles + t.
struct MirrorStep {
  MirrorAxis axis;
  int vertices = 0, triangles = 0;
  std::vector<int> vertexImage;
  std::vector<bool> onAxis;
};

/// The whole unfolding: the reflections in order, fundamental domain first.
struct MirrorUnfolding {
  std::vector<MirrorStep> steps;
  int inputCurveCount = 0;  ///< curves of the input (the axis curves are not among them)
  /// How many copies of the fundamental domain the full domain is made of.
  int copies() const { return 1 << steps.size(); }
  bool empty() const { return steps.empty(); }
};

/// The full domain's mesh input from the fundamental domain's, reflected about each
/// axis in turn. Checks the axes (unit direction, an axis curve in range whose edges
/// lie on the axis, a curve map for every input curve, at most two axes and then
/// perpendicular) and throws std::invalid_argument naming what is wrong.
TriangleMeshInput unfoldMeshInput(const TriangleMeshInput& fundamental, const std::vector<MirrorAxis>& axes,
                                  MirrorUnfolding& unfolding);

/// A per-vertex representation field of the fundamental mesh on the full mesh.
Eigen::MatrixX2d unfoldRepresentationField(const Eigen::MatrixX2d& field, const MirrorUnfolding& unfolding);

}  // namespace crossquad
