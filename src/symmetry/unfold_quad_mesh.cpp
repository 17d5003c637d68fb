#include "symmetry/unfold_quad_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace crossquad {
namespace {

QuadMesh reflectOnce(const QuadMesh& q, const LayoutUnfoldStep& map, const MirrorAxis& axis) {
  const int n = static_cast<int>(q.vertices.size());
  double extent = 0;
  for (const auto& v : q.vertices) extent = std::max(extent, (v - axis.point).norm());
  QuadMesh r;
  r.vertices = q.vertices;
  std::vector<int> image(n);
  std::vector<bool> onAxis(n, false);
  for (int v = 0; v < n; ++v) {
    if (std::abs(axis.offset(q.vertices[v])) <= 1e-9 * extent) {
      // On the axis (its edges' points, the corners where it meets a curve): its
      // own image, put on the line exactly.
      onAxis[v] = true;
      image[v] = v;
      r.vertices[v] = axis.project(q.vertices[v]);
      continue;
    }
    image[v] = static_cast<int>(r.vertices.size());
    r.vertices.push_back(axis.reflect(q.vertices[v]));
  }
  r.quads = q.quads;
  r.quadDomain = q.quadDomain;
  r.quadBlock.clear();
  for (const auto& f : q.quads) r.quads.push_back({image[f[0]], image[f[3]], image[f[2]], image[f[1]]});
  r.quadDomain.insert(r.quadDomain.end(), q.quadDomain.begin(), q.quadDomain.end());
  for (int side = 0; side < 2; ++side)
    for (int b : q.quadBlock) r.quadBlock.push_back(map.block.at(b)[side]);

  // Curve segments: the axis's become interior; the others and their images.
  std::vector<std::vector<int>> axisVertexCurves(n);
  for (const CurveSegment& s : q.curveSegments) {
    if (s.curve == axis.curve) continue;
    const int e = s.layoutEdge;
    r.curveSegments.push_back({s.vertices, s.curve, e >= 0 ? map.edge.at(e)[0] : -1});
    for (int v : s.vertices)
      if (onAxis[v]) axisVertexCurves[v].push_back(s.curve);
    if (onAxis[s.vertices[0]] && onAxis[s.vertices[1]]) continue;
    r.curveSegments.push_back(
        {{image[s.vertices[0]], image[s.vertices[1]]}, axis.mirrorCurve(s.curve), e >= 0 ? map.edge.at(e)[1] : -1});
  }
  r.vertexCurve.assign(r.vertices.size(), -1);
  for (int v = 0; v < n; ++v) {
    const int c = q.vertexCurve.empty() ? -1 : q.vertexCurve[v];
    if (!onAxis[v]) {
      r.vertexCurve[v] = c;
      r.vertexCurve[image[v]] = c >= 0 ? axis.mirrorCurve(c) : -1;
      continue;
    }
    // On the axis: interior now, or on the one curve that crosses the axis here.
    const std::vector<int>& cs = axisVertexCurves[v];
    r.vertexCurve[v] = !cs.empty() && std::all_of(cs.begin(), cs.end(), [&](int x) { return x == cs[0]; }) ? cs[0] : -1;
  }

  r.edgeSegments.assign(map.layout.edges.size(), 0);
  for (std::size_t e = 0; e < q.edgeSegments.size() && e < map.edge.size(); ++e) {
    const auto [a, b] = map.edge[e];
    if (map.axisEdge[e]) {  // its own image: counted once
      if (a >= 0) r.edgeSegments[a] += q.edgeSegments[e];
      continue;
    }
    if (a >= 0) r.edgeSegments[a] += q.edgeSegments[e];
    if (b >= 0) r.edgeSegments[b] += q.edgeSegments[e];
  }

  // One grid record per block of the new layout, from the one or two it was made of.
  const std::size_t nBlocks = map.layout.blocks.size();
  r.blockGrids.assign(nBlocks, {});
  std::vector<bool> seen(nBlocks, false);
  auto add = [&](int B, const BlockGrid& g) {
    BlockGrid& out = r.blockGrids[B];
    if (!seen[B]) {
      out = g;
      seen[B] = true;
      return;
    }
    out.minScaledJacobianInterpolated = std::min(out.minScaledJacobianInterpolated, g.minScaledJacobianInterpolated);
    out.minScaledJacobian = std::min(out.minScaledJacobian, g.minScaledJacobian);
    out.smoothed = out.smoothed || g.smoothed;
    out.winslowIterations += g.winslowIterations;
    out.optimiserMoves += g.optimiserMoves;
    out.foldoverFreeUntangled = out.foldoverFreeUntangled || g.foldoverFreeUntangled;
    out.patternIrregular += g.patternIrregular;  // each half's centres
    if (out.pattern == PatternKind::Grid) out.pattern = g.pattern;
  };
  for (const BlockGrid& g : q.blockGrids) {
    if (g.block < 0 || g.block >= static_cast<int>(map.block.size())) continue;
    add(map.block[g.block][0], g);
    add(map.block[g.block][1], g);  // the image (the other half of a merged block)
  }
  for (std::size_t B = 0; B < nBlocks; ++B) {
    const Block& blk = map.layout.blocks[B];
    BlockGrid& g = r.blockGrids[B];
    g.block = static_cast<int>(B);
    g.domain = blk.domain;
    g.threeSided = blk.threeSided();
    if (!g.threeSided && blk.sides.size() == 4)
      for (int k = 0; k < 2; ++k) {
        int segments = 0;
        for (int e : blk.sides[k].edges) segments += r.edgeSegments[e];
        g.size[k] = segments;
      }
  }

  // Each block's quads contiguous again (the image halves were appended at the end).
  std::vector<int> order(r.quads.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return r.quadBlock[a] < r.quadBlock[b]; });
  std::vector<std::array<int, 4>> quads;
  std::vector<int> block, domain;
  for (int i : order) {
    quads.push_back(r.quads[i]);
    block.push_back(r.quadBlock[i]);
    domain.push_back(r.quadDomain[i]);
  }
  r.quads = std::move(quads);
  r.quadBlock = std::move(block);
  r.quadDomain = std::move(domain);
  for (BlockGrid& g : r.blockGrids) g.quads = 0;
  for (std::size_t i = r.quads.size(); i-- > 0;) {
    BlockGrid& g = r.blockGrids[r.quadBlock[i]];
    g.firstQuad = static_cast<int>(i);
    ++g.quads;
  }

  r.warnings = q.warnings;
  r.globalSmoothingSweeps = q.globalSmoothingSweeps;
  r.globalSmoothingMoves = 2 * q.globalSmoothingMoves;
  r.crossBlockUntangleMoves = 2 * q.crossBlockUntangleMoves;
  r.crossBlockFoldoverFreeRuns = q.crossBlockFoldoverFreeRuns;
  r.slidVertices = 2 * q.slidVertices;
  r.globalMinMoves = 2 * q.globalMinMoves;
  r.timingsMs = q.timingsMs;
  return r;
}

}  // namespace

QuadMesh unfoldQuadMesh(const QuadMesh& fundamental, const std::vector<LayoutUnfoldStep>& steps,
                        const MirrorUnfolding& unfolding) {
  if (steps.size() != unfolding.steps.size())
    throw std::logic_error("mirror quad mesh: the layout steps do not match the axes");
  if (steps.empty()) return fundamental;  // nothing to reflect: its quality is measured already
  QuadMesh q = fundamental;
  // The fundamental part's grids do not cover the reflected copies: none are given.
  q.structuredGrids.clear();
  for (std::size_t k = 0; k < steps.size(); ++k) q = reflectOnce(q, steps[k], unfolding.steps[k].axis);
  // Quality on the full mesh; the expected boundary: edges of layout edges that bound one block side.
  const std::vector<int> sideUses = blockSideUses(steps.back().layout);
  std::vector<std::array<int, 2>> expected;
  for (const CurveSegment& s : q.curveSegments)
    if (s.layoutEdge >= 0 && s.layoutEdge < static_cast<int>(sideUses.size()) && sideUses[s.layoutEdge] == 1)
      expected.push_back(s.vertices);
  q.quality = measureQuadQuality(q.vertices, q.quads, q.quadDomain, expected);
  return q;
}

}  // namespace crossquad
