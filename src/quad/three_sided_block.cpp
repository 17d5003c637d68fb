#include "quad/three_sided_block.hpp"

#include <stdexcept>

#include "quad/midpoint_patch.hpp"

namespace crossquad {

ThreeSidedMesh meshThreeSidedBlock(const std::array<std::vector<int>, 3>& sides, const std::array<int, 3>& spokes,
                                   std::vector<Eigen::Vector2d>& positions, std::vector<std::array<int, 4>>& quads) {
  for (int i = 0; i < 3; ++i) {
    const int want = spokes[(i + 1) % 3] + spokes[(i + 2) % 3];
    if (spokes[i] < 1 || static_cast<int>(sides[i].size()) != want + 1)
      throw std::invalid_argument(
          "meshThreeSidedBlock: side totals must be a = s_b + s_c, b = s_c + s_a, c = s_a + s_b");
  }
  const MidpointPatch m =
      meshMidpointPatch({sides[0], sides[1], sides[2]}, {spokes[0], spokes[1], spokes[2]}, positions, quads);
  ThreeSidedMesh out;
  out.centre = m.centre;
  for (int i = 0; i < 3; ++i) {
    out.spokes[i] = m.spokes[i];
    out.patchQuads[i] = m.patchQuads[i];
  }
  return out;
}

}  // namespace crossquad
