#include "mesh/triangle_mesh.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unordered_map>

namespace crossquad {
namespace {

std::uint64_t edgeKey(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("triangle mesh: " + what); }

std::string pointText(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

}  // namespace

TriangleMesh::TriangleMesh(const TriangleMeshInput& in) : domainCount_(in.domainCount), curveCount_(in.curveCount) {
  if (in.positions.size() % 2 != 0) fail("positions must hold x, y pairs");
  if (in.triangles.size() % 3 != 0) fail("triangles must hold vertex triples");
  if (in.constrainedEdges.size() % 2 != 0) fail("constrained edges must hold vertex pairs");
  const std::size_t n = in.positions.size() / 2;
  const std::size_t m = in.triangles.size() / 3;
  const std::size_t k = in.constrainedEdges.size() / 2;
  if (n < 3 || m < 1) fail("needs at least 3 vertices and 1 triangle");
  if (n > static_cast<std::size_t>(std::numeric_limits<int>::max() / 4)) fail("too many vertices");
  if (in.triangleDomain.size() != m) fail("one domain tag per triangle is required");
  if (in.constrainedEdgeCurve.size() != k) fail("one curve tag per constrained edge is required");
  if (in.tangentCurve.size() != in.tangentVertex.size() || in.tangentDirection.size() != 2 * in.tangentVertex.size())
    fail("tangent arrays must have matching lengths");
  if (domainCount_ < 1) fail("domain count must be at least 1");

  points_.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    points_[i] = {in.positions[2 * i], in.positions[2 * i + 1]};
    if (!std::isfinite(points_[i].x()) || !std::isfinite(points_[i].y()))
      fail("vertex " + std::to_string(i) + " has a non-finite coordinate");
  }

  triangles_.resize(m);
  triangleDomain_.resize(m);
  vertexTriangles_.assign(n, {});
  for (std::size_t t = 0; t < m; ++t) {
    for (int i = 0; i < 3; ++i) {
      const std::uint32_t v = in.triangles[3 * t + i];
      if (v >= n)
        fail("triangle " + std::to_string(t) + " refers to vertex " + std::to_string(v) + " of " + std::to_string(n));
      triangles_[t][i] = static_cast<int>(v);
    }
    const auto& tri = triangles_[t];
    if (tri[0] == tri[1] || tri[1] == tri[2] || tri[0] == tri[2])
      fail("triangle " + std::to_string(t) + " repeats a vertex");
    triangleDomain_[t] = in.triangleDomain[t];
    if (triangleDomain_[t] < 0 || triangleDomain_[t] >= domainCount_)
      fail("triangle " + std::to_string(t) + " has domain tag " + std::to_string(triangleDomain_[t]) + " outside [0, " +
           std::to_string(domainCount_) + ")");
    if (!(triangleArea(static_cast<int>(t)) > 0.0))
      fail("triangle " + std::to_string(t) + " at " + pointText(points_[tri[0]]) +
           " has non-positive area (not counter-clockwise or degenerate)");
    for (int v : tri) vertexTriangles_[v].push_back(static_cast<int>(t));
  }

  // Unique edges and edge-triangle incidence.
  std::unordered_map<std::uint64_t, int> edgeIndex;
  edgeIndex.reserve(3 * m);
  triangleEdges_.resize(m);
  for (std::size_t t = 0; t < m; ++t) {
    for (int i = 0; i < 3; ++i) {
      const int a = triangles_[t][(i + 1) % 3];
      const int b = triangles_[t][(i + 2) % 3];
      auto [it, inserted] = edgeIndex.emplace(edgeKey(a, b), static_cast<int>(edges_.size()));
      if (inserted) {
        edges_.push_back({std::min(a, b), std::max(a, b)});
        edgeTriangles_.push_back({static_cast<int>(t), -1});
      } else {
        auto& et = edgeTriangles_[it->second];
        if (et[1] != -1)
          fail("edge (" + std::to_string(a) + ", " + std::to_string(b) + ") at " + pointText(points_[a]) +
               " has more than two triangles");
        // Two consistently oriented triangles run a shared edge in opposite directions.
        const auto& other = triangles_[et[0]];
        for (int j = 0; j < 3; ++j)
          if (other[j] == a && other[(j + 1) % 3] == b)
            fail("triangles " + std::to_string(et[0]) + " and " + std::to_string(t) + " overlap at edge (" +
                 std::to_string(a) + ", " + std::to_string(b) + ")");
        et[1] = static_cast<int>(t);
      }
      triangleEdges_[t][i] = it->second;
    }
  }
  findEdgeMap_ = std::move(edgeIndex);

  edgeCurve_.assign(edges_.size(), -1);
  constrainedVertex_.assign(n, false);
  for (std::size_t i = 0; i < k; ++i) {
    const std::uint32_t a = in.constrainedEdges[2 * i], b = in.constrainedEdges[2 * i + 1];
    if (a >= n || b >= n) fail("constrained edge " + std::to_string(i) + " refers to a vertex out of range");
    const int e = findEdge(static_cast<int>(a), static_cast<int>(b));
    if (e < 0)
      fail("constrained edge " + std::to_string(i) + " from " + pointText(points_[a]) + " to " + pointText(points_[b]) +
           " is not an edge of the triangulation");
    const int curve = in.constrainedEdgeCurve[i];
    if (curve < 0 || (curveCount_ > 0 && curve >= curveCount_))
      fail("constrained edge " + std::to_string(i) + " has curve tag " + std::to_string(curve) + " out of range");
    edgeCurve_[e] = curve;
    constrainedVertex_[a] = constrainedVertex_[b] = true;
  }

  vertexEdges_.assign(n, {});
  for (int e = 0; e < edgeCount(); ++e) {
    vertexEdges_[edges_[e][0]].push_back(e);
    vertexEdges_[edges_[e][1]].push_back(e);
    const auto& et = edgeTriangles_[e];
    const bool onMeshBoundary = et[1] < 0;
    const bool betweenDomains = !onMeshBoundary && triangleDomain_[et[0]] != triangleDomain_[et[1]];
    if ((onMeshBoundary || betweenDomains) && edgeCurve_[e] < 0)
      fail(std::string(onMeshBoundary ? "boundary" : "domain interface") + " edge from " +
           pointText(points_[edges_[e][0]]) + " to " + pointText(points_[edges_[e][1]]) +
           " is not tagged with a curve");
  }

  for (std::size_t v = 0; v < n; ++v)
    if (vertexTriangles_[v].empty())
      fail("vertex " + std::to_string(v) + " at " + pointText(points_[v]) + " is in no triangle");

  tangents_.assign(n, {});
  for (std::size_t i = 0; i < in.tangentVertex.size(); ++i) {
    const std::uint32_t v = in.tangentVertex[i];
    if (v >= n) fail("tangent entry " + std::to_string(i) + " refers to a vertex out of range");
    Eigen::Vector2d d(in.tangentDirection[2 * i], in.tangentDirection[2 * i + 1]);
    const double len = d.norm();
    if (!std::isfinite(len) || len < 1e-12) fail("tangent entry " + std::to_string(i) + " is not a direction");
    tangents_[v].push_back({in.tangentCurve[i], d / len});
  }

  cornerVertex_.assign(n, false);
  for (std::uint32_t v : in.cornerVertices) {
    if (v >= n) fail("corner vertex index out of range");
    cornerVertex_[v] = true;
  }

  buildDomainLoops();
}

void TriangleMesh::buildDomainLoops() {
  // Directed boundary edges of each domain: a triangle's edge whose other side is
  // not the same domain, run in the triangle's (counter-clockwise) direction, so the
  // domain is on the left.
  domainLoops_.assign(domainCount_, {});
  for (int d = 0; d < domainCount_; ++d) {
    std::unordered_map<int, std::vector<int>> next;  // from vertex -> to vertices
    std::size_t count = 0;
    for (int t = 0; t < triangleCount(); ++t) {
      if (triangleDomain_[t] != d) continue;
      for (int i = 0; i < 3; ++i) {
        const int nb = neighbour(t, i);
        if (nb >= 0 && triangleDomain_[nb] == d) continue;
        next[triangles_[t][(i + 1) % 3]].push_back(triangles_[t][(i + 2) % 3]);
        ++count;
      }
    }
    // Chain. Where a vertex has several outgoing edges (domain touching itself at a
    // vertex), take them in the order found; every directed edge is used once.
    std::size_t used = 0;
    while (used < count) {
      int start = -1;
      for (auto& [from, tos] : next)
        if (!tos.empty()) {
          start = from;
          break;
        }
      if (start < 0) break;
      BoundaryLoop loop;
      int v = start;
      while (true) {
        auto it = next.find(v);
        if (it == next.end() || it->second.empty()) break;
        loop.vertices.push_back(v);
        const int w = it->second.back();
        it->second.pop_back();
        ++used;
        v = w;
        if (v == start) break;
        if (loop.vertices.size() > count) fail("boundary of domain " + std::to_string(d) + " does not form loops");
      }
      if (v != start) fail("boundary of domain " + std::to_string(d) + " is not closed near " + pointText(points_[v]));
      domainLoops_[d].push_back(std::move(loop));
    }
    if (domainLoops_[d].empty()) fail("domain " + std::to_string(d) + " has no triangle");
  }
}

double TriangleMesh::triangleArea(int t) const {
  const auto& tri = triangles_[t];
  const Eigen::Vector2d a = points_[tri[1]] - points_[tri[0]];
  const Eigen::Vector2d b = points_[tri[2]] - points_[tri[0]];
  return 0.5 * (a.x() * b.y() - a.y() * b.x());
}

int TriangleMesh::neighbour(int t, int i) const {
  const auto& et = edgeTriangles_[triangleEdges_[t][i]];
  return et[0] == t ? et[1] : et[0];
}

int TriangleMesh::findEdge(int a, int b) const {
  auto it = findEdgeMap_.find(edgeKey(a, b));
  return it == findEdgeMap_.end() ? -1 : it->second;
}

double TriangleMesh::minEdgeLength() const {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& e : edges_) best = std::min(best, (points_[e[0]] - points_[e[1]]).norm());
  return best;
}

double TriangleMesh::meanEdgeLength() const {
  double sum = 0.0;
  for (const auto& e : edges_) sum += (points_[e[0]] - points_[e[1]]).norm();
  return edges_.empty() ? 0.0 : sum / static_cast<double>(edges_.size());
}

double TriangleMesh::maxEdgeLength() const {
  double best = 0.0;
  for (const auto& e : edges_) best = std::max(best, (points_[e[0]] - points_[e[1]]).norm());
  return best;
}

}  // namespace crossquad
