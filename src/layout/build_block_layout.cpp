#include "layout/build_block_layout.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "layout/layout_graph.hpp"
#include "layout/polyline_distance.hpp"

namespace crossquad {

namespace {

std::string pointText(const Eigen::Vector2d& p) {
  std::ostringstream s;
  s.precision(4);
  s << "(" << p.x() << ", " << p.y() << ")";
  return s.str();
}

/// The domains left and right of the mesh edge e run from a to b (-1: none).
std::pair<int, int> sideDomains(const TriangleMesh& mesh, int e, int a, int b) {
  int left = -1, right = -1;
  for (int t : mesh.edgeTriangles(e)) {
    if (t < 0) continue;
    const auto& tri = mesh.triangle(t);
    bool forward = false;
    for (int i = 0; i < 3; ++i)
      if (tri[i] == a && tri[(i + 1) % 3] == b) forward = true;
    (forward ? left : right) = mesh.triangleDomain(t);
  }
  return {left, right};
}

/// The local background edge length near a point: the mean length of the edges at
/// the nearest mesh vertex (a uniform grid of vertices; the aerofoil's mesh is
/// graded 100:1, so one global h cannot serve as the scale of every tolerance).
class LocalSizeField {
 public:
  explicit LocalSizeField(const TriangleMesh& mesh) : mesh_(mesh) {
    const int n = mesh.vertexCount();
    size_.assign(n, 0);
    std::vector<int> count(n, 0);
    for (int e = 0; e < mesh.edgeCount(); ++e) {
      const double l = (mesh.point(mesh.edge(e)[0]) - mesh.point(mesh.edge(e)[1])).norm();
      for (int v : mesh.edge(e)) {
        size_[v] += l;
        ++count[v];
      }
    }
    lo_ = Eigen::Vector2d(1e300, 1e300);
    Eigen::Vector2d hi(-1e300, -1e300);
    for (int v = 0; v < n; ++v) {
      if (count[v]) size_[v] /= count[v];
      lo_ = lo_.cwiseMin(mesh.point(v));
      hi = hi.cwiseMax(mesh.point(v));
    }
    const double area = std::max((hi.x() - lo_.x()) * (hi.y() - lo_.y()), 1e-300);
    cell_ = std::max(std::sqrt(area / std::max(n, 1)) * 2, 1e-12);
    nx_ = std::max(1, static_cast<int>((hi.x() - lo_.x()) / cell_) + 1);
    ny_ = std::max(1, static_cast<int>((hi.y() - lo_.y()) / cell_) + 1);
    grid_.resize(static_cast<std::size_t>(nx_) * ny_);
    for (int v = 0; v < n; ++v) grid_[index(mesh.point(v))].push_back(v);
  }
  double operator()(const Eigen::Vector2d& p) const {
    const int ci = std::clamp(static_cast<int>((p.x() - lo_.x()) / cell_), 0, nx_ - 1);
    const int cj = std::clamp(static_cast<int>((p.y() - lo_.y()) / cell_), 0, ny_ - 1);
    int best = -1;
    double bestD = 1e300;
    for (int r = 0; r < std::max(nx_, ny_); ++r) {
      for (int i = ci - r; i <= ci + r; ++i)
        for (int j = cj - r; j <= cj + r; ++j) {
          if (i < 0 || j < 0 || i >= nx_ || j >= ny_) continue;
          if (std::max(std::abs(i - ci), std::abs(j - cj)) != r) continue;
          for (int v : grid_[static_cast<std::size_t>(i) * ny_ + j]) {
            const double d = (mesh_.point(v) - p).squaredNorm();
            if (d < bestD) {
              bestD = d;
              best = v;
            }
          }
        }
      // A vertex found within ring r is the nearest once the rings beyond it are farther.
      if (best >= 0 && std::sqrt(bestD) <= r * cell_) break;
    }
    return best >= 0 && size_[best] > 0 ? size_[best] : 1.0;
  }

 private:
  std::size_t index(const Eigen::Vector2d& p) const {
    const int i = std::clamp(static_cast<int>((p.x() - lo_.x()) / cell_), 0, nx_ - 1);
    const int j = std::clamp(static_cast<int>((p.y() - lo_.y()) / cell_), 0, ny_ - 1);
    return static_cast<std::size_t>(i) * ny_ + j;
  }
  const TriangleMesh& mesh_;
  std::vector<double> size_;
  Eigen::Vector2d lo_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::vector<int>> grid_;
};

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The first point (by arc length, beyond `skip`) where `line` crosses one of
/// `others` or its own part more than `selfGap` of arc length back: the index of the
/// segment and the point; -1 when none.
int firstCrossing(const std::vector<Eigen::Vector2d>& line, const std::vector<const std::vector<Eigen::Vector2d>*>& others,
                  double skip, double selfGap, Eigen::Vector2d& point) {
  // Bounding boxes of chunks of 16 segments prune the test.
  struct Chunk {
    const std::vector<Eigen::Vector2d>* poly;
    std::size_t first, last;
    Eigen::Vector2d lo, hi;
    bool self;
  };
  std::vector<Chunk> chunks;
  auto addChunks = [&](const std::vector<Eigen::Vector2d>* poly, bool self) {
    for (std::size_t i = 0; i + 1 < poly->size(); i += 16) {
      Chunk c{poly, i, std::min(i + 16, poly->size() - 1), (*poly)[i], (*poly)[i], self};
      for (std::size_t k = c.first; k <= c.last; ++k) {
        c.lo = c.lo.cwiseMin((*poly)[k]);
        c.hi = c.hi.cwiseMax((*poly)[k]);
      }
      chunks.push_back(c);
    }
  };
  for (const auto* o : others) addChunks(o, false);
  addChunks(&line, true);
  std::vector<double> arc(line.size(), 0);
  for (std::size_t i = 1; i < line.size(); ++i) arc[i] = arc[i - 1] + (line[i] - line[i - 1]).norm();
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    if (arc[i + 1] <= skip) continue;
    const Eigen::Vector2d a0 = line[i], r = line[i + 1] - a0;
    const Eigen::Vector2d lo = a0.cwiseMin(line[i + 1]), hi = a0.cwiseMax(line[i + 1]);
    double bestT = 2;
    for (const Chunk& c : chunks) {
      if ((c.lo.array() > hi.array()).any() || (c.hi.array() < lo.array()).any()) continue;
      for (std::size_t k = c.first; k < c.last; ++k) {
        if (c.self && (k + 2 > i || arc[i] - arc[k + 1] < selfGap)) continue;
        const Eigen::Vector2d b0 = (*c.poly)[k], sv = (*c.poly)[k + 1] - b0;
        const double den = cross2(r, sv);
        if (std::abs(den) <= 1e-12 * r.norm() * sv.norm()) continue;
        const double t = cross2(b0 - a0, sv) / den, u = cross2(b0 - a0, r) / den;
        if (t < 0 || t > 1 || u < 0 || u > 1) continue;
        if (arc[i] + t * r.norm() <= skip) continue;
        bestT = std::min(bestT, t);
      }
    }
    if (bestT <= 1) {
      point = a0 + bestT * r;
      return static_cast<int>(i);
    }
  }
  return -1;
}

}  // namespace

BlockLayout buildBlockLayout(const TriangleMesh& mesh, const CrossFieldResult& fieldResult,
                             const SingularityResult& sing, const LayoutOptions& options,
                             BlockLayoutDetails* detailsOut) {
  using Clock = std::chrono::steady_clock;
  const Eigen::MatrixX2d& field = fieldResult.field;
  if (field.rows() != mesh.vertexCount()) throw std::invalid_argument("block layout: field size != vertex count");
  if (!field.allFinite()) throw std::invalid_argument("block layout: the field has NaN");
  BlockLayoutDetails details;
  const double h = mesh.edgeCount() > 0 ? mesh.meanEdgeLength() : 1.0;
  details.h = h;

  // 1. Separatrices (sections 3.2, 3.3).
  const auto t0 = Clock::now();
  details.starts = computeSeparatrixStarts(mesh, field, sing, options.starts);
  TraceOptions trace;
  trace.joint = options.mode == LayoutMode::Joint;
  trace.maxLength = options.maxSeparatrixLength;
  trace.stepFraction = options.stepFraction;
  trace.singularitySnap = options.singularitySnap * h;
  trace.cornerSnap = options.cornerSnap * h;
  trace.singularitySnapLocal = options.singularitySnap;
  trace.cornerSnapLocal = options.cornerSnap;
  details.traced = traceAllSeparatrices(mesh, field, sing, details.starts, trace);
  const auto t1 = Clock::now();
  const LocalSizeField localSize(mesh);

  LayoutGraph graph(h);
  graph.setLocalSize([&localSize](const Eigen::Vector2d& p) { return localSize(p); });
  std::vector<LayoutDefect> defects;
  // A singularity with fewer or more exits than its valence still gets the lines it
  // has: the faces around it then have other corner counts, which their patterns take.
  for (const auto& p : details.starts.problems) defects.push_back({p.what + ": traced with the exits found", p.where, true});

  // Lines stopped by the length or step bound (limit cycles: gear12's lines wind
  // round the rim for ever) are cut where they first cross another line or their
  // own earlier part, beyond one local h from their start: they end there as a
  // T-junction, as in a motorcycle graph. The others come first, so a cut line
  // never ends on a piece of line that is cut away later.
  std::vector<bool> cutAtCrossing(details.traced.lines.size(), false);
  // Twins: a separatrix joining singularities A and B traced from both ends (the
  // way back was not recognised at the far end) gives two lines a few h apart and a
  // thin lens between them; the later one is dropped when no point of it is farther
  // from the earlier one than a quarter of its length (two genuinely different
  // connections, round a hole, are much farther apart).
  std::vector<bool> twin(details.traced.lines.size(), false);
  {
    for (std::size_t li = 0; li < details.traced.lines.size(); ++li) {
      const TracedSeparatrix& a = details.traced.lines[li];
      const SeparatrixStart& sa = details.starts.starts[a.start];
      if (a.end != TraceEnd::Singularity || sa.source != SeparatrixSource::FieldSingularity) continue;
      for (std::size_t lj = 0; lj < li; ++lj) {
        const TracedSeparatrix& b = details.traced.lines[lj];
        const SeparatrixStart& sb = details.starts.starts[b.start];
        if (twin[lj] || b.end != TraceEnd::Singularity || sb.source != SeparatrixSource::FieldSingularity) continue;
        const bool same = (sb.sourceIndex == a.endSingularity && b.endSingularity == sa.sourceIndex) ||
                          (sb.sourceIndex == sa.sourceIndex && b.endSingularity == a.endSingularity);
        if (!same || a.endSingularity == sa.sourceIndex) continue;
        const double far = polylineDistance(a.polyline, b.polyline);
        if (far < 0.25 * a.length) {
          twin[li] = true;
          defects.push_back({"separatrix from " + pointText(sa.origin) + " to " + pointText(a.polyline.back()) +
                                 " is the twin of an earlier one (at most " + std::to_string(far / h) +
                                 " h away): dropped",
                             a.polyline[a.polyline.size() / 2], true});
          break;
        }
      }
    }
  }
  {
    std::vector<const std::vector<Eigen::Vector2d>*> finalLines;
    std::vector<int> bounded;
    for (std::size_t li = 0; li < details.traced.lines.size(); ++li) {
      const TraceEnd e = details.traced.lines[li].end;
      if (e == TraceEnd::LengthBound || e == TraceEnd::StepBound) bounded.push_back(static_cast<int>(li));
      else finalLines.push_back(&details.traced.lines[li].polyline);
    }
    for (int li : bounded) {
      TracedSeparatrix& tl = details.traced.lines[li];
      if (tl.polyline.size() < 3) continue;
      const double local = localSize(tl.polyline.front());
      Eigen::Vector2d x;
      const int seg = firstCrossing(tl.polyline, finalLines, local, 2 * local, x);
      if (seg < 0) continue;
      defects.push_back({"separatrix from " + pointText(tl.polyline.front()) + " stopped by the " + traceEndName(tl.end) +
                             " (a limit cycle): cut where it first crosses a line, at " + pointText(x),
                         x, true});
      tl.polyline.resize(seg + 1);
      tl.polyline.push_back(x);
      tl.segmentDomain.resize(seg + 1);
      double len = 0;
      for (std::size_t k = 1; k < tl.polyline.size(); ++k) len += (tl.polyline[k] - tl.polyline[k - 1]).norm();
      tl.length = len;
      cutAtCrossing[li] = true;
      finalLines.push_back(&tl.polyline);
    }
  }

  // 2. Nodes at mesh vertices (corners, line ends at vertices) and singularities.
  std::unordered_map<int, int> vertexNode;
  auto nodeAtVertex = [&](int v, LayoutNodeKind kind) {
    auto it = vertexNode.find(v);
    if (it != vertexNode.end()) return it->second;
    const LayoutNodeKind k = mesh.isCornerVertex(v) ? LayoutNodeKind::BoundaryCorner : kind;
    const int n = graph.addNode(mesh.point(v), k, 4, v);
    vertexNode[v] = n;
    return n;
  };
  for (int v = 0; v < mesh.vertexCount(); ++v)
    if (mesh.isCornerVertex(v) && mesh.isConstrainedVertex(v)) nodeAtVertex(v, LayoutNodeKind::BoundaryCorner);
  std::vector<int> singularityNode(sing.singularities.size(), -1);
  for (std::size_t s = 0; s < sing.singularities.size(); ++s) {
    const FieldSingularity& fs = sing.singularities[s];
    singularityNode[s] = graph.addNode({fs.x, fs.y}, LayoutNodeKind::FieldSingularity, fs.valence, -1);
  }

  // 3. Separatrix lines with their known cuts; cuts of mesh edges for the boundary.
  std::unordered_map<int, std::vector<LayoutGraph::Cut>> edgeCuts;  // mesh edge -> cuts (param along edge(e))
  std::vector<LayoutGraph::Line> lines;
  for (std::size_t li = 0; li < details.traced.lines.size(); ++li) {
    const TracedSeparatrix& tl = details.traced.lines[li];
    const SeparatrixStart& st = details.starts.starts[tl.start];
    LayoutGraph::Line line;
    line.points = tl.polyline;
    line.segmentDomain = tl.segmentDomain;
    line.separatrix = static_cast<int>(li);
    if (twin[li]) {
      lines.push_back(LayoutGraph::Line{});
      continue;
    }
    if (line.points.size() < 2 || line.segmentDomain.size() + 1 != line.points.size()) {
      defects.push_back({"separatrix from " + pointText(st.origin) + " is degenerate (" + traceEndName(tl.end) + "), dropped",
                         st.origin, true});
      lines.push_back(LayoutGraph::Line{});
      continue;
    }
    line.startNode = st.source == SeparatrixSource::FieldSingularity ? singularityNode[st.sourceIndex]
                                                                      : nodeAtVertex(st.vertex, LayoutNodeKind::BoundaryCorner);
    const Eigen::Vector2d endPoint = tl.polyline.back();
    switch (tl.end) {
      case TraceEnd::Singularity: line.endNode = singularityNode[tl.endSingularity]; break;
      case TraceEnd::Corner: line.endNode = nodeAtVertex(tl.endVertex, LayoutNodeKind::BoundaryCorner); break;
      case TraceEnd::Boundary:
      case TraceEnd::Interface:
        if (tl.endVertex >= 0) {
          line.endNode = nodeAtVertex(tl.endVertex, LayoutNodeKind::BoundaryEnd);
        } else {
          line.endNode = graph.addNode(endPoint, LayoutNodeKind::BoundaryEnd, 4, -1);
          edgeCuts[tl.endEdge].push_back({tl.endParam, line.endNode});
        }
        break;
      default:
        if (cutAtCrossing[li]) {  // ends on another line: a T-junction
          line.endNode = graph.addNode(endPoint, LayoutNodeKind::Crossing, 4, -1);
          break;
        }
        // Length / step bound or degenerate: a free end; pruned below as dangling.
        line.endNode = graph.addNode(endPoint, LayoutNodeKind::Crossing, 4, -1);
        defects.push_back({"separatrix from " + pointText(st.origin) + " stopped by the " + traceEndName(tl.end) +
                               " at " + pointText(endPoint),
                           endPoint, false});
        line.freeEnd = true;
        break;
    }
    for (const InterfacePassage& ip : tl.interfaces) {
      int node;
      if (ip.vertex >= 0) {
        node = nodeAtVertex(ip.vertex, LayoutNodeKind::InterfaceCrossing);
      } else {
        node = graph.addNode(tl.polyline[ip.pointIndex], LayoutNodeKind::InterfaceCrossing, 4, -1);
        edgeCuts[ip.edge].push_back({ip.param, node});
      }
      line.cuts.push_back({static_cast<double>(ip.pointIndex), node});
    }
    lines.push_back(std::move(line));
  }

  // 4. Boundary and interface chains from the constrained edges, split at corners,
  // at curve changes, at vertex nodes and at the cuts of step 3.
  {
    std::vector<std::vector<int>> adj(mesh.vertexCount());
    for (int e = 0; e < mesh.edgeCount(); ++e)
      if (mesh.isConstrainedEdge(e)) {
        adj[mesh.edge(e)[0]].push_back(e);
        adj[mesh.edge(e)[1]].push_back(e);
      }
    auto isBreak = [&](int v) {
      if (vertexNode.count(v)) return true;
      if (adj[v].size() != 2) return !adj[v].empty();
      return mesh.edgeCurve(adj[v][0]) != mesh.edgeCurve(adj[v][1]);
    };
    std::vector<bool> visited(mesh.edgeCount(), false);
    auto walk = [&](int v0, int e0) {
      int from = nodeAtVertex(v0, LayoutNodeKind::BoundaryEnd);
      std::vector<Eigen::Vector2d> pts{mesh.point(v0)};
      int v = v0, e = e0;
      const int curve = mesh.edgeCurve(e0);
      const int a0 = v0, b0 = mesh.edge(e0)[0] == v0 ? mesh.edge(e0)[1] : mesh.edge(e0)[0];
      const auto [left, right] = sideDomains(mesh, e0, a0, b0);
      for (int guard = 0; guard <= mesh.edgeCount(); ++guard) {
        visited[e] = true;
        const bool forward = mesh.edge(e)[0] == v;
        const int w = forward ? mesh.edge(e)[1] : mesh.edge(e)[0];
        auto it = edgeCuts.find(e);
        if (it != edgeCuts.end()) {
          std::vector<LayoutGraph::Cut> cuts = it->second;
          std::sort(cuts.begin(), cuts.end(), [&](const auto& x, const auto& y) {
            return forward ? x.param < y.param : x.param > y.param;
          });
          for (const auto& c : cuts) {
            pts.push_back(graph.node(c.node).point);
            graph.addEdge(from, c.node, pts, curve, -1, left, right);
            from = c.node;
            pts = {graph.node(c.node).point};
          }
        }
        pts.push_back(mesh.point(w));
        if (isBreak(w)) {
          graph.addEdge(from, nodeAtVertex(w, LayoutNodeKind::BoundaryEnd), pts, curve, -1, left, right);
          return;
        }
        int nextE = -1;
        for (int f : adj[w])
          if (f != e && !visited[f]) nextE = f;
        if (nextE < 0) {  // closed the loop without a break: cannot happen (v0 is a break)
          graph.addEdge(from, nodeAtVertex(w, LayoutNodeKind::BoundaryEnd), pts, curve, -1, left, right);
          return;
        }
        v = w;
        e = nextE;
      }
      throw std::runtime_error("block layout: boundary chain walk did not end");
    };
    for (int v = 0; v < mesh.vertexCount(); ++v)
      if (isBreak(v))
        for (int e : adj[v])
          if (!visited[e]) walk(v, e);
    // Closed curves without any break (a circle, a hole): anchored at their smallest vertex.
    for (int e = 0; e < mesh.edgeCount(); ++e)
      if (mesh.isConstrainedEdge(e) && !visited[e]) {
        const int v = mesh.edge(e)[0];
        nodeAtVertex(v, LayoutNodeKind::BoundaryEnd);
        walk(v, e);
      }
  }

  // 5. Crossings between separatrices, then the separatrix edges.
  graph.addLineCrossings(lines);
  for (const auto& line : lines)
    if (line.points.size() >= 2) graph.addLine(line);

  // 6. Clean-up, faces, blocks.
  LayoutGraph::FaceOptions fo;
  fo.nodeMerge = options.nodeMerge;
  fo.sliverWidth = options.sliverWidth;
  fo.cornerAngle = options.cornerAngleDeg * 3.14159265358979323846 / 180;
  fo.tangentReach = options.tangentReach;
  fo.maxRepairLines = options.maxRepairLines;
  fo.repairCandidates = options.repairCandidates;
  // Repair lines: field lines through the background mesh, ending at the first
  // curve (interfaces too) or singularity; the graph cuts them at the first edge.
  TraceOptions repairTrace = trace;
  repairTrace.joint = false;
  {
    Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
    for (int v = 0; v < mesh.vertexCount(); ++v) {
      lo = lo.cwiseMin(mesh.point(v));
      hi = hi.cwiseMax(mesh.point(v));
    }
    repairTrace.maxLength = 2 * (hi - lo).norm();
  }
  std::vector<TracedSeparatrix> repairTraces;
  graph.setStreamline(
      [&](const Eigen::Vector2d& p, const Eigen::Vector2d& d, int domain) {
        TracedSeparatrix t = traceStreamline(mesh, field, sing, details.starts, p, d, domain, -1, repairTrace);
        return t.polyline;
      },
      static_cast<int>(details.traced.lines.size()));
  fo.maxRepairRounds = options.maxRepairRounds;
  fo.repairCornerAngle = options.repairCornerAngleDeg * 3.14159265358979323846 / 180;
  BlockLayout layout = graph.finish(fo, defects);

  // Separatrices as traced, with their (final) end nodes.
  for (std::size_t li = 0; li < details.traced.lines.size(); ++li) {
    const TracedSeparatrix& tl = details.traced.lines[li];
    Separatrix s;
    s.polyline = tl.polyline;
    s.startNode = graph.finalNode(lines[li].startNode);
    s.endNode = graph.finalNode(lines[li].endNode);
    s.endReason = traceEndName(tl.end);
    if (tl.snapped) s.endReason += "-snapped";
    if (cutAtCrossing[li]) s.endReason += "-cut-at-crossing";
    layout.separatrices.push_back(std::move(s));
  }
  for (std::size_t k = 0; k < graph.repairLines().size(); ++k) {
    Separatrix s = graph.repairLines()[k];
    s.startNode = graph.finalNode(graph.repairEnds()[k].first);
    s.endNode = graph.finalNode(graph.repairEnds()[k].second);
    layout.separatrices.push_back(std::move(s));
  }

  measureBlocks(layout, details);
  const auto t2 = Clock::now();
  details.secondsSeparatrices = std::chrono::duration<double>(t1 - t0).count();
  details.secondsLayout = std::chrono::duration<double>(t2 - t1).count();
  if (detailsOut) *detailsOut = std::move(details);
  return layout;
}

void measureBlocks(const BlockLayout& layout, BlockLayoutDetails& details) {
  details.threeSided = 0;
  details.smallestBlockSide = 0;
  bool first = true;
  for (const Block& b : layout.blocks) {
    if (b.threeSided()) ++details.threeSided;
    for (const BlockSide& side : b.sides) {
      double len = 0;
      for (int e : side.edges) len += layout.edges[e].length();
      if (first || len < details.smallestBlockSide) details.smallestBlockSide = len;
      first = false;
    }
  }
}

}  // namespace crossquad
