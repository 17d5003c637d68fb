#include "quad/interval_assignment.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include "quad/bounded_simplex.hpp"

namespace crossquad {
namespace {

// A count variable n_k: a layout edge or a spoke of a three-sided block. Its cost
// g(n) = w * (piecewise-linear interpolation of |n - t| at the integers) is encoded
// over three LP columns, n = lo + u1 + u2 - d with
//   d  in [0, lo - 1]  slope w            (below lo)
//   u1 in [0, width1]  slope w (1 - 2 f)  (from lo to lo + 1, f = t - lo)
//   u2 in [0, inf)     slope w            (above lo + width1)
// lo = max(1, floor t); width1 = 1 when t >= 1, else 0 (then g has slope w from 1).
// The slopes increase, so an optimal LP point fills the pieces in order and the LP
// cost equals g(n); a bound on n maps to bounds on the pieces (branch()).
struct CountVariable {
  double target = 1, weight = 1;
  int lo = 1;
  double width1 = 1;
  double cost(int n) const { return weight * std::abs(n - target); }
};

struct Bounds {
  std::vector<double> lower, upper;
};

double countValue(const CountVariable& c, const std::vector<double>& x, int column) {
  return c.lo + x[column + 1] + x[column + 2] - x[column];
}

// Restrict count `c` (columns column..column+2) to n <= k (upperSide) or n >= k.
void branch(const CountVariable& c, int column, int k, bool upperSide, Bounds& b) {
  double& dLo = b.lower[column];
  double& dUp = b.upper[column];
  double& u1Lo = b.lower[column + 1];
  double& u1Up = b.upper[column + 1];
  double& u2Lo = b.lower[column + 2];
  double& u2Up = b.upper[column + 2];
  if (upperSide) {
    if (k >= c.lo + c.width1) {
      u2Up = std::min(u2Up, k - c.lo - c.width1);
    } else if (k >= c.lo) {
      u1Up = std::min(u1Up, static_cast<double>(k - c.lo));
      u2Up = 0;
    } else {
      u1Up = 0;
      u2Up = 0;
      dLo = std::max(dLo, static_cast<double>(c.lo - k));
    }
  } else {
    if (k <= c.lo) {
      dUp = std::min(dUp, static_cast<double>(c.lo - k));
    } else if (k <= c.lo + c.width1) {
      dUp = 0;
      u1Lo = std::max(u1Lo, static_cast<double>(k - c.lo));
    } else {
      dUp = 0;
      u1Lo = std::max(u1Lo, c.width1);
      u2Lo = std::max(u2Lo, k - c.lo - c.width1);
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
  std::vector<int> counts;  // count variable indices, column of counts[i] = 3 i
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

IntervalAssignment assignIntervals(const BlockLayout& layout, const IntervalAssignmentOptions& options) {
  if (!(options.size > 0) || !std::isfinite(options.size))
    throw std::invalid_argument("interval assignment: the size must be a positive number");
  const int nEdges = static_cast<int>(layout.edges.size());
  const int nBlocks = static_cast<int>(layout.blocks.size());
  IntervalAssignment out;
  out.edgeSegments.assign(nEdges, 0);
  out.edgeTarget.assign(nEdges, 0.0);
  out.edgeSize.assign(nEdges, options.size);
  out.spokeSegments.assign(nBlocks, {0, 0, 0});

  // Count variables: edges 0..nEdges-1, then three spokes per three-sided block.
  std::vector<int> spokeBase(nBlocks, -1);
  int nCounts = nEdges;
  std::vector<char> edgeUsed(nEdges, 0);
  std::vector<double> edgeDomainSize(nEdges, 0.0);
  auto sizeOf = [](const std::vector<double>& sizes, int i) {
    return i >= 0 && i < static_cast<int>(sizes.size()) && sizes[i] > 0 ? sizes[i] : 0.0;
  };
  for (int b = 0; b < nBlocks; ++b) {
    const Block& block = layout.blocks[b];
    const std::size_t ns = block.sides.size();
    if ((ns != 3 && ns != 4) || block.corners.size() != ns) {
      std::ostringstream s;
      s << "interval assignment: block " << b << " has " << block.corners.size() << " corners and " << ns
        << " sides; only 3- and 4-sided blocks can be meshed";
      throw std::invalid_argument(s.str());
    }
    const double domainSize = sizeOf(options.domainSizes, block.domain);
    for (const BlockSide& side : block.sides) {
      if (side.edges.empty())
        throw std::invalid_argument("interval assignment: block " + std::to_string(b) + " has an empty side");
      for (int e : side.edges) {
        if (e < 0 || e >= nEdges)
          throw std::invalid_argument("interval assignment: block " + std::to_string(b) +
                                      " refers to a missing edge " + std::to_string(e));
        edgeUsed[e] = 1;
        if (domainSize > 0)
          edgeDomainSize[e] = edgeDomainSize[e] > 0 ? std::min(edgeDomainSize[e], domainSize) : domainSize;
      }
    }
    if (ns == 3) {
      spokeBase[b] = nCounts;
      nCounts += 3;
    }
  }

  std::vector<CountVariable> counts(nCounts);
  auto setTarget = [&](int k, double target) {
    CountVariable& c = counts[k];
    c.target = target;
    c.weight = 1.0 / std::max(target, 1.0);
    c.lo = std::max(1, static_cast<int>(std::floor(target)));
    c.width1 = target >= 1 ? 1.0 : 0.0;
  };
  for (int e = 0; e < nEdges; ++e) {
    if (!edgeUsed[e]) continue;
    const int curve = layout.edges[e].curve;
    double h = sizeOf(options.curveSizes, curve);
    if (h == 0) h = edgeDomainSize[e];
    if (h == 0) h = options.size;
    out.edgeSize[e] = h;
    out.edgeTarget[e] = layout.edges[e].length() / h;
    setTarget(e, out.edgeTarget[e]);
  }
  for (int b = 0; b < nBlocks; ++b) {
    if (spokeBase[b] < 0) continue;
    const Block& block = layout.blocks[b];
    double h = sizeOf(options.domainSizes, block.domain);
    if (h == 0) h = options.size;
    std::array<Eigen::Vector2d, 3> mid;
    for (int i = 0; i < 3; ++i) mid[i] = sidePoint(layout, block.sides[i], 0.5);
    const Eigen::Vector2d centre = (mid[0] + mid[1] + mid[2]) / 3.0;
    for (int i = 0; i < 3; ++i) setTarget(spokeBase[b] + i, (centre - mid[i]).norm() / h);
  }

  // Connected components of the constraint graph.
  UnionFind uf(nCounts);
  for (int b = 0; b < nBlocks; ++b) {
    const Block& block = layout.blocks[b];
    const int first = block.sides[0].edges[0];
    for (const BlockSide& side : block.sides)
      for (int e : side.edges) uf.unite(e, first);
    if (spokeBase[b] >= 0)
      for (int i = 0; i < 3; ++i) uf.unite(spokeBase[b] + i, first);
  }
  std::map<int, ComponentProgram> programs;
  std::vector<int> columnOf(nCounts, -1);
  for (int k = 0; k < nCounts; ++k) {
    if (k < nEdges && !edgeUsed[k]) continue;
    ComponentProgram& p = programs[uf.find(k)];
    columnOf[k] = 3 * static_cast<int>(p.counts.size());
    p.counts.push_back(k);
  }
  for (int b = 0; b < nBlocks; ++b) programs[uf.find(layout.blocks[b].sides[0].edges[0])].blocks.push_back(b);

  for (auto& entry : programs) {
    // Not a structured binding: lambdas below capture p, which C++17 (clang) forbids.
    auto& p = entry.second;
    LinearProgram& lp = p.lp;
    lp.columns = 3 * static_cast<int>(p.counts.size());
    for (int k : p.counts) {
      const CountVariable& c = counts[k];
      lp.cost.insert(lp.cost.end(), {c.weight, c.weight * (1 - 2 * (c.target - c.lo)), c.weight});
      lp.lower.insert(lp.lower.end(), {0.0, 0.0, 0.0});
      lp.upper.insert(lp.upper.end(), {static_cast<double>(c.lo - 1), c.width1, LinearProgram::infinity});
    }
    // One equality row per constraint: sum_k a_k n_k = 0.
    auto addRow = [&](int b, const std::map<int, int>& coefficients) {
      std::vector<std::pair<int, double>> row;
      double rhs = 0;
      for (auto [k, a] : coefficients) {
        if (a == 0) continue;
        const int col = columnOf[k];
        row.push_back({col, -static_cast<double>(a)});
        row.push_back({col + 1, static_cast<double>(a)});
        row.push_back({col + 2, static_cast<double>(a)});
        rhs -= a * counts[k].lo;
      }
      if (row.empty()) return;
      lp.rows.push_back(std::move(row));
      lp.sense.push_back(RowSense::Equal);
      lp.rhs.push_back(rhs);
      p.rowBlock.push_back(b);
    };
    for (int b : p.blocks) {
      const Block& block = layout.blocks[b];
      if (block.sides.size() == 4) {
        for (int pair = 0; pair < 2; ++pair) {
          std::map<int, int> a;
          for (int e : block.sides[pair].edges) a[e] += 1;
          for (int e : block.sides[pair + 2].edges) a[e] -= 1;
          addRow(b, a);
        }
      } else {
        for (int i = 0; i < 3; ++i) {  // side i = spoke (i+1) + spoke (i+2)
          std::map<int, int> a;
          for (int e : block.sides[i].edges) a[e] += 1;
          a[spokeBase[b] + (i + 1) % 3] -= 1;
          a[spokeBase[b] + (i + 2) % 3] -= 1;
          addRow(b, a);
        }
      }
    }
  }

  out.components = static_cast<int>(programs.size());
  std::vector<int> value(nCounts, 0);
  for (auto& [root, p] : programs) {
    (void)root;
    const int nc = static_cast<int>(p.counts.size());
    Bounds rootBounds{p.lp.lower, p.lp.upper};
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
        const double v = countValue(counts[p.counts[i]], r.x, 3 * i);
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
        for (int i = 0; i < nc; ++i)
          best[i] = static_cast<int>(std::lround(countValue(counts[p.counts[i]], r.x, 3 * i)));
        continue;
      }
      const CountVariable& c = counts[p.counts[worst]];
      const int fl = static_cast<int>(std::floor(worstValue));
      Bounds down = node, up = node;
      branch(c, 3 * worst, fl, true, down);
      branch(c, 3 * worst, fl + 1, false, up);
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
            const int b = p.rowBlock[r];
            if (b == conflict[i] || std::find(conflict.begin(), conflict.end(), b) == conflict.end()) continue;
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
      throw std::runtime_error(
          "interval assignment: infeasible: block" + std::string(conflict.size() > 1 ? "s " : " ") +
          blockList(layout, conflict) +
          " cannot all have opposite sides of equal totals with every edge count >= 1"
          " (three-sided blocks also need each side shorter than the two others together)");
    }
    if (truncated)
      out.warnings.push_back("interval assignment: branch and bound stopped after " +
                             std::to_string(options.maxBranchNodes) +
                             " nodes; the assignment is balanced but may not be optimal for blocks " +
                             blockList(layout, p.blocks));
    for (int i = 0; i < nc; ++i) value[p.counts[i]] = best[i];
  }

  for (int e = 0; e < nEdges; ++e) out.edgeSegments[e] = edgeUsed[e] ? value[e] : 0;
  for (int b = 0; b < nBlocks; ++b)
    if (spokeBase[b] >= 0)
      for (int i = 0; i < 3; ++i) out.spokeSegments[b][i] = value[spokeBase[b] + i];
  out.objective = 0;
  for (int k = 0; k < nCounts; ++k)
    if (k >= nEdges || edgeUsed[k]) out.objective += counts[k].cost(value[k]);

  // Check the result (a guard on the solver, never an unbalanced block).
  for (int b = 0; b < nBlocks; ++b) {
    const std::vector<int> t = blockSideTotals(layout, b, out.edgeSegments);
    const auto& s = out.spokeSegments[b];
    const bool ok = t.size() == 4 ? (t[0] == t[2] && t[1] == t[3])
                                  : (t[0] == s[1] + s[2] && t[1] == s[2] + s[0] && t[2] == s[0] + s[1] &&
                                     s[0] >= 1 && s[1] >= 1 && s[2] >= 1);
    if (!ok) throw std::runtime_error("interval assignment: internal error, block " + std::to_string(b) + " unbalanced");
  }
  for (int e = 0; e < nEdges; ++e) {
    if (!edgeUsed[e]) {
      out.warnings.push_back("interval assignment: edge " + std::to_string(e) + " belongs to no block; not meshed");
      continue;
    }
    if (out.edgeSegments[e] < 1) throw std::runtime_error("interval assignment: internal error, edge count < 1");
    const double t = out.edgeTarget[e];
    const double miss = std::abs(out.edgeSegments[e] - t);
    if (miss > 1 && miss > options.sizeTolerance * t) {
      std::ostringstream s;
      s << "interval assignment: edge " << e;
      if (layout.edges[e].curve >= 0) s << " (curve " << layout.edges[e].curve << ")";
      s << " has " << out.edgeSegments[e] << " segments (size " << layout.edges[e].length() / out.edgeSegments[e]
        << ") for a target size " << out.edgeSize[e] << " (" << t
        << " segments): the blocks it bounds must balance";
      out.warnings.push_back(s.str());
    }
  }
  return out;
}

}  // namespace crossquad
