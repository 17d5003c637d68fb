#include "layout/build_block_layout.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <unordered_map>
#include <unordered_set>

#include "layout/layout_graph.hpp"

namespace crossquad {

double meanEdgeLength(const TriangleMesh& mesh) {
  double sum = 0;
  for (int e = 0; e < mesh.edgeCount(); ++e) sum += (mesh.point(mesh.edge(e)[0]) - mesh.point(mesh.edge(e)[1])).norm();
  return mesh.edgeCount() > 0 ? sum / mesh.edgeCount() : 1.0;
}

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

}  // namespace

BlockLayout buildBlockLayout(const TriangleMesh& mesh, const CrossFieldResult& fieldResult,
                             const SingularityResult& sing, const LayoutOptions& options,
                             BlockLayoutDetails* detailsOut) {
  using Clock = std::chrono::steady_clock;
  const Eigen::MatrixX2d& field = fieldResult.field;
  if (field.rows() != mesh.vertexCount()) throw std::invalid_argument("block layout: field size != vertex count");
  if (!field.allFinite()) throw std::invalid_argument("block layout: the field has NaN");
  BlockLayoutDetails details;
  const double h = meanEdgeLength(mesh);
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
  details.traced = traceAllSeparatrices(mesh, field, sing, details.starts, trace);
  const auto t1 = Clock::now();

  LayoutGraph graph(h);
  std::vector<LayoutDefect> defects;
  for (const auto& p : details.starts.problems) defects.push_back({p.what, p.where, false});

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
  fo.nodeMerge = options.nodeMerge * h;
  fo.sliverWidth = options.sliverWidth * h;
  fo.cornerAngle = options.cornerAngleDeg * 3.14159265358979323846 / 180;
  fo.tangentReach = options.tangentReach * h;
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
    layout.separatrices.push_back(std::move(s));
  }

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
  const auto t2 = Clock::now();
  details.secondsSeparatrices = std::chrono::duration<double>(t1 - t0).count();
  details.secondsLayout = std::chrono::duration<double>(t2 - t1).count();
  if (detailsOut) *detailsOut = std::move(details);
  return layout;
}

}  // namespace crossquad
