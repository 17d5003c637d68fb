#include "topology/trace_separatrix.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "field/representation_vector.hpp"

namespace crossquad {

const char* traceEndName(TraceEnd end) {
  switch (end) {
    case TraceEnd::Boundary: return "boundary";
    case TraceEnd::Interface: return "interface";
    case TraceEnd::Corner: return "corner";
    case TraceEnd::Singularity: return "singularity";
    case TraceEnd::LengthBound: return "length-bound";
    case TraceEnd::StepBound: return "step-bound";
    case TraceEnd::SelfReturn: return "self-return";
    case TraceEnd::Degenerate: return "degenerate";
  }
  return "?";
}

namespace {

constexpr double kPi = 3.14159265358979323846;

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double l2 = ab.squaredNorm();
  const double t = l2 > 0 ? std::clamp((p - a).dot(ab) / l2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

/// Geometry of one triangle: barycentric coordinates of points and of directions.
struct Tri {
  std::array<Eigen::Vector2d, 3> p;
  std::array<Eigen::Vector2d, 3> u;
  double twiceArea = 0;
  double longest = 0;

  Tri(const TriangleMesh& mesh, const Eigen::MatrixX2d& field, int t) {
    const auto& v = mesh.triangle(t);
    for (int i = 0; i < 3; ++i) {
      p[i] = mesh.point(v[i]);
      u[i] = field.row(v[i]).transpose();
    }
    twiceArea = cross2(p[1] - p[0], p[2] - p[0]);
    for (int i = 0; i < 3; ++i) longest = std::max(longest, (p[i] - p[(i + 1) % 3]).norm());
  }
  Eigen::Vector3d bary(const Eigen::Vector2d& x) const {
    Eigen::Vector3d l;
    for (int i = 0; i < 3; ++i) l[i] = cross2(p[(i + 2) % 3] - p[(i + 1) % 3], x - p[(i + 1) % 3]) / twiceArea;
    return l;
  }
  Eigen::Vector3d baryDirection(const Eigen::Vector2d& d) const {
    Eigen::Vector3d m;
    for (int i = 0; i < 3; ++i) m[i] = cross2(p[(i + 2) % 3] - p[(i + 1) % 3], d) / twiceArea;
    return m;
  }
  Eigen::Vector2d representation(const Eigen::Vector2d& x) const {
    Eigen::Vector3d l = bary(x).cwiseMax(0.0);
    const double s = l.sum();
    if (s > 0) l /= s;
    return l[0] * u[0] + l[1] * u[1] + l[2] * u[2];
  }
};

/// The branch of the cross encoded by u closest to ref (ref itself where u vanishes).
Eigen::Vector2d closestBranch(const Eigen::Vector2d& u, const Eigen::Vector2d& ref) {
  if (!(u.norm() > 1e-12)) return ref;
  Eigen::Vector2d best = ref;
  double bestDot = -2;
  for (const Eigen::Vector2d& b : crossDirections(u)) {
    const double dot = b.dot(ref);
    if (dot > bestDot) {
      bestDot = dot;
      best = b;
    }
  }
  return best;
}

/// How a ray from x along d leaves the triangle: distance and the edge (opposite
/// local vertex `edge`), or through local vertex `vertex` when two coordinates reach
/// zero together.
struct Exit {
  double distance = 0;
  int edge = -1;
  int vertex = -1;
};

Exit exitOf(const Tri& tri, const Eigen::Vector2d& x, const Eigen::Vector2d& d) {
  const Eigen::Vector3d l = tri.bary(x).cwiseMax(0.0);
  const Eigen::Vector3d m = tri.baryDirection(d);
  Exit e;
  e.distance = std::numeric_limits<double>::infinity();
  std::array<double, 3> tau{};
  for (int i = 0; i < 3; ++i) {
    tau[i] = m[i] < -1e-14 ? l[i] / -m[i] : std::numeric_limits<double>::infinity();
    if (tau[i] < e.distance) {
      e.distance = tau[i];
      e.edge = i;
    }
  }
  if (e.edge < 0) {  // cannot happen for a unit d (the m sum to zero); be safe
    e.distance = 0;
    e.edge = 0;
    return e;
  }
  // Through a vertex: a second coordinate reaches zero within a relative 1e-9.
  const double slack = 1e-9 * tri.longest;
  for (int j = 0; j < 3; ++j)
    if (j != e.edge && tau[j] <= e.distance + slack) e.vertex = 3 - e.edge - j;
  return e;
}

/// The constrained (boundary or interface) edge of the triangles `region` nearest to
/// x, or -1 if they have none.
int nearestConstrainedEdge(const TriangleMesh& mesh, const std::vector<int>& region, const Eigen::Vector2d& x) {
  int bestE = -1;
  double bestDist = 1e300;
  for (int rt : region)
    for (int i = 0; i < 3; ++i) {
      const int e = mesh.triangleEdge(rt, i);
      if (!mesh.isConstrainedEdge(e)) continue;
      const double dist = segmentDistance(x, mesh.point(mesh.edge(e)[0]), mesh.point(mesh.edge(e)[1]));
      if (dist < bestDist) {
        bestDist = dist;
        bestE = e;
      }
    }
  return bestE;
}

}  // namespace

namespace {

struct Tracer {
  const TriangleMesh& mesh;
  const Eigen::MatrixX2d& field;
  const SingularityResult& sing;
  const SeparatrixStarts& starts;
  const TraceOptions& opt;
  std::vector<int> cornerVertices;
  std::vector<double> triSize;
  double maxLength = 0;
  int maxSteps = 0;

  Tracer(const TriangleMesh& m, const Eigen::MatrixX2d& f, const SingularityResult& s, const SeparatrixStarts& st,
         const TraceOptions& o)
      : mesh(m), field(f), sing(s), starts(st), opt(o) {
    double boundaryLength = 0;
    for (int e = 0; e < mesh.edgeCount(); ++e)
      if (mesh.isConstrainedEdge(e))
        boundaryLength += (mesh.point(mesh.edge(e)[0]) - mesh.point(mesh.edge(e)[1])).norm();
    maxLength = opt.maxLength > 0 ? opt.maxLength : 2 * boundaryLength;
    maxSteps = opt.maxSteps > 0 ? opt.maxSteps : 8 * mesh.triangleCount() + 1000;
    for (int v = 0; v < mesh.vertexCount(); ++v)
      if (mesh.isCornerVertex(v)) cornerVertices.push_back(v);
    if (opt.singularitySnapLocal > 0 || opt.cornerSnapLocal > 0) triSize = triangleSizes(mesh);
  }

  /// After the point just appended: adds the last turn to `netTurn`; once that is a
  /// full turn, the first time the end is within the gap of the line's earlier part
  /// (more than a quarter of its length back), the line is closed onto it: the end
  /// point is replaced by its foot there. True when it was.
  bool selfReturn(TracedSeparatrix& line, double& netTurn, int t) const {
    auto& p = line.polyline;
    const std::size_t n = p.size();
    if (n < 3) return false;
    const Eigen::Vector2d a = p[n - 2] - p[n - 3], b = p[n - 1] - p[n - 2];
    if (a.squaredNorm() > 0 && b.squaredNorm() > 0) netTurn += std::atan2(cross2(a, b), a.dot(b));
    if (std::abs(netTurn) < 2 * kPi) return false;
    const double gap = opt.selfReturnGapLocal * (t >= 0 && !triSize.empty() ? triSize[t] : 1.0);
    const Eigen::Vector2d x = p[n - 1];
    double arc = 0, bestD = gap;
    std::size_t bestK = n;
    Eigen::Vector2d bestFoot = x;
    for (std::size_t k = 0; k + 1 < n - 1; ++k) {
      const double len = (p[k + 1] - p[k]).norm();
      if (arc + len > 0.75 * line.length) break;  // the recent part of the line
      arc += len;
      if (!(len > 0)) continue;
      const double s = std::clamp((x - p[k]).dot(p[k + 1] - p[k]) / (len * len), 0.0, 1.0);
      const Eigen::Vector2d foot = p[k] + s * (p[k + 1] - p[k]);
      const double d = (x - foot).norm();
      if (d < bestD) {
        bestD = d;
        bestK = k;
        bestFoot = foot;
      }
    }
    if (bestK == n) return false;
    line.length += (bestFoot - x).norm();
    p.push_back(bestFoot);
    line.segmentDomain.push_back(line.segmentDomain.back());
    return true;
  }

  double singularitySnapIn(int t) const {
    return opt.singularitySnapLocal > 0 && t >= 0 ? opt.singularitySnapLocal * triSize[t] : opt.singularitySnap;
  }
  double cornerSnapAt(const Eigen::Vector2d& x, int e) const {
    if (!(opt.cornerSnapLocal > 0) || e < 0) return opt.cornerSnap;
    (void)x;
    double s = 0;
    int n = 0;
    for (int t : mesh.edgeTriangles(e))
      if (t >= 0) {
        s += triSize[t];
        ++n;
      }
    return n ? opt.cornerSnapLocal * s / n : opt.cornerSnap;
  }
  double cornerSnapAtVertex(int v) const {
    if (!(opt.cornerSnapLocal > 0)) return opt.cornerSnap;
    double s = 0;
    int n = 0;
    for (int t : mesh.vertexTriangles(v)) {
      s += triSize[t];
      ++n;
    }
    return n ? opt.cornerSnapLocal * s / n : opt.cornerSnap;
  }

  /// The triangle among `candidates` (filtered by domain when >= 0) that the ray from
  /// x along d enters, or -1.
  int locate(const std::vector<int>& candidates, const Eigen::Vector2d& x, const Eigen::Vector2d& d, int domain,
             const std::vector<int>* exclude = nullptr) const {
    int best = -1;
    double bestScore = -1e-9;
    for (int t : candidates) {
      if (domain >= 0 && mesh.triangleDomain(t) != domain) continue;
      if (exclude && std::find(exclude->begin(), exclude->end(), t) != exclude->end()) continue;
      const Tri tri(mesh, field, t);
      const Eigen::Vector3d l = tri.bary(x);
      if (l.minCoeff() < -1e-7) continue;
      const Eigen::Vector3d m = tri.baryDirection(d) * tri.longest;
      // The smallest coordinate a short way along the ray, in units of the edge.
      double score = 1e300;
      for (int i = 0; i < 3; ++i) score = std::min(score, l[i] < 1e-7 ? m[i] : 1.0);
      if (score > bestScore) {
        bestScore = score;
        best = t;
      }
    }
    return best;
  }

  int nearestCorner(const Eigen::Vector2d& x, double radius) const {
    int best = -1;
    double bestD = radius;
    for (int v : cornerVertices) {
      const double dist = (mesh.point(v) - x).norm();
      if (dist <= bestD) {
        bestD = dist;
        best = v;
      }
    }
    return best;
  }

  double edgeParam(int e, const Eigen::Vector2d& x) const {
    const Eigen::Vector2d a = mesh.point(mesh.edge(e)[0]), b = mesh.point(mesh.edge(e)[1]);
    return std::clamp((x - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
  }

  void endAtCorner(TracedSeparatrix& line, int v, bool snapped) const {
    line.end = TraceEnd::Corner;
    line.endVertex = v;
    line.snapped = snapped;
    line.polyline.back() = mesh.point(v);
  }

  /// Ends the line on the constrained edge e (local edge of t) at x, or at a corner near x.
  void endOnEdge(TracedSeparatrix& line, int e, const Eigen::Vector2d& x, TraceEnd why) const {
    const int c = nearestCorner(x, cornerSnapAt(x, e));
    if (c >= 0) return endAtCorner(line, c, (mesh.point(c) - x).norm() > 0);
    line.end = why;
    line.endEdge = e;
    line.endParam = edgeParam(e, x);
    const Eigen::Vector2d a = mesh.point(mesh.edge(e)[0]), b = mesh.point(mesh.edge(e)[1]);
    line.polyline.back() = (1 - line.endParam) * a + line.endParam * b;
  }

  void endAtVertex(TracedSeparatrix& line, int v, TraceEnd why) const {
    const int c = nearestCorner(mesh.point(v), cornerSnapAtVertex(v));
    if (c >= 0) return endAtCorner(line, c, c != v);
    line.end = why;
    line.endVertex = v;
    line.polyline.back() = mesh.point(v);
  }

  TracedSeparatrix trace(int startIndex) const { return trace(starts.starts.at(startIndex), startIndex); }

  TracedSeparatrix trace(const SeparatrixStart& st, int startIndex) const {
    TracedSeparatrix line;
    line.start = startIndex;
    line.polyline.push_back(st.origin);
    const int sourceSingularity = st.source == SeparatrixSource::FieldSingularity ? st.sourceIndex : -1;

    Eigen::Vector2d x = st.point, d = st.direction;
    int t = -1;
    if (sourceSingularity >= 0) {
      const std::vector<int>& region = starts.singularRegion[sourceSingularity];
      std::vector<int> candidates;
      for (int rt : region)
        for (int v : mesh.triangle(rt))
          for (int nt : mesh.vertexTriangles(v)) candidates.push_back(nt);
      line.polyline.push_back(x);
      line.segmentDomain.push_back(st.domain);
      line.length = (x - st.origin).norm();
      t = locate(candidates, x, d, opt.joint ? -1 : st.domain, &region);
      if (t < 0) {
        // The exit point is on the domain boundary: the line ends there at once.
        const int bestE = nearestConstrainedEdge(mesh, region, x);
        if (bestE >= 0)
          endOnEdge(line, bestE, x, TraceEnd::Boundary);
        else
          line.end = TraceEnd::Degenerate;
        return line;
      }
      if (opt.joint && mesh.triangleDomain(t) != st.domain) {
        // The exit point lies on an interface (the singular region touches it): the
        // line crosses it right there, which is a passage like any other (without one
        // the line would join two domains with no node on the interface).
        const int bestE = nearestConstrainedEdge(mesh, region, x);
        if (bestE >= 0) {
          InterfacePassage ip;
          ip.pointIndex = line.polyline.size() - 1;
          ip.edge = bestE;
          ip.param = edgeParam(bestE, x);
          const Eigen::Vector2d a = mesh.point(mesh.edge(bestE)[0]), b = mesh.point(mesh.edge(bestE)[1]);
          if (ip.param <= 1e-9 || ip.param >= 1 - 1e-9) {
            ip.vertex = ip.param <= 1e-9 ? mesh.edge(bestE)[0] : mesh.edge(bestE)[1];
            ip.edge = -1;
            line.polyline.back() = mesh.point(ip.vertex);
          } else {
            line.polyline.back() = (1 - ip.param) * a + ip.param * b;
          }
          x = line.polyline.back();
          line.interfaces.push_back(ip);
        }
      }
    } else if (st.vertex < 0) {
      // A free point (a repair line from a node of the layout): the triangle of the
      // domain holding it, the one the ray enters when it lies on an edge.
      std::vector<int> candidates;
      for (int tt = 0; tt < mesh.triangleCount(); ++tt) {
        if (mesh.triangleDomain(tt) != st.domain) continue;
        const Tri tri(mesh, field, tt);
        if (tri.bary(x).minCoeff() >= -1e-7) candidates.push_back(tt);
      }
      t = locate(candidates, x, d, st.domain);
      if (t < 0) {
        line.polyline.push_back(x);
        line.segmentDomain.push_back(st.domain);
        line.end = TraceEnd::Degenerate;
        return line;
      }
    } else {
      t = locate(mesh.vertexTriangles(st.vertex), x, d, st.domain);
      if (t < 0) {
        line.polyline.push_back(x);
        line.segmentDomain.push_back(st.domain);
        line.end = TraceEnd::Degenerate;
        return line;
      }
    }

    bool leftSource = sourceSingularity < 0;
    const Eigen::Vector2d source = st.origin;
    int steps = 0;
    double netTurn = 0;   // signed turn of the polyline so far (radians)
    int entryLocal = -1;  // local index of the edge the line entered t by
    while (true) {
      const Tri tri(mesh, field, t);
      const int domain = mesh.triangleDomain(t);
      // The branch closest to the incoming direction, carried over the triangle.
      d = closestBranch(tri.representation(x), d);
      const double sigma = opt.stepFraction * tri.longest;
      Exit exit;
      bool leaving = false;
      for (int sub = 0; sub < 64 && !leaving; ++sub) {
        if (++steps > maxSteps) {
          line.end = TraceEnd::StepBound;
          line.steps = steps;
          return line;
        }
        Eigen::Vector2d k1 = closestBranch(tri.representation(x), d);
        // A line running (almost) along the edge it came in by would bounce back
        // and forth across it: follow the edge instead.
        if (entryLocal >= 0 && tri.bary(x)[entryLocal] < 1e-9 && tri.baryDirection(k1)[entryLocal] <= 0) {
          const auto& vv = mesh.triangle(t);
          Eigen::Vector2d along =
              (mesh.point(vv[(entryLocal + 2) % 3]) - mesh.point(vv[(entryLocal + 1) % 3])).normalized();
          if (along.dot(k1) < 0) along = -along;
          k1 = along;
        }
        const Exit e1 = exitOf(tri, x, k1);
        const double s = std::min(sigma, e1.distance);
        const Eigen::Vector2d k2 = closestBranch(tri.representation(x + s * k1), k1);
        Eigen::Vector2d dd = k1 + k2;
        dd = dd.norm() > 1e-12 ? Eigen::Vector2d(dd.normalized()) : k1;
        if (entryLocal >= 0 && tri.bary(x)[entryLocal] < 1e-9 && tri.baryDirection(dd)[entryLocal] <= 0) dd = k1;
        exit = exitOf(tri, x, dd);
        Eigen::Vector2d next;
        if (exit.distance <= sigma) {
          next = x + exit.distance * dd;
          leaving = true;
        } else {
          next = x + sigma * dd;
        }
        // Snap to a singular point passed within the radius (not the line's own
        // source until the line has left its neighbourhood).
        for (std::size_t si = 0; si < sing.singularities.size(); ++si) {
          const FieldSingularity& fs = sing.singularities[si];
          if (static_cast<int>(si) == sourceSingularity && !leftSource) continue;
          // Only a singularity of the domain the line is in (one across an interface
          // is reached, in joint mode, by crossing the interface first).
          if (fs.domain != domain) continue;
          const Eigen::Vector2d sp(fs.x, fs.y);
          if (segmentDistance(sp, x, next) < singularitySnapIn(t)) {
            line.polyline.push_back(sp);
            line.segmentDomain.push_back(domain);
            line.length += (sp - x).norm();
            line.end = TraceEnd::Singularity;
            line.endSingularity = static_cast<int>(si);
            line.snapped = true;
            line.steps = steps;
            return line;
          }
        }
        line.length += (next - x).norm();
        const bool moved = (next - x).norm() > 0;
        x = next;
        d = dd;
        if (moved) {
          line.polyline.push_back(x);
          line.segmentDomain.push_back(domain);
          if (opt.selfReturnGapLocal > 0 && selfReturn(line, netTurn, t)) {
            line.end = TraceEnd::SelfReturn;
            line.steps = steps;
            return line;
          }
        }
        entryLocal = -1;
        if (!leftSource && (x - source).norm() > 2 * singularitySnapIn(t)) leftSource = true;
        if (line.length > maxLength) {
          line.end = TraceEnd::LengthBound;
          line.steps = steps;
          return line;
        }
      }
      line.steps = steps;
      if (!leaving) {  // 64 substeps without leaving: the step is degenerate
        line.end = TraceEnd::StepBound;
        return line;
      }

      const auto& tv = mesh.triangle(t);
      int nextT = -1;
      if (exit.vertex >= 0) {
        const int v = tv[exit.vertex];
        x = mesh.point(v);
        line.polyline.back() = x;
        if (mesh.isCornerVertex(v)) {
          endAtCorner(line, v, false);
          return line;
        }
        nextT = locate(mesh.vertexTriangles(v), x, d, opt.joint ? -1 : domain);
        if (nextT < 0) {
          endAtVertex(line, v, TraceEnd::Boundary);
          return line;
        }
        if (nextT >= 0 && mesh.triangleDomain(nextT) != domain) {
          InterfacePassage ip;
          ip.pointIndex = line.polyline.size() - 1;
          ip.vertex = v;
          line.interfaces.push_back(ip);
        } else if (!opt.joint && mesh.isConstrainedVertex(v)) {
          // Separate mode passing along an interface vertex stays in its domain.
        }
      } else {
        const int e = mesh.triangleEdge(t, exit.edge);
        const int nb = mesh.neighbour(t, exit.edge);
        if (nb < 0) {
          endOnEdge(line, e, x, TraceEnd::Boundary);
          return line;
        }
        if (mesh.isConstrainedEdge(e) || mesh.triangleDomain(nb) != domain) {
          if (!opt.joint) {
            endOnEdge(line, e, x, TraceEnd::Interface);
            return line;
          }
          const int c = nearestCorner(x, cornerSnapAt(x, e));
          if (c >= 0) {
            endAtCorner(line, c, true);
            return line;
          }
          InterfacePassage ip;
          ip.pointIndex = line.polyline.size() - 1;
          ip.edge = e;
          ip.param = edgeParam(e, x);
          line.interfaces.push_back(ip);
        }
        nextT = nb;
      }
      // Entering a singular region ends the line exactly at its singularity.
      const int target = starts.triangleSingularity.empty() ? -1 : starts.triangleSingularity[nextT];
      if (target >= 0 && (target != sourceSingularity || leftSource)) {
        const FieldSingularity& fs = sing.singularities[target];
        const Eigen::Vector2d sp(fs.x, fs.y);
        line.length += (sp - x).norm();
        line.polyline.push_back(sp);
        line.segmentDomain.push_back(mesh.triangleDomain(nextT));
        line.end = TraceEnd::Singularity;
        line.endSingularity = target;
        return line;
      }
      entryLocal = -1;
      if (exit.vertex < 0) {
        const int e = mesh.triangleEdge(t, exit.edge);
        for (int i = 0; i < 3; ++i)
          if (mesh.triangleEdge(nextT, i) == e) entryLocal = i;
      }
      t = nextT;
    }
  }
};

/// Among `candidates` starts, the one whose direction is closest to `back`; -1 when
/// none is within maxAngle.
int closestStart(const SeparatrixStarts& starts, const std::vector<int>& candidates, const Eigen::Vector2d& back,
                 double maxAngle) {
  int best = -1;
  double bestAngle = maxAngle;
  for (int c : candidates) {
    const double a = std::abs(signedAngle(starts.starts[c].direction, back));
    if (a <= bestAngle) {
      bestAngle = a;
      best = c;
    }
  }
  return best;
}

/// Direction from the end of the line back along it, measured at about `reach`.
Eigen::Vector2d backDirection(const TracedSeparatrix& line, double reach) {
  const auto& P = line.polyline;
  const Eigen::Vector2d end = P.back();
  for (std::size_t k = P.size() - 1; k-- > 0;) {
    if ((P[k] - end).norm() >= reach || k == 0) {
      const Eigen::Vector2d r = P[k] - end;
      if (r.norm() > 0) return r.normalized();
    }
  }
  return {1, 0};
}

}  // namespace

std::vector<double> triangleSizes(const TriangleMesh& mesh) {
  std::vector<double> out(mesh.triangleCount(), 0);
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const auto& v = mesh.triangle(t);
    double s = 0;
    for (int i = 0; i < 3; ++i) s += (mesh.point(v[i]) - mesh.point(v[(i + 1) % 3])).norm();
    out[t] = s / 3;
  }
  return out;
}

TracedSeparatrix traceStreamline(const TriangleMesh& mesh, const Eigen::MatrixX2d& field,
                                 const SingularityResult& singularities, const SeparatrixStarts& starts,
                                 const Eigen::Vector2d& point, const Eigen::Vector2d& direction, int domain, int vertex,
                                 const TraceOptions& options) {
  if (field.rows() != mesh.vertexCount()) throw std::invalid_argument("trace streamline: field size != vertex count");
  Tracer tracer(mesh, field, singularities, starts, options);
  // From a field singularity the field gives no direction (and the line would snap
  // back onto its own point at once): the line leaves as the singularity's
  // separatrix closest to `direction`, out of its singular region like one.
  const Eigen::Vector2d want = direction.normalized();
  for (std::size_t si = 0; si < singularities.singularities.size() && si < starts.singularityStarts.size(); ++si) {
    const FieldSingularity& fs = singularities.singularities[si];
    const Eigen::Vector2d sp(fs.x, fs.y);
    if ((sp - point).norm() > 1e-9 * std::max(1.0, sp.norm())) continue;
    int best = -1;
    double bestDot = -2;
    for (int k : starts.singularityStarts[si]) {
      const SeparatrixStart& c = starts.starts[k];
      if (c.domain != domain) continue;
      const double dot = c.direction.dot(want);
      if (dot > bestDot) {
        bestDot = dot;
        best = k;
      }
    }
    if (best >= 0) {
      TracedSeparatrix line = tracer.trace(starts.starts[best], -1);
      line.start = -1;
      return line;
    }
  }
  SeparatrixStart st;
  st.source = SeparatrixSource::ConcaveCorner;  // no singular region to leave
  st.origin = point;
  st.point = point;
  st.direction = direction.normalized();
  st.domain = domain;
  st.vertex = vertex;
  return tracer.trace(st, -1);
}

TracedSeparatrix traceSeparatrix(const TriangleMesh& mesh, const Eigen::MatrixX2d& field,
                                 const SingularityResult& singularities, const SeparatrixStarts& starts, int start,
                                 const TraceOptions& options) {
  if (field.rows() != mesh.vertexCount()) throw std::invalid_argument("trace separatrix: field size != vertex count");
  Tracer tracer(mesh, field, singularities, starts, options);
  return tracer.trace(start);
}

TracedSeparatrices traceAllSeparatrices(const TriangleMesh& mesh, const Eigen::MatrixX2d& field,
                                        const SingularityResult& singularities, const SeparatrixStarts& starts,
                                        const TraceOptions& options) {
  if (field.rows() != mesh.vertexCount()) throw std::invalid_argument("trace separatrix: field size != vertex count");
  Tracer tracer(mesh, field, singularities, starts, options);
  TracedSeparatrices out;
  const int n = static_cast<int>(starts.starts.size());
  out.skippedBy.assign(n, -1);
  std::vector<bool> done(n, false);
  // The way back is measured a little away from the end point, where the line is
  // not yet bent by the snap (about two snap radii, at least a tiny length).
  const double reachAbs = std::max(2 * options.singularitySnap, 1e-9);
  const std::vector<double> triSize = options.singularitySnapLocal > 0 ? triangleSizes(mesh) : std::vector<double>{};
  for (int i = 0; i < n; ++i) {
    if (done[i]) continue;
    done[i] = true;
    TracedSeparatrix line = tracer.trace(i);
    const int lineIndex = static_cast<int>(out.lines.size());
    int mark = -1;
    if (line.end == TraceEnd::Singularity && line.polyline.size() >= 2) {
      // Every start of that singularity is a candidate: the closest is the one this
      // line came in along (at most 60 degrees off for valence 3, 36 for valence 5).
      const int st = singularities.singularities[line.endSingularity].triangle;
      const double reach =
          triSize.empty() || st < 0 ? reachAbs : std::max(2 * options.singularitySnapLocal * triSize[st], 1e-9);
      mark = closestStart(starts, starts.singularityStarts[line.endSingularity], backDirection(line, reach), kPi);
    } else if (line.end == TraceEnd::Corner && line.endVertex >= 0) {
      for (std::size_t ci = 0; ci < singularities.concaveCorners.size(); ++ci)
        if (singularities.concaveCorners[ci].vertex == line.endVertex) {
          double reach = reachAbs;
          if (!triSize.empty()) {
            double sz = 0;
            int n = 0;
            for (int t : mesh.vertexTriangles(line.endVertex)) {
              sz += triSize[t];
              ++n;
            }
            if (n) reach = std::max(2 * options.singularitySnapLocal * sz / n, 1e-9);
          }
          mark = closestStart(starts, starts.cornerStarts[ci], backDirection(line, reach), kPi / 4);
        }
    }
    if (mark >= 0 && mark != i && !done[mark]) {
      done[mark] = true;
      out.skippedBy[mark] = lineIndex;
    }
    out.lines.push_back(std::move(line));
  }
  return out;
}

}  // namespace crossquad
