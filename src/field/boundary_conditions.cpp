#include "field/boundary_conditions.hpp"

#include <stdexcept>
#include <string>

#include "field/representation_vector.hpp"

namespace crossquad {

BoundaryConditions boundaryConditions(const TriangleMesh& mesh, const BoundaryConditionOptions& options) {
  const int n = mesh.vertexCount();
  BoundaryConditions bc;
  bc.isDirichlet.assign(n, false);
  bc.value = Eigen::MatrixX2d::Zero(n, 2);

  // Directions of the constrained edges at each vertex, for vertices the front end
  // gave no exact tangent.
  std::vector<std::vector<Eigen::Vector2d>> edgeDirections(n);
  for (int e = 0; e < mesh.edgeCount(); ++e) {
    if (!mesh.isConstrainedEdge(e)) continue;
    const auto& ed = mesh.edge(e);
    const Eigen::Vector2d d = mesh.point(ed[1]) - mesh.point(ed[0]);
    edgeDirections[ed[0]].push_back(d);
    edgeDirections[ed[1]].push_back(d);
  }

  for (int v = 0; v < n; ++v) {
    if (!mesh.isConstrainedVertex(v)) continue;
    Eigen::Vector2d sum = Eigen::Vector2d::Zero();
    int count = 0;
    for (const BoundaryTangent& t : mesh.boundaryTangents(v)) {
      sum += representationFromDirection(t.direction);
      ++count;
    }
    if (count == 0) {
      bc.polylineFallback.push_back(v);
      for (const Eigen::Vector2d& d : edgeDirections[v]) {
        sum += representationFromDirection(d);
        ++count;
      }
    }
    if (count == 0) continue;  // cannot happen: a constrained vertex has an edge
    const Eigen::Vector2d mean = sum / count;
    if (mean.norm() < options.freeCornerThreshold) {
      bc.freeCorners.push_back(v);
      continue;
    }
    bc.isDirichlet[v] = true;
    bc.value.row(v) = mean.normalized().transpose();
  }

  std::vector<bool> hasDirichlet(mesh.domainCount(), false);
  for (int t = 0; t < mesh.triangleCount(); ++t)
    for (int v : mesh.triangle(t))
      if (bc.isDirichlet[v]) hasDirichlet[mesh.triangleDomain(t)] = true;
  for (int d = 0; d < mesh.domainCount(); ++d)
    if (!hasDirichlet[d])
      throw std::invalid_argument("cross field: domain " + std::to_string(d) +
                                  " has no boundary vertex with a defined direction "
                                  "(no Dirichlet condition), its field is undetermined");
  return bc;
}

}  // namespace crossquad
