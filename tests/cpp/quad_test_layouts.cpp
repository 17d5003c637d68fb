#include "quad_test_layouts.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace crossquad::testing {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

int LayoutBuilder::node(double x, double y, LayoutNodeKind kind, int valence) {
  LayoutNode n;
  n.point = {x, y};
  n.kind = kind;
  n.valence = valence;
  layout.nodes.push_back(n);
  return static_cast<int>(layout.nodes.size()) - 1;
}

int LayoutBuilder::line(int from, int to, int curve) { return polyline(from, to, {}, curve); }

int LayoutBuilder::arc(int from, int to, Eigen::Vector2d centre, int pieces, int curve, bool ccw) {
  const Eigen::Vector2d a = layout.nodes[from].point - centre, b = layout.nodes[to].point - centre;
  const double r = a.norm();
  const double t0 = std::atan2(a.y(), a.x());
  double sweep = std::atan2(b.y(), b.x()) - t0;
  if (ccw) {
    while (sweep <= 0) sweep += 2 * kPi;
  } else {
    while (sweep >= 0) sweep -= 2 * kPi;
  }
  std::vector<Eigen::Vector2d> inner;
  for (int k = 1; k < pieces; ++k) {
    const double t = t0 + sweep * k / pieces;
    inner.push_back(centre + r * Eigen::Vector2d(std::cos(t), std::sin(t)));
  }
  return polyline(from, to, inner, curve);
}

int LayoutBuilder::polyline(int from, int to, const std::vector<Eigen::Vector2d>& inner, int curve) {
  LayoutEdge e;
  e.from = from;
  e.to = to;
  e.curve = curve;
  e.polyline.push_back(layout.nodes[from].point);
  e.polyline.insert(e.polyline.end(), inner.begin(), inner.end());
  e.polyline.push_back(layout.nodes[to].point);
  layout.edges.push_back(e);
  return static_cast<int>(layout.edges.size()) - 1;
}

int LayoutBuilder::block(int domain, const std::vector<int>& corners, const std::vector<std::vector<int>>& sides) {
  if (corners.size() != sides.size()) throw std::invalid_argument("LayoutBuilder::block: one side per corner");
  Block b;
  b.domain = domain;
  b.corners = corners;
  for (std::size_t s = 0; s < sides.size(); ++s) {
    BlockSide side;
    int at = corners[s];
    for (int e : sides[s]) {
      const LayoutEdge& edge = layout.edges[e];
      if (edge.from == at) {
        side.reversed.push_back(false);
        at = edge.to;
      } else if (edge.to == at) {
        side.reversed.push_back(true);
        at = edge.from;
      } else {
        throw std::invalid_argument("LayoutBuilder::block: edges do not chain");
      }
      side.edges.push_back(e);
    }
    if (at != corners[(s + 1) % corners.size()])
      throw std::invalid_argument("LayoutBuilder::block: side does not end at the next corner");
    b.sides.push_back(side);
  }
  layout.blocks.push_back(b);
  return static_cast<int>(layout.blocks.size()) - 1;
}

int LayoutBuilder::blockUnchecked(int domain, const std::vector<int>& corners,
                                  const std::vector<std::vector<int>>& sides) {
  Block b;
  b.domain = domain;
  b.corners = corners;
  for (const auto& s : sides) b.sides.push_back({s, std::vector<bool>(s.size(), false)});
  layout.blocks.push_back(b);
  return static_cast<int>(layout.blocks.size()) - 1;
}

BlockLayout unitSquareLayout() {
  LayoutBuilder lb;
  const int a = lb.node(0, 0), b = lb.node(1, 0), c = lb.node(1, 1), d = lb.node(0, 1);
  const int e0 = lb.line(a, b, 0), e1 = lb.line(b, c, 1), e2 = lb.line(c, d, 2), e3 = lb.line(d, a, 3);
  lb.block(0, {a, b, c, d}, {{e0}, {e1}, {e2}, {e3}});
  return lb.layout;
}

BlockLayout tJunctionSquareLayout(double t) {
  using K = LayoutNodeKind;
  LayoutBuilder lb;
  const int p00 = lb.node(0, 0), pt0 = lb.node(t, 0, K::BoundaryEnd), p10 = lb.node(1, 0);
  const int p0m = lb.node(0, 0.5, K::BoundaryEnd), ptm = lb.node(t, 0.5, K::Crossing),
            p1m = lb.node(1, 0.5, K::BoundaryEnd);
  const int p0h = lb.node(0, 0.8, K::BoundaryEnd), p1h = lb.node(1, 0.8, K::BoundaryEnd);
  const int p01 = lb.node(0, 1), p11 = lb.node(1, 1);
  // curves: 0 bottom, 1 right, 2 top, 3 left
  const int b0 = lb.line(p00, pt0, 0), b1 = lb.line(pt0, p10, 0);
  const int r0 = lb.line(p10, p1m, 1), r1 = lb.line(p1m, p1h, 1), r2 = lb.line(p1h, p11, 1);
  const int top = lb.line(p11, p01, 2);
  const int l2 = lb.line(p01, p0h, 3), l1 = lb.line(p0h, p0m, 3), l0 = lb.line(p0m, p00, 3);
  const int mid = lb.line(pt0, ptm), hl = lb.line(p0m, ptm), hr = lb.line(ptm, p1m), hh = lb.line(p0h, p1h);
  lb.block(0, {p00, pt0, ptm, p0m}, {{b0}, {mid}, {hl}, {l0}});
  lb.block(0, {pt0, p10, p1m, ptm}, {{b1}, {r0}, {hr}, {mid}});
  lb.block(0, {p0m, p1m, p1h, p0h}, {{hl, hr}, {r1}, {hh}, {l1}});
  lb.block(0, {p0h, p1h, p11, p01}, {{hh}, {r2}, {top}, {l2}});
  return lb.layout;
}

BlockLayout lShapeLayout() {
  using K = LayoutNodeKind;
  LayoutBuilder lb;
  const int p00 = lb.node(0, 0), p10 = lb.node(1, 0, K::BoundaryEnd), p20 = lb.node(2, 0), p21 = lb.node(2, 1);
  const int p11 = lb.node(1, 1), p12 = lb.node(1, 2), p02 = lb.node(0, 2), p01 = lb.node(0, 1, K::BoundaryEnd);
  // curves: 0 bottom (0,0)-(2,0), 1 right (2,0)-(2,1), 2 (2,1)-(1,1), 3 (1,1)-(1,2), 4 top, 5 left
  const int b0 = lb.line(p00, p10, 0), b1 = lb.line(p10, p20, 0), r = lb.line(p20, p21, 1);
  const int c0 = lb.line(p21, p11, 2), c1 = lb.line(p11, p12, 3), t = lb.line(p12, p02, 4);
  const int l1 = lb.line(p02, p01, 5), l0 = lb.line(p01, p00, 5);
  const int sv = lb.line(p10, p11), sh = lb.line(p01, p11);  // separatrices of the concave corner
  lb.block(0, {p00, p10, p11, p01}, {{b0}, {sv}, {sh}, {l0}});
  lb.block(0, {p10, p20, p21, p11}, {{b1}, {r}, {c0}, {sv}});
  lb.block(0, {p01, p11, p12, p02}, {{sh}, {c1}, {t}, {l1}});
  return lb.layout;
}

BlockLayout diskLayout(double r, double a, int arcPieces) {
  using K = LayoutNodeKind;
  LayoutBuilder lb;
  int inner[4], outer[4];
  for (int k = 0; k < 4; ++k) {
    const double t = kPi / 4 + k * kPi / 2;
    inner[k] = lb.node(a * std::sqrt(2.0) * std::cos(t), a * std::sqrt(2.0) * std::sin(t), K::FieldSingularity, 3);
    outer[k] = lb.node(r * std::cos(t), r * std::sin(t), K::BoundaryEnd);
  }
  int square[4], diagonal[4], arcs[4];
  for (int k = 0; k < 4; ++k) {
    square[k] = lb.line(inner[k], inner[(k + 1) % 4]);
    diagonal[k] = lb.line(inner[k], outer[k]);
    arcs[k] = lb.arc(outer[k], outer[(k + 1) % 4], {0, 0}, arcPieces, 0);
  }
  // Centre: corners counter-clockwise from (-a, -a).
  lb.block(0, {inner[2], inner[3], inner[0], inner[1]}, {{square[2]}, {square[3]}, {square[0]}, {square[1]}});
  for (int k = 0; k < 4; ++k) {
    const int n = (k + 1) % 4;
    lb.block(0, {inner[k], outer[k], outer[n], inner[n]}, {{diagonal[k]}, {arcs[k]}, {diagonal[n]}, {square[k]}});
  }
  return lb.layout;
}

BlockLayout slottedBlockLayout(double depth, double y0, double width) {
  LayoutBuilder lb;
  const int a = lb.node(0, 0), b = lb.node(2, 0), c = lb.node(2, 2), d = lb.node(0, 2);
  const int s0 = lb.node(0, y0 + width), s1 = lb.node(depth, y0 + width), s2 = lb.node(depth, y0), s3 = lb.node(0, y0);
  const int e0 = lb.line(a, b, 0), e1 = lb.line(b, c, 1), e2 = lb.line(c, d, 2);
  const int l0 = lb.line(d, s0, 3), l1 = lb.line(s0, s1, 3), l2 = lb.line(s1, s2, 3), l3 = lb.line(s2, s3, 3),
            l4 = lb.line(s3, a, 3);
  lb.block(0, {a, b, c, d}, {{e0}, {e1}, {e2}, {l0, l1, l2, l3, l4}});
  return lb.layout;
}

BlockLayout sectorLayout(double angleDeg, int arcPieces) {
  LayoutBuilder lb;
  const double t = angleDeg * kPi / 180;
  const int o = lb.node(0, 0), a = lb.node(1, 0), b = lb.node(std::cos(t), std::sin(t));
  const int e0 = lb.line(o, a, 0), e1 = lb.arc(a, b, {0, 0}, arcPieces, 1), e2 = lb.line(b, o, 2);
  lb.block(0, {o, a, b}, {{e0}, {e1}, {e2}});
  return lb.layout;
}

BlockLayout sBandLayout(double w, int pieces) {
  // Side q: radius 1 - w over the first bend, 1 + w under the second; side p the
  // other way round. Both from the left end to the right end.
  auto side = [&](double r1, double r2) {
    std::vector<Eigen::Vector2d> pts;
    for (int k = 1; k < pieces; ++k) {
      const double t = kPi * (1.0 - static_cast<double>(k) / pieces);
      pts.emplace_back(r1 * std::cos(t), r1 * std::sin(t));
    }
    pts.emplace_back(1.0 - w * (r1 < 1 ? 1 : -1), 0.0);
    for (int k = 1; k < pieces; ++k) {
      const double t = kPi * (1.0 + static_cast<double>(k) / pieces);
      pts.emplace_back(2.0 + r2 * std::cos(t), r2 * std::sin(t));
    }
    return pts;
  };
  LayoutBuilder lb;
  const int q0 = lb.node(-(1 - w), 0), q1 = lb.node(3 + w, 0), p1 = lb.node(3 - w, 0), p0 = lb.node(-(1 + w), 0);
  const int eq = lb.polyline(q0, q1, side(1 - w, 1 + w), 0);
  const int eEnd = lb.line(q1, p1, 1);
  std::vector<Eigen::Vector2d> back = side(1 + w, 1 - w);
  std::reverse(back.begin(), back.end());
  const int ep = lb.polyline(p1, p0, back, 2);
  const int eStart = lb.line(p0, q0, 3);
  lb.block(0, {q0, q1, p1, p0}, {{eq}, {eEnd}, {ep}, {eStart}});
  return lb.layout;
}

BlockLayout infeasibleLayout() {
  // Block 0: side 0 = e0, side 2 = e2 + e3. Block 1 has e2 and e0 as opposite sides
  // (it wraps around block 0), so e0 = e2 + e3 and e2 = e0: e3 = 0.
  LayoutBuilder lb;
  for (int k = 0; k < 8; ++k) lb.node(k, 0);
  for (int k = 0; k < 8; ++k) lb.line(k, (k + 1) % 8);
  lb.blockUnchecked(0, {0, 1, 2, 3}, {{0}, {1}, {2, 3}, {4}});
  lb.blockUnchecked(0, {4, 5, 6, 7}, {{2}, {5}, {0}, {6}});
  return lb.layout;
}

SnapToCurves circleProjector(Eigen::Vector2d centre, double radius) {
  return [centre, radius](const std::vector<int>&, std::vector<Eigen::Vector2d>& points) {
    for (Eigen::Vector2d& p : points) p = centre + radius * (p - centre).normalized();
  };
}

}  // namespace crossquad::testing
