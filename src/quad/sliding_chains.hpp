// The polylines along which the worst-quad repair (worst_quad_repair.hpp) slides the
// mesh vertices of boundary curves.
//
// The other smoothers slide a vertex only inside its layout edge: the edge's end
// nodes stay where the layout put them. At a separatrix end on a smooth stretch of
// boundary (LayoutNodeKind::BoundaryEnd: a T-junction, nothing geometric) that is
// needlessly strict: where a separatrix arrives at a shallow angle (8 to 15 degrees
// at concave corners of coastlines and near sharp tips of icons, medium and
// lamborghini of the corpus), the two blocks' corners there stay at 8 and 172 degrees
// whatever their interiors do. So each run of boundary layout edges of one curve,
// joined at such nodes where the curve does not turn, becomes one polyline, and its
// nodes and inner vertices all slide along it. Boundary corners, kinks (pinned, as
// elsewhere: a chord across one would cut it off) and interface curves stay.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "layout/block_layout.hpp"
#include "quad/arclength_polyline.hpp"
#include "quad/edge_discretisation.hpp"

namespace crossquad {

struct SlidingChains {
  std::vector<std::vector<Eigen::Vector2d>> points;      ///< per chain: its polyline
  std::vector<std::unique_ptr<ArclengthPolyline>> arcs;  ///< per chain, over `points`
  std::vector<const ArclengthPolyline*> arcOf;           ///< per mesh vertex: its chain, nullptr when it stays
  std::vector<int> curveOf;                              ///< per mesh vertex: the chain's curve, -1 when it stays
  int slidingNodes = 0;                                  ///< separatrix ends that slide
};

/// `sideUses` per layout edge (block sides it bounds: 1 on a boundary); `pinned` per
/// layout edge, per vertex of disc.edgeVertices (a kink: stays); `vertices` the mesh's
/// vertex count. A separatrix end joins its two edges when their polylines turn by
/// at most `smoothTurnDegrees` there.
SlidingChains slidingChains(const BlockLayout& layout, const EdgeDiscretisation& disc, const std::vector<int>& sideUses,
                            const std::vector<std::vector<char>>& pinned, std::size_t vertices,
                            double smoothTurnDegrees = 10.0);

}  // namespace crossquad
