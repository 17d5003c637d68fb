// The midpoint subdivision of an N-sided polygon (N >= 3) into N four-sided patches
// around one centre point: side k is split after w_{k-1} segments, spoke k runs from
// the centre to the split point of side k (w_k segments), and the patch at corner k
// is  corner k -> split of side k -> centre -> split of side k-1 -> corner k,
// one Coons patch (transfinite_interpolation.hpp). Opposite sides equal in every
// patch gives side k = w_{k-1} + w_{k+1} (interval_assignment.hpp).
//
// Every corner keeps one quad of its own angle, the split points are flat (two quads
// of ~90 degrees) and the centre has N quads of about 360/N degrees: the one
// irregular vertex (valence N) that a face of N corners needs. The spokes are
// straight; the centre is the mean of the split points unless the interpolated
// patches fold or flatten (a block with a strongly curved side: a straight spoke then
// leaves the block), when a few candidate centres (the area centroid, points towards
// the corners and the split points) are tried and the one with the best minimum
// scaled Jacobian is kept. The block smoother then moves the centre and the spokes
// as it moves every other interior vertex. three_sided_block.hpp is the case N = 3.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "quad/transfinite_interpolation.hpp"

namespace crossquad {

struct MidpointPatch {
  int centre = -1;                       ///< vertex index of the centre
  std::vector<std::vector<int>> spokes;  ///< spoke k from the centre to the split point of side k
  std::vector<int> patchQuads;           ///< quads of the patch at corner k
  std::vector<QuadPatch> grids;          ///< the grid of the patch at corner k
};

/// `sides` counter-clockwise as vertex indices (side k from corner k to corner k+1),
/// `spokes` the N spoke counts with side k = w_{k-1} + w_{k+1} segments. Appends the
/// new vertices (centre, spoke interiors, patch interiors) to `positions` and the
/// quads, counter-clockwise, to `quads`. Throws std::invalid_argument when N < 3 or
/// the counts do not satisfy the constraints.
MidpointPatch meshMidpointPatch(const std::vector<std::vector<int>>& sides, const std::vector<int>& spokes,
                                std::vector<Eigen::Vector2d>& positions, std::vector<std::array<int, 4>>& quads);

}  // namespace crossquad
