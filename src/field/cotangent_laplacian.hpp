// The P1 finite element stiffness matrix of T_h (paper section 2.3).
#pragma once

#include <Eigen/SparseCore>

#include "mesh/triangle_mesh.hpp"

namespace crossquad {

/// K (n by n, n = vertexCount) with K_ij = -(cot a_ij + cot b_ij) / 2 for an edge ij
/// (a, b the angles opposite it) and K_ii = -sum_j K_ij, so that for a P1 function u,
/// u^T K u = integral of |grad u|^2 (the Dirichlet energy, J of eq. 3). Symmetric,
/// positive semi-definite, K * 1 = 0. Off-diagonal entries are positive where the
/// angles opposite an edge sum to more than pi (non-Delaunay edges): nothing here
/// assumes their sign. Assembled once over all triangles of all domains; domains only
/// couple through vertices they share, which are interface (Dirichlet) vertices.
Eigen::SparseMatrix<double> cotangentLaplacian(const TriangleMesh& mesh);

}  // namespace crossquad
