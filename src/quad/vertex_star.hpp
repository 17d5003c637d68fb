// The quads around one vertex, set up once when an optimiser visits the vertex, then
// evaluated for many trial positions of that vertex alone. Of each quad's four
// corners the opposite one does not move and two of its edges do not change, so a
// trial computes two edges, three corners and one square root per quad instead of
// everything quadScaledJacobian does (the vertex smoothers spend most of their time
// here: measured on the paper case at 9,000 quads).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Core>

namespace crossquad {

class VertexStar {
 public:
  /// The quads[q] for q in `around` (counter-clockwise, indices into x) all contain
  /// vertex v.
  template <class Indices>
  VertexStar(const std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 4>>& quads, const Indices& around,
             int v) {
    quads_.reserve(around.size());
    for (int q : around) {
      const std::array<int, 4>& c = quads[q];
      int j = 0;
      while (j < 3 && c[j] != v) ++j;
      StarQuad s;
      s.next = x[c[(j + 1) % 4]];
      s.opposite = x[c[(j + 2) % 4]];
      s.prev = x[c[(j + 3) % 4]];
      s.nextEdge = s.opposite - s.next;  // leaves `next` towards the opposite corner
      s.prevEdge = s.opposite - s.prev;
      s.nextEdge2 = s.nextEdge.squaredNorm();
      s.prevEdge2 = s.prevEdge.squaredNorm();
      // The opposite corner: e1 = prev - opposite, e2 = next - opposite.
      const Eigen::Vector2d e1 = -s.prevEdge, e2 = -s.nextEdge;
      s.fixedCorner = signedSquare(cross(e1, e2), s.prevEdge2 * s.nextEdge2);
      quads_.push_back(s);
    }
  }

  /// The scaled Jacobian of each quad with the vertex at p, as (minimum, sum).
  std::pair<double, double> minAndSum(const Eigen::Vector2d& p) const {
    double m = 1, sum = 0;
    for (const StarQuad& s : quads_) {
      const double q = quality(s, p);
      m = std::min(m, q);
      sum += q;
    }
    return {m, sum};
  }

  /// The squared length of the shortest edge from the vertex at p (the optimisers'
  /// collapse guard: the scaled Jacobian does not see an edge shrinking to a point).
  double shortestEdge2(const Eigen::Vector2d& p) const {
    double m = std::numeric_limits<double>::infinity();
    for (const StarQuad& s : quads_) m = std::min({m, (s.next - p).squaredNorm(), (s.prev - p).squaredNorm()});
    return m;
  }

  double min(const Eigen::Vector2d& p) const {
    double m = 1;
    for (const StarQuad& s : quads_) m = std::min(m, quality(s, p));
    return m;
  }

 private:
  struct StarQuad {
    Eigen::Vector2d next, opposite, prev, nextEdge, prevEdge;
    double nextEdge2 = 0, prevEdge2 = 0, fixedCorner = 0;
  };

  static double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }
  /// c |c| / l (l the product of the two squared edge lengths; 0 when an edge is 0):
  /// ordered as c / sqrt(l), as quadScaledJacobian compares its corners.
  static double signedSquare(double c, double l) { return l > 0 ? c * std::abs(c) / l : 0.0; }

  /// The same value as quadScaledJacobian of the quad (v at p, next, opposite, prev).
  static double quality(const StarQuad& s, const Eigen::Vector2d& p) {
    const Eigen::Vector2d toNext = s.next - p, toPrev = s.prev - p;
    const double n2 = toNext.squaredNorm(), p2 = toPrev.squaredNorm();
    double worst = std::min(1.0, s.fixedCorner);
    worst = std::min(worst, signedSquare(cross(toNext, toPrev), n2 * p2));                // at the vertex
    worst = std::min(worst, signedSquare(cross(s.nextEdge, -toNext), s.nextEdge2 * n2));  // at next
    worst = std::min(worst, signedSquare(cross(-toPrev, s.prevEdge), p2 * s.prevEdge2));  // at prev
    return worst >= 0 ? std::sqrt(worst) : -std::sqrt(-worst);
  }

  std::vector<StarQuad> quads_;
};

}  // namespace crossquad
