// An independent check of the final mesh against the background triangulation, run
// by the pipeline after the quad stage: whatever the layout or the quad stage got
// wrong (a face left out, a block side discretised twice, overlapping blocks), a
// mesh that fails this is never returned as valid.
#pragma once

#include <string>
#include <vector>

#include "mesh/triangle_mesh.hpp"
#include "quad/quad_mesh.hpp"

namespace crossquad {

struct QuadCoverOptions {
  /// Allowed relative difference between the quad area and the triangulation area
  /// of a domain. Both put their boundary points on the exact curves, so they differ
  /// only by chord (sagitta) errors, far below 1% at any size the mesher accepts;
  /// a missing or doubled block is a few percent or more.
  double relativeAreaTolerance = 0.01;
};

/// Problems found (empty when the mesh is valid):
///  - a mesh edge used by more than two quads, or twice in the same direction;
///  - a mesh edge used by one quad that is not on a boundary or interface curve
///    (a hole or hanging node inside the domain);
///  - a domain whose quad area differs from its triangulation area.
std::vector<std::string> checkQuadMeshCoversDomains(const TriangleMesh& background, const QuadMesh& quads,
                                                    const QuadCoverOptions& options = {});

}  // namespace crossquad
