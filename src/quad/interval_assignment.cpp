#include "quad/interval_assignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <set>
#include <sstream>
#include <stdexcept>

#include "quad/bounded_simplex.hpp"

namespace crossquad {
namespace {

// A class variable n_c: the common count of a set of counts (layout edges and spokes
// of three-sided blocks) that the blocks tie together by plain equalities (opposite
// block sides of one edge each: a chord of the structured mesh). Its cost is
//   g(n) = sum over the members k of (n - t_k)^2,
// the squared deviation of every member from its own target, unweighted, so that a
// chord takes the mean of its edges' targets (length / h for the chord as a whole,
// neither its shortest nor its longest edge). g is encoded exactly at the integers by
// its piecewise-linear interpolation over unit pieces around base = max(1, floor t):
//   n = base + sum(up pieces) - sum(down pieces),
// up piece j covering [base + j, base + j + 1] with slope g(base+j+1) - g(base+j), the
// last up piece unbounded; down pieces likewise towards 1, the last one taking the
// rest of the way down to n = 1. Beyond the kPieces unit pieces each side the slope
// is held (a convex under-estimate far from the target, exact near it). The slopes
// increase, so an optimal LP point fills the pieces in order and a bound on n maps to
// bounds on the pieces (branch()).
constexpr int kPieces = 6;

struct Piece {
  int sign = 1;       // +1 up, -1 down
  double width = 1;   // may be +inf (last up piece)
  double offset = 0;  // sum of the widths of the earlier pieces on the same side
  double slope = 0;
};

struct ClassVariable {
  std::vector<double> targets;                    // of the members
  int minimum = 1;                                // the largest minimum count of the members
  int maximum = std::numeric_limits<int>::max();  // the smallest fixed count of a member
  int base = 1;
  std::vector<Piece> pieces;  // up pieces in order, then down pieces in order
  int column = 0;             // first LP column
  double cost(int n) const {
    double c = 0;
    for (double t : targets) c += (n - t) * (n - t);
    return c;
  }
  void build() {
    double mean = 0;
    for (double t : targets) mean += t;
    mean /= std::max<std::size_t>(1, targets.size());
    base = std::min(maximum, std::max(minimum, static_cast<int>(std::floor(mean))));
    pieces.clear();
    for (int j = 0; j <= kPieces; ++j) {
      const double slope = cost(base + j + 1) - cost(base + j);
      pieces.push_back({1, j < kPieces ? 1.0 : LinearProgram::infinity, static_cast<double>(j), slope});
    }
    const int room = base - minimum;  // n >= minimum
    for (int j = 0; j < std::min(room, kPieces + 1); ++j) {
      const double slope = cost(base - j - 1) - cost(base - j);
      const double width = j < kPieces ? 1.0 : static_cast<double>(room - kPieces);
      pieces.push_back({-1, width, static_cast<double>(j), slope});
    }
  }
};

// Segments a layout edge needs so that no segment spans more than `maxTurnDeg` of
// the edge's tangent turn: a circle of radius r cut into chords of turn a deviates
// from it by r (1 - cos(a / 2)), so without this bound a small hole could come out as
// a heptagon whatever the quad size.
int minimumSegments(const LayoutEdge& edge, double maxTurnDeg) {
  if (!(maxTurnDeg > 0) || edge.curve < 0 || edge.polyline.size() < 3) return 1;
  const double turnDeg = edge.tangentTurnDeg();
  return std::max(1, static_cast<int>(std::ceil(turnDeg / maxTurnDeg - 1e-9)));
}

struct Bounds {
  std::vector<double> lower, upper;
};

double classValue(const ClassVariable& c, const std::vector<double>& x) {
  double n = c.base;
  for (std::size_t j = 0; j < c.pieces.size(); ++j) n += c.pieces[j].sign * x[c.column + j];
  return n;
}

double clampTo(double v, double width) { return std::max(0.0, std::min(v, width)); }

// Restrict class c to n <= k (upperSide) or n >= k, through the bounds of its pieces.
void branch(const ClassVariable& c, int k, bool upperSide, Bounds& b) {
  for (std::size_t j = 0; j < c.pieces.size(); ++j) {
    const Piece& p = c.pieces[j];
    double& lo = b.lower[c.column + j];
    double& up = b.upper[c.column + j];
    if (upperSide) {
      if (p.sign > 0)
        up = std::min(up, clampTo(k - c.base - p.offset, p.width));
      else if (k < c.base)
        lo = std::max(lo, clampTo(c.base - k - p.offset, p.width));
    } else {
      if (p.sign < 0)
        up = std::min(up, clampTo(c.base - k - p.offset, p.width));
      else if (k > c.base)
        lo = std::max(lo, clampTo(k - c.base - p.offset, p.width));
    }
  }
}

struct UnionFind {
  std::vector<int> parent;
  explicit UnionFind(int n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  }
  void unite(int a, int b) { parent[find(a)] = find(b); }
};

// Point at arc-length fraction `fraction` along the concatenated edges of a side.
Eigen::Vector2d sidePoint(const BlockLayout& layout, const BlockSide& side, double fraction) {
  std::vector<Eigen::Vector2d> pts;
  for (std::size_t k = 0; k < side.edges.size(); ++k) {
    const auto& poly = layout.edges[side.edges[k]].polyline;
    const bool rev = k < side.reversed.size() && side.reversed[k];
    for (std::size_t q = 0; q < poly.size(); ++q) pts.push_back(rev ? poly[poly.size() - 1 - q] : poly[q]);
  }
  double total = 0;
  for (std::size_t q = 1; q < pts.size(); ++q) total += (pts[q] - pts[q - 1]).norm();
  double want = fraction * total, run = 0;
  for (std::size_t q = 1; q < pts.size(); ++q) {
    const double len = (pts[q] - pts[q - 1]).norm();
    if (run + len >= want && len > 0) return pts[q - 1] + (want - run) / len * (pts[q] - pts[q - 1]);
    run += len;
  }
  return pts.empty() ? Eigen::Vector2d(0, 0) : pts.back();
}

double sideLength(const BlockLayout& layout, const BlockSide& side) {
  double total = 0;
  for (int e : side.edges) total += layout.edges[e].length();
  return total;
}

/// Targets of a pattern's variables (length / h): a side part by its split fraction
/// of the side, a cut by the distance between its ends, a spoke by the distance from
/// its polygon's centre (the mean of the midpoints of the polygon's sides, as for the
/// three-sided block) to the midpoint of its side.
std::vector<double> patternTargets(const BlockLayout& layout, const Block& block, const BlockPattern& pat, double h) {
  auto splitFraction = [&](int side) {
    for (const PatternVariable& v : pat.variables)
      if (v.role == PatternVariableRole::SidePart && v.side == side && v.part == 0) return v.splitFraction;
    return 0.5;
  };
  auto splitPoint = [&](int side) { return sidePoint(layout, block.sides[side], splitFraction(side)); };
  auto termMidpoint = [&](const PatternTerm& t) -> Eigen::Vector2d {
    if (t.blockSide >= 0) return sidePoint(layout, block.sides[t.blockSide], 0.5);
    const PatternVariable& v = pat.variables[t.variable];
    if (v.role == PatternVariableRole::Cut) return 0.5 * (splitPoint(v.side) + splitPoint(v.toSide));
    const double f = splitFraction(v.side);
    return sidePoint(layout, block.sides[v.side], v.part == 0 ? 0.5 * f : 0.5 * (1 + f));
  };
  std::vector<double> t(pat.variables.size(), 1.0);
  if (pat.kind == PatternKind::RingLens) {
    // A ring one layer thick; inner sides the rest; the lens halves its two sides and
    // its cut spans the block (between the midpoints of its two boundary chains);
    // spokes as a triangle with those sides would need them.
    const int n = pat.corners;
    t[pat.ringVariable] = 1.0;
    std::vector<double> inner(n);
    for (int i = 0; i < n; ++i)
      inner[i] = t[pat.innerSideVariables[i]] = std::max(1.0, sideLength(layout, block.sides[i]) / h - 2);
    double chain[2] = {0, 0};
    Eigen::Vector2d mid[2];
    for (int s = 0; s < 2; ++s) {
      const int from = pat.lensCorners[s], to = pat.lensCorners[1 - s];
      double best = -1;
      for (int i = from; i != to; i = (i + 1) % n) {
        chain[s] += inner[i];
        if (inner[i] > best) {
          best = inner[i];
          mid[s] = sidePoint(layout, block.sides[i], 0.5);
        }
      }
    }
    const int l = pat.lensFirstVariable;
    t[l + 0] = t[l + 1] = chain[0] / 2;
    t[l + 2] = t[l + 3] = chain[1] / 2;
    t[l + 4] = std::max(1.0, (mid[0] - mid[1]).norm() / h);
    for (const PatternPolygon& poly : pat.polygons) {
      const std::size_t m = poly.sides.size();
      for (std::size_t i = 0; i < m; ++i) {
        auto sideTarget = [&](std::size_t j) { return t[poly.sides[j].front().variable]; };
        t[poly.spokes[i]] =
            std::max(1.0, 0.5 * (sideTarget((i + m - 1) % m) + sideTarget((i + 1) % m) - sideTarget(i)));
      }
    }
    return t;
  }
  for (std::size_t k = 0; k < pat.variables.size(); ++k) {
    const PatternVariable& v = pat.variables[k];
    if (v.role == PatternVariableRole::SidePart) {
      const double f = splitFraction(v.side);
      t[k] = (v.part == 0 ? f : 1 - f) * sideLength(layout, block.sides[v.side]) / h;
    } else if (v.role == PatternVariableRole::Cut) {
      t[k] = (splitPoint(v.side) - splitPoint(v.toSide)).norm() / h;
    }
  }
  for (const PatternPolygon& poly : pat.polygons) {
    if (poly.grid) continue;
    std::vector<Eigen::Vector2d> mid;
    for (const auto& side : poly.sides) {
      Eigen::Vector2d m(0, 0);
      for (const PatternTerm& term : side) m += termMidpoint(term);
      mid.push_back(m / static_cast<double>(side.size()));
    }
    Eigen::Vector2d centre(0, 0);
    for (const auto& m : mid) centre += m;
    centre /= static_cast<double>(mid.size());
    for (std::size_t i = 0; i < mid.size(); ++i) t[poly.spokes[i]] = (centre - mid[i]).norm() / h;
  }
  return t;
}

std::string blockList(const BlockLayout& layout, const std::vector<int>& blocks) {
  std::ostringstream s;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    if (i) s << ", ";
    s << blocks[i] << " (domain " << layout.blocks[blocks[i]].domain << ")";
  }
  return s.str();
}

// The integer program of one connected component.
struct ComponentProgram {
  std::vector<int> counts;  // class variable indices
  std::vector<int> blocks;
  LinearProgram lp;
  std::vector<int> rowBlock;  // block of each row
};

}  // namespace

std::vector<int> blockSideTotals(const BlockLayout& layout, int block, const std::vector<int>& segments) {
  std::vector<int> totals;
  for (const BlockSide& side : layout.blocks[block].sides) {
    int sum = 0;
    for (int e : side.edges) sum += segments[e];
    totals.push_back(sum);
  }
  return totals;
}

bool onFixedCurve(const BlockLayout& layout, const std::vector<int>& curveSegments, int e) {
  const int c = layout.edges[e].curve;
  return c >= 0 && c < static_cast<int>(curveSegments.size()) && curveSegments[c] > 0;
}

IntervalAssignment assignIntervals(const BlockLayout& layout, const IntervalAssignmentOptions& options,
                                   const std::vector<BlockPattern>& patternsIn) {
  if (!(options.size > 0) || !std::isfinite(options.size))
    throw std::invalid_argument("interval assignment: the size must be a positive number");
  const int nEdges = static_cast<int>(layout.edges.size());
  const int nBlocks = static_cast<int>(layout.blocks.size());
  IntervalAssignment out;
  out.edgeSegments.assign(nEdges, 0);
  out.edgeTarget.assign(nEdges, 0.0);
  out.edgeSize.assign(nEdges, options.size);
  out.spokeSegments.assign(nBlocks, {0, 0, 0});

  // Count variables: edges 0..nEdges-1, then the variables of every block's pattern
  // (none for a grid).
  if (!patternsIn.empty() && static_cast<int>(patternsIn.size()) != nBlocks)
    throw std::invalid_argument("interval assignment: one pattern per block expected");
  std::vector<BlockPattern> patterns;
  std::vector<int> variableBase(nBlocks, -1);
  int nCounts = nEdges;
  std::vector<char> edgeUsed(nEdges, 0);
  std::vector<double> edgeDomainSize(nEdges, 0.0);
  auto sizeOf = [](const std::vector<double>& sizes, int i) {
    return i >= 0 && i < static_cast<int>(sizes.size()) && sizes[i] > 0 ? sizes[i] : 0.0;
  };
  for (int b = 0; b < nBlocks; ++b) {
    const Block& block = layout.blocks[b];
    const std::size_t ns = block.sides.size();
    if (ns < 2 || ns > 6 || block.corners.size() != ns) {
      std::ostringstream s;
      s << "interval assignment: block " << b << " has " << block.corners.size() << " corners and " << ns
        << " sides; only blocks of 2 to 6 sides can be meshed";
      throw std::invalid_argument(s.str());
    }
    patterns.push_back(patternsIn.empty() ? defaultPattern(static_cast<int>(ns)) : patternsIn[b]);
    if (patterns.back().corners != static_cast<int>(ns))
      throw std::invalid_argument("interval assignment: the pattern of block " + std::to_string(b) +
                                  " is for another number of corners");
    const double domainSize = sizeOf(options.domainSizes, block.domain);
    for (const BlockSide& side : block.sides) {
      if (side.edges.empty())
        throw std::invalid_argument("interval assignment: block " + std::to_string(b) + " has an empty side");
      for (int e : side.edges) {
        if (e < 0 || e >= nEdges)
          throw std::invalid_argument("interval assignment: block " + std::to_string(b) + " refers to a missing edge " +
                                      std::to_string(e));
        edgeUsed[e] = 1;
        if (domainSize > 0)
          edgeDomainSize[e] = edgeDomainSize[e] > 0 ? std::min(edgeDomainSize[e], domainSize) : domainSize;
      }
    }
    if (!patterns.back().variables.empty()) {
      variableBase[b] = nCounts;
      nCounts += static_cast<int>(patterns.back().variables.size());
    }
  }
  out.patternCounts.assign(nBlocks, {});

  std::vector<double> target(nCounts, 1.0);
  std::vector<int> minimum(nCounts, 1);
  for (int e = 0; e < nEdges; ++e) {
    if (!edgeUsed[e]) continue;
    minimum[e] = minimumSegments(layout.edges[e], options.maxTurnPerSegmentDeg);
    if (e < static_cast<int>(options.minimumSegments.size()))
      minimum[e] = std::max(minimum[e], options.minimumSegments[e]);
    if (onFixedCurve(layout, options.curveSegments, e)) minimum[e] = 1;
    const int curve = layout.edges[e].curve;
    double h = sizeOf(options.curveSizes, curve);
    if (h == 0) h = edgeDomainSize[e];
    if (h == 0) h = options.size;
    out.edgeSize[e] = h;
    out.edgeTarget[e] = layout.edges[e].length() / h;
    target[e] = out.edgeTarget[e];
  }
  // On a curve with a fixed count N the size is the curve's length over N, so that
  // N is shared among its edges by length.
  if (!options.curveSegments.empty()) {
    std::vector<double> curveLength(options.curveSegments.size(), 0.0);
    for (int e = 0; e < nEdges; ++e)
      if (edgeUsed[e] && onFixedCurve(layout, options.curveSegments, e))
        curveLength[layout.edges[e].curve] += layout.edges[e].length();
    for (int e = 0; e < nEdges; ++e) {
      if (!edgeUsed[e] || !onFixedCurve(layout, options.curveSegments, e)) continue;
      const int c = layout.edges[e].curve;
      out.edgeSize[e] = curveLength[c] / options.curveSegments[c];
      out.edgeTarget[e] = target[e] = layout.edges[e].length() / out.edgeSize[e];
    }
  }
  for (int e = 0; e < nEdges && e < static_cast<int>(options.edgeTargets.size()); ++e)
    if (edgeUsed[e] && options.edgeTargets[e] > 0) {
      out.edgeTarget[e] = target[e] = options.edgeTargets[e];
      out.edgeSize[e] = layout.edges[e].length() / target[e];
    }
  for (int b = 0; b < nBlocks; ++b) {
    if (variableBase[b] < 0) continue;
    const Block& block = layout.blocks[b];
    double h = sizeOf(options.domainSizes, block.domain);
    if (h == 0) h = options.size;
    const std::vector<double> t = patternTargets(layout, block, patterns[b], h);
    for (std::size_t v = 0; v < t.size(); ++v) target[variableBase[b] + v] = t[v];
  }

  // The rows of block b over the counts: sum_k a_k n_k = 0 each.
  auto blockRows = [&](int b) {
    const Block& block = layout.blocks[b];
    const BlockPattern& pat = patterns[b];
    std::vector<std::map<int, int>> rows;
    auto addTerms = [&](std::map<int, int>& a, const std::vector<PatternTerm>& terms, int sign) {
      for (const PatternTerm& t : terms) {
        if (t.blockSide >= 0)
          for (int e : block.sides[t.blockSide].edges) a[e] += sign;
        else
          a[variableBase[b] + t.variable] += sign;
      }
    };
    for (std::size_t v = 0; v < pat.variables.size(); ++v) {  // a split side = its two parts
      const PatternVariable& var = pat.variables[v];
      if (var.role != PatternVariableRole::SidePart || var.part != 0) continue;
      std::map<int, int> a;
      for (int e : block.sides[var.side].edges) a[e] += 1;
      for (std::size_t w = 0; w < pat.variables.size(); ++w)
        if (pat.variables[w].role == PatternVariableRole::SidePart && pat.variables[w].side == var.side)
          a[variableBase[b] + static_cast<int>(w)] -= 1;
      rows.push_back(std::move(a));
    }
    for (const PatternRow& row : pat.rows) {
      std::map<int, int> a;
      for (const auto& [term, coefficient] : row.terms) addTerms(a, {term}, coefficient);
      rows.push_back(std::move(a));
    }
    for (const PatternPolygon& poly : pat.polygons) {
      const int n = static_cast<int>(poly.sides.size());
      if (poly.grid) {
        for (int pair = 0; pair < 2; ++pair) {
          std::map<int, int> a;
          addTerms(a, poly.sides[pair], 1);
          addTerms(a, poly.sides[pair + 2], -1);
          rows.push_back(std::move(a));
        }
      } else {
        for (int i = 0; i < n; ++i) {  // side i = spoke (i-1) + spoke (i+1)
          std::map<int, int> a;
          addTerms(a, poly.sides[i], 1);
          a[variableBase[b] + poly.spokes[(i + n - 1) % n]] -= 1;
          a[variableBase[b] + poly.spokes[(i + 1) % n]] -= 1;
          rows.push_back(std::move(a));
        }
      }
    }
    return rows;
  };

  // Presolve: opposite sides of one edge each are plain equalities; their edges form
  // the chords of the mesh and share one class variable.
  UnionFind same(nCounts);
  std::vector<std::pair<int, int>> presolved;  // (block, edge) of every equality merged
  for (int b = 0; b < nBlocks; ++b) {
    const Block& block = layout.blocks[b];
    if (patterns[b].kind != PatternKind::Grid) continue;
    for (int pair = 0; pair < 2; ++pair)
      if (block.sides[pair].edges.size() == 1 && block.sides[pair + 2].edges.size() == 1) {
        same.unite(block.sides[pair].edges[0], block.sides[pair + 2].edges[0]);
        presolved.push_back({b, block.sides[pair].edges[0]});
      }
  }
  std::vector<int> classOf(nCounts, -1);
  std::vector<ClassVariable> classes;
  {
    std::map<int, int> classOfRoot;
    for (int k = 0; k < nCounts; ++k) {
      if (k < nEdges && !edgeUsed[k]) continue;
      auto [it, fresh] = classOfRoot.emplace(same.find(k), static_cast<int>(classes.size()));
      if (fresh) classes.emplace_back();
      classOf[k] = it->second;
      classes[it->second].targets.push_back(target[k]);
      classes[it->second].minimum = std::max(classes[it->second].minimum, minimum[k]);
      if (k < nEdges && k < static_cast<int>(options.fixedSegments.size()) && options.fixedSegments[k] > 0) {
        const int f = options.fixedSegments[k];
        classes[it->second].minimum = std::max(classes[it->second].minimum, f);
        classes[it->second].maximum = std::min(classes[it->second].maximum, f);
      }
    }
  }
  for (std::size_t c = 0; c < classes.size(); ++c)
    if (classes[c].minimum > classes[c].maximum) {
      std::ostringstream m;
      m << "interval assignment: edges with fixed segment counts";
      for (int e = 0; e < nEdges; ++e)
        if (classOf[e] == static_cast<int>(c) && e < static_cast<int>(options.fixedSegments.size()) &&
            options.fixedSegments[e] > 0)
          m << " " << e << " (" << options.fixedSegments[e] << ")";
      m << " are tied by opposite block sides (or the turn bound asks for " << classes[c].minimum
        << "): they cannot all keep their counts";
      std::vector<int> blocks;  // the grid blocks whose opposite sides tie them
      for (auto [b, e] : presolved)
        if (classOf[e] == static_cast<int>(c) && std::find(blocks.begin(), blocks.end(), b) == blocks.end())
          blocks.push_back(b);
      std::sort(blocks.begin(), blocks.end());
      throw IntervalInfeasible(m.str(), blocks);
    }
  for (ClassVariable& c : classes) c.build();
  const int nClasses = static_cast<int>(classes.size());

  // The remaining constraints, over the classes: sum_c a_c n_c = 0 per row.
  struct Row {
    int block;                 // the block whose row it is; -1 - c: the fixed count of curve c
    std::map<int, int> a;      // class -> coefficient, zeros removed
    std::vector<int> touched;  // every class of the row, cancelled ones too
    int constant = 0;          // sum_c a_c n_c = constant
  };
  std::vector<Row> rows;
  auto addRow = [&](int b, const std::map<int, int>& countCoefficients, int constant = 0) {
    Row r{b, {}, {}, constant};
    for (auto [k, a] : countCoefficients) {
      r.a[classOf[k]] += a;
      r.touched.push_back(classOf[k]);
    }
    for (auto it = r.a.begin(); it != r.a.end();) it = it->second == 0 ? r.a.erase(it) : std::next(it);
    if (!r.a.empty()) rows.push_back(std::move(r));
  };
  for (int b = 0; b < nBlocks; ++b)
    for (const auto& a : blockRows(b)) addRow(b, a);
  // A curve's fixed count: the sum over its edges (each once, also an interface's).
  std::vector<std::map<int, int>> curveRows(options.curveSegments.size());
  for (int e = 0; e < nEdges; ++e)
    if (edgeUsed[e] && onFixedCurve(layout, options.curveSegments, e)) curveRows[layout.edges[e].curve][e] += 1;
  for (std::size_t c = 0; c < curveRows.size(); ++c)
    if (!curveRows[c].empty()) addRow(-1 - static_cast<int>(c), curveRows[c], options.curveSegments[c]);

  // Connected components of the classes through the rows: independent programs.
  UnionFind uf(std::max(1, nClasses));
  for (const Row& r : rows)
    for (auto [c, a] : r.a) uf.unite(c, r.a.begin()->first);
  std::map<int, ComponentProgram> programs;
  for (int c = 0; c < nClasses; ++c) programs[uf.find(c)].counts.push_back(c);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    ComponentProgram& p = programs[uf.find(rows[r].a.begin()->first)];
    p.rowBlock.push_back(rows[r].block);
    if (rows[r].block >= 0 && std::find(p.blocks.begin(), p.blocks.end(), rows[r].block) == p.blocks.end())
      p.blocks.push_back(rows[r].block);
  }
  for (auto& entry : programs) {
    auto& p = entry.second;
    LinearProgram& lp = p.lp;
    for (int c : p.counts) {
      ClassVariable& cv = classes[c];
      cv.column = lp.columns;
      for (const Piece& piece : cv.pieces) {
        lp.cost.push_back(piece.slope);
        lp.lower.push_back(0.0);
        lp.upper.push_back(piece.width);
      }
      lp.columns += static_cast<int>(cv.pieces.size());
    }
  }
  for (const Row& r : rows) {
    ComponentProgram& p = programs[uf.find(r.a.begin()->first)];
    std::vector<std::pair<int, double>> row;
    double rhs = r.constant;
    for (auto [c, a] : r.a) {
      const ClassVariable& cv = classes[c];
      for (std::size_t j = 0; j < cv.pieces.size(); ++j)
        row.push_back({cv.column + static_cast<int>(j), static_cast<double>(a * cv.pieces[j].sign)});
      rhs -= a * cv.base;
    }
    p.lp.rows.push_back(std::move(row));
    p.lp.sense.push_back(RowSense::Equal);
    p.lp.rhs.push_back(rhs);
  }

  out.components = static_cast<int>(programs.size());
  std::vector<int> classValueOf(nClasses, 1);
  for (auto& [root, p] : programs) {
    const int nc = static_cast<int>(p.counts.size());
    if (p.lp.rows.empty()) {  // an unconstrained chord: the integer nearest its optimum
      for (int c : p.counts) {
        const ClassVariable& cv = classes[c];
        // Never below the class minimum (the turn bound): base >= minimum, and the
        // candidates start there (this once started from 1 and kept it).
        int best = cv.base;
        for (int n = std::max(cv.minimum, cv.base - 1); n <= std::min(cv.maximum, cv.base + 2); ++n)
          if (cv.cost(n) < cv.cost(best)) best = n;
        classValueOf[c] = best;
      }
      continue;
    }
    Bounds rootBounds{p.lp.lower, p.lp.upper};
    for (int c : p.counts)  // fixed counts: n <= maximum (n >= minimum is built in)
      if (classes[c].maximum < std::numeric_limits<int>::max())
        branch(classes[c], classes[c].maximum, true, rootBounds);
    std::vector<Bounds> stack{rootBounds};
    double incumbent = LinearProgram::infinity;
    std::vector<int> best;
    int nodes = 0;
    bool truncated = false;
    LinearProgram lp = p.lp;
    while (!stack.empty()) {
      if (nodes >= options.maxBranchNodes) {
        truncated = true;
        break;
      }
      Bounds node = std::move(stack.back());
      stack.pop_back();
      lp.lower = node.lower;
      lp.upper = node.upper;
      const LpResult r = solveLinearProgram(lp);
      ++nodes;
      if (r.status == LpStatus::IterationLimit)
        throw std::runtime_error("interval assignment: the LP relaxation did not converge for blocks " +
                                 blockList(layout, p.blocks));
      if (r.status != LpStatus::Optimal) {
        continue;
      }
      if (r.objective >= incumbent - 1e-9) continue;
      int worst = -1;
      double worstFrac = 1e-6, worstValue = 0;
      for (int i = 0; i < nc; ++i) {
        const double v = classValue(classes[p.counts[i]], r.x);
        const double frac = std::abs(v - std::round(v));
        if (frac > worstFrac) {
          worstFrac = frac;
          worst = i;
          worstValue = v;
        }
      }
      if (worst < 0) {
        incumbent = r.objective;
        best.resize(nc);
        for (int i = 0; i < nc; ++i) best[i] = static_cast<int>(std::lround(classValue(classes[p.counts[i]], r.x)));
        continue;
      }
      const ClassVariable& c = classes[p.counts[worst]];
      const int fl = static_cast<int>(std::floor(worstValue));
      Bounds down = node, up = node;
      branch(c, fl, true, down);
      branch(c, fl + 1, false, up);
      // Depth first, the nearer side explored first (pushed last).
      if (worstValue - fl < 0.5) {
        stack.push_back(std::move(up));
        stack.push_back(std::move(down));
      } else {
        stack.push_back(std::move(down));
        stack.push_back(std::move(up));
      }
    }
    out.branchNodes += nodes;
    if (best.empty()) {
      if (truncated)
        throw std::runtime_error("interval assignment: no balanced assignment found within " +
                                 std::to_string(options.maxBranchNodes) + " branch nodes for blocks " +
                                 blockList(layout, p.blocks));
      // Deletion filter: drop every block whose constraints are not needed for the
      // infeasibility, leaving a minimal conflicting set to name.
      std::vector<int> conflict = p.blocks;
      if (p.blocks.size() <= 200) {
        for (std::size_t i = 0; i < conflict.size();) {
          LinearProgram trial = p.lp;
          trial.rows.clear();
          trial.sense.clear();
          trial.rhs.clear();
          for (std::size_t r = 0; r < p.lp.rows.size(); ++r) {
            const int b = p.rowBlock[r];  // a curve's row (b < 0) stays: it is the user's
            if (b >= 0 && (b == conflict[i] || std::find(conflict.begin(), conflict.end(), b) == conflict.end()))
              continue;
            trial.rows.push_back(p.lp.rows[r]);
            trial.sense.push_back(p.lp.sense[r]);
            trial.rhs.push_back(p.lp.rhs[r]);
          }
          if (solveLinearProgram(trial).status == LpStatus::Infeasible)
            conflict.erase(conflict.begin() + static_cast<std::ptrdiff_t>(i));
          else
            ++i;
        }
      }
      // The blocks whose equalities the presolve merged into the classes involved.
      std::vector<char> involved(nClasses, 0);
      for (std::size_t r = 0; r < rows.size(); ++r) {
        const bool fixedCurveRow = rows[r].block < 0 && uf.find(rows[r].a.begin()->first) == root;
        if (fixedCurveRow || std::find(conflict.begin(), conflict.end(), rows[r].block) != conflict.end())
          for (int c : rows[r].touched) involved[c] = 1;
      }
      for (auto [b, e] : presolved)
        if (involved[classOf[e]] && std::find(conflict.begin(), conflict.end(), b) == conflict.end())
          conflict.push_back(b);
      std::sort(conflict.begin(), conflict.end());
      // Which kind of conflict it is: with a three-sided block its triangle
      // inequalities may be part of it; four-sided blocks alone conflict only when a
      // chain of opposite sides closes on itself with unequal ends (a ring of strips
      // closed through a T-junction: an edge would need 0 segments), a layout defect.
      bool threeSided = false;
      for (int b : conflict) threeSided |= patterns[b].kind != PatternKind::Grid;
      const std::string why =
          threeSided ? " (pattern blocks also need each side shorter than its neighbours' spokes together)"
                     : " (four-sided blocks only: a chain of opposite sides closes on itself with unequal ends, "
                       "e.g. a ring of blocks closed through a T-junction, so some edge would need 0 segments: a "
                       "layout defect)";
      std::set<int> fixedCurveIds;  // the curves whose counts are rows of this program
      for (int b : p.rowBlock)
        if (b < 0) fixedCurveIds.insert(-1 - b);
      std::ostringstream fixedCurves;
      for (int c : fixedCurveIds)
        fixedCurves << (fixedCurves.str().empty() ? "" : ", ") << "curve #" << c << " (" << options.curveSegments[c]
                    << ")";
      std::ostringstream near;
      near.precision(4);
      if (!conflict.empty() && !layout.blocks[conflict.front()].corners.empty()) {
        const Eigen::Vector2d& c = layout.nodes[layout.blocks[conflict.front()].corners.front()].point;
        near << ", near (" << c.x() << ", " << c.y() << ")";
      }
      throw IntervalInfeasible(
          "interval assignment: infeasible: block" + std::string(conflict.size() > 1 ? "s " : " ") +
              blockList(layout, conflict) +
              " cannot all have opposite sides of equal totals with every edge count >= 1" +
              (fixedCurves.str().empty() ? why : " and keep the segment counts asked for " + fixedCurves.str()) +
              near.str(),
          conflict);
    }
    if (truncated)
      out.warnings.push_back(
          "interval assignment: branch and bound stopped after " + std::to_string(options.maxBranchNodes) +
          " nodes; the assignment is balanced but may not be optimal for blocks " + blockList(layout, p.blocks));
    for (int i = 0; i < nc; ++i) classValueOf[p.counts[i]] = best[i];
  }

  std::vector<int> value(nCounts, 0);
  for (int k = 0; k < nCounts; ++k)
    if (classOf[k] >= 0) value[k] = classValueOf[classOf[k]];
  for (int e = 0; e < nEdges; ++e) out.edgeSegments[e] = edgeUsed[e] ? value[e] : 0;
  for (int b = 0; b < nBlocks; ++b) {
    if (variableBase[b] < 0) continue;
    for (std::size_t v = 0; v < patterns[b].variables.size(); ++v)
      out.patternCounts[b].push_back(value[variableBase[b] + v]);
    if (patterns[b].kind == PatternKind::Midpoint && patterns[b].corners == 3)
      for (int i = 0; i < 3; ++i) out.spokeSegments[b][i] = out.patternCounts[b][i];
  }
  out.objective = 0;
  for (int k = 0; k < nCounts; ++k)
    if (classOf[k] >= 0) out.objective += (value[k] - target[k]) * (value[k] - target[k]);

  // Check the result (a guard on the solver, never an unbalanced block).
  for (int b = 0; b < nBlocks; ++b) {
    bool ok = true;
    for (const auto& row : blockRows(b)) {
      long sum = 0;
      for (auto [k, a] : row) sum += static_cast<long>(a) * value[k];
      ok &= sum == 0;
    }
    for (int v : out.patternCounts[b]) ok &= v >= 1;
    if (!ok)
      throw std::runtime_error("interval assignment: internal error, block " + std::to_string(b) + " unbalanced");
  }
  for (std::size_t c = 0; c < curveRows.size(); ++c) {
    if (curveRows[c].empty()) continue;
    int sum = 0;
    for (auto [e, a] : curveRows[c]) sum += a * value[e];
    if (sum != options.curveSegments[c])
      throw std::runtime_error("interval assignment: internal error, curve #" + std::to_string(c) + " has " +
                               std::to_string(sum) + " segments, not " + std::to_string(options.curveSegments[c]));
  }
  for (int e = 0; e < nEdges; ++e) {
    if (!edgeUsed[e]) {
      out.warnings.push_back("interval assignment: edge " + std::to_string(e) + " belongs to no block; not meshed");
      continue;
    }
    if (out.edgeSegments[e] < 1) throw std::runtime_error("interval assignment: internal error, edge count < 1");
    const double t = out.edgeTarget[e];
    const double miss = std::abs(out.edgeSegments[e] - t);
    if (miss > 1 && miss > options.sizeTolerance * t && !onFixedCurve(layout, options.curveSegments, e)) {
      std::ostringstream s;
      s << "interval assignment: edge " << e;
      if (layout.edges[e].curve >= 0) s << " (curve " << layout.edges[e].curve << ")";
      s << " has " << out.edgeSegments[e] << " segments (size " << layout.edges[e].length() / out.edgeSegments[e]
        << ") for a target size " << out.edgeSize[e] << " (" << t << " segments): the blocks it bounds must balance";
      out.warnings.push_back(s.str());
    }
  }
  return out;
}

}  // namespace crossquad
