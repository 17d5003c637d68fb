// Multi-domain test meshes for the layout tests: single-domain meshes from
// test_meshes.hpp glued along their common curves (identical samples), each part a
// domain of its own.
#pragma once

#include <vector>

#include "mesh/triangle_mesh.hpp"

namespace crossquad::testing {

/// The parts glued where their vertices coincide (to 1e-9): part k becomes domain k;
/// a constrained edge present in several parts is kept once, with the first part's
/// curve index (the interface).
TriangleMeshInput glueDomains(const std::vector<TriangleMeshInput>& parts);

/// [0,2]^2 minus the disk of radius 0.5 at (1, 1) (domain 0) and that disk (domain 1).
TriangleMeshInput squareWithDisk(double h);

}  // namespace crossquad::testing
