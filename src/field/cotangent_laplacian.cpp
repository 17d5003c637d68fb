#include "field/cotangent_laplacian.hpp"

#include <vector>

namespace crossquad {

Eigen::SparseMatrix<double> cotangentLaplacian(const TriangleMesh& mesh) {
  const int n = mesh.vertexCount();
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(static_cast<std::size_t>(mesh.triangleCount()) * 9);
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const auto& tri = mesh.triangle(t);
    for (int i = 0; i < 3; ++i) {
      // The angle at vertex i weighs the opposite edge (j, k).
      const int a = tri[i], b = tri[(i + 1) % 3], c = tri[(i + 2) % 3];
      const Eigen::Vector2d e1 = mesh.point(b) - mesh.point(a);
      const Eigen::Vector2d e2 = mesh.point(c) - mesh.point(a);
      const double cross = e1.x() * e2.y() - e1.y() * e2.x();
      const double w = 0.5 * e1.dot(e2) / cross;  // cot(angle at a) / 2
      entries.emplace_back(b, c, -w);
      entries.emplace_back(c, b, -w);
      entries.emplace_back(b, b, w);
      entries.emplace_back(c, c, w);
    }
  }
  Eigen::SparseMatrix<double> K(n, n);
  K.setFromTriplets(entries.begin(), entries.end());
  return K;
}

}  // namespace crossquad
