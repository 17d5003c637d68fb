#include "symmetry/unfold_results.hpp"

#include <algorithm>

namespace crossquad {

CrossFieldResult unfoldCrossFieldResult(const CrossFieldResult& fundamental, const MirrorUnfolding& unfolding) {
  CrossFieldResult r = fundamental;
  r.field = unfoldRepresentationField(fundamental.field, unfolding);
  r.linearField = unfoldRepresentationField(fundamental.linearField, unfolding);
  const double copies = unfolding.copies();
  r.energyLinear *= copies;
  r.energyFinal *= copies;
  for (double& e : r.energyHistory) e *= copies;
  for (const MirrorStep& s : unfolding.steps) {
    std::vector<int> corners = r.freeCorners;
    for (int v : r.freeCorners)
      if (!s.onAxis[v]) corners.push_back(s.vertexImage[v]);
    r.freeCorners = std::move(corners);
  }
  std::sort(r.freeCorners.begin(), r.freeCorners.end());
  return r;
}

SingularityResult unfoldSingularities(const SingularityResult& fundamental, const SingularityResult& full,
                                      const MirrorUnfolding& unfolding) {
  SingularityResult r = fundamental;
  for (const MirrorStep& s : unfolding.steps) {
    const std::size_t ns = r.singularities.size(), nc = r.concaveCorners.size();
    for (std::size_t i = 0; i < ns; ++i) {
      FieldSingularity m = r.singularities[i];
      const Eigen::Vector2d p = s.axis.reflect({m.x, m.y});
      m.x = p.x();
      m.y = p.y();
      m.triangle = m.triangle >= 0 ? s.triangles + m.triangle : -1;
      // A zero at a vertex on the axis is its own image (never with the cross
      // aligned there, where |u| = 1); keep it once.
      if (m.vertex >= 0 && s.onAxis[m.vertex]) continue;
      if (m.vertex >= 0) m.vertex = s.vertexImage[m.vertex];
      r.singularities.push_back(m);
    }
    for (std::size_t i = 0; i < nc; ++i) {
      ConcaveCorner m = r.concaveCorners[i];
      if (m.vertex >= 0 && s.onAxis[m.vertex]) continue;
      const Eigen::Vector2d p = s.axis.reflect({m.x, m.y});
      m.x = p.x();
      m.y = p.y();
      if (m.vertex >= 0) m.vertex = s.vertexImage[m.vertex];
      r.concaveCorners.push_back(m);
    }
  }
  r.loops = full.loops;
  r.boundaryResolved = full.boundaryResolved;
  r.domainIndexSum.assign(full.domainIndexSum.size(), 0);
  r.valence3 = r.valence5 = 0;
  for (const FieldSingularity& s : r.singularities) {
    if (s.domain >= 0 && s.domain < static_cast<int>(r.domainIndexSum.size())) r.domainIndexSum[s.domain] += s.index;
    r.valence3 += s.valence == 3 ? 1 : 0;
    r.valence5 += s.valence == 5 ? 1 : 0;
  }
  return r;
}

}  // namespace crossquad
