// Points on the layout edges (paper section 4): every edge used by a block is cut
// into its assigned number of segments, uniformly in arc length along its polyline,
// once for the whole layout. A block side and the block (or domain) on its other
// side read the same vertex indices, so shared edges are discretised once and the
// mesh conforms by construction, with no tolerance-based merging.
//
// The points on boundary and interface curves (LayoutEdge::curve >= 0), and the
// layout nodes that lie on exactly one curve, are then handed in ONE batched call to
// the optional snapToCurves hook, which may move them onto the exact curve (the
// polylines are chords of the arcs and splines the TypeScript side holds exactly).
#pragma once

#include <functional>
#include <vector>

#include <Eigen/Core>

#include "layout/block_layout.hpp"
#include "quad/polyline_kinks.hpp"

namespace crossquad {

/// Receives every point that lies on a curve with its curve index (same order, same
/// size) and may move the points; it must not resize the vector.
using SnapToCurves = std::function<void(const std::vector<int>& curveOfPoint, std::vector<Eigen::Vector2d>& points)>;

struct EdgeDiscretisation {
  std::vector<Eigen::Vector2d> points;         ///< the first mesh vertices: nodes, then edge interiors
  std::vector<int> pointCurve;                 ///< per point: its curve, -1 when on none (or a corner of several)
  std::vector<int> nodeVertex;                 ///< per layout node: its point, -1 if no meshed edge touches it
  std::vector<std::vector<int>> edgeVertices;  ///< per layout edge, from `from` to `to`: n_e + 1 points
  int snappedPoints = 0;                       ///< points handed to the hook (0 without a hook)
  int refusedSnaps = 0;                        ///< snaps refused as too far (the point stays on its chord)
};

/// `segments` per layout edge (0 = not meshed); on curve edges, the point nearest
/// each kink of the polyline is put on it (polyline_kinks.hpp: at `knownKinks` when
/// given). Throws std::runtime_error when the hook resizes the vector or returns a
/// non-finite point.
/// `arcLengths` (optional, by layout edge): the n_e + 1 arc lengths from the edge's
/// `from` end of its points (a graded curve, curve_grading.hpp) instead of uniform
/// ones; an empty entry is uniform.
EdgeDiscretisation discretiseEdges(const BlockLayout& layout, const std::vector<int>& segments,
                                   const SnapToCurves& snapToCurves = {}, const KnownKinks* knownKinks = nullptr,
                                   const std::vector<std::vector<double>>* arcLengths = nullptr);

/// The vertex indices along side `side` of `block`, from corner `side` to the next
/// corner (the edges joined, reversed where the side runs them backwards). Throws
/// std::runtime_error when the edges do not chain from corner to corner.
std::vector<int> blockSideVertices(const BlockLayout& layout, const EdgeDiscretisation& d, int block, int side);

}  // namespace crossquad
