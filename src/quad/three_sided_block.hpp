// Three-sided blocks (paper Prop. 2: a region with a corner of small angle where one
// family of streamlines converges) meshed with quadrilaterals only: the midpoint
// subdivision into three four-sided patches around a centre point (the "triangle
// primitive" of submapping; Tam & Armstrong; Mitchell's interval assignment).
//
//              C2
//             /  \            sides a = C0 -> C1, b = C1 -> C2, c = C2 -> C0, split
//           Mc    Mb          at Ma, Mb, Mc; spokes O -> Ma (s_a segments),
//           / \  / \          O -> Mb (s_b), O -> Mc (s_c). Patch at C0: C0 Ma O Mc,
//          /   O    \         at C1: C1 Mb O Ma, at C2: C2 Mc O Mb. Opposite sides
//         C0---Ma----C1       equal in each patch gives
//   a = s_b + s_c, b = s_c + s_a, c = s_a + s_b   (interval_assignment.hpp),
//   Ma after s_c segments of a, Mb after s_a segments of b, Mc after s_b of c.
//
// Why this scheme: every triangle corner keeps a single quad of its own angle (the
// small-angle corner of Prop. 2 gets one quad corner of that angle, e.g. 45 degrees,
// scaled Jacobian sin 45), the split points are flat (two quads of ~90 degrees), and
// the centre has three quads of ~120 degrees: no quad is collapsed, none has a
// 180-degree corner. The price is one interior vertex of valence 3 per three-sided
// block (the centre), which the quality report counts as irregular. The spokes are
// straight; the centre is the mean of the three split points unless that folds or
// flattens a patch (a block with a strongly curved side: a straight spoke then leaves
// the block), when a few candidate centres (towards the corners, the split points and
// the area centroid) are tried and the one with the best minimum scaled Jacobian of
// the interpolated patches is kept. The block smoother (smoothing.hpp) then moves the
// centre and spokes as it moves every other interior vertex. The case N = 3 of
// midpoint_patch.hpp, which does the work.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace crossquad {

struct ThreeSidedMesh {
  int centre = -1;                         ///< vertex index of O
  std::array<std::vector<int>, 3> spokes;  ///< spoke i from O to the split point of side i
  std::array<int, 3> patchQuads{0, 0, 0};  ///< quads of the patches at C0, C1, C2
};

/// `sides` counter-clockwise as vertex indices (side k from corner k to corner k+1),
/// `spokes` = {s_a, s_b, s_c} with side totals a = s_b + s_c etc. Appends the new
/// vertices (centre, spoke interiors, patch interiors) to `positions` and the quads,
/// counter-clockwise, to `quads`. Throws std::invalid_argument when the counts do not
/// satisfy the constraints.
ThreeSidedMesh meshThreeSidedBlock(const std::array<std::vector<int>, 3>& sides, const std::array<int, 3>& spokes,
                                   std::vector<Eigen::Vector2d>& positions, std::vector<std::array<int, 4>>& quads);

}  // namespace crossquad
