// The quad mesh of the fundamental domain's layout reflected onto the full domain
// (see mirror_unfolding.hpp): meshed once on the half or quarter, whose axis sides
// are straight boundary edges the smoothing slides along, and reflected, it is an
// exact mirror image of itself; a block merged across an axis is the union of its
// two meshed halves, whose grids meet on the axis with the same points (the axis edge
// was discretised once and is its own image).
#pragma once

#include <vector>

#include "quad/quad_mesh.hpp"
#include "symmetry/mirror_unfolding.hpp"
#include "symmetry/unfold_layout.hpp"

namespace crossquad {

/// `steps`: what unfoldBlockLayout did to the layout `fundamental` was meshed on.
/// Quads are reordered so that each block's are contiguous again (BlockGrid::
/// firstQuad); the quality is measured on the full mesh.
QuadMesh unfoldQuadMesh(const QuadMesh& fundamental, const std::vector<LayoutUnfoldStep>& steps,
                        const MirrorUnfolding& unfolding);

}  // namespace crossquad
