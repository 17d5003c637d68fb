// Block layouts built by hand for the quad-stage tests (the partition stage that
// produces them is tested on its own): nodes, straight / arc / polyline edges, and
// blocks whose sides are chained from corner to corner (the `reversed` flags are
// worked out from the chaining).
#pragma once

#include <vector>

#include <Eigen/Core>

#include "layout/block_layout.hpp"
#include "quad/edge_discretisation.hpp"

namespace crossquad::testing {

class LayoutBuilder {
 public:
  int node(double x, double y, LayoutNodeKind kind = LayoutNodeKind::BoundaryCorner, int valence = 4);
  int line(int from, int to, int curve = -1);
  /// Along the circle of `centre` through both nodes, counter-clockwise from `from`
  /// to `to` when ccw, else clockwise, as `pieces` chords (the exact arc is not kept).
  int arc(int from, int to, Eigen::Vector2d centre, int pieces, int curve = -1, bool ccw = true);
  int polyline(int from, int to, const std::vector<Eigen::Vector2d>& inner, int curve = -1);
  /// Corners counter-clockwise; sides[k] the edges from corners[k] to corners[k + 1].
  /// Throws std::invalid_argument when the edges do not chain.
  int block(int domain, const std::vector<int>& corners, const std::vector<std::vector<int>>& sides);
  /// A block given as is (for combinatorial tests of the interval assignment).
  int blockUnchecked(int domain, const std::vector<int>& corners, const std::vector<std::vector<int>>& sides);
  BlockLayout layout;
};

/// [0,1]^2 as one block, its sides curves 0..3.
BlockLayout unitSquareLayout();
/// [0,1]^2 in four blocks: [0,t]x[0,.5], [t,1]x[0,.5], [0,1]x[.5,.8], [0,1]x[.8,1]; the
/// third block's bottom side is two edges (a T-junction at (t, 0.5)).
BlockLayout tJunctionSquareLayout(double t = 0.43);
/// [0,2]^2 minus [1,2]x[1,2] in three blocks around the concave corner (1, 1).
BlockLayout lShapeLayout();
/// Disk of centre 0 and radius r: an inner square of half side a (its corners valence
/// 3 singularities) and four curved blocks; the circle is curve 0, each quarter arc
/// given as `arcPieces` chords.
BlockLayout diskLayout(double r = 1.0, double a = 0.4, int arcPieces = 6);
/// A four-sided block [0,2]^2 whose left side (curve 3, five edges: the slot's corners
/// are nodes) runs into a slot [0, depth] x [y0, y0 + width]: a concave block on
/// which plain TFI folds.
BlockLayout slottedBlockLayout(double depth = 1.4, double y0 = 0.9, double width = 0.3);
/// The circular sector of radius 1 and angle `angleDeg` at the origin: a three-sided
/// block (two straight sides, curves 0 and 2, and the arc, curve 1).
BlockLayout sectorLayout(double angleDeg = 45.0, int arcPieces = 8);
/// A band of half width w along an S (two half circles of radius 1, centres (0, 0) and
/// (2, 0), over the first and under the second), one four-sided block: its long
/// sides (curves 0 and 2, `pieces` chords per half circle) have the same length, but
/// the outer side of each bend is the longer, so points at the same arc length on
/// the two are not opposite each other (by pi w at the middle).
BlockLayout sBandLayout(double w = 0.2, int pieces = 24);
/// Two blocks whose constraints force an edge count to 0: no balanced assignment.
BlockLayout infeasibleLayout();

/// Projects every point onto the circle (any curve index).
SnapToCurves circleProjector(Eigen::Vector2d centre, double radius);

}  // namespace crossquad::testing
