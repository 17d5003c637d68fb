#include "layout/local_size_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "layout/layout_tolerances.hpp"

namespace crossquad {

LocalSizeField::LocalSizeField(const TriangleMesh& mesh) : mesh_(mesh) {
  const int n = mesh.vertexCount();
  size_.assign(n, 0);
  std::vector<int> count(n, 0);
  for (int e = 0; e < mesh.edgeCount(); ++e) {
    const double l = (mesh.point(mesh.edge(e)[0]) - mesh.point(mesh.edge(e)[1])).norm();
    for (int v : mesh.edge(e)) {
      size_[v] += l;
      ++count[v];
    }
  }
  lo_ = Eigen::Vector2d(1e300, 1e300);
  Eigen::Vector2d hi(-1e300, -1e300);
  for (int v = 0; v < n; ++v) {
    if (count[v]) size_[v] /= count[v];
    lo_ = lo_.cwiseMin(mesh.point(v));
    hi = hi.cwiseMax(mesh.point(v));
  }
  const double area = std::max((hi.x() - lo_.x()) * (hi.y() - lo_.y()), layout_tol::kLocalSizeMinArea);
  cell_ = std::max(std::sqrt(area / std::max(n, 1)) * layout_tol::kLocalSizeGridCell, layout_tol::kLocalSizeMinCell);
  nx_ = std::max(1, static_cast<int>((hi.x() - lo_.x()) / cell_) + 1);
  ny_ = std::max(1, static_cast<int>((hi.y() - lo_.y()) / cell_) + 1);
  grid_.resize(static_cast<std::size_t>(nx_) * ny_);
  for (int v = 0; v < n; ++v) grid_[index(mesh.point(v))].push_back(v);
}

double LocalSizeField::operator()(const Eigen::Vector2d& p) const {
  const int ci = std::clamp(static_cast<int>((p.x() - lo_.x()) / cell_), 0, nx_ - 1);
  const int cj = std::clamp(static_cast<int>((p.y() - lo_.y()) / cell_), 0, ny_ - 1);
  int best = -1;
  double bestD = 1e300;
  // Rings of cells round p's cell, nearest first.
  for (int r = 0; r < std::max(nx_, ny_); ++r) {
    for (int i = ci - r; i <= ci + r; ++i)
      for (int j = cj - r; j <= cj + r; ++j) {
        if (i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
        if (std::max(std::abs(i - ci), std::abs(j - cj)) != r) continue;
        for (int v : grid_[static_cast<std::size_t>(i) * ny_ + j]) {
          const double d = (mesh_.point(v) - p).squaredNorm();
          if (d < bestD) {
            bestD = d;
            best = v;
          }
        }
      }
    // A vertex found within ring r is the nearest once the rings beyond it are farther.
    if (best >= 0 && std::sqrt(bestD) <= r * cell_) break;
  }
  return best >= 0 && size_[best] > 0 ? size_[best] : 1.0;
}

std::size_t LocalSizeField::index(const Eigen::Vector2d& p) const {
  const int i = std::clamp(static_cast<int>((p.x() - lo_.x()) / cell_), 0, nx_ - 1);
  const int j = std::clamp(static_cast<int>((p.y() - lo_.y()) / cell_), 0, ny_ - 1);
  return static_cast<std::size_t>(i) * ny_ + j;
}

}  // namespace crossquad
