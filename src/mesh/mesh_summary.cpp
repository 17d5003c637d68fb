#include "mesh/mesh_summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace crossquad {

std::array<double, 3> triangleAngles(const TriangleMesh& mesh, int t) {
  std::array<double, 3> angles{};
  const auto& tri = mesh.triangle(t);
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d a = mesh.point(tri[(i + 1) % 3]) - mesh.point(tri[i]);
    const Eigen::Vector2d b = mesh.point(tri[(i + 2) % 3]) - mesh.point(tri[i]);
    // atan2 of cross and dot is accurate for angles near 0 and pi, unlike acos.
    angles[i] = std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), a.dot(b));
  }
  return angles;
}

namespace {

/// Fills the narrow-passage figures of `s`. Two boundary vertices are close along
/// the boundary when they are at most kNear loop steps apart on one loop of one
/// domain (the edge across a corner joins the corner's two neighbours, 2 steps).
void countNarrowPassages(const TriangleMesh& mesh, MeshSummary& s) {
  constexpr int kNear = 3;
  // Every (loop, position) of each vertex: an interface vertex is on loops of two
  // domains, a corner of a hole touching nothing else on one.
  std::vector<std::vector<std::pair<int, int>>> where(mesh.vertexCount());
  std::vector<int> loopSize;
  for (int d = 0; d < mesh.domainCount(); ++d)
    for (const BoundaryLoop& loop : mesh.domainLoops(d)) {
      const int id = static_cast<int>(loopSize.size());
      loopSize.push_back(static_cast<int>(loop.vertices.size()));
      for (std::size_t i = 0; i < loop.vertices.size(); ++i)
        where[loop.vertices[i]].push_back({id, static_cast<int>(i)});
    }
  double narrowest = 1e300;
  for (int e = 0; e < mesh.edgeCount(); ++e) {
    if (mesh.isConstrainedEdge(e)) continue;
    const int a = mesh.edge(e)[0], b = mesh.edge(e)[1];
    if (where[a].empty() || where[b].empty()) continue;
    bool near = false;
    for (const auto& [la, ia] : where[a])
      for (const auto& [lb, ib] : where[b])
        if (la == lb) {
          const int steps = std::abs(ia - ib);
          near |= std::min(steps, loopSize[la] - steps) <= kNear;
        }
    if (near) continue;
    ++s.narrowPassageEdges;
    const double len = (mesh.point(a) - mesh.point(b)).norm();
    if (len < narrowest) {
      narrowest = len;
      s.narrowestPassage = len;
      s.narrowestPassageAt = 0.5 * (mesh.point(a) + mesh.point(b));
    }
  }
}

/// Fills the narrowest-gap figures of `s` (a uniform grid of cells of twice the
/// mean edge length over the boundary vertices: pairs closer than that only).
void findNarrowestGap(const TriangleMesh& mesh, MeshSummary& s) {
  s.meanEdgeLength = mesh.meanEdgeLength();
  const double reach = 2 * s.meanEdgeLength;
  if (!(reach > 0)) return;
  struct Sample {
    Eigen::Vector2d p;
    int loop, domain;
  };
  std::vector<Sample> samples;
  int loops = 0;
  for (int d = 0; d < mesh.domainCount(); ++d)
    for (const BoundaryLoop& loop : mesh.domainLoops(d)) {
      const int id = loops++;
      for (int v : loop.vertices) samples.push_back({mesh.point(v), id, d});
    }
  std::unordered_map<std::int64_t, std::vector<int>> cells;
  auto cellOf = [&](const Eigen::Vector2d& p, int dx, int dy) {
    const std::int64_t i = static_cast<std::int64_t>(std::floor(p.x() / reach)) + dx;
    const std::int64_t j = static_cast<std::int64_t>(std::floor(p.y() / reach)) + dy;
    return i * 73856093 ^ j * 19349663;
  };
  for (std::size_t k = 0; k < samples.size(); ++k) cells[cellOf(samples[k].p, 0, 0)].push_back(static_cast<int>(k));
  double best = reach;
  for (std::size_t a = 0; a < samples.size(); ++a)
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy) {
        const auto it = cells.find(cellOf(samples[a].p, dx, dy));
        if (it == cells.end()) continue;
        for (int b : it->second) {
          if (b <= static_cast<int>(a)) continue;
          const Sample& x = samples[a];
          const Sample& y = samples[b];
          const double dist = (x.p - y.p).norm();
          if (!(dist < best) || dist == 0) continue;
          if (x.loop == y.loop || x.domain != y.domain) continue;
          best = dist;
          s.narrowestGap = dist;
          s.narrowestGapAt = 0.5 * (x.p + y.p);
        }
      }
}

}  // namespace

MeshSummary summarizeMesh(const TriangleMesh& mesh) {
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  MeshSummary s;
  s.vertices = mesh.vertexCount();
  s.triangles = mesh.triangleCount();
  s.edges = mesh.edgeCount();
  s.minEdgeLength = mesh.minEdgeLength();
  s.maxEdgeLength = mesh.maxEdgeLength();
  for (int e = 0; e < mesh.edgeCount(); ++e) {
    if (!mesh.isConstrainedEdge(e)) continue;
    ++s.constrainedEdges;
    const auto& et = mesh.edgeTriangles(e);
    if (et[1] >= 0 && mesh.triangleDomain(et[0]) != mesh.triangleDomain(et[1])) ++s.interfaceEdges;
  }
  for (int v = 0; v < mesh.vertexCount(); ++v) s.constrainedVertices += mesh.isConstrainedVertex(v) ? 1 : 0;

  double minAngle = 1e300, maxAngle = 0;
  s.areaPerDomain.assign(mesh.domainCount(), 0.0);
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const auto angles = triangleAngles(mesh, t);
    s.areaPerDomain[mesh.triangleDomain(t)] += mesh.triangleArea(t);
    bool obtuseOpposite = false;
    for (int i = 0; i < 3; ++i) {
      minAngle = std::min(minAngle, angles[i]);
      maxAngle = std::max(maxAngle, angles[i]);
      // The edge opposite vertex i is triangleEdge(t, i).
      if (angles[i] > 0.5 * 3.14159265358979323846 + 1e-12 && mesh.isConstrainedEdge(mesh.triangleEdge(t, i)))
        obtuseOpposite = true;
    }
    s.obtuseOppositeConstrained += obtuseOpposite ? 1 : 0;
  }
  s.minAngleDeg = minAngle * kDeg;
  s.maxAngleDeg = maxAngle * kDeg;
  for (int d = 0; d < mesh.domainCount(); ++d) s.loopsPerDomain.push_back(static_cast<int>(mesh.domainLoops(d).size()));
  countNarrowPassages(mesh, s);
  findNarrowestGap(mesh, s);
  return s;
}

}  // namespace crossquad
