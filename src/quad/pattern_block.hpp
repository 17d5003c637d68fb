// Meshing one block by its pattern (block_pattern.hpp): its sides split at the
// counts of their parts, straight cuts between the split points, and every
// sub-polygon meshed as a grid (one Coons patch) or a midpoint polygon
// (midpoint_patch.hpp). The block smoother then treats every vertex it added (cut
// and spoke points, centres, patch interiors) as an interior vertex of the block.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "quad/block_pattern.hpp"
#include "quad/transfinite_interpolation.hpp"

namespace crossquad {

/// `sides`: the block's side chains, counter-clockwise (side k from corner k to corner
/// k+1, sharing end vertices); `counts`: the interval assignment's count of every
/// pattern variable. Appends vertices and counter-clockwise quads. Throws
/// std::invalid_argument when the counts do not fit the sides or the pattern.
/// `grids` (optional) receives every structured sub-grid made (the grid polygons,
/// the midpoint patches' corner patches, the ring's corner grids and strips), for
/// the block smoother's Winslow pass over each. Returns the vertices of valence
/// other than 4 it made inside the block (a transition's depend on where its
/// template row lies; the others' are BlockPattern::irregularVertices()).
int meshPatternBlock(const BlockPattern& pattern, const std::vector<std::vector<int>>& sides,
                     const std::vector<int>& counts, std::vector<Eigen::Vector2d>& positions,
                     std::vector<std::array<int, 4>>& quads, std::vector<QuadPatch>* grids = nullptr);

}  // namespace crossquad
