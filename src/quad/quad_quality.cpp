#include "quad/quad_quality.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <stdexcept>

namespace crossquad {
namespace {

constexpr double kPi = 3.14159265358979323846;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

struct Topology {
  std::vector<int> valence;
  std::vector<char> boundary;
  int usedVertices = 0, boundaryVertices = 0, irregularInterior = 0;
  int nonConforming = 0;
  std::vector<std::string> problems;
  std::vector<std::array<int, 2>> onceUsed;  // edges used by one quad, (min, max)
};

// Edges of the quads in `subset` (all quads when empty), bucketed by their smaller
// vertex (CSR), so the count is linear in the mesh size.
Topology topology(int nVertices, const std::vector<std::array<int, 4>>& quads, const std::vector<int>& subset) {
  Topology t;
  const std::size_t nq = subset.empty() ? quads.size() : subset.size();
  auto quadAt = [&](std::size_t k) -> const std::array<int, 4>& { return quads[subset.empty() ? k : subset[k]]; };
  std::vector<int> start(nVertices + 1, 0);
  for (std::size_t k = 0; k < nq; ++k) {
    const auto& q = quadAt(k);
    for (int c = 0; c < 4; ++c) ++start[std::min(q[c], q[(c + 1) % 4]) + 1];
  }
  for (int v = 0; v < nVertices; ++v) start[v + 1] += start[v];
  std::vector<std::int64_t> slot(start[nVertices]);  // other vertex * 2 + (direction min -> max ? 0 : 1)
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (std::size_t k = 0; k < nq; ++k) {
    const auto& q = quadAt(k);
    for (int c = 0; c < 4; ++c) {
      const int a = q[c], b = q[(c + 1) % 4];
      const int lo = std::min(a, b), hi = std::max(a, b);
      slot[fill[lo]++] = static_cast<std::int64_t>(hi) * 2 + (a == lo ? 0 : 1);
    }
  }
  t.valence.assign(nVertices, 0);
  t.boundary.assign(nVertices, 0);
  std::vector<char> used(nVertices, 0);
  for (std::size_t k = 0; k < nq; ++k)
    for (int v : quadAt(k)) used[v] = 1;
  for (int lo = 0; lo < nVertices; ++lo) {
    std::sort(slot.begin() + start[lo], slot.begin() + start[lo + 1]);
    for (int s = start[lo]; s < start[lo + 1];) {
      const std::int64_t hi = slot[s] / 2;
      int count = 0, forward = 0;
      for (; s < start[lo + 1] && slot[s] / 2 == hi; ++s, ++count) forward += slot[s] % 2 == 0;
      ++t.valence[lo];
      ++t.valence[hi];
      const bool degenerate = hi == lo;
      if (count == 1 && !degenerate) {
        t.boundary[lo] = t.boundary[hi] = 1;
        t.onceUsed.push_back({lo, static_cast<int>(hi)});
      } else if (degenerate || count > 2 || forward != 1) {
        ++t.nonConforming;
        if (t.problems.size() < 8) {
          std::ostringstream m;
          m << "edge " << lo << "-" << hi << " used by " << count << " quads"
            << (count == 2 ? " in the same direction" : "");
          t.problems.push_back(m.str());
        }
      }
    }
  }
  for (int v = 0; v < nVertices; ++v) {
    if (!used[v]) continue;
    ++t.usedVertices;
    if (t.boundary[v])
      ++t.boundaryVertices;
    else if (t.valence[v] != 4)
      ++t.irregularInterior;
  }
  return t;
}

}  // namespace

double cornerScaledJacobian(const Eigen::Vector2d& prev, const Eigen::Vector2d& at, const Eigen::Vector2d& next) {
  const Eigen::Vector2d e1 = next - at, e2 = prev - at;
  const double l = e1.norm() * e2.norm();
  return l > 0 ? cross(e1, e2) / l : 0.0;
}

double quadScaledJacobian(const std::array<Eigen::Vector2d, 4>& p) noexcept {
  // The smoothers call this in their inner loops, so one square root per quad: corner
  // k has cross(e_{k-1}, e_k) / (|e_{k-1}| |e_k|) (e_k = p[k+1] - p[k]; the same value
  // as cornerScaledJacobian), and its square with the sign, c |c| / (|e_{k-1}|^2
  // |e_k|^2), orders the corners the same way.
  std::array<Eigen::Vector2d, 4> e;
  std::array<double, 4> len2;
  for (int k = 0; k < 4; ++k) {
    e[k] = p[(k + 1) % 4] - p[k];
    len2[k] = e[k].squaredNorm();
  }
  double worst = 1;  // signed square of the smallest corner value
  for (int k = 0; k < 4; ++k) {
    const int prev = (k + 3) % 4;
    const double l = len2[k] * len2[prev];
    const double c = cross(e[prev], e[k]);
    worst = std::min(worst, l > 0 ? c * std::abs(c) / l : 0.0);
  }
  return worst >= 0 ? std::sqrt(worst) : -std::sqrt(-worst);
}

double quadScaledJacobian(const std::vector<Eigen::Vector2d>& x, const std::array<int, 4>& q) noexcept {
  return quadScaledJacobian({x[q[0]], x[q[1]], x[q[2]], x[q[3]]});
}

double minQuadScaledJacobian(const std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 4>>& quads,
                             std::size_t first, std::size_t count) {
  double m = 1;
  for (std::size_t k = first; k < first + count; ++k) m = std::min(m, quadScaledJacobian(x, quads[k]));
  return m;
}

double quadMinAngleDeg(const std::array<Eigen::Vector2d, 4>& p) {
  double angle = 180;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector2d e1 = p[(k + 1) % 4] - p[k], e2 = p[(k + 3) % 4] - p[k];
    const double a = std::atan2(std::abs(cross(e1, e2)), e1.dot(e2)) * 180.0 / kPi;
    angle = std::min(angle, a);
  }
  return angle;
}

QualityStats qualityStats(std::vector<double> values) {
  QualityStats s;
  if (values.empty()) return s;
  double sum = 0;
  s.min = values[0];
  for (double v : values) {
    sum += v;
    s.min = std::min(s.min, v);
  }
  s.mean = sum / values.size();
  const double rank = 0.05 * (values.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(rank));
  std::nth_element(values.begin(), values.begin() + lo, values.end());
  const double a = values[lo];
  double b = a;
  if (lo + 1 < values.size()) b = *std::min_element(values.begin() + lo + 1, values.end());
  s.p5 = a + (rank - lo) * (b - a);
  return s;
}

QuadQuality measureQuadQuality(const std::vector<Eigen::Vector2d>& vertices,
                               const std::vector<std::array<int, 4>>& quads, const std::vector<int>& quadDomain,
                               const std::vector<std::array<int, 2>>& expectedBoundaryEdges) {
  const int nv = static_cast<int>(vertices.size());
  for (const auto& q : quads)
    for (int v : q)
      if (v < 0 || v >= nv) throw std::invalid_argument("measureQuadQuality: vertex index out of range");
  if (!quadDomain.empty() && quadDomain.size() != quads.size())
    throw std::invalid_argument("measureQuadQuality: one domain per quad expected");

  QuadQuality r;
  r.quads = static_cast<int>(quads.size());
  r.quadScaledJacobian.resize(quads.size());
  r.quadMinAngleDeg.resize(quads.size());
  for (std::size_t k = 0; k < quads.size(); ++k) {
    const std::array<Eigen::Vector2d, 4> p{vertices[quads[k][0]], vertices[quads[k][1]], vertices[quads[k][2]],
                                           vertices[quads[k][3]]};
    r.quadScaledJacobian[k] = quadScaledJacobian(p);
    r.quadMinAngleDeg[k] = quadMinAngleDeg(p);
    if (r.quadScaledJacobian[k] <= 0) ++r.inverted;
  }
  r.scaledJacobian = qualityStats(r.quadScaledJacobian);
  r.minAngleDeg = qualityStats(r.quadMinAngleDeg);

  Topology t = topology(nv, quads, {});
  r.vertices = t.usedVertices;
  r.boundaryVertices = t.boundaryVertices;
  r.irregularInterior = t.irregularInterior;
  r.nonConformingEdges = t.nonConforming;
  r.conformityProblems = t.problems;
  if (!expectedBoundaryEdges.empty()) {
    std::vector<std::array<int, 2>> expected;
    expected.reserve(expectedBoundaryEdges.size());
    for (auto e : expectedBoundaryEdges) expected.push_back({std::min(e[0], e[1]), std::max(e[0], e[1])});
    std::sort(expected.begin(), expected.end());
    std::sort(t.onceUsed.begin(), t.onceUsed.end());
    std::vector<std::array<int, 2>> extra, missing;
    std::set_difference(t.onceUsed.begin(), t.onceUsed.end(), expected.begin(), expected.end(),
                        std::back_inserter(extra));
    std::set_difference(expected.begin(), expected.end(), t.onceUsed.begin(), t.onceUsed.end(),
                        std::back_inserter(missing));
    r.nonConformingEdges += static_cast<int>(extra.size() + missing.size());
    for (auto e : extra)
      if (r.conformityProblems.size() < 8)
        r.conformityProblems.push_back(
            "edge " + std::to_string(e[0]) + "-" + std::to_string(e[1]) +
            " used by one quad but not on the boundary (hanging node or duplicated interface)");
    for (auto e : missing)
      if (r.conformityProblems.size() < 8)
        r.conformityProblems.push_back("boundary edge " + std::to_string(e[0]) + "-" + std::to_string(e[1]) +
                                       " not used by exactly one quad");
  }
  r.conforming = r.nonConformingEdges == 0;
  r.valence = std::move(t.valence);
  r.boundaryVertex = std::move(t.boundary);

  int maxDomain = -1;
  for (int d : quadDomain) maxDomain = std::max(maxDomain, d);
  if (quadDomain.empty() && !quads.empty()) maxDomain = 0;
  for (int d = 0; d <= maxDomain; ++d) {
    std::vector<int> subset;
    for (std::size_t k = 0; k < quads.size(); ++k)
      if (quadDomain.empty() || quadDomain[k] == d) subset.push_back(static_cast<int>(k));
    if (subset.empty()) continue;
    DomainQuadQuality dq;
    dq.domain = d;
    dq.quads = static_cast<int>(subset.size());
    std::vector<double> sj, angle;
    for (int k : subset) {
      sj.push_back(r.quadScaledJacobian[k]);
      angle.push_back(r.quadMinAngleDeg[k]);
      if (r.quadScaledJacobian[k] <= 0) ++dq.inverted;
    }
    dq.scaledJacobian = qualityStats(std::move(sj));
    dq.minAngleDeg = qualityStats(std::move(angle));
    if (maxDomain == 0) {
      dq.vertices = r.vertices;
      dq.irregularInterior = r.irregularInterior;
    } else {
      const Topology td = topology(nv, quads, subset);
      dq.vertices = td.usedVertices;
      dq.irregularInterior = td.irregularInterior;
    }
    r.domains.push_back(dq);
  }
  return r;
}

}  // namespace crossquad
