#include "quad/curve_grading.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace crossquad {

namespace {

/// The size function's parameters for a curve of N segments: h(s) = 1 + k sigma(s),
/// sigma(s) = s (or min(s, L - s) for a bump).
struct SizeFunction {
  double k = 0, length = 1;
  bool bump = false;
  double sigma(double s) const { return bump ? std::min(s, length - s) : s; }
  double h(double s) const { return 1 + k * sigma(s); }
  /// The integral of 1 / h from 0 to s.
  double density(double s) const {
    auto f = [&](double x) { return k != 0 ? std::log(1 + k * x) / k : x; };
    if (!bump || s <= length / 2) return f(std::min(s, length));
    return 2 * f(length / 2) - f(length - s);
  }
};

SizeFunction sizeFunction(const GradedEdge& e, double curveSegments) {
  SizeFunction f;
  f.length = e.curveLength;
  f.bump = e.grading.bump;
  const double steps = f.bump ? curveSegments / 2 : curveSegments;
  const double span = f.bump ? e.curveLength / 2 : e.curveLength;
  f.k = span > 0 ? (std::pow(e.grading.ratio, steps) - 1) / span : 0;
  return f;
}

}  // namespace

std::vector<GradedEdge> gradedEdges(const BlockLayout& layout, const std::vector<int>& segments,
                                    const std::vector<CurveGrading>& byCurve,
                                    const std::vector<Eigen::Vector2d>& curveStart) {
  const int nEdges = static_cast<int>(layout.edges.size());
  std::vector<GradedEdge> out(nEdges);
  for (int c = 0; c < static_cast<int>(byCurve.size()) && c < static_cast<int>(curveStart.size()); ++c) {
    if (!byCurve[c].graded()) continue;
    std::vector<int> edges;
    for (int e = 0; e < nEdges; ++e)
      if (layout.edges[e].curve == c && e < static_cast<int>(segments.size()) && segments[e] > 0) edges.push_back(e);
    if (edges.empty()) continue;
    // The chain starts at the end node nearest the curve's start.
    int node = -1;
    double nearest = std::numeric_limits<double>::infinity();
    for (int e : edges)
      for (int n : {layout.edges[e].from, layout.edges[e].to}) {
        const double d = (layout.nodes[n].point - curveStart[c]).norm();
        if (d < nearest) nearest = d, node = n;
      }
    double at = 0, total = 0;
    for (int e : edges) total += layout.edges[e].length();
    std::vector<char> done(nEdges, 0);
    for (std::size_t step = 0; step < edges.size(); ++step) {
      int next = -1;
      for (int e : edges)
        if (!done[e] && (layout.edges[e].from == node || layout.edges[e].to == node)) {
          next = e;
          break;
        }
      if (next < 0) break;  // not one chain (should not happen): the rest stays uniform
      done[next] = 1;
      const LayoutEdge& edge = layout.edges[next];
      const double len = edge.length();
      GradedEdge& g = out[next];
      g.graded = true;
      g.grading = byCurve[c];
      g.curveLength = total;
      const bool forward = edge.from == node;
      g.a = forward ? at : at + len;
      g.b = forward ? at + len : at;
      at += len;
      node = forward ? edge.to : edge.from;
    }
  }
  return out;
}

std::vector<double> gradedArcLengths(const GradedEdge& edge, int n, int curveSegments, double length) {
  std::vector<double> s(n + 1);
  const SizeFunction f = sizeFunction(edge, std::max(1, curveSegments));
  const double da = f.density(edge.a), db = f.density(edge.b);
  // Equal parts of the density between a and b, mapped back to arc positions by
  // bisection (the density is monotone in s), then to arc lengths from `from`.
  const double lo = std::min(edge.a, edge.b), hi = std::max(edge.a, edge.b);
  for (int k = 0; k <= n; ++k) {
    const double target = da + (db - da) * k / n;
    double x0 = lo, x1 = hi;
    for (int it = 0; it < 80; ++it) {
      const double mid = 0.5 * (x0 + x1);
      if (f.density(mid) < target)
        x0 = mid;
      else
        x1 = mid;
    }
    const double pos = 0.5 * (x0 + x1);
    s[k] = std::abs(pos - edge.a) / std::max(hi - lo, 1e-300) * length;
  }
  s[0] = 0;
  s[n] = length;
  return s;
}

double gradedShare(const GradedEdge& edge, double curveSegments) {
  const SizeFunction f = sizeFunction(edge, std::max(1.0, curveSegments));
  const double whole = f.density(edge.curveLength);
  return whole > 0 ? std::abs(f.density(edge.b) - f.density(edge.a)) / whole * curveSegments : 0;
}

}  // namespace crossquad
