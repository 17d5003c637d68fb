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
  /// Largest allowed relative difference between the quad area and the
  /// triangulation area of a domain, whatever the chord bound. Both put their
  /// boundary points on the exact curves, so they differ only by chord (sagitta)
  /// errors, which the chord bound below measures. Not 1%: a coarse mesh of a curved
  /// domain differs by more and is right (a ring round a hole of radius 1.26 at size
  /// 0.34: 2.1%, 0.11 of its chord bound; the small inner domains of multi-domain
  /// inputs: 1.0%); a missing block leaves free edges, caught by the edge check.
  double relativeAreaTolerance = 0.05;
  /// The difference must also stay below this many times the chord bound of the two
  /// boundaries (the area between a chord and its arc, L^2 theta / 12 per segment
  /// turning by theta, summed over both meshes' curve segments): a block reaching
  /// over a hole by less than 1% of the area is caught too (fuzz thin-s1-i1418).
  double chordBoundFactor = 3.0;
};

/// Problems found (empty when the mesh is valid):
///  - a mesh edge used by more than two quads, or twice in the same direction;
///  - a mesh edge used by one quad that is not on a boundary or interface curve
///    (a hole or hanging node inside the domain);
///  - a domain whose quad area differs from its triangulation area by more than
///    the chord bound (or 5%).
std::vector<std::string> checkQuadMeshCoversDomains(const TriangleMesh& background, const QuadMesh& quads,
                                                    const QuadCoverOptions& options = {});

}  // namespace crossquad
