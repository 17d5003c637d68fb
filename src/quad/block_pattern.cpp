#include "quad/block_pattern.hpp"

#include <sstream>
#include <stdexcept>

namespace crossquad {
namespace {

PatternTerm wholeSide(int side) { return PatternTerm{side, -1, false}; }
PatternTerm variable(int v, bool reversed = false) { return PatternTerm{-1, v, reversed}; }

int addVariable(BlockPattern& p, PatternVariable v) {
  p.variables.push_back(v);
  return static_cast<int>(p.variables.size()) - 1;
}

int sidePart(BlockPattern& p, int side, int part) {
  PatternVariable v;
  v.role = PatternVariableRole::SidePart;
  v.side = side;
  v.part = part;
  return addVariable(p, v);
}

int cut(BlockPattern& p, int fromSide, int toSide) {
  PatternVariable v;
  v.role = PatternVariableRole::Cut;
  v.side = fromSide;
  v.toSide = toSide;
  return addVariable(p, v);
}

/// Adds the polygon; a 4-sided one is a grid, any other gets one spoke per side.
void addPolygon(BlockPattern& p, std::vector<std::vector<PatternTerm>> sides) {
  PatternPolygon poly;
  poly.sides = std::move(sides);
  poly.grid = poly.sides.size() == 4;
  const int index = static_cast<int>(p.polygons.size());
  if (!poly.grid)
    for (std::size_t i = 0; i < poly.sides.size(); ++i) {
      PatternVariable v;
      v.role = PatternVariableRole::Spoke;
      v.polygon = index;
      v.polygonSide = static_cast<int>(i);
      poly.spokes.push_back(addVariable(p, v));
    }
  p.polygons.push_back(std::move(poly));
}

}  // namespace

const char* patternKindName(PatternKind kind) {
  switch (kind) {
    case PatternKind::Grid: return "grid";
    case PatternKind::Midpoint: return "midpoint";
    case PatternKind::Lens: return "lens";
    case PatternKind::CornerCut: return "corner-cut";
    case PatternKind::RingLens: return "ring-lens";
    case PatternKind::Transition: return "transition";
  }
  return "unknown";
}

int BlockPattern::irregularVertices() const {
  if (kind == PatternKind::RingLens) return corners;  // 2 lens centres, corners - 2 flattened inner corners
  int n = 0;
  for (const PatternPolygon& poly : polygons) n += !poly.grid && poly.sides.size() != 4;
  return n;
}

BlockPattern defaultPattern(int corners) {
  BlockPattern p;
  p.corners = corners;
  if (corners == 4) {
    p.kind = PatternKind::Grid;
    addPolygon(p, {{wholeSide(0)}, {wholeSide(1)}, {wholeSide(2)}, {wholeSide(3)}});
    return p;
  }
  if (corners == 3 || corners == 5 || corners == 6) {
    p.kind = PatternKind::Midpoint;
    std::vector<std::vector<PatternTerm>> sides;
    for (int i = 0; i < corners; ++i) sides.push_back({wholeSide(i)});
    addPolygon(p, std::move(sides));
    return p;
  }
  if (corners == 2) {
    // Side 0 runs from corner 0 to corner 1, side 1 back. The cut joins their split
    // points P (side 0) and Q (side 1); the triangle at corner 0 is P -> Q -> corner 0
    // -> P, the one at corner 1 is P -> corner 1 -> Q -> P.
    p.kind = PatternKind::Lens;
    const int a1 = sidePart(p, 0, 0), a2 = sidePart(p, 0, 1);
    const int b1 = sidePart(p, 1, 0), b2 = sidePart(p, 1, 1);
    const int c = cut(p, 0, 1);
    addPolygon(p, {{variable(a1)}, {variable(c)}, {variable(b2)}});
    addPolygon(p, {{variable(a2)}, {variable(b1)}, {variable(c, true)}});
    return p;
  }
  std::ostringstream m;
  m << "block pattern: no pattern for a block with " << corners << " corners (2 to 6 are meshed)";
  throw std::invalid_argument(m.str());
}

BlockPattern cornerCutPattern(int corners, int corner) {
  if (corners < 3 || corner < 0 || corner >= corners)
    throw std::invalid_argument("block pattern: a corner cut needs at least 3 corners and a corner among them");
  BlockPattern p;
  p.kind = PatternKind::CornerCut;
  p.corners = corners;
  p.cutCorner = corner;
  const int before = (corner + corners - 1) % corners;  // side k-1, ends at the corner
  const int x1 = sidePart(p, before, 0), x2 = sidePart(p, before, 1);
  const int y1 = sidePart(p, corner, 0), y2 = sidePart(p, corner, 1);
  const int c = cut(p, before, corner);
  addPolygon(p, {{variable(x2)}, {variable(y1)}, {variable(c, true)}});
  std::vector<std::vector<PatternTerm>> rest;
  for (int j = 1; j <= corners - 2; ++j) rest.push_back({wholeSide((corner + j) % corners)});
  rest.push_back({variable(x1)});
  rest.push_back({variable(c)});
  rest.push_back({variable(y2)});
  addPolygon(p, std::move(rest));
  return p;
}

BlockPattern ringLensPattern(int corners, int a, int b) {
  if (corners < 2 || a < 0 || b < 0 || a >= corners || b >= corners || a == b)
    throw std::invalid_argument("block pattern: a ring lens needs at least 2 corners and two different lens corners");
  BlockPattern p;
  p.kind = PatternKind::RingLens;
  p.corners = corners;
  p.lensCorners[0] = a;
  p.lensCorners[1] = b;
  PatternVariable free;
  free.role = PatternVariableRole::Free;
  p.ringVariable = addVariable(p, free);
  for (int i = 0; i < corners; ++i) p.innerSideVariables.push_back(addVariable(p, free));
  // Side i = t + inner_i + t.
  for (int i = 0; i < corners; ++i)
    p.rows.push_back({{{wholeSide(i), 1}, {variable(p.ringVariable), -2}, {variable(p.innerSideVariables[i]), -1}}});
  // The lens on the inner chains: its variables after ours, its side parts free.
  const BlockPattern lens = defaultPattern(2);
  p.lensFirstVariable = static_cast<int>(p.variables.size());
  for (PatternVariable v : lens.variables) {
    if (v.role == PatternVariableRole::SidePart || v.role == PatternVariableRole::Cut)
      v.role = PatternVariableRole::Free;
    p.variables.push_back(v);
  }
  for (PatternPolygon poly : lens.polygons) {
    for (auto& side : poly.sides)
      for (PatternTerm& t : side) t.variable += p.lensFirstVariable;
    for (int& s : poly.spokes) s += p.lensFirstVariable;
    p.polygons.push_back(std::move(poly));
  }
  // Lens side 0 = inner chain a -> b = parts 0 + 1 of it; lens side 1 = chain b -> a.
  for (int lensSide = 0; lensSide < 2; ++lensSide) {
    PatternRow row;
    const int from = p.lensCorners[lensSide], to = p.lensCorners[1 - lensSide];
    for (int i = from; i != to; i = (i + 1) % corners) row.terms.push_back({variable(p.innerSideVariables[i]), 1});
    row.terms.push_back({variable(p.lensFirstVariable + 2 * lensSide), -1});
    row.terms.push_back({variable(p.lensFirstVariable + 2 * lensSide + 1), -1});
    p.rows.push_back(std::move(row));
  }
  return p;
}

BlockPattern transitionPattern(int fineSide) {
  if (fineSide < 0 || fineSide >= 4) throw std::invalid_argument("block pattern: a transition's fine side is 0 to 3");
  BlockPattern p;
  p.kind = PatternKind::Transition;
  p.corners = 4;
  p.fineSide = fineSide;
  // side s = 3 side (s + 2); side (s + 1) = side (s + 3). No variables: the rows are
  // over whole sides.
  p.rows.push_back({{{wholeSide(fineSide), 1}, {wholeSide((fineSide + 2) % 4), -3}}});
  p.rows.push_back({{{wholeSide((fineSide + 1) % 4), 1}, {wholeSide((fineSide + 3) % 4), -1}}});
  return p;
}

std::string checkPattern(const BlockPattern& p) {
  if (p.kind == PatternKind::Transition) {
    if (p.corners != 4 || p.fineSide < 0 || p.fineSide >= 4) return "transition: 4 corners and a fine side 0 to 3";
    if (!p.variables.empty() || !p.polygons.empty() || p.rows.size() != 2)
      return "transition: two rows over whole sides, no variables or polygons";
    return {};
  }
  if (p.kind == PatternKind::RingLens) {
    const std::string lens = checkPattern(defaultPattern(2));
    if (!lens.empty()) return lens;
    if (static_cast<int>(p.innerSideVariables.size()) != p.corners ||
        p.rows.size() != static_cast<std::size_t>(p.corners) + 2)
      return "ring lens: one inner side per corner and one row per side and per lens side expected";
    return {};
  }
  std::vector<int> uses(p.variables.size(), 0);
  std::vector<int> sideUses(p.corners, 0);
  for (std::size_t k = 0; k < p.polygons.size(); ++k) {
    const PatternPolygon& poly = p.polygons[k];
    if (poly.sides.size() < 3) return "polygon " + std::to_string(k) + " has fewer than 3 sides";
    if (poly.grid != (poly.sides.size() == 4))
      return "polygon " + std::to_string(k) + ": only 4-sided polygons are grids";
    if (!poly.grid && poly.spokes.size() != poly.sides.size())
      return "polygon " + std::to_string(k) + " needs one spoke per side";
    for (const auto& side : poly.sides)
      for (const PatternTerm& t : side) {
        if ((t.blockSide >= 0) == (t.variable >= 0)) return "a term is neither a block side nor a variable";
        if (t.blockSide >= p.corners || t.variable >= static_cast<int>(p.variables.size()))
          return "a term is out of range";
        if (t.blockSide >= 0)
          ++sideUses[t.blockSide];
        else
          ++uses[t.variable];
      }
    for (int s : poly.spokes) ++uses[s];
  }
  for (std::size_t v = 0; v < p.variables.size(); ++v) {
    const PatternVariable& var = p.variables[v];
    const int want = var.role == PatternVariableRole::Cut ? 2 : 1;
    if (uses[v] != want) return "variable " + std::to_string(v) + " is used " + std::to_string(uses[v]) + " times";
    if (var.role == PatternVariableRole::SidePart) ++sideUses[var.side];
  }
  // A split side appears through its two parts, a whole side once.
  for (int s = 0; s < p.corners; ++s) {
    int parts = 0;
    for (const PatternVariable& var : p.variables) parts += var.role == PatternVariableRole::SidePart && var.side == s;
    if (parts != 0 && parts != 2)
      return "block side " + std::to_string(s) + " is split into " + std::to_string(parts) + " parts";
    if (sideUses[s] != (parts ? 2 : 1)) return "block side " + std::to_string(s) + " is not covered exactly once";
  }
  return {};
}

}  // namespace crossquad
