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

namespace {

/// The transition (block_pattern.hpp), with the fine side s at the bottom: a Coons
/// patch of the whole block at the fine resolution (3w x m; side s+2 resampled at
/// thirds of its segments) gives every row; the template row is the first row j* at
/// least twice as high as its cells are wide (a template's corners cannot all be
/// 45 degrees or more in a lower row: a size field grades sides s+1 and s+3, so the
/// rows next to the fine side are as thin as its spacing), under it the fine grid
/// 3w x j*, over it a w x (m - j* - 1) grid up to side s+2 (the coarse line g_0 ..
/// g_w is line j* + 1 at every third point). Under each coarse segment g_k g_k+1,
/// over f_0 .. f_3 of line j*, the 3-to-1 template:
///
///     g_k ----------- g_k+1
///      |  \   D   /   |
///      | A  p1---p2  C |        A = f0 f1 p1 g_k, B = f1 f2 p2 p1,
///      |    |  B  |    |        C = f2 f3 g_k+1 p2, D = p1 p2 g_k+1 g_k
///     f0 -- f1 -- f2 -- f3
///
/// p1 and p2 on the lines from f1 and f2 to the points a third and two thirds along
/// the coarse segment, one fine cell below it (both corners at g_k then 45 degrees
/// in a row twice as high as a fine cell), at least halfway. Each template quad is a
/// 1 x 1 grid of `grids` (for .p3d). Returns the irregular vertices inside the block:
/// p1 and p2 of every template (valence 3), and the w - 1 inner vertices of the
/// coarse line (valence 6) when it is not side s+2 itself.
int meshTransitionBlock(const BlockPattern& pattern, const std::vector<std::vector<int>>& sides,
                        std::vector<Eigen::Vector2d>& positions, std::vector<std::array<int, 4>>& quads,
                        std::vector<QuadPatch>* grids) {
  const int s = pattern.fineSide;
  const std::vector<int>& fine = sides[s];
  const std::vector<int>& right = sides[(s + 1) % 4];
  const std::vector<int>& coarse = sides[(s + 2) % 4];
  const std::vector<int>& left = sides[(s + 3) % 4];
  const int w = static_cast<int>(coarse.size()) - 1, m = static_cast<int>(right.size()) - 1;
  if (w < 1 || m < 1 || static_cast<int>(fine.size()) - 1 != 3 * w || static_cast<int>(left.size()) - 1 != m) {
    std::ostringstream msg;
    msg << "meshPatternBlock: a transition needs 3 x " << w << " segments on its fine side (it has " << fine.size() - 1
        << ") and equal sides between (" << m << ", " << left.size() - 1 << ")";
    throw std::invalid_argument(msg.str());
  }
  const int n = 3 * w;
  // The whole block at the fine resolution: node (i, j) at j (n + 1) + i.
  std::vector<Eigen::Vector2d> bottom, rightP, top, leftP, pts;
  for (int i = 0; i <= n; ++i) bottom.push_back(positions[fine[i]]);
  for (int j = 0; j <= m; ++j) {
    rightP.push_back(positions[right[j]]);
    leftP.push_back(positions[left[m - j]]);
  }
  for (int i = 0; i <= n; ++i) {  // side s+2 runs from corner s+2 back to corner s+3
    const int k = i / 3, r = i % 3;
    const Eigen::Vector2d a = positions[coarse[w - k]];
    top.push_back(r == 0 ? a : Eigen::Vector2d(a + (positions[coarse[w - k - 1]] - a) * (r / 3.0)));
  }
  coonsPatch(bottom, rightP, top, leftP, pts);
  const auto at = [&](int i, int j) -> const Eigen::Vector2d& {
    return pts[static_cast<std::size_t>(j) * (n + 1) + i];
  };
  // The first row twice as high as its cells are wide, else the most nearly so (the
  // policy, quad_mesh.cpp, takes only blocks at least that high).
  int row = m - 1;
  double bestAspect = -1;
  for (int j = 0; j < m; ++j) {
    double high = 0, wide = 0;
    for (int i = 0; i <= n; ++i) high += (at(i, j + 1) - at(i, j)).norm();
    for (int i = 0; i < n; ++i) wide += (at(i + 1, j) - at(i, j)).norm();
    const double aspect = wide > 0 ? (high / (n + 1)) / (wide / n) : 0;
    if (aspect >= 2) {
      row = j;
      break;
    }
    if (aspect > bestAspect) {
      bestAspect = aspect;
      row = j;
    }
  }
  // The vertices of line j of the fine patch, its ends those of sides s+3 and s+1.
  auto line = [&](int j, int step) {
    std::vector<int> v{left[m - j]};
    for (int i = step; i < n; i += step) {
      v.push_back(static_cast<int>(positions.size()));
      positions.push_back(at(i, j));
    }
    v.push_back(right[j]);
    return v;
  };
  std::vector<int> f = fine;
  if (row > 0) {
    f = line(row, 1);
    QuadPatch below = meshQuadPatch({fine, sliceChain(right, 0, row), reversedChain(f), sliceChain(left, m - row, m)},
                                    positions, quads);
    if (grids) grids->push_back(std::move(below));
  }
  std::vector<int> g;
  if (row + 1 == m) {
    g = reversedChain(coarse);
  } else {
    g = line(row + 1, 3);
    QuadPatch above =
        meshQuadPatch({g, sliceChain(right, row + 1, m), coarse, sliceChain(left, 0, m - row - 1)}, positions, quads);
    if (grids) grids->push_back(std::move(above));
  }
  auto add = [&](int a, int b, int c, int d) {
    quads.push_back({a, b, c, d});
    if (grids) grids->push_back(QuadPatch{1, 1, {a, b, d, c}});
  };
  for (int k = 0; k < w; ++k) {
    const int f0 = f[3 * k], f1 = f[3 * k + 1], f2 = f[3 * k + 2], f3 = f[3 * k + 3];
    const Eigen::Vector2d a = positions[g[k]], b = positions[g[k + 1]];
    const double cell = ((positions[f3] - positions[f0]).norm()) / 3;
    auto inner = [&](int from, const Eigen::Vector2d& to) {
      const Eigen::Vector2d d = to - positions[from];
      const double len = d.norm();
      const double t = len > 0 ? std::max(0.5, 1 - cell / len) : 0.5;
      return Eigen::Vector2d(positions[from] + t * d);
    };
    const int p1 = static_cast<int>(positions.size());
    positions.push_back(inner(f1, (2 * a + b) / 3));
    const int p2 = static_cast<int>(positions.size());
    positions.push_back(inner(f2, (a + 2 * b) / 3));
    add(f0, f1, p1, g[k]);
    add(f1, f2, p2, p1);
    add(f2, f3, g[k + 1], p2);
    add(p1, p2, g[k + 1], g[k]);
  }
  return 2 * w + (row + 1 < m ? w - 1 : 0);
}

}  // namespace

int meshPatternBlock(const BlockPattern& pattern, const std::vector<std::vector<int>>& sides,
                     const std::vector<int>& counts, std::vector<Eigen::Vector2d>& positions,
                     std::vector<std::array<int, 4>>& quads, std::vector<QuadPatch>* grids) {
  if (pattern.kind == PatternKind::Transition) {
    if (sides.size() != 4 || !counts.empty())
      throw std::invalid_argument("meshPatternBlock: the sides or counts do not match the pattern");
    return meshTransitionBlock(pattern, sides, positions, quads, grids);
  }
  if (pattern.kind == PatternKind::RingLens) {
    if (static_cast<int>(sides.size()) != pattern.corners || counts.size() != pattern.variables.size())
      throw std::invalid_argument("meshPatternBlock: the sides or counts do not match the pattern");
    meshRingLensBlock(pattern, sides, counts, positions, quads, grids);
    return pattern.irregularVertices();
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
  return pattern.irregularVertices();
}

}  // namespace crossquad
