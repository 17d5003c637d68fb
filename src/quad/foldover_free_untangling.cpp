#include "quad/foldover_free_untangling.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "quad/corner_energy.hpp"
#include "quad/quad_quality.hpp"

namespace crossquad {

namespace {

int countInverted(const std::vector<Eigen::Vector2d>& positions, const std::vector<std::array<int, 4>>& quads) {
  int n = 0;
  for (const auto& q : quads)
    if (!(quadScaledJacobian(positions, q) > 0)) ++n;
  return n;
}

}  // namespace

FoldoverFreeResult untangleFoldoverFree(std::vector<Eigen::Vector2d>& positions,
                                        const std::vector<std::array<int, 4>>& quads,
                                        const std::vector<int>& freeVertices, const FoldoverFreeOptions& options) {
  FoldoverFreeResult result;
  result.invertedBefore = result.invertedAfter = countInverted(positions, quads);
  if (freeVertices.empty() || quads.empty()) {
    result.untangled = result.invertedBefore == 0;
    return result;
  }
  std::vector<Eigen::Vector2d> saved(freeVertices.size());
  for (std::size_t k = 0; k < freeVertices.size(); ++k) saved[k] = positions[freeVertices[k]];

  CornerEnergy energy(positions, quads, freeVertices, options.theta, 0.25);
  Eigen::VectorXd x = energy.unknowns(), gradient(x.size());
  result.minDetBefore = result.minDetAfter = energy.minDet();
  double eps = 1;  // the paper's start: the references have det 1
  double bestDet = result.minDetBefore;
  int bestAt = 0;
  for (int outer = 0; outer < options.outerIterations; ++outer) {
    const double before = energy.evaluate(x, eps, gradient);
    const LbfgsResult r = minimiseLbfgs(
        x, [&](const Eigen::VectorXd& y, Eigen::VectorXd& g) { return energy.evaluate(y, eps, g); }, options.inner);
    result.outerIterations = outer + 1;
    result.innerIterations += r.iterations;
    energy.setPositions(x);
    const double after = r.value;
    const double detMin = energy.minDet();
    result.minDetAfter = detMin;
    // The paper's update: aim at the smallest eps that keeps the worst corner's
    // chi a factor (1 - sigma) below its current value, sigma from the energy drop.
    const double sigma = std::max(1 - after / before, 0.1);
    const double mu = (1 - sigma) * chi(eps, detMin);
    eps = detMin < mu ? std::max(1e-9, 2 * std::sqrt(mu * (mu - detMin))) : 1e-9;
    if (detMin > 0 && std::abs(before - after) <= options.energyTolerance * std::abs(after)) break;
    if (detMin > bestDet + options.stallTolerance * std::abs(bestDet)) {
      bestDet = detMin;
      bestAt = outer;
    } else if (detMin <= 0 && outer - bestAt >= options.stallIterations) {
      break;
    }
  }
  energy.setPositions(x);
  const int invertedAfter = countInverted(positions, quads);
  if (invertedAfter < result.invertedBefore) {
    result.invertedAfter = invertedAfter;
    result.applied = true;
  } else {
    for (std::size_t k = 0; k < freeVertices.size(); ++k) positions[freeVertices[k]] = saved[k];
    result.minDetAfter = result.minDetBefore;
  }
  result.untangled = result.invertedAfter == 0;
  return result;
}

CornerEnergySmoothing smoothByCornerEnergy(std::vector<Eigen::Vector2d>& positions,
                                           const std::vector<std::array<int, 4>>& quads,
                                           const std::vector<int>& freeVertices, int iterations, double legFloor,
                                           double theta) {
  CornerEnergySmoothing result;
  if (freeVertices.empty() || quads.empty() || iterations <= 0) return result;
  CornerEnergy energy(positions, quads, freeVertices, theta, legFloor);
  Eigen::VectorXd x = energy.unknowns(), gradient(x.size());
  // eps far below every corner's det: the barrier form (the mesh is valid to start
  // with, and the line search never accepts an infinite energy).
  constexpr double kBarrierEps = 1e-12;
  // Stops once an iteration lowers the energy by less than 1e-7 of it: the plate with
  // a hole at 10,500 quads after 76 iterations instead of 100, the same figures to
  // the fifth decimal (1e-6 stopped after 44 but lost the disk's p5 at its default
  // size, 0.969 -> 0.964).
  const LbfgsOptions o{iterations, 7, 1e-7, 40, 1e-4, 1e-7};
  const LbfgsResult r = minimiseLbfgs(
      x, [&](const Eigen::VectorXd& y, Eigen::VectorXd& g) { return energy.evaluate(y, kBarrierEps, g); }, o);
  energy.setPositions(x);
  result.iterations = r.iterations;
  result.inverted = countInverted(positions, quads);
  return result;
}

}  // namespace crossquad
