// Tracing separatrices through the background triangulation (paper section 3.2).
//
// Triangle by triangle: at the point X where the line enters a triangle with the
// direction d, the branch of the interpolated cross closest to d is chosen, and that
// choice is carried over the triangle (at any point the branch closest to the current
// direction), giving an ordinary vector field there, integrated with Heun's method
// (predictor along k1, corrector along (k1 + k2) / 2), in steps of at most
// `stepFraction` of the triangle's longest edge, until the line leaves the triangle.
//
// A line stops
//   - on the boundary of the domain (a mesh edge with no triangle of the domain behind);
//   - at a boundary corner it meets within `cornerSnap` (it then ends exactly there);
//   - in a triangle of a singular region, or within `singularitySnap` of a singular
//     point: it ends exactly at that singularity (and the caller marks the
//     separatrix leaving that singularity back along this line as used);
//   - on an interface in separate mode (joint mode goes on into the next domain);
//   - back on itself (with selfReturnGapLocal > 0): once its tangent has turned by a
//     full turn (it went round a hole, where field lines close or spiral), at the
//     first point within that gap of its own earlier part; it ends ON that part, so
//     the layout makes a T-junction there instead of a spiral;
//   - past the length bound or the step bound: reported, never an endless loop.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "field/singularities.hpp"
#include "mesh/triangle_mesh.hpp"
#include "topology/separatrix_starts.hpp"

namespace crossquad {

enum class TraceEnd {
  Boundary,     ///< met a domain boundary curve
  Interface,    ///< separate mode: met an interface between two domains
  Corner,       ///< ended at a boundary corner vertex (hit or snapped)
  Singularity,  ///< entered a singular region or passed within the snap radius
  LengthBound,  ///< longer than maxLength
  StepBound,    ///< more than maxSteps integration steps
  SelfReturn,   ///< came back onto its own earlier part after a full turn (ends on it)
  Degenerate,   ///< could not leave its start (no triangle in the start direction)
};
const char* traceEndName(TraceEnd end);

struct TraceOptions {
  /// Joint mode: go on through interfaces into the neighbouring domain.
  bool joint = true;
  /// Absolute bounds; <= 0 chooses them from the mesh: maxLength = 2 x the total
  /// length of all constrained edges (no separatrix of a sane layout is longer than
  /// the whole boundary), maxSteps = 8 x triangles + 1000 (a line crossing every
  /// triangle a few times is looping).
  double maxLength = 0;
  int maxSteps = 0;
  /// Heun step as a fraction of the current triangle's longest edge.
  double stepFraction = 0.5;
  /// Absolute radii (buildBlockLayout sets them relative to h).
  double singularitySnap = 0;
  double cornerSnap = 0;
  /// When > 0, the radii in units of the local edge length instead (the mean edge
  /// length of the triangle the line is in): on a graded background mesh (the
  /// aerofoil: 0.0007 to 0.12) a radius of one mean h would swallow whole gaps.
  double singularitySnapLocal = 0;
  double cornerSnapLocal = 0;
  /// > 0: a line whose tangent has turned by a full turn ends on its own earlier part
  /// once it passes within this many local edge lengths of it (TraceEnd::SelfReturn).
  double selfReturnGapLocal = 0;
};

/// Joint mode: where a line passes from one domain into another.
struct InterfacePassage {
  std::size_t pointIndex = 0;  ///< index in the polyline of the crossing point
  int edge = -1;               ///< mesh edge crossed (param along edge(e)[0] -> edge(e)[1]) ...
  double param = 0;
  int vertex = -1;  ///< ... or mesh vertex passed through
};

struct TracedSeparatrix {
  int start = -1;                         ///< index into SeparatrixStarts::starts
  std::vector<Eigen::Vector2d> polyline;  ///< from the origin (singularity / corner)
  std::vector<int> segmentDomain;         ///< domain of each polyline segment
  TraceEnd end = TraceEnd::Degenerate;
  int endSingularity = -1;  ///< Singularity
  int endVertex = -1;       ///< Corner, or a boundary / interface end exactly at a vertex
  int endEdge = -1;         ///< Boundary / Interface end inside a mesh edge ...
  double endParam = 0;      ///< ... at (1 - s) point(edge[0]) + s point(edge[1])
  bool snapped = false;     ///< ended by a snap (singularity or corner), not a hit
  std::vector<InterfacePassage> interfaces;
  double length = 0;
  int steps = 0;
};

/// Traces start `start` of `starts`.
TracedSeparatrix traceSeparatrix(const TriangleMesh& mesh, const Eigen::MatrixX2d& field,
                                 const SingularityResult& singularities, const SeparatrixStarts& starts, int start,
                                 const TraceOptions& options);

/// A field line that is no separatrix (the layout repairs, build_block_layout.hpp):
/// from `point` in `domain` (a boundary vertex when `vertex` >= 0) along the cross
/// branch closest to `direction`, with the same stops as a separatrix.
TracedSeparatrix traceStreamline(const TriangleMesh& mesh, const Eigen::MatrixX2d& field,
                                 const SingularityResult& singularities, const SeparatrixStarts& starts,
                                 const Eigen::Vector2d& point, const Eigen::Vector2d& direction, int domain, int vertex,
                                 const TraceOptions& options);

/// The mean edge length of every triangle (the local h of the snap radii).
std::vector<double> triangleSizes(const TriangleMesh& mesh);

struct TracedSeparatrices {
  std::vector<TracedSeparatrix> lines;
  /// Starts not traced because a traced line arrived along them (per start: the
  /// index in `lines` of that line, -1 when traced or not skipped).
  std::vector<int> skippedBy;
};

/// Traces every start in order, skipping the starts that an already traced line
/// arrived along (a line ending at a singularity or concave corner marks the start
/// of that point whose direction is closest to the way back along the line).
TracedSeparatrices traceAllSeparatrices(const TriangleMesh& mesh, const Eigen::MatrixX2d& field,
                                        const SingularityResult& singularities, const SeparatrixStarts& starts,
                                        const TraceOptions& options);

}  // namespace crossquad
