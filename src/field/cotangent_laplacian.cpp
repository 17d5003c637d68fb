#include "field/cotangent_laplacian.hpp"

#include <algorithm>
#include <vector>

namespace crossquad {

Eigen::SparseMatrix<double> cotangentLaplacian(const TriangleMesh& mesh) {
  // Edge by edge: the weight of edge (b, c) sums cot(angle opposite) / 2 over its one
  // or two triangles; the matrix is then written column by column straight into
  // compressed storage (its pattern is the vertex adjacency plus the diagonal). A
  // triplet list and setFromTriplets took as long as the linear solve it feeds.
  const int n = mesh.vertexCount();
  std::vector<double> weight(static_cast<std::size_t>(mesh.edgeCount()), 0.0);
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const auto& tri = mesh.triangle(t);
    for (int i = 0; i < 3; ++i) {
      // The angle at vertex i weighs the opposite edge (i + 1, i + 2).
      const int a = tri[i], b = tri[(i + 1) % 3], c = tri[(i + 2) % 3];
      const Eigen::Vector2d e1 = mesh.point(b) - mesh.point(a);
      const Eigen::Vector2d e2 = mesh.point(c) - mesh.point(a);
      const double cross = e1.x() * e2.y() - e1.y() * e2.x();
      weight[static_cast<std::size_t>(mesh.triangleEdge(t, i))] += 0.5 * e1.dot(e2) / cross;
    }
  }
  // Column v: its neighbours and itself, rows ascending.
  std::vector<int> start(static_cast<std::size_t>(n) + 1, 0);
  for (int e = 0; e < mesh.edgeCount(); ++e) {
    ++start[static_cast<std::size_t>(mesh.edge(e)[0]) + 1];
    ++start[static_cast<std::size_t>(mesh.edge(e)[1]) + 1];
  }
  for (int v = 0; v < n; ++v) start[static_cast<std::size_t>(v) + 1] += start[static_cast<std::size_t>(v)] + 1;
  std::vector<std::pair<int, double>> entries(static_cast<std::size_t>(start.back()));
  std::vector<int> fill(start.begin(), start.end() - 1);
  std::vector<double> diagonal(static_cast<std::size_t>(n), 0.0);
  for (int e = 0; e < mesh.edgeCount(); ++e) {
    const auto [a, b] = mesh.edge(e);
    const double w = weight[static_cast<std::size_t>(e)];
    entries[static_cast<std::size_t>(fill[static_cast<std::size_t>(a)]++)] = {b, -w};
    entries[static_cast<std::size_t>(fill[static_cast<std::size_t>(b)]++)] = {a, -w};
    diagonal[static_cast<std::size_t>(a)] += w;
    diagonal[static_cast<std::size_t>(b)] += w;
  }
  for (int v = 0; v < n; ++v)
    entries[static_cast<std::size_t>(fill[static_cast<std::size_t>(v)])] = {v, diagonal[static_cast<std::size_t>(v)]};

  Eigen::SparseMatrix<double> K(n, n);
  K.reserve(static_cast<Eigen::Index>(entries.size()));
  for (int v = 0; v < n; ++v) {
    const auto first = entries.begin() + start[static_cast<std::size_t>(v)];
    const auto last = entries.begin() + start[static_cast<std::size_t>(v) + 1];
    std::sort(first, last, [](const auto& x, const auto& y) { return x.first < y.first; });
    K.startVec(v);
    for (auto it = first; it != last; ++it) K.insertBack(it->first, v) = it->second;
  }
  K.finalize();
  return K;
}

}  // namespace crossquad
