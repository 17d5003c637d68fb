#include "field/singularities.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

#include "field/representation_vector.hpp"

namespace crossquad {

namespace {

constexpr double kPi = 3.14159265358979323846;

/// The turn of the PL field along the edge a -> b, in (-pi, pi]. Exactly opposite
/// vectors (the field vanishes on the edge) turn by +pi going from the smaller to the
/// larger index and -pi back, so that the two triangles of an edge see opposite
/// turns, windings add up over any union of triangles, and the zero on the edge is
/// counted in exactly one of them.
double edgeTurn(const Eigen::MatrixX2d& u, int a, int b) {
  const Eigen::Vector2d ua = u.row(a).transpose(), ub = u.row(b).transpose();
  const double cross = ua.x() * ub.y() - ua.y() * ub.x();
  const double dot = ua.dot(ub);
  if (cross == 0 && dot < 0) return a < b ? kPi : -kPi;
  return std::atan2(cross, dot);
}

int windingNumber(double turn) { return static_cast<int>(std::lround(turn / (2 * kPi))); }

/// The turn (left positive, in [-pi, pi]) of the boundary of a domain at loop vertex c,
/// arriving from `prev` and leaving to `next` (the domain on the left), taken from the
/// exact tangents of the curves meeting at c, not from the polyline. Returns false
/// when c is a smooth point of the geometry: fewer than two tangents (a point inside
/// one curve, or the start of a closed curve), or two tangents along the same line
/// that continue each other. Tangents along the same line that fold back (a cusp, a
/// zero-angle trailing edge) turn by +-pi; their sign is the one of the polyline.
bool exactTurnAt(const TriangleMesh& mesh, int prev, int c, int next, double smoothTolerance, double& tau) {
  const Eigen::Vector2d in = (mesh.point(c) - mesh.point(prev)).normalized();
  const Eigen::Vector2d out = (mesh.point(next) - mesh.point(c)).normalized();
  const auto& tangents = mesh.boundaryTangents(c);
  if (tangents.size() < 2) {
    if (!tangents.empty() || !mesh.isCornerVertex(c)) return false;
    // A corner the front end gave no exact tangent: only the polyline is left.
    tau = signedAngle(in, out);
    return true;
  }
  // The exact tangents of the curves arriving and leaving (a T-junction has a third
  // one, of the curve bounding the other domain).
  std::size_t iin = 0;
  for (std::size_t k = 1; k < tangents.size(); ++k)
    if (std::abs(tangents[k].direction.dot(in)) > std::abs(tangents[iin].direction.dot(in))) iin = k;
  std::size_t iout = iin == 0 ? 1 : 0;
  for (std::size_t k = 0; k < tangents.size(); ++k)
    if (k != iin && std::abs(tangents[k].direction.dot(out)) > std::abs(tangents[iout].direction.dot(out))) iout = k;
  const Eigen::Vector2d tin = tangents[iin].direction * (tangents[iin].direction.dot(in) < 0 ? -1.0 : 1.0);
  const Eigen::Vector2d tout = tangents[iout].direction * (tangents[iout].direction.dot(out) < 0 ? -1.0 : 1.0);
  tau = signedAngle(tin, tout);
  if (std::abs(tau) <= smoothTolerance) return false;  // G1 joint of two curves
  if (std::abs(tau) >= kPi - smoothTolerance) {
    // A cusp: the exact tangents cannot tell +pi from -pi, the polyline can.
    tau = signedAngle(in, out) >= 0 ? kPi : -kPi;
  }
  return true;
}

}  // namespace

SingularityResult computeSingularities(const TriangleMesh& mesh, const Eigen::MatrixX2d& u,
                                       const SingularityOptions& options) {
  const int n = mesh.vertexCount();
  if (u.rows() != n) throw std::invalid_argument("singularities: field size != vertex count");
  if (!u.allFinite()) throw std::invalid_argument("singularities: the field has NaN");
  SingularityResult res;
  res.domainIndexSum.assign(mesh.domainCount(), 0);

  std::vector<bool> zero(n, false);
  for (int v = 0; v < n; ++v) zero[v] = u.row(v).norm() < options.zeroNorm;

  // Zeros inside triangles or on their edges (Prop. 1).
  for (int t = 0; t < mesh.triangleCount(); ++t) {
    const auto& tri = mesh.triangle(t);
    if (zero[tri[0]] || zero[tri[1]] || zero[tri[2]]) continue;
    const double turn = edgeTurn(u, tri[0], tri[1]) + edgeTurn(u, tri[1], tri[2]) + edgeTurn(u, tri[2], tri[0]);
    const int index = windingNumber(turn);
    if (index == 0) continue;
    // The zero of the linear interpolant: u0 + b1 (u1 - u0) + b2 (u2 - u0) = 0.
    const Eigen::Vector2d u0 = u.row(tri[0]).transpose();
    Eigen::Matrix2d A;
    A.col(0) = u.row(tri[1]).transpose() - u0;
    A.col(1) = u.row(tri[2]).transpose() - u0;
    Eigen::Vector2d b = A.fullPivLu().solve(-u0);
    // Inside the closed triangle by the degree argument; clamp rounding.
    b = b.cwiseMax(0.0);
    if (!b.allFinite()) b = Eigen::Vector2d(1.0 / 3, 1.0 / 3);
    if (b.sum() > 1) b /= b.sum();
    const Eigen::Vector2d p0 = mesh.point(tri[0]);
    const Eigen::Vector2d p = p0 + b[0] * (mesh.point(tri[1]) - p0) + b[1] * (mesh.point(tri[2]) - p0);
    FieldSingularity s;
    s.triangle = t;
    s.x = p.x();
    s.y = p.y();
    s.index = index;
    s.valence = 4 - index;
    s.domain = mesh.triangleDomain(t);
    res.singularities.push_back(s);
  }

  // Zeros exactly at a vertex: the index is the winding along the link of the vertex
  // (each star triangle contributes its edge opposite the vertex, counter-clockwise).
  for (int v = 0; v < n; ++v) {
    if (!zero[v] || mesh.isConstrainedVertex(v)) continue;
    double turn = 0;
    int owner = -1;
    for (int t : mesh.vertexTriangles(v)) {
      const auto& tri = mesh.triangle(t);
      int i = 0;
      while (tri[i] != v) ++i;
      const int a = tri[(i + 1) % 3], b = tri[(i + 2) % 3];
      if (zero[a] || zero[b]) throw std::invalid_argument("singularities: the field vanishes at two adjacent vertices");
      turn += edgeTurn(u, a, b);
      if (owner < 0 || t < owner) owner = t;
    }
    const int index = windingNumber(turn);
    if (index == 0 || owner < 0) continue;
    FieldSingularity s;
    s.triangle = owner;
    s.vertex = v;
    s.x = mesh.point(v).x();
    s.y = mesh.point(v).y();
    s.index = index;
    s.valence = 4 - index;
    s.domain = mesh.triangleDomain(owner);
    res.singularities.push_back(s);
  }
  for (const FieldSingularity& s : res.singularities) {
    res.domainIndexSum[s.domain] += s.index;
    if (s.valence == 3) ++res.valence3;
    if (s.valence == 5) ++res.valence5;
  }

  // Concave corners (geometric singularities, section 3.3): true C0 corners of the
  // geometry (exact tangents differing by more than the tolerance) whose interior angle
  // in a domain, pi minus the turn of the domain's loop there, exceeds pi. The angle
  // summed from triangles is not used to decide: at the start vertex of a closed
  // smooth curve (a circular hole) it is 180 + 360 / N degrees and says nothing.
  const double smoothTolerance = options.concaveToleranceDeg * kPi / 180;
  for (int d = 0; d < mesh.domainCount(); ++d)
    for (const BoundaryLoop& loop : mesh.domainLoops(d)) {
      const std::vector<int>& L = loop.vertices;
      const std::size_t m = L.size();
      for (std::size_t i = 0; i < m; ++i) {
        const int c = L[i];
        if (!mesh.isCornerVertex(c)) continue;
        double tau = 0;
        if (!exactTurnAt(mesh, L[(i + m - 1) % m], c, L[(i + 1) % m], smoothTolerance, tau)) continue;
        const double interior = kPi - tau;
        if (interior > kPi + smoothTolerance)
          res.concaveCorners.push_back({c, mesh.point(c).x(), mesh.point(c).y(), interior * 180 / kPi, d});
      }
    }

  // Per loop: discrete winding of the field against the geometric expectation.
  for (int d = 0; d < mesh.domainCount(); ++d) {
    const auto& loops = mesh.domainLoops(d);
    for (std::size_t l = 0; l < loops.size(); ++l) {
      const std::vector<int>& L = loops[l].vertices;
      const std::size_t m = L.size();
      LoopWindingCheck check;
      check.domain = d;
      check.loop = static_cast<int>(l);
      double turn = 0, area2 = 0;
      for (std::size_t i = 0; i < m; ++i) {
        const int a = L[i], b = L[(i + 1) % m];
        turn += edgeTurn(u, a, b);
        area2 += mesh.point(a).x() * mesh.point(b).y() - mesh.point(b).x() * mesh.point(a).y();
      }
      check.discreteWinding = windingNumber(turn);
      int expected = area2 > 0 ? 4 : -4;
      int lo = 0, hi = 0;
      for (std::size_t i = 0; i < m; ++i) {
        const int c = L[i];
        if (!mesh.isCornerVertex(c) && mesh.boundaryTangents(c).size() < 2) continue;
        // A smooth point (or a G1 joint): its turn is part of the smooth 4 x turning.
        double tau = 0;
        if (!exactTurnAt(mesh, L[(i + m - 1) % m], c, L[(i + 1) % m], smoothTolerance, tau)) continue;
        const double jump = reduceAngle(4 * tau);
        const int drop = static_cast<int>(std::lround((4 * tau - jump) / (2 * kPi)));
        expected -= drop;
        if (std::abs(std::cos(0.5 * jump)) < options.freeCornerThreshold) {
          // Left free: the field may turn the other way round here (jump - 2 pi or
          // jump + 2 pi), one unit less or more.
          ++check.ambiguousCorners;
          if (jump > 0)
            --lo;
          else
            ++hi;
        }
      }
      check.geometricWinding = expected;
      check.resolved = check.discreteWinding >= expected + lo && check.discreteWinding <= expected + hi;
      if (!check.resolved) res.boundaryResolved = false;
      res.loops.push_back(check);
    }
  }
  return res;
}

}  // namespace crossquad
