#include "quad/three_sided_block.hpp"

#include <stdexcept>

#include "quad/quad_quality.hpp"
#include "quad/transfinite_interpolation.hpp"

namespace crossquad {
namespace {

std::vector<int> slice(const std::vector<int>& v, int from, int to) {  // inclusive
  return std::vector<int>(v.begin() + from, v.begin() + to + 1);
}

std::vector<int> reversed(std::vector<int> v) { return std::vector<int>(v.rbegin(), v.rend()); }

/// Below this minimum scaled Jacobian of the interpolated patches the centre is searched.
constexpr double kSearchCentreBelow = 0.3;

/// The smallest scaled Jacobian of the quads from `first` on.
double minScaledJacobianFrom(const std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 4>>& quads,
                             std::size_t first) {
  return minQuadScaledJacobian(x, quads, first, quads.size() - first);
}

/// The three patches around `centre`, appended to positions and quads.
ThreeSidedMesh buildAround(const Eigen::Vector2d& centre, const std::array<std::vector<int>, 3>& sides,
                           const std::array<int, 3>& spokes, const std::array<int, 3>& splitAt,
                           const std::array<int, 3>& split, std::vector<Eigen::Vector2d>& positions,
                           std::vector<std::array<int, 4>>& quads) {
  ThreeSidedMesh out;
  out.centre = static_cast<int>(positions.size());
  positions.push_back(centre);
  for (int i = 0; i < 3; ++i) {
    const int n = spokes[i];
    std::vector<int>& s = out.spokes[i];
    s.push_back(out.centre);
    const Eigen::Vector2d end = positions[split[i]];
    for (int k = 1; k < n; ++k) {
      s.push_back(static_cast<int>(positions.size()));
      positions.push_back(centre + (end - centre) * (static_cast<double>(k) / n));
    }
    s.push_back(split[i]);
  }
  // Patch at corner k: from corner k along side k to its split point, the spoke of
  // side k back to O, the spoke of side k-1 out to its split point, and the rest of
  // side k-1 to corner k.
  for (int k = 0; k < 3; ++k) {
    const int prev = (k + 2) % 3;
    const std::array<std::vector<int>, 4> patchSides{
        slice(sides[k], 0, splitAt[k]), reversed(out.spokes[k]), out.spokes[prev],
        slice(sides[prev], splitAt[prev], static_cast<int>(sides[prev].size()) - 1)};
    const std::size_t before = quads.size();
    meshQuadPatch(patchSides, positions, quads);
    out.patchQuads[k] = static_cast<int>(quads.size() - before);
  }
  return out;
}

}  // namespace

ThreeSidedMesh meshThreeSidedBlock(const std::array<std::vector<int>, 3>& sides, const std::array<int, 3>& spokes,
                                   std::vector<Eigen::Vector2d>& positions,
                                   std::vector<std::array<int, 4>>& quads) {
  for (int i = 0; i < 3; ++i) {
    const int want = spokes[(i + 1) % 3] + spokes[(i + 2) % 3];
    if (spokes[i] < 1 || static_cast<int>(sides[i].size()) != want + 1)
      throw std::invalid_argument("meshThreeSidedBlock: side totals must be a = s_b + s_c, b = s_c + s_a, c = s_a + s_b");
  }
  const std::array<int, 3> splitAt{spokes[2], spokes[0], spokes[1]};  // Ma after s_c, Mb after s_a, Mc after s_b
  std::array<int, 3> split;
  for (int i = 0; i < 3; ++i) split[i] = sides[i][splitAt[i]];

  const Eigen::Vector2d mean = (positions[split[0]] + positions[split[1]] + positions[split[2]]) / 3.0;
  const std::size_t firstVertex = positions.size(), firstQuad = quads.size();
  ThreeSidedMesh out = buildAround(mean, sides, spokes, splitAt, split, positions, quads);
  if (minScaledJacobianFrom(positions, quads, firstQuad) >= kSearchCentreBelow) return out;

  // Candidates: towards each corner and each split point from the mean, and the
  // area centroid of the block polygon.
  std::vector<Eigen::Vector2d> candidates;
  Eigen::Vector2d centroid(0, 0);
  double area = 0;
  std::vector<Eigen::Vector2d> polygon;
  for (const auto& side : sides)
    for (std::size_t i = 0; i + 1 < side.size(); ++i) polygon.push_back(positions[side[i]]);
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
    const double c = polygon[j].x() * polygon[i].y() - polygon[i].x() * polygon[j].y();
    area += 0.5 * c;
    centroid += c * (polygon[j] + polygon[i]) / 6.0;
  }
  if (std::abs(area) > 0) candidates.push_back(centroid / area);
  for (int i = 0; i < 3; ++i)
    for (double t : {0.2, 0.4, 0.6})
      for (const Eigen::Vector2d& towards : {positions[sides[i].front()], positions[split[i]]})
        candidates.push_back(mean + t * (towards - mean));
  double best = minScaledJacobianFrom(positions, quads, firstQuad);
  Eigen::Vector2d bestCentre = mean;
  for (const Eigen::Vector2d& c : candidates) {
    positions.resize(firstVertex);
    quads.resize(firstQuad);
    buildAround(c, sides, spokes, splitAt, split, positions, quads);
    const double q = minScaledJacobianFrom(positions, quads, firstQuad);
    if (q > best) {
      best = q;
      bestCentre = c;
    }
  }
  positions.resize(firstVertex);
  quads.resize(firstQuad);
  out = buildAround(bestCentre, sides, spokes, splitAt, split, positions, quads);
  return out;
}

}  // namespace crossquad
