#include "checks/quad_mesh_covers_domains.hpp"

#include <algorithm>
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
      if (freeInside++ == 0) report("mesh edge at " + at(mid) + " bounds one quad but lies on no boundary curve (a hole or hanging node)");
    }
  }
  if (freeInside > 1) report(std::to_string(freeInside) + " free edges inside the domains in all");

  std::vector<double> quadArea(background.domainCount(), 0.0), triangleArea(background.domainCount(), 0.0);
  for (int t = 0; t < background.triangleCount(); ++t) triangleArea[background.triangleDomain(t)] += background.triangleArea(t);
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
  for (int d = 0; d < background.domainCount(); ++d) {
    const double expected = triangleArea[d];
    if (std::abs(quadArea[d] - expected) > options.relativeAreaTolerance * std::abs(expected)) {
      std::ostringstream s;
      s << "the quads of domain " << d << " cover an area of " << quadArea[d] << ", the domain has " << expected;
      report(s.str());
    }
  }
  return problems;
}

}  // namespace crossquad
