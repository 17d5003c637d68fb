#include "checks/quad_mesh_covers_domains.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

namespace crossquad {
namespace {

std::uint64_t key(int a, int b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | static_cast<std::uint32_t>(b);
}

std::string at(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

constexpr std::size_t kMaxReported = 5;

/// Sum over segments of the area between the segment and the curve it stands for,
/// L^2 theta / 12 (a circular arc of chord L turning by theta: sagitta L theta / 8,
/// area 2/3 L sagitta), theta the larger turn to the neighbouring segment of the
/// same curve at either end (0 at curve ends: corners are not curvature).
/// With `chord` > 0, the same for chords of that length on the curves the segments
/// follow: h^2 theta / 12 per segment (a segment of length l turning by theta holds
/// l / h chords of length h, each turning by theta h / l).
double chordBound(const std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 3>>& segments,
                  double chord = 0) {
  // segments: (a, b, curve). Neighbours per (vertex, curve).
  std::unordered_map<std::uint64_t, std::vector<int>> at;
  auto vk = [](int v, int c) { return (static_cast<std::uint64_t>(v) << 32) | static_cast<std::uint32_t>(c); };
  for (std::size_t s = 0; s < segments.size(); ++s)
    for (int e = 0; e < 2; ++e) at[vk(segments[s][e], segments[s][2])].push_back(static_cast<int>(s));
  auto turnAt = [&](int v, int c) {
    const auto it = at.find(vk(v, c));
    if (it == at.end() || it->second.size() != 2) return 0.0;
    const auto& s0 = segments[it->second[0]];
    const auto& s1 = segments[it->second[1]];
    const int a = s0[0] == v ? s0[1] : s0[0], b = s1[0] == v ? s1[1] : s1[0];
    const Eigen::Vector2d d0 = x[v] - x[a], d1 = x[b] - x[v];
    return std::abs(std::atan2(d0.x() * d1.y() - d0.y() * d1.x(), d0.dot(d1)));
  };
  double sum = 0;
  for (const auto& s : segments) {
    const double theta = std::max(turnAt(s[0], s[2]), turnAt(s[1], s[2]));
    sum += (chord > 0 ? chord * chord : (x[s[0]] - x[s[1]]).squaredNorm()) * theta / 12;
  }
  return sum;
}

}  // namespace

std::vector<std::string> checkQuadMeshCoversDomains(const TriangleMesh& background, const QuadMesh& q,
                                                    const QuadCoverOptions& options) {
  std::vector<std::string> problems;
  auto report = [&](const std::string& what) {
    if (problems.size() < kMaxReported) problems.push_back(what);
  };

  // Directed uses of every undirected edge: +1 for a < b, -1 for a > b.
  struct Use {
    int count = 0;
    int direction = 0;
  };
  std::unordered_map<std::uint64_t, Use> uses;
  uses.reserve(4 * q.quads.size());
  for (const auto& f : q.quads)
    for (int i = 0; i < 4; ++i) {
      const int a = f[i], b = f[(i + 1) % 4];
      Use& u = uses[key(a, b)];
      ++u.count;
      u.direction += a < b ? 1 : -1;
    }
  std::unordered_set<std::uint64_t> onCurve;
  for (const auto& s : q.curveSegments) onCurve.insert(key(s.vertices[0], s.vertices[1]));

  int overused = 0, sameDirection = 0, freeInside = 0;
  for (const auto& [k, u] : uses) {
    const int a = static_cast<int>(k >> 32), b = static_cast<int>(k & 0xffffffffu);
    const Eigen::Vector2d mid = 0.5 * (q.vertices[a] + q.vertices[b]);
    if (u.count > 2) {
      if (overused++ == 0) report("mesh edge at " + at(mid) + " is used by " + std::to_string(u.count) + " quads");
    } else if (u.count == 2 && u.direction != 0) {
      if (sameDirection++ == 0) report("two quads run the edge at " + at(mid) + " the same way (they overlap)");
    } else if (u.count == 1 && !onCurve.count(k)) {
      if (freeInside++ == 0)
        report("mesh edge at " + at(mid) + " bounds one quad but lies on no boundary curve (a hole or hanging node)");
    }
  }
  if (freeInside > 1) report(std::to_string(freeInside) + " free edges inside the domains in all");

  std::vector<double> quadArea(background.domainCount(), 0.0), triangleArea(background.domainCount(), 0.0);
  for (int t = 0; t < background.triangleCount(); ++t)
    triangleArea[background.triangleDomain(t)] += background.triangleArea(t);
  for (std::size_t k = 0; k < q.quads.size(); ++k) {
    const auto& f = q.quads[k];
    double a = 0;
    for (int i = 0; i < 4; ++i) {
      const auto& p = q.vertices[f[i]];
      const auto& r = q.vertices[f[(i + 1) % 4]];
      a += p.x() * r.y() - r.x() * p.y();
    }
    const int d = q.quadDomain.empty() ? 0 : q.quadDomain[k];
    if (d >= 0 && d < background.domainCount()) quadArea[d] += 0.5 * a;
  }
  // One chord bound for all domains (an interface counts for both: generous).
  std::vector<std::array<int, 3>> quadSegments, triangleSegments;
  for (const auto& s : q.curveSegments) quadSegments.push_back({s.vertices[0], s.vertices[1], s.curve});
  for (int e = 0; e < background.edgeCount(); ++e)
    if (background.isConstrainedEdge(e))
      triangleSegments.push_back({background.edge(e)[0], background.edge(e)[1], background.edgeCurve(e)});
  const double bound = chordBound(q.vertices, quadSegments) + chordBound(background.points(), triangleSegments);
  // What chords of the requested size would cost (the background's curves at chord
  // `size`): a coarse mesh of a curved domain may be off by that much and be right.
  // On a curve with a fixed count the chords are the user's, however coarse: their
  // own bound counts there (the mesh's segments of those curves), not chords of `size`.
  const auto fixedCurve = [&](int c) {
    return c >= 0 && c < static_cast<int>(options.curveSegments.size()) && options.curveSegments[c] > 0;
  };
  std::vector<std::array<int, 3>> freeTriangleSegments, fixedQuadSegments;
  for (const auto& s : triangleSegments)
    if (!fixedCurve(s[2])) freeTriangleSegments.push_back(s);
  for (const auto& s : quadSegments)
    if (fixedCurve(s[2])) fixedQuadSegments.push_back(s);
  const double requested =
      (options.size > 0 ? chordBound(background.points(), freeTriangleSegments, options.size) : 0) +
      chordBound(q.vertices, fixedQuadSegments);
  for (int d = 0; d < background.domainCount(); ++d) {
    const double expected = triangleArea[d];
    const double tolerance =
        std::min(std::max(options.relativeAreaTolerance * std::abs(expected), options.chordBoundFactor * requested),
                 options.chordBoundFactor * bound + 1e-9 * std::abs(expected));
    if (std::abs(quadArea[d] - expected) > tolerance) {
      std::ostringstream s;
      s << "the quads of domain " << d << " cover an area of " << quadArea[d] << ", the domain has " << expected
        << " (more apart than " << options.chordBoundFactor << " x the chord bound " << bound
        << " of the two boundaries: a block reaches over a boundary or leaves a gap)";
      report(s.str());
    }
  }
  return problems;
}

}  // namespace crossquad
