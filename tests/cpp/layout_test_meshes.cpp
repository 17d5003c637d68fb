#include "layout_test_meshes.hpp"

#include <cmath>
#include <map>
#include <set>

#include "test_meshes.hpp"

namespace crossquad::testing {

TriangleMeshInput glueDomains(const std::vector<TriangleMeshInput>& parts) {
  TriangleMeshInput out;
  std::map<std::pair<long long, long long>, int> byPosition;
  std::map<std::pair<int, int>, int> edgeCurve;  // glued vertex pair -> curve
  std::set<std::pair<int, int>> tangentSeen;
  std::set<int> corners;
  int curveOffset = 0;
  for (std::size_t k = 0; k < parts.size(); ++k) {
    const TriangleMeshInput& in = parts[k];
    std::vector<int> map(in.positions.size() / 2);
    for (std::size_t v = 0; v < map.size(); ++v) {
      const double x = in.positions[2 * v], y = in.positions[2 * v + 1];
      const auto key = std::make_pair(std::llround(x * 1e9), std::llround(y * 1e9));
      auto it = byPosition.find(key);
      if (it != byPosition.end()) {
        map[v] = it->second;
      } else {
        map[v] = static_cast<int>(out.positions.size() / 2);
        byPosition[key] = map[v];
        out.positions.push_back(x);
        out.positions.push_back(y);
      }
    }
    for (std::uint32_t t : in.triangles) out.triangles.push_back(static_cast<std::uint32_t>(map[t]));
    for (std::size_t t = 0; t < in.triangleDomain.size(); ++t) out.triangleDomain.push_back(static_cast<int>(k));
    std::map<int, int> curveMap;  // this part's curve -> glued curve
    for (std::size_t e = 0; e < in.constrainedEdgeCurve.size(); ++e) {
      int a = map[in.constrainedEdges[2 * e]], b = map[in.constrainedEdges[2 * e + 1]];
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = edgeCurve.find(key);
      if (it != edgeCurve.end()) {
        curveMap[in.constrainedEdgeCurve[e]] = it->second;
        continue;
      }
      int c = in.constrainedEdgeCurve[e];
      const int glued = curveMap.count(c) ? curveMap[c] : c + curveOffset;
      curveMap[c] = glued;
      edgeCurve[key] = glued;
      out.constrainedEdges.push_back(static_cast<std::uint32_t>(a));
      out.constrainedEdges.push_back(static_cast<std::uint32_t>(b));
      out.constrainedEdgeCurve.push_back(glued);
    }
    for (std::size_t i = 0; i < in.tangentVertex.size(); ++i) {
      const int v = map[in.tangentVertex[i]];
      const int c =
          curveMap.count(in.tangentCurve[i]) ? curveMap[in.tangentCurve[i]] : in.tangentCurve[i] + curveOffset;
      if (!tangentSeen.insert({v, c}).second) continue;
      out.tangentVertex.push_back(static_cast<std::uint32_t>(v));
      out.tangentCurve.push_back(c);
      out.tangentDirection.push_back(in.tangentDirection[2 * i]);
      out.tangentDirection.push_back(in.tangentDirection[2 * i + 1]);
    }
    for (std::uint32_t c : in.cornerVertices) corners.insert(map[c]);
    curveOffset += in.curveCount;
  }
  for (int c : corners) out.cornerVertices.push_back(static_cast<std::uint32_t>(c));
  out.domainCount = static_cast<int>(parts.size());
  int maxCurve = -1;
  for (int c : out.constrainedEdgeCurve) maxCurve = std::max(maxCurve, c);
  out.curveCount = maxCurve + 1;
  return out;
}

TriangleMeshInput squareWithDisk(double h) {
  constexpr double kPi = 3.14159265358979323846;
  TriangleMeshInput outer =
      meshShape({polygonLoop({{0, 0}, {2, 0}, {2, 2}, {0, 2}}), {TestCurve::circleArc({1, 1}, 0.5, 0, -2 * kPi)}}, h);
  TriangleMeshInput inner = meshShape({{TestCurve::circleArc({1, 1}, 0.5, 0, 2 * kPi)}}, h);
  return glueDomains({outer, inner});
}

}  // namespace crossquad::testing
