#include "quad/pattern_block.hpp"

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "quad/midpoint_patch.hpp"
#include "quad/transfinite_interpolation.hpp"

namespace crossquad {

namespace {

std::vector<int> sliceChain(const std::vector<int>& v, int from, int to) {  // inclusive
  return std::vector<int>(v.begin() + from, v.begin() + to + 1);
}

std::vector<int> reversedChain(std::vector<int> v) { return std::vector<int>(v.rbegin(), v.rend()); }

/// A straight chain of `segments` segments from vertex a to vertex b (new interior points).
std::vector<int> straightChain(int a, int b, int segments, std::vector<Eigen::Vector2d>& positions) {
  std::vector<int> c{a};
  const Eigen::Vector2d pa = positions[a], pb = positions[b];
  for (int k = 1; k < segments; ++k) {
    c.push_back(static_cast<int>(positions.size()));
    positions.push_back(pa + (pb - pa) * (static_cast<double>(k) / segments));
  }
  c.push_back(b);
  return c;
}

/// The ring (corner grids and strips, t layers) and the lens inside it.
void meshRingLensBlock(const BlockPattern& pattern, const std::vector<std::vector<int>>& sides,
                       const std::vector<int>& counts, std::vector<Eigen::Vector2d>& positions,
                       std::vector<std::array<int, 4>>& quads, std::vector<QuadPatch>* grids) {
  auto keep = [&](QuadPatch p) {
    if (grids) grids->push_back(std::move(p));
  };
  const int n = pattern.corners;
  const int t = counts[pattern.ringVariable];
  std::vector<int> inner(n);
  for (int i = 0; i < n; ++i) {
    inner[i] = counts[pattern.innerSideVariables[i]];
    if (static_cast<int>(sides[i].size()) - 1 != 2 * t + inner[i])
      throw std::invalid_argument("meshPatternBlock: a ring lens side does not have t + inner + t segments");
  }
  // Inner corner i: the parallelogram completion of the corner by the points t
  // segments along its two sides (exact for a right-angled grid corner).
  std::vector<int> innerCorner(n);
  for (int i = 0; i < n; ++i) {
    const int prev = (i + n - 1) % n;
    const Eigen::Vector2d c = positions[sides[i].front()];
    const Eigen::Vector2d along = positions[sides[i][t]], back = positions[sides[prev][sides[prev].size() - 1 - t]];
    innerCorner[i] = static_cast<int>(positions.size());
    positions.push_back(along + back - c);
  }
  // Radials: from the point t along side i to inner corner i, and from the point t
  // before the end of side i to inner corner i+1; inner sides between inner corners.
  std::vector<std::vector<int>> radialStart(n), radialEnd(n), innerSide(n);
  for (int i = 0; i < n; ++i) {
    const int next = (i + 1) % n;
    radialStart[i] = straightChain(sides[i][t], innerCorner[i], t, positions);
    radialEnd[i] = straightChain(sides[i][sides[i].size() - 1 - t], innerCorner[next], t, positions);
    innerSide[i] = straightChain(innerCorner[i], innerCorner[next], inner[i], positions);
  }
  for (int i = 0; i < n; ++i) {
    const int prev = (i + n - 1) % n;
    const int len = static_cast<int>(sides[i].size()) - 1, lenPrev = static_cast<int>(sides[prev].size()) - 1;
    keep(meshQuadPatch({sliceChain(sides[i], 0, t), radialStart[i], reversedChain(radialEnd[prev]),
                        sliceChain(sides[prev], lenPrev - t, lenPrev)},
                       positions, quads));
    keep(meshQuadPatch(
        {sliceChain(sides[i], t, len - t), radialEnd[i], reversedChain(innerSide[i]), reversedChain(radialStart[i])},
        positions, quads));
  }
  // The lens on the inner chains.
  std::vector<std::vector<int>> lensSides(2);
  for (int s = 0; s < 2; ++s) {
    const int from = pattern.lensCorners[s], to = pattern.lensCorners[1 - s];
    for (int i = from; i != to; i = (i + 1) % n)
      lensSides[s].insert(lensSides[s].end(), lensSides[s].empty() ? innerSide[i].begin() : innerSide[i].begin() + 1,
                          innerSide[i].end());
  }
  const BlockPattern lens = defaultPattern(2);
  const std::vector<int> lensCounts(
      counts.begin() + pattern.lensFirstVariable,
      counts.begin() + pattern.lensFirstVariable + static_cast<long>(lens.variables.size()));
  meshPatternBlock(lens, lensSides, lensCounts, positions, quads, grids);
}

}  // namespace

void meshPatternBlock(const BlockPattern& pattern, const std::vector<std::vector<int>>& sides,
                      const std::vector<int>& counts, std::vector<Eigen::Vector2d>& positions,
                      std::vector<std::array<int, 4>>& quads, std::vector<QuadPatch>* grids) {
  if (pattern.kind == PatternKind::RingLens) {
    if (static_cast<int>(sides.size()) != pattern.corners || counts.size() != pattern.variables.size())
      throw std::invalid_argument("meshPatternBlock: the sides or counts do not match the pattern");
    meshRingLensBlock(pattern, sides, counts, positions, quads, grids);
    return;
  }
  if (static_cast<int>(sides.size()) != pattern.corners || counts.size() != pattern.variables.size())
    throw std::invalid_argument("meshPatternBlock: the sides or counts do not match the pattern");
  // Each pattern variable's vertex chain (spokes excepted: the midpoint patch makes them).
  std::vector<std::vector<int>> chain(pattern.variables.size());
  std::vector<int> splitVertex(sides.size(), -1);
  for (std::size_t v = 0; v < pattern.variables.size(); ++v) {
    const PatternVariable& var = pattern.variables[v];
    if (var.role != PatternVariableRole::SidePart) continue;
    const std::vector<int>& side = sides[var.side];
    int first = 0;  // segments of part 0
    for (std::size_t w = 0; w < pattern.variables.size(); ++w)
      if (pattern.variables[w].role == PatternVariableRole::SidePart && pattern.variables[w].side == var.side &&
          pattern.variables[w].part == 0)
        first = counts[w];
    if (first < 1 || first >= static_cast<int>(side.size()) - 1) {
      std::ostringstream m;
      m << "meshPatternBlock: side " << var.side << " of " << side.size() - 1 << " segments cannot be split after "
        << first;
      throw std::invalid_argument(m.str());
    }
    splitVertex[var.side] = side[first];
    chain[v] = var.part == 0 ? std::vector<int>(side.begin(), side.begin() + first + 1)
                             : std::vector<int>(side.begin() + first, side.end());
    if (static_cast<int>(chain[v].size()) - 1 != counts[v])
      throw std::invalid_argument("meshPatternBlock: a side part's count does not match its side");
  }
  for (std::size_t v = 0; v < pattern.variables.size(); ++v) {
    const PatternVariable& var = pattern.variables[v];
    if (var.role != PatternVariableRole::Cut) continue;
    const int from = splitVertex[var.side], to = splitVertex[var.toSide];
    if (from < 0 || to < 0) throw std::invalid_argument("meshPatternBlock: a cut between sides that are not split");
    chain[v] = straightChain(from, to, counts[v], positions);
  }
  auto termChain = [&](const PatternTerm& t) {
    std::vector<int> c = t.blockSide >= 0 ? sides[t.blockSide] : chain[t.variable];
    if (t.reversed) std::reverse(c.begin(), c.end());
    return c;
  };
  for (const PatternPolygon& poly : pattern.polygons) {
    std::vector<std::vector<int>> polySides;
    for (const auto& terms : poly.sides) {
      std::vector<int> c;
      for (const PatternTerm& t : terms) {
        const std::vector<int> piece = termChain(t);
        c.insert(c.end(), c.empty() ? piece.begin() : piece.begin() + 1, piece.end());
      }
      polySides.push_back(std::move(c));
    }
    if (poly.grid) {
      QuadPatch p = meshQuadPatch({polySides[0], polySides[1], polySides[2], polySides[3]}, positions, quads);
      if (grids) grids->push_back(std::move(p));
    } else {
      std::vector<int> spokes;
      for (int s : poly.spokes) spokes.push_back(counts[s]);
      MidpointPatch m = meshMidpointPatch(polySides, spokes, positions, quads);
      if (grids) grids->insert(grids->end(), m.grids.begin(), m.grids.end());
    }
  }
}

}  // namespace crossquad
