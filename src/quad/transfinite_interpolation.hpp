// Transfinite (Coons) interpolation of a structured grid over four discretised sides
// (paper section 4: "a bilinear transfinite interpolation over each region").
//
// Grid node (i, j), 0 <= i <= M, 0 <= j <= N, is stored at j (M + 1) + i. The sides
// are given in grid orientation:
//   bottom (j = 0) and top (j = N): M + 1 points, i increasing;
//   left (i = 0) and right (i = M): N + 1 points, j increasing;
// with shared corners (bottom[0] = left[0], bottom[M] = right[0], top[0] = left[N],
// top[M] = right[N]).
//
// Each side is parameterised by arc length, so the opposite sides' parameters differ
// (u_b(i) on the bottom, u_t(i) on the top, v_l(j), v_r(j)). Node (i, j) takes the
// parameters (u, v) where the straight lines u = (1 - v) u_b + v u_t and
// v = (1 - u) v_l + u v_r cross (Thompson, Warsi, Mastin, "Numerical grid
// generation", ch. 8), then the Coons formula
//   P = (1-v) B_i + v T_i + (1-u) L_j + u R_j
//       - [(1-u)(1-v) P00 + u(1-v) PM0 + (1-u) v P0N + u v PMN]
// which reproduces the four sides exactly and, with uniform sides, is the bilinear
// map of the paper.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

namespace crossquad {

/// Fills `grid` with (M + 1)(N + 1) points; the boundary nodes are the given side
/// points exactly. Throws std::invalid_argument when the sides do not match.
void coonsPatch(const std::vector<Eigen::Vector2d>& bottom, const std::vector<Eigen::Vector2d>& right,
                const std::vector<Eigen::Vector2d>& top, const std::vector<Eigen::Vector2d>& left,
                std::vector<Eigen::Vector2d>& grid);

/// One structured patch over four sides given as vertex indices, counter-clockwise:
/// sides[k] runs from corner k to corner k + 1 (corner 0 = node (0, 0), corner 1 =
/// (M, 0), corner 2 = (M, N), corner 3 = (0, N)); sides[0] and sides[2] have M + 1
/// entries, sides[1] and sides[3] N + 1. Appends the (M - 1)(N - 1) interior
/// vertices to `positions` (Coons interpolation) and the M N quads, counter-clockwise
/// when the corners are, to `quads`.
struct QuadPatch {
  int M = 0, N = 0;
  std::vector<int> grid;  ///< (M + 1)(N + 1) vertex indices, node (i, j) at j (M + 1) + i
};
QuadPatch meshQuadPatch(const std::array<std::vector<int>, 4>& sides, std::vector<Eigen::Vector2d>& positions,
                        std::vector<std::array<int, 4>>& quads);

/// Cumulative arc length of a polyline scaled to [0, 1] (uniform when its length is 0).
std::vector<double> arcLengthParameters(const std::vector<Eigen::Vector2d>& points);

}  // namespace crossquad
