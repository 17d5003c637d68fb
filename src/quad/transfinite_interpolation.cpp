#include "quad/transfinite_interpolation.hpp"

#include <stdexcept>

namespace crossquad {

std::vector<double> arcLengthParameters(const std::vector<Eigen::Vector2d>& points) {
  const std::size_t n = points.size();
  std::vector<double> s(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) s[k] = s[k - 1] + (points[k] - points[k - 1]).norm();
  if (n < 2) return s;
  const double total = s[n - 1];
  for (std::size_t k = 0; k < n; ++k) s[k] = total > 0 ? s[k] / total : static_cast<double>(k) / (n - 1);
  s[n - 1] = 1.0;
  return s;
}

void coonsPatch(const std::vector<Eigen::Vector2d>& bottom, const std::vector<Eigen::Vector2d>& right,
                const std::vector<Eigen::Vector2d>& top, const std::vector<Eigen::Vector2d>& left,
                std::vector<Eigen::Vector2d>& grid) {
  const std::size_t m1 = bottom.size(), n1 = left.size();
  if (m1 < 2 || n1 < 2 || top.size() != m1 || right.size() != n1)
    throw std::invalid_argument("coonsPatch: opposite sides must have the same number of points (>= 2)");
  const int M = static_cast<int>(m1) - 1, N = static_cast<int>(n1) - 1;
  const std::vector<double> ub = arcLengthParameters(bottom), ut = arcLengthParameters(top);
  const std::vector<double> vl = arcLengthParameters(left), vr = arcLengthParameters(right);
  const Eigen::Vector2d p00 = bottom[0], pM0 = bottom[M], p0N = top[0], pMN = top[M];
  grid.resize(m1 * n1);
  for (int i = 0; i <= M; ++i) {
    grid[i] = bottom[i];
    grid[static_cast<std::size_t>(N) * m1 + i] = top[i];
  }
  for (int j = 1; j < N; ++j) {
    const std::size_t row = static_cast<std::size_t>(j) * m1;
    grid[row] = left[j];
    grid[row + M] = right[j];
    const double dv = vr[j] - vl[j];
    for (int i = 1; i < M; ++i) {
      const double du = ut[i] - ub[i];
      const double u = (ub[i] + vl[j] * du) / (1.0 - du * dv);
      const double v = vl[j] + u * dv;
      grid[row + i] = (1 - v) * bottom[i] + v * top[i] + (1 - u) * left[j] + u * right[j] -
                      ((1 - u) * (1 - v) * p00 + u * (1 - v) * pM0 + (1 - u) * v * p0N + u * v * pMN);
    }
  }
}

QuadPatch meshQuadPatch(const std::array<std::vector<int>, 4>& sides, std::vector<Eigen::Vector2d>& positions,
                        std::vector<std::array<int, 4>>& quads) {
  QuadPatch patch;
  if (sides[0].size() != sides[2].size() || sides[1].size() != sides[3].size() || sides[0].size() < 2 ||
      sides[1].size() < 2)
    throw std::invalid_argument("meshQuadPatch: opposite sides must have the same number of points (>= 2)");
  patch.M = static_cast<int>(sides[0].size()) - 1;
  patch.N = static_cast<int>(sides[1].size()) - 1;
  const int M = patch.M, N = patch.N;
  const std::size_t m1 = M + 1;
  // Grid orientation: bottom = side 0, right = side 1, top = side 2 reversed, left = side 3 reversed.
  std::vector<int>& g = patch.grid;
  g.assign(m1 * (N + 1), -1);
  for (int i = 0; i <= M; ++i) {
    g[i] = sides[0][i];
    g[N * m1 + i] = sides[2][M - i];
  }
  for (int j = 0; j <= N; ++j) {
    g[j * m1 + M] = sides[1][j];
    g[j * m1] = sides[3][N - j];
  }
  std::vector<Eigen::Vector2d> bottom(m1), top(m1), left(N + 1), right(N + 1), pts;
  for (int i = 0; i <= M; ++i) {
    bottom[i] = positions[g[i]];
    top[i] = positions[g[N * m1 + i]];
  }
  for (int j = 0; j <= N; ++j) {
    left[j] = positions[g[j * m1]];
    right[j] = positions[g[j * m1 + M]];
  }
  coonsPatch(bottom, right, top, left, pts);
  positions.reserve(positions.size() + static_cast<std::size_t>(M - 1 > 0 ? M - 1 : 0) * (N - 1 > 0 ? N - 1 : 0));
  for (int j = 1; j < N; ++j)
    for (int i = 1; i < M; ++i) {
      g[j * m1 + i] = static_cast<int>(positions.size());
      positions.push_back(pts[j * m1 + i]);
    }
  quads.reserve(quads.size() + static_cast<std::size_t>(M) * N);
  for (int j = 0; j < N; ++j)
    for (int i = 0; i < M; ++i)
      quads.push_back({g[j * m1 + i], g[j * m1 + i + 1], g[(j + 1) * m1 + i + 1], g[(j + 1) * m1 + i]});
  return patch;
}

}  // namespace crossquad
