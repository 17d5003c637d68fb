// buildBlockLayout: the layout stage end to end, step by step (separatrices traced
// and prepared, then the graph assembled from the mesh's curves and the lines, then
// LayoutGraph::finish). The steps' own work is in prepare_separatrices.cpp and the
// layout_graph_*.cpp files; this file is the assembly.
#include "layout/build_block_layout.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <unordered_map>

#include "layout/layout_graph.hpp"
#include "layout/layout_tolerances.hpp"
#include "layout/local_size_field.hpp"
#include "layout/plane_geometry.hpp"
#include "layout/point_text.hpp"
#include "layout/prepare_separatrices.hpp"

namespace crossquad {

namespace {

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

/// The graph nodes at mesh vertices, one per vertex (made on first use; a corner
/// vertex is a BoundaryCorner whatever the caller asks for).
class VertexNodes {
 public:
  VertexNodes(const TriangleMesh& mesh, LayoutGraph& graph) : mesh_(mesh), graph_(graph) {}
  int at(int v, LayoutNodeKind kind) {
    auto it = node_.find(v);
    if (it != node_.end()) return it->second;
    const LayoutNodeKind k = mesh_.isCornerVertex(v) ? LayoutNodeKind::BoundaryCorner : kind;
    const int n = graph_.addNode(mesh_.point(v), k, 4, v);
    node_[v] = n;
    return n;
  }
  bool has(int v) const { return node_.count(v) > 0; }

 private:
  const TriangleMesh& mesh_;
  LayoutGraph& graph_;
  std::unordered_map<int, int> node_;
};

/// Cuts of mesh edges where lines end on or cross a curve: mesh edge -> cuts
/// (param along mesh.edge(e)).
using EdgeCuts = std::unordered_map<int, std::vector<LayoutGraph::Cut>>;

TraceOptions separatrixTraceOptions(const LayoutOptions& options, double h) {
  TraceOptions trace;
  trace.joint = options.mode == LayoutMode::Joint;
  trace.maxLength = options.maxSeparatrixLength;
  trace.stepFraction = options.stepFraction;
  trace.singularitySnap = options.singularitySnap * h;
  trace.cornerSnap = options.cornerSnap * h;
  trace.singularitySnapLocal = options.singularitySnap;
  trace.cornerSnapLocal = options.cornerSnap;
  trace.selfReturnGapLocal = options.selfReturnGap;
  return trace;
}

/// Repair lines: field lines through the background mesh, ending at the first curve
/// (interfaces too) or singularity; the graph cuts them at the first edge.
TraceOptions repairTraceOptions(const TraceOptions& trace, const TriangleMesh& mesh) {
  TraceOptions repairTrace = trace;
  repairTrace.joint = false;
  repairTrace.selfReturnGapLocal = 0;  // repair lines end where they first meet the graph
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  for (int v = 0; v < mesh.vertexCount(); ++v) {
    lo = lo.cwiseMin(mesh.point(v));
    hi = hi.cwiseMax(mesh.point(v));
  }
  repairTrace.maxLength = layout_tol::kRepairTraceLength * (hi - lo).norm();
  return repairTrace;
}

LayoutGraph::FaceOptions faceOptions(const LayoutOptions& options) {
  LayoutGraph::FaceOptions fo;
  fo.nodeMerge = options.nodeMerge;
  fo.sliverWidth = options.sliverWidth;
  fo.cornerAngle = plane::radians(options.cornerAngleDeg);
  fo.tangentReach = options.tangentReach;
  fo.maxRepairLines = options.maxRepairLines;
  fo.repairCandidates = options.repairCandidates;
  fo.maxRepairRounds = options.maxRepairRounds;
  fo.repairCornerAngle = plane::radians(options.repairCornerAngleDeg);
  return fo;
}

/// Nodes at the corners of the curves (constrained corner vertices) and at the
/// singularities: per singularity, its node.
std::vector<int> addCornerAndSingularityNodes(const TriangleMesh& mesh, const SingularityResult& sing,
                                              VertexNodes& vertexNodes, LayoutGraph& graph) {
  for (int v = 0; v < mesh.vertexCount(); ++v)
    if (mesh.isCornerVertex(v) && mesh.isConstrainedVertex(v)) vertexNodes.at(v, LayoutNodeKind::BoundaryCorner);
  std::vector<int> singularityNode(sing.singularities.size(), -1);
  for (std::size_t s = 0; s < sing.singularities.size(); ++s) {
    const FieldSingularity& fs = sing.singularities[s];
    singularityNode[s] = graph.addNode({fs.x, fs.y}, LayoutNodeKind::FieldSingularity, fs.valence, -1);
  }
  return singularityNode;
}

/// The traced separatrices as graph lines, with their end nodes and the cuts known
/// from the tracing (interface passages); their ends on curves go to `edgeCuts`. A
/// twin or a degenerate line is an empty Line (the indices stay the separatrices').
std::vector<LayoutGraph::Line> separatrixLines(const BlockLayoutDetails& details, const std::vector<bool>& twin,
                                               const std::vector<bool>& cutAtCrossing,
                                               const std::vector<int>& singularityNode, VertexNodes& vertexNodes,
                                               LayoutGraph& graph, EdgeCuts& edgeCuts,
                                               std::vector<LayoutDefect>& defects) {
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
      defects.push_back(
          {LayoutDefectKind::DegenerateSeparatrix,
           "separatrix from " + pointText(st.origin) + " is degenerate (" + traceEndName(tl.end) + "), dropped",
           st.origin, true});
      lines.push_back(LayoutGraph::Line{});
      continue;
    }
    line.startNode = st.source == SeparatrixSource::FieldSingularity
                         ? singularityNode[st.sourceIndex]
                         : vertexNodes.at(st.vertex, LayoutNodeKind::BoundaryCorner);
    const Eigen::Vector2d endPoint = tl.polyline.back();
    switch (tl.end) {
      case TraceEnd::Singularity: line.endNode = singularityNode[tl.endSingularity]; break;
      case TraceEnd::SelfReturn:  // ends on its own earlier part: a T-junction there
        line.endNode = graph.addNode(endPoint, LayoutNodeKind::Crossing, 4, -1);
        break;
      case TraceEnd::Corner: line.endNode = vertexNodes.at(tl.endVertex, LayoutNodeKind::BoundaryCorner); break;
      case TraceEnd::Boundary:
      case TraceEnd::Interface:
        if (tl.endVertex >= 0) {
          line.endNode = vertexNodes.at(tl.endVertex, LayoutNodeKind::BoundaryEnd);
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
        // Length / step bound or degenerate: a free end; pruned later as dangling.
        line.endNode = graph.addNode(endPoint, LayoutNodeKind::Crossing, 4, -1);
        defects.push_back({LayoutDefectKind::StoppedSeparatrix,
                           "separatrix from " + pointText(st.origin) + " stopped by the " + traceEndName(tl.end) +
                               " at " + pointText(endPoint),
                           endPoint, false});
        line.freeEnd = true;
        break;
    }
    for (const InterfacePassage& ip : tl.interfaces) {
      int node;
      if (ip.vertex >= 0) {
        node = vertexNodes.at(ip.vertex, LayoutNodeKind::InterfaceCrossing);
      } else {
        node = graph.addNode(tl.polyline[ip.pointIndex], LayoutNodeKind::InterfaceCrossing, 4, -1);
        edgeCuts[ip.edge].push_back({ip.param, node});
      }
      line.cuts.push_back({static_cast<double>(ip.pointIndex), node});
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

/// Boundary and interface chains from the constrained edges, split at corners, at
/// curve changes, at vertex nodes and at the cuts of the separatrix lines.
void addBoundaryChains(const TriangleMesh& mesh, const EdgeCuts& edgeCuts, VertexNodes& vertexNodes,
                       LayoutGraph& graph) {
  std::vector<std::vector<int>> adj(mesh.vertexCount());
  for (int e = 0; e < mesh.edgeCount(); ++e)
    if (mesh.isConstrainedEdge(e)) {
      adj[mesh.edge(e)[0]].push_back(e);
      adj[mesh.edge(e)[1]].push_back(e);
    }
  auto isBreak = [&](int v) {
    if (vertexNodes.has(v)) return true;
    if (adj[v].size() != 2) return !adj[v].empty();
    return mesh.edgeCurve(adj[v][0]) != mesh.edgeCurve(adj[v][1]);
  };
  std::vector<bool> visited(mesh.edgeCount(), false);
  // From a break vertex v0 along mesh edge e0 to the next break: graph edges.
  auto walk = [&](int v0, int e0) {
    int from = vertexNodes.at(v0, LayoutNodeKind::BoundaryEnd);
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
        std::sort(cuts.begin(), cuts.end(),
                  [&](const auto& x, const auto& y) { return forward ? x.param < y.param : x.param > y.param; });
        for (const auto& c : cuts) {
          pts.push_back(graph.node(c.node).point);
          graph.addEdge(from, c.node, pts, curve, -1, left, right);
          from = c.node;
          pts = {graph.node(c.node).point};
        }
      }
      pts.push_back(mesh.point(w));
      if (isBreak(w)) {
        graph.addEdge(from, vertexNodes.at(w, LayoutNodeKind::BoundaryEnd), pts, curve, -1, left, right);
        return;
      }
      int nextE = -1;
      for (int f : adj[w])
        if (f != e && !visited[f]) nextE = f;
      if (nextE < 0) {  // closed the loop without a break: cannot happen (v0 is a break)
        graph.addEdge(from, vertexNodes.at(w, LayoutNodeKind::BoundaryEnd), pts, curve, -1, left, right);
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
      vertexNodes.at(v, LayoutNodeKind::BoundaryEnd);
      walk(v, e);
    }
}

/// The separatrices of the finished layout: the traced ones (with their final end
/// nodes; a twin or degenerate one has none), then the repair lines.
void addSeparatrices(const BlockLayoutDetails& details, const std::vector<LayoutGraph::Line>& lines,
                     const std::vector<bool>& cutAtCrossing, const LayoutGraph& graph, BlockLayout& layout) {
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

  // 1. Separatrices (sections 3.2, 3.3): starts, tracing.
  const auto t0 = Clock::now();
  details.starts = computeSeparatrixStarts(mesh, field, sing, options.starts);
  const TraceOptions trace = separatrixTraceOptions(options, h);
  details.traced = traceAllSeparatrices(mesh, field, sing, details.starts, trace);
  const auto t1 = Clock::now();
  const LocalSizeField localSize(mesh);

  // 2. The lines made ready for the graph: start problems reported, twins and lines
  // into sharp tips dropped, limit cycles cut.
  std::vector<LayoutDefect> defects;
  reportStartProblems(details.starts, defects);
  std::vector<bool> twin = findTwinSeparatrices(details.starts, details.traced, h, defects);
  const std::vector<bool> intoTip = findLinesIntoSharpTips(mesh, details.starts, details.traced, defects);
  for (std::size_t li = 0; li < twin.size(); ++li) twin[li] = twin[li] || intoTip[li];  // both dropped
  const std::vector<bool> cutAtCrossing = cutLimitCycles(details.traced, localSize, defects);

  // 3. Nodes at mesh vertices (corners, line ends at vertices) and singularities.
  LayoutGraph graph(h);
  graph.setLocalSize([&localSize](const Eigen::Vector2d& p) { return localSize(p); });
  VertexNodes vertexNodes(mesh, graph);
  const std::vector<int> singularityNode = addCornerAndSingularityNodes(mesh, sing, vertexNodes, graph);

  // 4. Separatrix lines with their known cuts; cuts of mesh edges for the boundary.
  EdgeCuts edgeCuts;
  std::vector<LayoutGraph::Line> lines =
      separatrixLines(details, twin, cutAtCrossing, singularityNode, vertexNodes, graph, edgeCuts, defects);

  // 5. Boundary and interface chains, split at the nodes and cuts so far.
  addBoundaryChains(mesh, edgeCuts, vertexNodes, graph);

  // 6. Crossings between separatrices, then the separatrix edges.
  graph.addLineCrossings(lines);
  for (const auto& line : lines)
    if (line.points.size() >= 2) graph.addLine(line);

  // 7. Clean-up, repairs (field lines traced on demand), faces, blocks.
  const TraceOptions repairTrace = repairTraceOptions(trace, mesh);
  graph.setStreamline(
      [&](const Eigen::Vector2d& p, const Eigen::Vector2d& d, int domain) {
        TracedSeparatrix t = traceStreamline(mesh, field, sing, details.starts, p, d, domain, -1, repairTrace);
        return t.polyline;
      },
      static_cast<int>(details.traced.lines.size()));
  BlockLayout layout = graph.finish(faceOptions(options), defects);
  addSeparatrices(details, lines, cutAtCrossing, graph, layout);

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
