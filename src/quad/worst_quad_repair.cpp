#include "quad/worst_quad_repair.hpp"

#include <algorithm>
#include <numeric>

#include "quad/corner_energy.hpp"
#include "quad/lbfgs_minimiser.hpp"
#include "quad/quad_quality.hpp"

namespace crossquad {

namespace {

std::vector<std::vector<int>> quadsOfVertices(std::size_t vertices, const std::vector<std::array<int, 4>>& quads) {
  std::vector<std::vector<int>> of(vertices);
  for (std::size_t q = 0; q < quads.size(); ++q)
    for (int v : quads[q]) of[v].push_back(static_cast<int>(q));
  return of;
}

double smallestScaledJacobian(const std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 4>>& quads) {
  double m = 1;
  for (const auto& q : quads) m = std::min(m, quadScaledJacobian(x, q));
  return m;
}

/// A cluster's smallest scaled Jacobian and its deficit: how far its quads are below
/// the threshold, summed.
struct ClusterQuality {
  double min = 1, deficit = 0, sum = 0;
};

ClusterQuality clusterQuality(const std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 4>>& quads,
                              double threshold) {
  ClusterQuality c;
  for (const auto& q : quads) {
    const double s = quadScaledJacobian(x, q);
    c.min = std::min(c.min, s);
    c.sum += s;
    c.deficit += std::max(0.0, threshold - s);
  }
  return c;
}

/// The clusters: the quads below the threshold grown by `rings` rings (through shared
/// vertices), split into connected groups. Each group is a list of quad indices.
std::vector<std::vector<int>> clustersOf(const std::vector<int>& seeds, const std::vector<std::array<int, 4>>& quads,
                                         const std::vector<std::vector<int>>& quadsOf, int rings) {
  std::vector<char> inRegion(quads.size(), 0);
  std::vector<int> frontier = seeds;
  for (int q : seeds) inRegion[q] = 1;
  for (int r = 0; r < rings; ++r) {
    std::vector<int> next;
    for (int q : frontier)
      for (int v : quads[q])
        for (int n : quadsOf[v])
          if (!inRegion[n]) {
            inRegion[n] = 1;
            next.push_back(n);
          }
    frontier.swap(next);
  }
  std::vector<int> cluster(quads.size(), -1);
  std::vector<std::vector<int>> clusters;
  for (int start : seeds) {
    if (cluster[start] >= 0) continue;
    const int id = static_cast<int>(clusters.size());
    clusters.emplace_back();
    std::vector<int> stack{start};
    cluster[start] = id;
    while (!stack.empty()) {
      const int q = stack.back();
      stack.pop_back();
      clusters[id].push_back(q);
      for (int v : quads[q])
        for (int n : quadsOf[v])
          if (inRegion[n] && cluster[n] < 0) {
            cluster[n] = id;
            stack.push_back(n);
          }
    }
  }
  return clusters;
}

/// One cluster's minimisation: the corner energy over every quad that touches a
/// moving vertex, the sliding vertices parametrised by arc length.
struct ClusterSolve {
  std::vector<int> moving;                                       ///< vertices that move (free and sliding)
  std::vector<const ArclengthPolyline*> along;                   ///< by moving vertex: its polyline, or nullptr
  std::vector<const std::vector<Eigen::Vector2d>*> alongPoints;  ///< the same polylines' points
  std::vector<std::array<int, 4>> energyQuads;                   ///< every quad with a moving vertex
};

ClusterSolve setUpCluster(const std::vector<int>& clusterQuads, const std::vector<std::array<int, 4>>& quads,
                          const std::vector<std::vector<int>>& quadsOf, const std::vector<char>& fixed,
                          const std::vector<const ArclengthPolyline*>& slideAlong, std::vector<int>& mark, int stamp) {
  ClusterSolve c;
  for (int q : clusterQuads)
    for (int v : quads[q]) {
      if (mark[v] == stamp) continue;
      mark[v] = stamp;
      const ArclengthPolyline* a = slideAlong.empty() ? nullptr : slideAlong[v];
      if (fixed[v] && !a) continue;
      c.moving.push_back(v);
      c.along.push_back(fixed[v] ? a : nullptr);
      c.alongPoints.push_back(fixed[v] ? &a->points() : nullptr);
    }
  std::vector<int> energy;
  for (int v : c.moving)
    for (int q : quadsOf[v]) energy.push_back(q);
  std::sort(energy.begin(), energy.end());
  energy.erase(std::unique(energy.begin(), energy.end()), energy.end());
  for (int q : energy) c.energyQuads.push_back(quads[q]);
  return c;
}

/// Minimises the corner energy of the cluster from the current positions; returns the
/// L-BFGS iterations. x is left at the result.
int minimiseCluster(std::vector<Eigen::Vector2d>& x, const ClusterSolve& c, const WorstQuadRepairOptions& options,
                    double power) {
  CornerEnergy energy(x, c.energyQuads, c.moving, 1.0 / 128.0, options.legFloor);
  // Unknowns: two coordinates for a free vertex, one arc length for a sliding one.
  std::vector<int> offset(c.moving.size());
  int n = 0;
  for (std::size_t k = 0; k < c.moving.size(); ++k) {
    offset[k] = n;
    n += c.along[k] ? 1 : 2;
  }
  Eigen::VectorXd z(n);
  for (std::size_t k = 0; k < c.moving.size(); ++k) {
    if (c.along[k])
      z[offset[k]] = c.along[k]->closestLength(x[c.moving[k]]);
    else
      z.segment<2>(offset[k]) = x[c.moving[k]];
  }
  Eigen::VectorXd y(2 * c.moving.size()), gy(2 * c.moving.size());
  const auto toPositions = [&](const Eigen::VectorXd& zz) {
    for (std::size_t k = 0; k < c.moving.size(); ++k)
      y.segment<2>(2 * k) = c.along[k] ? c.along[k]->at(zz[offset[k]]) : Eigen::Vector2d(zz.segment<2>(offset[k]));
  };
  // eps far below every det: a barrier (the mesh is valid to start with), as in
  // smoothByCornerEnergy.
  constexpr double kBarrierEps = 1e-12;
  const auto f = [&](const Eigen::VectorXd& zz, Eigen::VectorXd& g) {
    toPositions(zz);
    const double e = energy.evaluate(y, kBarrierEps, gy, power);
    g.resize(zz.size());
    for (std::size_t k = 0; k < c.moving.size(); ++k) {
      if (c.along[k])
        g[offset[k]] = gy.segment<2>(2 * k).dot(c.along[k]->tangentAt(zz[offset[k]]));
      else
        g.segment<2>(offset[k]) = gy.segment<2>(2 * k);
    }
    return e;
  };
  const LbfgsOptions o{options.iterations, 7, 1e-7, 40, 1e-4, 1e-9};
  const LbfgsResult r = minimiseLbfgs(z, f, o);
  toPositions(z);
  energy.setPositions(y);
  return r.iterations;
}

}  // namespace

WorstQuadRepair repairWorstQuads(std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 4>>& quads,
                                 const std::vector<char>& fixed,
                                 const std::vector<const ArclengthPolyline*>& slideAlong,
                                 const WorstQuadRepairOptions& options, const SnapSlidVertices& snap,
                                 const PolishCluster& polish) {
  WorstQuadRepair result;
  result.minBefore = result.minAfter = smallestScaledJacobian(x, quads);
  // An inverted mesh is the untanglers' business: the barrier needs a valid start.
  if (quads.empty() || result.minBefore <= 0 || options.iterations <= 0) return result;
  const std::vector<std::vector<int>> quadsOf = quadsOfVertices(x.size(), quads);
  std::vector<int> mark(x.size(), -1);
  int stamp = 0;
  for (std::size_t round = 0; round < options.ringsPerRound.size(); ++round) {
    std::vector<int> seeds;
    for (std::size_t q = 0; q < quads.size(); ++q)
      if (quadScaledJacobian(x, quads[q]) < options.belowScaledJacobian) seeds.push_back(static_cast<int>(q));
    if (round == 0) result.quadsBelow = static_cast<int>(seeds.size());
    if (seeds.empty()) break;
    result.rounds = static_cast<int>(round) + 1;
    const std::vector<std::vector<int>> clusters = clustersOf(seeds, quads, quadsOf, options.ringsPerRound[round]);
    result.clusters += static_cast<int>(clusters.size());
    int kept = 0;
    for (const std::vector<int>& cluster : clusters) {
      const ClusterSolve c = setUpCluster(cluster, quads, quadsOf, fixed, slideAlong, mark, stamp++);
      if (c.moving.empty()) continue;
      const ClusterQuality before = clusterQuality(x, c.energyQuads, options.belowScaledJacobian);
      std::vector<Eigen::Vector2d> saved(c.moving.size()), best;
      for (std::size_t k = 0; k < c.moving.size(); ++k) saved[k] = x[c.moving[k]];
      // Kept when the cluster's worst quad does not get worse, its quads below the
      // threshold get better together (its worst alone may be held by fixed vertices:
      // a sharp tip, a pinned kink; the other quads of the cluster may still gain) and
      // its mean does not drop (without the polish, the power 4 result of the aerofoil's one
      // cluster raised its worst 0.46 -> 0.63 but lowered the mesh's p5 0.943 -> 0.934).
      // Of the powers' results the one with the best worst quad, then the least deficit.
      ClusterQuality bestQuality = before;
      int bestIterations = 0;
      std::vector<int> bestSlid;
      for (double power : options.powers) {
        for (std::size_t k = 0; k < c.moving.size(); ++k) x[c.moving[k]] = saved[k];
        const int iterations = minimiseCluster(x, c, options, power);
        if (polish) polish(x, c.energyQuads, c.moving, c.alongPoints);
        std::vector<int> slid;
        for (std::size_t k = 0; k < c.moving.size(); ++k)
          if (c.along[k] && x[c.moving[k]] != saved[k]) slid.push_back(c.moving[k]);
        if (snap && !slid.empty()) snap(slid, x);
        const ClusterQuality after = clusterQuality(x, c.energyQuads, options.belowScaledJacobian);
        const bool acceptable =
            after.min >= before.min && after.deficit < before.deficit - 1e-6 && after.sum >= before.sum;
        const bool better =
            after.min > bestQuality.min || (after.min == bestQuality.min && after.deficit < bestQuality.deficit);
        if (acceptable && (best.empty() || better)) {
          bestQuality = after;
          bestIterations = iterations;
          bestSlid = slid;
          best.resize(c.moving.size());
          for (std::size_t k = 0; k < c.moving.size(); ++k) best[k] = x[c.moving[k]];
        }
      }
      const std::vector<Eigen::Vector2d>& keep = best.empty() ? saved : best;
      for (std::size_t k = 0; k < c.moving.size(); ++k) x[c.moving[k]] = keep[k];
      if (!best.empty()) {
        ++kept;
        result.iterations += bestIterations;
        result.slidVertices += static_cast<int>(bestSlid.size());
      }
    }
    result.improved += kept;
  }
  result.minAfter = smallestScaledJacobian(x, quads);
  return result;
}

}  // namespace crossquad
