#include "symmetry/mirror_unfolding.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>

namespace crossquad {

Eigen::Vector2d MirrorAxis::reflectRepresentation(const Eigen::Vector2d& u) const {
  // e^{8ia} by three angle doublings of (cos a, sin a): exact for the x and y axes,
  // whose mirrored field is then exactly conj(u).
  double c = direction.x(), s = direction.y();
  for (int k = 0; k < 3; ++k) {
    const double c2 = c * c - s * s, s2 = 2 * c * s;
    c = c2;
    s = s2;
  }
  return {c * u.x() + s * u.y(), s * u.x() - c * u.y()};
}

namespace {

std::string axisName(std::size_t k) { return "mirror axis " + std::to_string(k); }

/// The checks unfoldMeshInput promises, on the axes as given.
void checkAxes(const std::vector<MirrorAxis>& axes, int inputCurves, int curveCount) {
  if (axes.size() > 2)
    throw std::invalid_argument("mirror symmetry: at most two axes, got " + std::to_string(axes.size()));
  for (std::size_t k = 0; k < axes.size(); ++k) {
    const MirrorAxis& a = axes[k];
    if (!a.point.allFinite() || !a.direction.allFinite() || std::abs(a.direction.norm() - 1) > 1e-9)
      throw std::invalid_argument(axisName(k) + ": the point must be finite and the direction a unit vector");
    if (a.curve < inputCurves || a.curve >= curveCount)
      throw std::invalid_argument(axisName(k) + ": its curve index " + std::to_string(a.curve) +
                                  " must be one of the last " + std::to_string(axes.size()) + " of " +
                                  std::to_string(curveCount) + " curves");
    if (static_cast<int>(a.curveMirror.size()) != inputCurves)
      throw std::invalid_argument(axisName(k) + ": the curve map has " + std::to_string(a.curveMirror.size()) +
                                  " entries for " + std::to_string(inputCurves) + " input curves");
    for (int c = 0; c < inputCurves; ++c) {
      const int m = a.curveMirror[c];
      if (m < 0 || m >= inputCurves || a.curveMirror[m] != c)
        throw std::invalid_argument(axisName(k) + ": the curve map is not a reflection (curve " + std::to_string(c) +
                                    " -> " + std::to_string(m) + ")");
    }
  }
  if (axes.size() == 2 && std::abs(axes[0].direction.dot(axes[1].direction)) > 1e-9)
    throw std::invalid_argument("mirror symmetry: two axes must be perpendicular");
  if (axes.size() == 2 && axes[0].curve == axes[1].curve)
    throw std::invalid_argument("mirror symmetry: the two axes need curves of their own");
}

/// One reflection: the mesh and its mirror image glued along the axis.
TriangleMeshInput reflectOnce(const TriangleMeshInput& in, const MirrorAxis& axis, std::size_t k, MirrorStep& step) {
  const int n = static_cast<int>(in.positions.size() / 2), m = static_cast<int>(in.triangles.size() / 3);
  const std::size_t edges = in.constrainedEdgeCurve.size();
  if (in.constrainedEdges.size() != 2 * edges || in.triangleDomain.size() != static_cast<std::size_t>(m) ||
      in.tangentCurve.size() != in.tangentVertex.size() || in.tangentDirection.size() != 2 * in.tangentVertex.size())
    throw std::invalid_argument(axisName(k) + ": the mesh arrays have inconsistent sizes");
  auto point = [&](int v) { return Eigen::Vector2d(in.positions[2 * v], in.positions[2 * v + 1]); };
  step.axis = axis;
  step.vertices = n;
  step.triangles = m;
  step.onAxis.assign(n, false);
  double extent = 0;
  for (int v = 0; v < n; ++v) extent = std::max(extent, (point(v) - axis.point).norm());
  int axisEdges = 0;
  for (std::size_t e = 0; e < edges; ++e) {
    if (in.constrainedEdgeCurve[e] != axis.curve) continue;
    ++axisEdges;
    for (int j = 0; j < 2; ++j) {
      const std::uint32_t v = in.constrainedEdges[2 * e + j];
      if (v >= static_cast<std::uint32_t>(n))
        throw std::invalid_argument(axisName(k) + ": an edge vertex is out of range");
      step.onAxis[v] = true;
    }
  }
  if (axisEdges == 0)
    throw std::invalid_argument(axisName(k) + ": no constrained edge carries its curve " + std::to_string(axis.curve));
  step.vertexImage.assign(n, -1);
  int next = n;
  for (int v = 0; v < n; ++v) {
    if (!step.onAxis[v]) {
      step.vertexImage[v] = next++;
      continue;
    }
    step.vertexImage[v] = v;
    const double off = std::abs(axis.offset(point(v)));
    if (off > 1e-9 * std::max(extent, 1e-300))
      throw std::invalid_argument(axisName(k) + ": vertex " + std::to_string(v) + " of its curve lies " +
                                  std::to_string(off) + " off the axis");
  }

  TriangleMeshInput out;
  out.domainCount = in.domainCount;
  out.curveCount = in.curveCount;
  out.positions = in.positions;
  out.positions.resize(2 * next);
  for (int v = 0; v < n; ++v) {
    if (step.onAxis[v]) continue;
    const Eigen::Vector2d q = axis.reflect(point(v));
    out.positions[2 * step.vertexImage[v]] = q.x();
    out.positions[2 * step.vertexImage[v] + 1] = q.y();
  }
  out.triangles = in.triangles;
  out.triangleDomain = in.triangleDomain;
  for (int t = 0; t < m; ++t) {
    // A reflection reverses orientation: swap two vertices to keep counter-clockwise.
    const std::uint32_t a = in.triangles[3 * t], b = in.triangles[3 * t + 1], c = in.triangles[3 * t + 2];
    if (std::max({a, b, c}) >= static_cast<std::uint32_t>(n))
      throw std::invalid_argument(axisName(k) + ": a triangle vertex is out of range");
    out.triangles.push_back(step.vertexImage[a]);
    out.triangles.push_back(step.vertexImage[c]);
    out.triangles.push_back(step.vertexImage[b]);
    out.triangleDomain.push_back(in.triangleDomain[t]);
  }
  // Constrained edges: the axis edges become interior; the others and their images.
  std::map<std::uint32_t, std::vector<int>> axisVertexCurves;  // curves of the edges at each axis vertex
  auto addEdge = [&](std::uint32_t a, std::uint32_t b, int curve) {
    out.constrainedEdges.push_back(a);
    out.constrainedEdges.push_back(b);
    out.constrainedEdgeCurve.push_back(curve);
    for (std::uint32_t v : {a, b})
      if (v < static_cast<std::uint32_t>(n) && step.onAxis[v]) axisVertexCurves[v].push_back(curve);
  };
  for (std::size_t e = 0; e < edges; ++e) {
    const int curve = in.constrainedEdgeCurve[e];
    if (curve == axis.curve) continue;
    const std::uint32_t a = in.constrainedEdges[2 * e], b = in.constrainedEdges[2 * e + 1];
    if (std::max(a, b) >= static_cast<std::uint32_t>(n))
      throw std::invalid_argument(axisName(k) + ": an edge vertex is out of range");
    addEdge(a, b, curve);
    if (step.onAxis[a] && step.onAxis[b])
      continue;  // its own image (never on a valid input: no curve runs along an axis)
    addEdge(step.vertexImage[a], step.vertexImage[b], axis.mirrorCurve(curve));
  }
  for (std::size_t i = 0; i < in.tangentVertex.size(); ++i) {
    const std::uint32_t v = in.tangentVertex[i];
    const int curve = in.tangentCurve[i];
    if (curve == axis.curve) continue;
    if (v >= static_cast<std::uint32_t>(n))
      throw std::invalid_argument(axisName(k) + ": a tangent vertex is out of range");
    const Eigen::Vector2d d(in.tangentDirection[2 * i], in.tangentDirection[2 * i + 1]);
    out.tangentVertex.push_back(v);
    out.tangentCurve.push_back(curve);
    out.tangentDirection.push_back(d.x());
    out.tangentDirection.push_back(d.y());
    // On the axis a curve it maps onto itself has one tangent there (across the axis).
    if (step.onAxis[v] && axis.mirrorCurve(curve) == curve) continue;
    const Eigen::Vector2d r = axis.reflectDirection(d);
    out.tangentVertex.push_back(step.vertexImage[v]);
    out.tangentCurve.push_back(axis.mirrorCurve(curve));
    out.tangentDirection.push_back(r.x());
    out.tangentDirection.push_back(r.y());
  }
  for (std::uint32_t v : in.cornerVertices) {
    if (v >= static_cast<std::uint32_t>(n))
      throw std::invalid_argument(axisName(k) + ": a corner vertex is out of range");
    if (!step.onAxis[v]) {
      out.cornerVertices.push_back(v);
      out.cornerVertices.push_back(step.vertexImage[v]);
      continue;
    }
    // Where the axis met a curve the fundamental domain had a corner; unfolded, a
    // point with two edges of one curve is a smooth point of it (or, with none, an
    // interior point where two axes crossed). Where two curves meet it stays.
    const auto it = axisVertexCurves.find(v);
    const bool smooth = it == axisVertexCurves.end() || (it->second.size() == 2 && it->second[0] == it->second[1]);
    if (!smooth) out.cornerVertices.push_back(v);
  }
  std::sort(out.cornerVertices.begin(), out.cornerVertices.end());
  return out;
}

}  // namespace

TriangleMeshInput unfoldMeshInput(const TriangleMeshInput& fundamental, const std::vector<MirrorAxis>& axes,
                                  MirrorUnfolding& unfolding) {
  const int inputCurves = fundamental.curveCount - static_cast<int>(axes.size());
  checkAxes(axes, inputCurves, fundamental.curveCount);
  unfolding = {};
  unfolding.inputCurveCount = inputCurves;
  TriangleMeshInput mesh = fundamental;
  for (std::size_t k = 0; k < axes.size(); ++k) {
    MirrorAxis axis = axes[k];
    // The other axis is perpendicular: the reflection maps it onto itself.
    axis.curveMirror.resize(fundamental.curveCount);
    for (int c = inputCurves; c < fundamental.curveCount; ++c) axis.curveMirror[c] = c;
    MirrorStep step;
    mesh = reflectOnce(mesh, axis, k, step);
    unfolding.steps.push_back(std::move(step));
  }
  for (int c : mesh.constrainedEdgeCurve)
    if (c >= inputCurves)
      throw std::invalid_argument("mirror symmetry: an edge of curve " + std::to_string(c) +
                                  " is neither an input curve nor an axis");
  mesh.curveCount = inputCurves;
  return mesh;
}

Eigen::MatrixX2d unfoldRepresentationField(const Eigen::MatrixX2d& field, const MirrorUnfolding& unfolding) {
  Eigen::MatrixX2d u = field;
  for (const MirrorStep& s : unfolding.steps) {
    if (u.rows() != s.vertices) throw std::invalid_argument("mirror symmetry: a field of the wrong size to unfold");
    const int n = s.vertices;
    int images = 0;
    for (int v = 0; v < n; ++v) images += s.onAxis[v] ? 0 : 1;
    Eigen::MatrixX2d w(n + images, 2);
    w.topRows(n) = u;
    for (int v = 0; v < n; ++v)
      if (!s.onAxis[v]) w.row(s.vertexImage[v]) = s.axis.reflectRepresentation(u.row(v).transpose()).transpose();
    u = std::move(w);
  }
  return u;
}

}  // namespace crossquad
