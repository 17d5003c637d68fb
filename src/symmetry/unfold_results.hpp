// The field stage's results on the fundamental domain, reflected onto the full
// domain (see mirror_unfolding.hpp): every singularity and concave corner and its
// mirror images, the field at every vertex of the unfolded mesh.
#pragma once

#include "field/cross_field.hpp"
#include "field/singularities.hpp"
#include "symmetry/mirror_unfolding.hpp"

namespace crossquad {

/// The fundamental domain's field result on the full mesh: both fields unfolded, the
/// energies (sums over triangles) times the number of copies, the vertex lists
/// (free corners) mapped with their images; the solver's counts are the solve's.
CrossFieldResult unfoldCrossFieldResult(const CrossFieldResult& fundamental, const MirrorUnfolding& unfolding);

/// The fundamental domain's singularities and concave corners with their images
/// (triangle and vertex indices of the full mesh). The boundary checks (loops,
/// domainIndexSum, boundaryResolved) are taken from `full`, the singularity finder
/// run on the full mesh, which knows the full boundary loops.
SingularityResult unfoldSingularities(const SingularityResult& fundamental, const SingularityResult& full,
                                      const MirrorUnfolding& unfolding);

}  // namespace crossquad
