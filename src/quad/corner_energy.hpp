// The corner energy of Garanzha, Kaporin, Kudryavtseva, Protais, Ray, Sokolov,
// "Foldover-free maps in 50 lines of code" (ACM TOG 40(4), 2021), applied to quad
// corners: every corner of every quad is an element whose Jacobian maps a reference
// right angle (legs the quad's mean side lengths) onto the corner's two edges. Shared
// by the untangler and the smoothers of foldover_free_untangling.hpp and by the repair
// of the worst quads (worst_quad_repair.hpp), which minimise it with L-BFGS.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "layout/plane_geometry.hpp"

namespace crossquad {

/// chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2, written for D < 0 without the
/// cancellation of the two terms (the paper's stable form), and its derivative in D,
/// (1 + D / sqrt(eps^2 + D^2)) / 2, sharing the square root.
struct Chi {
  double value, derivative;
};
inline Chi chiWithDerivative(double eps, double det) {
  const double r = std::sqrt(eps * eps + det * det);
  return {det > 0 ? 0.5 * (det + r) : 0.5 * eps * eps / (r - det), 0.5 + 0.5 * det / r};
}
inline double chi(double eps, double det) { return chiWithDerivative(eps, det).value; }

/// The corner elements of a patch, their reference legs and weights, and the map
/// between free vertices and unknowns.
class CornerEnergy {
 public:
  /// `legFloor`: no reference leg below this fraction of the median leg (see below).
  CornerEnergy(std::vector<Eigen::Vector2d>& positions, const std::vector<std::array<int, 4>>& quads,
               const std::vector<int>& freeVertices, double theta, double legFloor)
      : positions_(positions), quads_(quads), free_(freeVertices), theta_(theta) {
    unknown_.assign(positions.size(), -1);
    for (std::size_t k = 0; k < freeVertices.size(); ++k) unknown_[freeVertices[k]] = static_cast<int>(k);
    legs_.resize(quads.size());
    double referenceArea = 0, patchArea = 0;
    for (std::size_t q = 0; q < quads.size(); ++q) {
      const auto& v = quads[q];
      const auto len = [&](int a, int b) { return (positions[v[b]] - positions[v[a]]).norm(); };
      legs_[q] = {0.5 * (len(0, 1) + len(3, 2)), 0.5 * (len(1, 2) + len(0, 3))};
      referenceArea += legs_[q][0] * legs_[q][1];
      const Eigen::Vector2d d1 = positions[v[2]] - positions[v[0]], d2 = positions[v[3]] - positions[v[1]];
      patchArea += 0.5 * plane::cross2(d1, d2);
    }
    // A collapsed quad (two nodes on one point: a fold) would get a reference of zero
    // size, whose normalised dets are then huge: no leg below `legFloor` x the median
    // (a quarter, for the untangler and, see SmoothingOptions::cornerEnergyLegFloor,
    // the smoother).
    std::vector<double> all;
    for (const auto& l : legs_) all.insert(all.end(), {l[0], l[1]});
    std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
    const double floor = std::max(legFloor * all[all.size() / 2], std::numeric_limits<double>::min());
    referenceArea = 0;
    for (auto& l : legs_) {
      l[0] = std::max(l[0], floor);
      l[1] = std::max(l[1], floor);
      referenceArea += l[0] * l[1];
    }
    const double scale = patchArea > 0 ? std::sqrt(patchArea / referenceArea) : 1.0;
    for (auto& l : legs_) {
      l[0] *= scale;
      l[1] *= scale;
    }
    // Weights: each corner a quarter of its quad's reference area, normalised so that
    // the energy is O(1) per corner whatever the patch's size.
    totalWeight_ = 0;
    for (const auto& l : legs_) totalWeight_ += l[0] * l[1];
    weight_.resize(quads.size());
    for (std::size_t q = 0; q < quads.size(); ++q) weight_[q] = 0.25 * legs_[q][0] * legs_[q][1] / totalWeight_;
  }

  Eigen::VectorXd unknowns() const {
    Eigen::VectorXd x(2 * free_.size());
    for (std::size_t k = 0; k < free_.size(); ++k) x.segment<2>(2 * k) = positions_[free_[k]];
    return x;
  }
  void setPositions(const Eigen::VectorXd& x) {
    for (std::size_t k = 0; k < free_.size(); ++k) positions_[free_[k]] = x.segment<2>(2 * k);
  }

  /// The smallest normalised corner det at the current positions.
  double minDet() const {
    double m = std::numeric_limits<double>::infinity();
    forEachCorner([&](std::size_t, int, int, int, const Eigen::Vector2d& p, const Eigen::Vector2d& q, double, double) {
      m = std::min(m, plane::cross2(p, q));
    });
    return m;
  }

  /// The energy at eps for the unknowns x (written into positions), its gradient.
  /// `power` p > 1 sums each corner's energy to the power p instead: as p grows
  /// this tends to the largest corner energy, so the worst corners weigh most (the
  /// worst-quad repair; 1 for the untangler and the smoother).
  // Most of the quad stage's time is here (the whole-mesh smoothing evaluates every
  // corner some 100 times): the weights are computed once (the constructor), chi and
  // its derivative share their square root, and the L-BFGS allocates nothing per
  // iteration: the paper case's corner-energy smoothing 105 -> 67 ms native. Each
  // expression is written as it was when chi and its derivative were separate, so
  // that results are the same to the last bit. Why not fewer divisions (the legs'
  // reciprocals, 1 / chi once: 3 divisions per corner instead of 17, 57 ms instead of
  // 100 in WebAssembly): the passes after this one branch on its last bits, and on the
  // corpus the minima moved by up to 0.17 both ways, one more shape below the quality
  // floor (icon android 0.458 -> 0.284). A faster form waits for a repair whose result
  // does not hang on rounding.
  double evaluate(const Eigen::VectorXd& x, double eps, Eigen::VectorXd& gradient, double power = 1) {
    // Two instantiations, not one test of `power` per corner: written as a ternary,
    // the compiler turned it into a select and called std::pow for every corner even
    // at power 1, and musl's pow in WebAssembly is slow (the paper case's
    // whole-mesh smoothing: 48 of its 100 ms). The values are the same either way.
    return power == 1 ? evaluateWith<false>(x, eps, gradient, 1) : evaluateWith<true>(x, eps, gradient, power);
  }

 private:
  template <bool Powered>
  double evaluateWith(const Eigen::VectorXd& x, double eps, Eigen::VectorXd& gradient, double power) {
    setPositions(x);
    gradient.setZero(x.size());
    double energy = 0;
    forEachCorner([&](std::size_t quad, int i0, int i1, int i2, const Eigen::Vector2d& p, const Eigen::Vector2d& q,
                      double a, double b) {
      const double w = weight_[quad];
      const double det = plane::cross2(p, q);
      const auto [c1, c2] = chiWithDerivative(eps, det);
      const double shape = (p.squaredNorm() + q.squaredNorm()) / c1;
      const double area = (1 + det * det) / c1;
      const double e = (1 - theta_) * shape + theta_ * area;
      double scale = 1.0, powered = e;
      if constexpr (Powered) {
        // The repair's power 2 by multiplication (std::pow was a tenth of the native
        // instructions of a hard icon's quad stage, firefox; more in WebAssembly). The
        // same values: pow(e, 1) is e, and e * e is pow(e, 2) correctly rounded. Not
        // power 4 as e2 * e2 (two roundings where pow has one): the repair branches on
        // the last bits, and on the corpus that moved 14 minima, 11 down, one quad of
        // icon firefox below the quality floor.
        if (power == 2) {
          scale = 2 * e;
          powered = e * e;
        } else {
          scale = power * std::pow(e, power - 1);
          powered = std::pow(e, power);
        }
      }
      energy += w * powered;
      // d det / dp = (q.y, -q.x), d det / dq = (-p.y, p.x).
      const Eigen::Vector2d detP(q.y(), -q.x()), detQ(-p.y(), p.x());
      const double dDet = ((1 - theta_) * (-shape * c2) + theta_ * (2 * det - area * c2)) / c1;
      const Eigen::Vector2d gp = scale * w * ((1 - theta_) * 2 * p / c1 + dDet * detP) / a;
      const Eigen::Vector2d gq = scale * w * ((1 - theta_) * 2 * q / c1 + dDet * detQ) / b;
      // p = (x[i1] - x[i0]) / a, q = (x[i2] - x[i0]) / b.
      if (unknown_[i1] >= 0) gradient.segment<2>(2 * unknown_[i1]) += gp;
      if (unknown_[i2] >= 0) gradient.segment<2>(2 * unknown_[i2]) += gq;
      if (unknown_[i0] >= 0) gradient.segment<2>(2 * unknown_[i0]) -= gp + gq;
    });
    return energy;
  }

  /// Calls f(quad, corner vertex, next, previous, p, q, a, b) for every corner, where
  /// p and q are its two edges divided by their reference legs a and b.
  template <class F>
  void forEachCorner(F&& f) const {
    for (std::size_t quad = 0; quad < quads_.size(); ++quad) {
      const auto& v = quads_[quad];
      for (int c = 0; c < 4; ++c) {
        const int i0 = v[c], i1 = v[(c + 1) % 4], i2 = v[(c + 3) % 4];
        // Even corners start along sides 01 / 23 (leg 0), odd ones along 12 / 30.
        const double a = legs_[quad][c % 2], b = legs_[quad][1 - c % 2];
        f(quad, i0, i1, i2, (positions_[i1] - positions_[i0]) / a, (positions_[i2] - positions_[i0]) / b, a, b);
      }
    }
  }

  std::vector<Eigen::Vector2d>& positions_;
  const std::vector<std::array<int, 4>>& quads_;
  const std::vector<int>& free_;
  double theta_;
  std::vector<int> unknown_;
  std::vector<std::array<double, 2>> legs_;
  std::vector<double> weight_;  ///< per quad: a quarter of its reference area over the total
  double totalWeight_ = 1;
};

}  // namespace crossquad
