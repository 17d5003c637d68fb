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
  /// triangulation area of a domain, unless chords of the requested `size` would
  /// differ by more (chordBoundFactor times their chord bound): both meshes put their
  /// boundary points on the exact curves, so they differ by chord (sagitta) errors;
  /// a missing or doubled block is a few percent or more, and a curved edge that
  /// balancing left far coarser than the size asks for loses area beyond both (fuzz
  /// star-s1-i1872: 1.5%, refused; the ring round a hole of radius 1.26 at size 0.34,
  /// thin-s2-i1391: 2.1%, within 3 times its chord bound at that size, kept).
  double relativeAreaTolerance = 0.01;
  /// The requested quad size (0: unknown, the relative bound alone).
  double size = 0;
  /// The difference must also stay below this many times the chord bound of the two
  /// boundaries (the area between a chord and its arc, L^2 theta / 12 per segment
  /// turning by theta, summed over both meshes' curve segments): a block reaching
  /// over a hole by less than 1% of the area is caught too (fuzz thin-s1-i1418).
  double chordBoundFactor = 3.0;
  /// By curve: a fixed segment count ("segments"; 0 or absent: none). Such a curve's
  /// chords are the user's, however coarse: the requested chord bound takes the mesh's
  /// own segments there instead of chords of `size`.
  std::vector<int> curveSegments;
};

/// Problems found (empty when the mesh is valid):
///  - a mesh edge used by more than two quads, or twice in the same direction;
///  - a mesh edge used by one quad that is not on a boundary or interface curve
///    (a hole or hanging node inside the domain);
///  - a domain whose quad area differs from its triangulation area by more than
///    the chord bound of the two boundaries, or than both 1% and the chord bound of
///    the requested size.
std::vector<std::string> checkQuadMeshCoversDomains(const TriangleMesh& background, const QuadMesh& quads,
                                                    const QuadCoverOptions& options = {});

}  // namespace crossquad
