#include "topology/separatrix_starts.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "field/representation_vector.hpp"

namespace crossquad {

namespace {

constexpr double kPi = 3.14159265358979323846;

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The directions into the domain along which lines leave a concave corner: the
/// angle alpha (from ray0, counter-clockwise) split into `parts` near-right angles,
/// each direction then replaced by a branch of the cross at the corner when the field
/// has one there. Each line gets its own branch: the tracer follows the branch
/// nearest its direction, so two directions nearest the same branch (a corner near
/// 225 degrees, where the cross sits half-way) would trace one line twice. A branch
/// within 12 degrees of either side of the corner is no line into the domain.
std::vector<Eigen::Vector2d> cornerDirections(const Eigen::Vector2d& ray0, double alpha, int parts,
                                              const Eigen::Vector2d& uv) {
  auto rotated = [&](double a) {
    return Eigen::Vector2d(std::cos(a) * ray0.x() - std::sin(a) * ray0.y(),
                           std::sin(a) * ray0.x() + std::cos(a) * ray0.y());
  };
  std::vector<double> wanted;  // angles from ray0
  for (int k = 1; k < parts; ++k) wanted.push_back(k * alpha / parts);
  std::vector<Eigen::Vector2d> out;
  if (uv.norm() <= 0.5) {
    for (double a : wanted) out.push_back(rotated(a));
    return out;
  }
  const double margin = 12 * kPi / 180;
  std::vector<std::pair<double, Eigen::Vector2d>> branches;  // inside the corner, by angle from ray0
  for (const Eigen::Vector2d& b : crossDirections(uv)) {
    double a = std::atan2(cross2(ray0, b), ray0.dot(b));
    if (a < 0) a += 2 * kPi;
    if (a > margin && a < alpha - margin) branches.push_back({a, b.normalized()});
  }
  std::sort(branches.begin(), branches.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  // Order-preserving assignment of the wanted directions to distinct branches with
  // the least total deviation (at most 4 branches, at most 3 directions: brute force).
  const std::size_t nb = branches.size(), nw = wanted.size();
  if (nb == 0) {
    for (double a : wanted) out.push_back(rotated(a));
    return out;
  }
  const std::size_t take = std::min(nb, nw);
  double best = 1e300;
  std::vector<std::size_t> bestPick, bestWanted;
  // Choose `take` of the wanted directions and `take` of the branches, both in order.
  for (unsigned wm = 0; wm < (1u << nw); ++wm) {
    if (static_cast<std::size_t>(__builtin_popcount(wm)) != take) continue;
    for (unsigned bm = 0; bm < (1u << nb); ++bm) {
      if (static_cast<std::size_t>(__builtin_popcount(bm)) != take) continue;
      std::vector<std::size_t> w, b;
      for (std::size_t i = 0; i < nw; ++i)
        if (wm >> i & 1u) w.push_back(i);
      for (std::size_t i = 0; i < nb; ++i)
        if (bm >> i & 1u) b.push_back(i);
      double cost = 0;
      for (std::size_t i = 0; i < take; ++i) cost += std::abs(wanted[w[i]] - branches[b[i]].first);
      if (cost < best) {
        best = cost;
        bestPick = b;
        bestWanted = w;
      }
    }
  }
  for (std::size_t i = 0; i < take; ++i) out.push_back(branches[bestPick[i]].second);
  return out;
}

/// The singular region of a point p in triangle t: t, plus the neighbour across an
/// edge p lies on, plus the star of a vertex p sits on.
std::vector<int> singularRegion(const TriangleMesh& mesh, int t, const Eigen::Vector2d& p, int vertex, double tol) {
  if (vertex >= 0) return mesh.vertexTriangles(vertex);
  const auto& tri = mesh.triangle(t);
  double shortest = 1e300;
  for (int i = 0; i < 3; ++i) shortest = std::min(shortest, (mesh.point(tri[i]) - mesh.point(tri[(i + 1) % 3])).norm());
  const double eps = tol * shortest;
  for (int i = 0; i < 3; ++i)
    if ((mesh.point(tri[i]) - p).norm() < eps) return mesh.vertexTriangles(tri[i]);
  std::vector<int> region{t};
  for (int i = 0; i < 3; ++i) {
    const Eigen::Vector2d a = mesh.point(tri[(i + 1) % 3]), b = mesh.point(tri[(i + 2) % 3]);
    const double dist = std::abs(cross2(b - a, p - a)) / (b - a).norm();
    const int nb = mesh.neighbour(t, i);
    if (dist < eps && nb >= 0) region.push_back(nb);
  }
  return region;
}

/// The boundary of a union of triangles as one counter-clockwise loop of vertices.
std::vector<int> regionLoop(const TriangleMesh& mesh, const std::vector<int>& region) {
  std::map<std::pair<int, int>, int> directed;
  for (int t : region) {
    const auto& tri = mesh.triangle(t);
    for (int i = 0; i < 3; ++i) ++directed[{tri[i], tri[(i + 1) % 3]}];
  }
  std::map<int, int> next;
  for (const auto& [e, c] : directed)
    if (!directed.count({e.second, e.first})) next[e.first] = e.second;
  if (next.empty()) throw std::runtime_error("separatrix starts: empty singular region boundary");
  std::vector<int> loop;
  int v = next.begin()->first;
  for (std::size_t k = 0; k <= next.size(); ++k) {
    loop.push_back(v);
    auto it = next.find(v);
    if (it == next.end()) throw std::runtime_error("separatrix starts: open singular region boundary");
    v = it->second;
    if (v == loop.front()) break;
  }
  if (loop.size() != next.size()) throw std::runtime_error("separatrix starts: singular region is not a disk");
  return loop;
}

/// Zeros of g along the closed polygon `loop` (vertex positions and field values).
std::vector<Eigen::Vector2d> equation11Zeros(const std::vector<Eigen::Vector2d>& P,
                                             const std::vector<Eigen::Vector2d>& U, const Eigen::Vector2d& s0,
                                             int samples) {
  const std::size_t m = P.size();
  auto g = [&](std::size_t e, double s) {
    const Eigen::Vector2d p = (1 - s) * P[e] + s * P[(e + 1) % m];
    const Eigen::Vector2d u = (1 - s) * U[e] + s * U[(e + 1) % m];
    const Eigen::Vector2d r = p - s0;
    return reduceAngle(std::atan2(u.y(), u.x()) - 4 * std::atan2(r.y(), r.x()));
  };
  std::vector<Eigen::Vector2d> zeros;
  for (std::size_t e = 0; e < m; ++e) {
    double s0p = 0, g0 = g(e, 0);
    for (int k = 1; k <= samples; ++k) {
      const double s1 = static_cast<double>(k) / samples;
      const double g1 = g(e, s1);
      // A continuous sign change (not the wrap at +-pi); the sample at s = 0 of an
      // edge belongs to it, the one at s = 1 to the next edge (half-open intervals).
      const bool change = (g0 >= 0) != (g1 >= 0) && std::abs(g1 - g0) < kPi;
      if (change && !(k == samples && g1 == 0)) {
        double lo = s0p, hi = s1, glo = g0;
        for (int it = 0; it < 60; ++it) {
          const double mid = 0.5 * (lo + hi), gm = g(e, mid);
          if ((gm >= 0) == (glo >= 0)) {
            lo = mid;
            glo = gm;
          } else {
            hi = mid;
          }
        }
        const double s = 0.5 * (lo + hi);
        zeros.push_back((1 - s) * P[e] + s * P[(e + 1) % m]);
      }
      s0p = s1;
      g0 = g1;
    }
  }
  return zeros;
}

std::string where(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

}  // namespace

SeparatrixStarts computeSeparatrixStarts(const TriangleMesh& mesh, const Eigen::MatrixX2d& field,
                                         const SingularityResult& sing, const SeparatrixStartOptions& options) {
  if (field.rows() != mesh.vertexCount()) throw std::invalid_argument("separatrix starts: field size != vertex count");
  SeparatrixStarts out;
  out.triangleSingularity.assign(mesh.triangleCount(), -1);
  out.singularityStarts.resize(sing.singularities.size());
  out.singularRegion.resize(sing.singularities.size());
  out.cornerStarts.resize(sing.concaveCorners.size());

  for (std::size_t si = 0; si < sing.singularities.size(); ++si) {
    const FieldSingularity& s = sing.singularities[si];
    const Eigen::Vector2d s0(s.x, s.y);
    if (s.triangle < 0 || s.triangle >= mesh.triangleCount())
      throw std::invalid_argument("separatrix starts: singularity triangle out of range");
    std::vector<int> region = singularRegion(mesh, s.triangle, s0, s.vertex, options.onEdgeTolerance);
    // Two regions may touch or overlap (two singularities in neighbouring triangles):
    // a triangle belongs to the first singularity claiming it.
    for (int t : region)
      if (out.triangleSingularity[t] < 0) out.triangleSingularity[t] = static_cast<int>(si);
    out.singularRegion[si] = region;
    const std::vector<int> loop = regionLoop(mesh, region);
    std::vector<Eigen::Vector2d> P, U;
    for (int v : loop) {
      P.push_back(mesh.point(v));
      U.push_back(field.row(v).transpose());
    }
    const int valence = s.valence;
    std::vector<Eigen::Vector2d> zeros;
    for (int samples = options.samplesPerEdge; samples <= options.maxSamplesPerEdge; samples *= 2) {
      zeros = equation11Zeros(P, U, s0, samples);
      if (static_cast<int>(zeros.size()) == valence) break;
    }
    if (static_cast<int>(zeros.size()) != valence) {
      out.problems.push_back({"singularity of valence " + std::to_string(valence) + " at " + where(s0) + " has " +
                                  std::to_string(zeros.size()) + " separatrix exits (eq. 11)",
                              s0});
    }
    for (const Eigen::Vector2d& p : zeros) {
      SeparatrixStart st;
      st.source = SeparatrixSource::FieldSingularity;
      st.sourceIndex = static_cast<int>(si);
      st.origin = s0;
      st.point = p;
      const Eigen::Vector2d r = p - s0;
      st.direction = r.norm() > 0 ? Eigen::Vector2d(r.normalized()) : Eigen::Vector2d(1, 0);
      st.domain = s.domain;
      out.singularityStarts[si].push_back(static_cast<int>(out.starts.size()));
      out.starts.push_back(st);
    }
  }

  for (std::size_t ci = 0; ci < sing.concaveCorners.size(); ++ci) {
    const ConcaveCorner& c = sing.concaveCorners[ci];
    const int v = c.vertex;
    // The star of v in the domain, counter-clockwise, from the triangle whose
    // clockwise side is a boundary of the domain.
    int first = -1, firstLocal = -1;
    for (int t : mesh.vertexTriangles(v)) {
      if (mesh.triangleDomain(t) != c.domain) continue;
      const auto& tri = mesh.triangle(t);
      const int i = tri[0] == v ? 0 : tri[1] == v ? 1 : 2;
      const int prev = mesh.neighbour(t, (i + 2) % 3);
      if (prev < 0 || mesh.triangleDomain(prev) != c.domain) {
        first = t;
        firstLocal = i;
        break;
      }
    }
    if (first < 0) {
      out.problems.push_back(
          {"concave corner at " + where(mesh.point(v)) + " has no boundary in its domain", mesh.point(v)});
      continue;
    }
    const auto& tri = mesh.triangle(first);
    const Eigen::Vector2d ray0 = (mesh.point(tri[(firstLocal + 1) % 3]) - mesh.point(v)).normalized();
    const double alpha = c.angleDeg * kPi / 180;
    const int parts = static_cast<int>(std::lround(c.angleDeg / 90.0));
    const Eigen::Vector2d uv = field.row(v).transpose();
    const std::vector<Eigen::Vector2d> dirs = cornerDirections(ray0, alpha, parts, uv);
    for (const Eigen::Vector2d& d : dirs) {
      SeparatrixStart st;
      st.source = SeparatrixSource::ConcaveCorner;
      st.sourceIndex = static_cast<int>(ci);
      st.origin = mesh.point(v);
      st.point = mesh.point(v);
      st.direction = d.normalized();
      st.domain = c.domain;
      st.vertex = v;
      out.cornerStarts[ci].push_back(static_cast<int>(out.starts.size()));
      out.starts.push_back(st);
    }
  }
  return out;
}

}  // namespace crossquad
