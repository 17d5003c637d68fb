#include "quad/midpoint_patch.hpp"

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

double minScaledJacobianFrom(const std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 4>>& quads,
                             std::size_t first) {
  return minQuadScaledJacobian(x, quads, first, quads.size() - first);
}

/// The N patches around `centre`, appended to positions and quads.
MidpointPatch buildAround(const Eigen::Vector2d& centre, const std::vector<std::vector<int>>& sides,
                          const std::vector<int>& spokes, const std::vector<int>& splitAt,
                          const std::vector<int>& split, std::vector<Eigen::Vector2d>& positions,
                          std::vector<std::array<int, 4>>& quads) {
  const int n = static_cast<int>(sides.size());
  MidpointPatch out;
  out.centre = static_cast<int>(positions.size());
  positions.push_back(centre);
  out.spokes.resize(n);
  out.patchQuads.assign(n, 0);
  for (int i = 0; i < n; ++i) {
    const int m = spokes[i];
    std::vector<int>& s = out.spokes[i];
    s.push_back(out.centre);
    const Eigen::Vector2d end = positions[split[i]];
    for (int k = 1; k < m; ++k) {
      s.push_back(static_cast<int>(positions.size()));
      positions.push_back(centre + (end - centre) * (static_cast<double>(k) / m));
    }
    s.push_back(split[i]);
  }
  for (int k = 0; k < n; ++k) {
    const int prev = (k + n - 1) % n;
    const std::array<std::vector<int>, 4> patchSides{
        slice(sides[k], 0, splitAt[k]), reversed(out.spokes[k]), out.spokes[prev],
        slice(sides[prev], splitAt[prev], static_cast<int>(sides[prev].size()) - 1)};
    const std::size_t before = quads.size();
    out.grids.push_back(meshQuadPatch(patchSides, positions, quads));
    out.patchQuads[k] = static_cast<int>(quads.size() - before);
  }
  return out;
}

}  // namespace

MidpointPatch meshMidpointPatch(const std::vector<std::vector<int>>& sides, const std::vector<int>& spokes,
                                std::vector<Eigen::Vector2d>& positions, std::vector<std::array<int, 4>>& quads) {
  const int n = static_cast<int>(sides.size());
  if (n < 3 || static_cast<int>(spokes.size()) != n)
    throw std::invalid_argument("meshMidpointPatch: needs N >= 3 sides and one spoke count per side");
  for (int i = 0; i < n; ++i) {
    const int want = spokes[(i + n - 1) % n] + spokes[(i + 1) % n];
    if (spokes[i] < 1 || static_cast<int>(sides[i].size()) != want + 1)
      throw std::invalid_argument("meshMidpointPatch: side k must have w_{k-1} + w_{k+1} segments, every w >= 1");
  }
  std::vector<int> splitAt(n), split(n);
  for (int i = 0; i < n; ++i) {
    splitAt[i] = spokes[(i + n - 1) % n];
    split[i] = sides[i][splitAt[i]];
  }

  Eigen::Vector2d mean(0, 0);
  for (int i = 0; i < n; ++i) mean += positions[split[i]];
  mean /= n;
  const std::size_t firstVertex = positions.size(), firstQuad = quads.size();
  MidpointPatch out = buildAround(mean, sides, spokes, splitAt, split, positions, quads);
  if (minScaledJacobianFrom(positions, quads, firstQuad) >= kSearchCentreBelow) return out;

  // Candidates: the area centroid of the polygon, and points towards each corner and
  // each split point from the mean.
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
  for (int i = 0; i < n; ++i)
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
  return buildAround(bestCentre, sides, spokes, splitAt, split, positions, quads);
}

}  // namespace crossquad
