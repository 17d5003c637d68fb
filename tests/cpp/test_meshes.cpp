#include "test_meshes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

namespace crossquad::testing {

namespace {

constexpr double kPi = 3.14159265358979323846;

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

struct Segment {
  int a, b, curve;
};

/// Even-odd rule over all boundary segments.
bool inside(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& pts, const std::vector<Segment>& segs) {
  bool in = false;
  for (const Segment& s : segs) {
    const Eigen::Vector2d &a = pts[s.a], &b = pts[s.b];
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (x > p.x()) in = !in;
    }
  }
  return in;
}

struct Tri {
  std::array<int, 3> v;
  Eigen::Vector2d centre;
  double radius2;
};

Tri makeTri(const std::vector<Eigen::Vector2d>& P, int a, int b, int c) {
  const Eigen::Vector2d &A = P[a], &B = P[b], &C = P[c];
  const double d = 2 * (A.x() * (B.y() - C.y()) + B.x() * (C.y() - A.y()) + C.x() * (A.y() - B.y()));
  const double a2 = A.squaredNorm(), b2 = B.squaredNorm(), c2 = C.squaredNorm();
  Eigen::Vector2d o((a2 * (B.y() - C.y()) + b2 * (C.y() - A.y()) + c2 * (A.y() - B.y())) / d,
                    (a2 * (C.x() - B.x()) + b2 * (A.x() - C.x()) + c2 * (B.x() - A.x())) / d);
  // Counter-clockwise.
  const double orient = (B - A).x() * (C - A).y() - (B - A).y() * (C - A).x();
  Tri t;
  t.v = orient > 0 ? std::array<int, 3>{a, b, c} : std::array<int, 3>{a, c, b};
  t.centre = o;
  t.radius2 = (A - o).squaredNorm();
  return t;
}

/// Bowyer-Watson over all points (the last three are a super triangle), in the given
/// order. The interior lattice goes first: the samples of a circle are cocircular, and
/// once interior points exist no triangle of three samples can be Delaunay, so the
/// in-circle test never has to decide that tie.
std::vector<std::array<int, 3>> delaunay(const std::vector<Eigen::Vector2d>& P, int superStart,
                                         const std::vector<int>& order) {
  std::vector<Tri> tris{makeTri(P, superStart, superStart + 1, superStart + 2)};
  for (int p : order) {
    std::map<std::pair<int, int>, int> edgeCount;
    std::vector<Tri> keep;
    keep.reserve(tris.size() + 2);
    for (const Tri& t : tris) {
      if ((P[p] - t.centre).squaredNorm() < t.radius2) {
        for (int i = 0; i < 3; ++i) {
          int a = t.v[i], b = t.v[(i + 1) % 3];
          ++edgeCount[{std::min(a, b), std::max(a, b)}];
        }
      } else {
        keep.push_back(t);
      }
    }
    for (const auto& [e, count] : edgeCount)
      if (count == 1) keep.push_back(makeTri(P, e.first, e.second, p));
    tris.swap(keep);
  }
  std::vector<std::array<int, 3>> out;
  for (const Tri& t : tris)
    if (t.v[0] < superStart && t.v[1] < superStart && t.v[2] < superStart) out.push_back(t.v);
  return out;
}

}  // namespace

TestCurve TestCurve::line(Eigen::Vector2d from, Eigen::Vector2d to) {
  TestCurve c;
  c.a = from;
  c.b = to;
  return c;
}

TestCurve TestCurve::circleArc(Eigen::Vector2d centre, double radius, double from, double to) {
  TestCurve c;
  c.arc = true;
  c.c = centre;
  c.r = radius;
  c.t0 = from;
  c.t1 = to;
  return c;
}

Eigen::Vector2d TestCurve::at(double s) const {
  if (!arc) return a + s * (b - a);
  const double t = t0 + s * (t1 - t0);
  return c + r * Eigen::Vector2d(std::cos(t), std::sin(t));
}

Eigen::Vector2d TestCurve::tangent(double s) const {
  if (!arc) return (b - a).normalized();
  const double t = t0 + s * (t1 - t0);
  const double sign = t1 > t0 ? 1.0 : -1.0;
  return sign * Eigen::Vector2d(-std::sin(t), std::cos(t));
}

double TestCurve::length() const { return arc ? r * std::abs(t1 - t0) : (b - a).norm(); }

TestLoop polygonLoop(const std::vector<Eigen::Vector2d>& corners) {
  TestLoop loop;
  for (std::size_t i = 0; i < corners.size(); ++i)
    loop.push_back(TestCurve::line(corners[i], corners[(i + 1) % corners.size()]));
  return loop;
}

TriangleMeshInput meshShape(const std::vector<TestLoop>& loops, double h) {
  std::vector<Eigen::Vector2d> P;
  std::vector<Segment> segs;
  TriangleMeshInput in;
  std::vector<std::pair<int, std::pair<int, Eigen::Vector2d>>> tangents;  // vertex, curve, dir
  int curveId = 0;
  for (const TestLoop& loop : loops) {
    const int loopStart = static_cast<int>(P.size());
    const int firstCurve = curveId;
    for (std::size_t k = 0; k < loop.size(); ++k, ++curveId) {
      const TestCurve& c = loop[k];
      const int n = std::max(1, static_cast<int>(std::ceil(c.length() / h - 1e-9)));
      for (int i = 0; i < n; ++i) {
        const int v = static_cast<int>(P.size());
        P.push_back(c.at(static_cast<double>(i) / n));
        tangents.push_back({v, {curveId, c.tangent(static_cast<double>(i) / n)}});
        if (i == 0 && loop.size() > 1) {
          // The joint with the previous curve: a corner with both tangents.
          const int prev = k == 0 ? firstCurve + static_cast<int>(loop.size()) - 1 : curveId - 1;
          const TestCurve& pc = loop[k == 0 ? loop.size() - 1 : k - 1];
          tangents.push_back({v, {prev, pc.tangent(1.0)}});
          in.cornerVertices.push_back(static_cast<std::uint32_t>(v));
        }
        const int next = (k + 1 == loop.size() && i + 1 == n) ? loopStart : v + 1;
        segs.push_back({v, next, curveId});
      }
    }
  }
  const int boundaryCount = static_cast<int>(P.size());

  Eigen::Vector2d lo = P[0], hi = P[0];
  for (const auto& p : P) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  // Interior: hexagonal lattice, jittered (1e-3 h) against exactly cocircular points.
  std::uint32_t seed = 12345;
  auto jitter = [&]() {
    seed = seed * 1664525u + 1013904223u;
    return (static_cast<double>(seed >> 8) / 16777216.0 - 0.5) * 2e-3 * h;
  };
  const double dy = h * std::sqrt(3.0) / 2;
  for (int j = 0; lo.y() + j * dy <= hi.y(); ++j)
    for (int i = 0; lo.x() + i * h <= hi.x() + h; ++i) {
      Eigen::Vector2d p(lo.x() + i * h + (j % 2 ? 0.5 * h : 0.0), lo.y() + j * dy);
      if (!inside(p, P, segs)) continue;
      double d = 1e300;
      for (const Segment& s : segs) d = std::min(d, segmentDistance(p, P[s.a], P[s.b]));
      if (d < 0.6 * h) continue;
      P.push_back(p + Eigen::Vector2d(jitter(), jitter()));
    }
  const int pointCount = static_cast<int>(P.size());
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  const double big = 20 * (hi - lo).maxCoeff() + 1;
  P.push_back(mid + Eigen::Vector2d(-big, -big));
  P.push_back(mid + Eigen::Vector2d(big, -big));
  P.push_back(mid + Eigen::Vector2d(0, big));
  std::vector<int> order;
  for (int v = boundaryCount; v < pointCount; ++v) order.push_back(v);
  // Boundary samples in a scrambled (deterministic) order, not along the curve.
  for (int k = 0; k < boundaryCount; ++k)
    order.push_back(static_cast<int>((static_cast<long long>(k) * 7919) % boundaryCount));
  std::vector<std::array<int, 3>> all = delaunay(P, pointCount, order);

  std::set<std::pair<int, int>> edges;
  for (const auto& t : all) {
    const Eigen::Vector2d centroid = (P[t[0]] + P[t[1]] + P[t[2]]) / 3;
    if (!inside(centroid, P, segs)) continue;
    for (int i = 0; i < 3; ++i) {
      in.triangles.push_back(static_cast<std::uint32_t>(t[i]));
      const int a = t[i], b = t[(i + 1) % 3];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
    in.triangleDomain.push_back(0);
  }
  for (const Segment& s : segs) {
    if (!edges.count({std::min(s.a, s.b), std::max(s.a, s.b)}))
      throw std::runtime_error("test mesh: boundary segment " + std::to_string(s.a) + "-" + std::to_string(s.b) +
                               " at (" + std::to_string(P[s.a].x()) + "," + std::to_string(P[s.a].y()) +
                               ") is not a Delaunay edge");
    in.constrainedEdges.push_back(static_cast<std::uint32_t>(s.a));
    in.constrainedEdges.push_back(static_cast<std::uint32_t>(s.b));
    in.constrainedEdgeCurve.push_back(s.curve);
  }
  for (int v = 0; v < pointCount; ++v) {
    in.positions.push_back(P[v].x());
    in.positions.push_back(P[v].y());
  }
  for (const auto& [v, ct] : tangents) {
    in.tangentVertex.push_back(static_cast<std::uint32_t>(v));
    in.tangentCurve.push_back(ct.first);
    in.tangentDirection.push_back(ct.second.x());
    in.tangentDirection.push_back(ct.second.y());
  }
  in.domainCount = 1;
  in.curveCount = curveId;
  return in;
}

TriangleMeshInput unitSquare(double h) { return rectangle(1, 1, h); }

TriangleMeshInput rectangle(double width, double height, double h) {
  return meshShape({polygonLoop({{0, 0}, {width, 0}, {width, height}, {0, height}})}, h);
}

TriangleMeshInput lShape(double h) {
  return meshShape({polygonLoop({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}})}, h);
}

TriangleMeshInput uShape(double h) {
  return meshShape({polygonLoop({{0, 0}, {3, 0}, {3, 2}, {2, 2}, {2, 1}, {1, 1}, {1, 2}, {0, 2}})}, h);
}

TriangleMeshInput disk(Eigen::Vector2d centre, double radius, double startAngle, double h) {
  return meshShape({{TestCurve::circleArc(centre, radius, startAngle, startAngle + 2 * kPi)}}, h);
}

TriangleMeshInput equilateralTriangle(double h) {
  return meshShape({polygonLoop({{0, 0}, {1, 0}, {0.5, std::sqrt(3.0) / 2}})}, h);
}

TriangleMeshInput plateWithHole(double h) {
  return meshShape({polygonLoop({{0, 0}, {2, 0}, {2, 2}, {0, 2}}), {TestCurve::circleArc({1, 1}, 0.4, 0, -2 * kPi)}},
                   h);
}

TriangleMeshInput quarterCircleRectangle(double h) {
  TestLoop loop{TestCurve::line({0.5, 0}, {1.5, 0}), TestCurve::circleArc({2, 0}, 0.5, kPi, kPi / 2),
                TestCurve::line({2, 0.5}, {2, 1}),   TestCurve::line({2, 1}, {0, 1}),
                TestCurve::line({0, 1}, {0, 0.5}),   TestCurve::circleArc({0, 0}, 0.5, kPi / 2, 0)};
  return meshShape({loop}, h);
}

TriangleMeshInput rotatedInput(const TriangleMeshInput& in, double angle, Eigen::Vector2d centre) {
  TriangleMeshInput out = in;
  const Eigen::Rotation2Dd R(angle);
  for (std::size_t i = 0; i + 1 < in.positions.size(); i += 2) {
    const Eigen::Vector2d p = centre + R * (Eigen::Vector2d(in.positions[i], in.positions[i + 1]) - centre);
    out.positions[i] = p.x();
    out.positions[i + 1] = p.y();
  }
  for (std::size_t i = 0; i + 1 < in.tangentDirection.size(); i += 2) {
    const Eigen::Vector2d d = R * Eigen::Vector2d(in.tangentDirection[i], in.tangentDirection[i + 1]);
    out.tangentDirection[i] = d.x();
    out.tangentDirection[i + 1] = d.y();
  }
  return out;
}

}  // namespace crossquad::testing
