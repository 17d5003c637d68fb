// The block layout of the fundamental domain reflected onto the full domain (see
// mirror_unfolding.hpp). Per axis: every node, edge, block, separatrix and defect
// gets its mirror image (nodes on the axis are their own); a block with one side on
// the axis whose two ends meet the axis at right angles is merged with its image into
// one four-sided block (the axis there is no line of the layout: the corners at its
// ends become 180 degree points); a separatrix that ended on the axis is joined with
// its image into one line; the two edges left at such an axis point are joined.
// Blocks that cannot be merged (three-sided, or a slanted end) keep the axis edge
// as an interior line between them and their image.
#pragma once

#include <array>
#include <vector>

#include "layout/block_layout.hpp"
#include "symmetry/mirror_unfolding.hpp"

namespace crossquad {

struct LayoutUnfoldOptions {
  /// A block corner at an end of its axis side is taken back when the block side
  /// leaving it is within this of perpendicular to the axis (degrees): merged, the
  /// angle there is 180 degrees within twice this, inside the layout's
  /// cornerAngleDeg (40) that makes a corner.
  double rightAngleToleranceDeg = 20.0;
  /// Where the direction of a side leaving a corner is measured (absolute length;
  /// at most the first edge).
  double reach = 0;
};

/// What one reflection did, for unfolding what was computed on the layout before it
/// (the quad mesh): indices before the step -> after it.
struct LayoutUnfoldStep {
  /// Per block: the block it became and the block its image became (the same merged one).
  std::vector<std::array<int, 2>> block;
  /// Per edge: the edge it became and the edge its image became (-1: removed, an axis
  /// edge inside a merged block; both the joined edge where it was joined with its image).
  std::vector<std::array<int, 2>> edge;
  std::vector<bool> axisEdge;  ///< per edge: it lay on the axis (its own image)
  BlockLayout layout;          ///< the layout after the step
};

/// The full domain's layout. Node mesh vertices and edge curves are mapped with the
/// unfolding's vertex images and curve maps.
BlockLayout unfoldBlockLayout(const BlockLayout& fundamental, const MirrorUnfolding& unfolding,
                              const LayoutUnfoldOptions& options = {}, std::vector<LayoutUnfoldStep>* steps = nullptr);

}  // namespace crossquad
