// The only file that knows Embind. Thin: typed arrays in (one bulk copy each),
// plain JS objects with typed arrays out (copied, never views into the heap), and
// every C++ exception turned into {ok: false, errorKind, error} so the module never
// aborts and stays usable after a failure (TOOLCHAIN.md section 3). The objects built
// here are declared in bindings/crossquad.d.mts, their one description;
// tests/js/core_shapes.test.ts holds every returned object to it, key by key.
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <exception>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "layout/layout_svg.hpp"
#include "mesh/mesh_summary.hpp"
#include "mesh/triangle_mesh.hpp"
#include "pipeline.hpp"
#include "quad/quad_quality.hpp"

using emscripten::val;

namespace {

template <typename T>
std::vector<T> arrayField(const val& object, const char* name) {
  const val field = object[name];
  if (field.isUndefined() || field.isNull()) return {};
  return emscripten::convertJSArrayToNumberVector<T>(field);
}

template <typename T>
val typedArray(const char* constructor, const std::vector<T>& data) {
  // new Float64Array(view) copies, so the result survives heap growth.
  return val::global(constructor).new_(emscripten::typed_memory_view(data.size(), data.data()));
}

crossquad::TriangleMeshInput meshInputFrom(const val& js) {
  crossquad::TriangleMeshInput in;
  in.positions = arrayField<double>(js, "positions");
  in.triangles = arrayField<std::uint32_t>(js, "triangles");
  in.triangleDomain = arrayField<std::int32_t>(js, "triangleDomain");
  in.constrainedEdges = arrayField<std::uint32_t>(js, "constrainedEdges");
  in.constrainedEdgeCurve = arrayField<std::int32_t>(js, "constrainedEdgeCurve");
  in.tangentVertex = arrayField<std::uint32_t>(js, "tangentVertex");
  in.tangentCurve = arrayField<std::int32_t>(js, "tangentCurve");
  in.tangentDirection = arrayField<double>(js, "tangentDirection");
  in.cornerVertices = arrayField<std::uint32_t>(js, "cornerVertices");
  in.domainCount = js["domainCount"].as<int>();
  in.curveCount = js["curveCount"].as<int>();
  return in;
}

/// input.mirrorAxes (optional): [{point: [x, y], direction: [x, y], curve, curveMirror}]
/// for a triangulation of the fundamental domain of a mirror-symmetric input.
std::vector<crossquad::MirrorAxis> mirrorAxesFrom(const val& js) {
  std::vector<crossquad::MirrorAxis> axes;
  const val list = js["mirrorAxes"];
  if (list.isUndefined() || list.isNull()) return axes;
  const int n = list["length"].as<int>();
  for (int k = 0; k < n; ++k) {
    const val a = list[k];
    crossquad::MirrorAxis axis;
    const std::vector<double> point = arrayField<double>(a, "point"), direction = arrayField<double>(a, "direction");
    if (point.size() != 2 || direction.size() != 2)
      throw std::invalid_argument("mirror axis " + std::to_string(k) + ": point and direction must be [x, y]");
    axis.point = {point[0], point[1]};
    axis.direction = {direction[0], direction[1]};
    axis.curve = a["curve"].as<int>();
    axis.curveMirror = arrayField<int>(a, "curveMirror");
    axes.push_back(std::move(axis));
  }
  return axes;
}

val meshInputObject(const crossquad::TriangleMeshInput& in) {
  val out = val::object();
  out.set("positions", typedArray("Float64Array", in.positions));
  out.set("triangles", typedArray("Uint32Array", in.triangles));
  out.set("triangleDomain", typedArray("Int32Array", in.triangleDomain));
  out.set("constrainedEdges", typedArray("Uint32Array", in.constrainedEdges));
  out.set("constrainedEdgeCurve", typedArray("Int32Array", in.constrainedEdgeCurve));
  out.set("tangentVertex", typedArray("Uint32Array", in.tangentVertex));
  out.set("tangentCurve", typedArray("Int32Array", in.tangentCurve));
  out.set("tangentDirection", typedArray("Float64Array", in.tangentDirection));
  out.set("cornerVertices", typedArray("Uint32Array", in.cornerVertices));
  out.set("domainCount", in.domainCount);
  out.set("curveCount", in.curveCount);
  return out;
}

val failure(const char* kind, const std::string& message) {
  val out = val::object();
  out.set("ok", false);
  out.set("errorKind", std::string(kind));
  out.set("error", message);
  return out;
}

template <typename F>
val guarded(F&& body) {
  try {
    return body();
  } catch (const std::invalid_argument& e) {
    return failure("input", e.what());
  } catch (const std::exception& e) {
    return failure("internal", e.what());
  } catch (...) {
    return failure("internal", "unknown C++ exception");
  }
}

val summaryObject(const crossquad::MeshSummary& s) {
  val out = val::object();
  out.set("vertices", s.vertices);
  out.set("triangles", s.triangles);
  out.set("edges", s.edges);
  out.set("constrainedEdges", s.constrainedEdges);
  out.set("interfaceEdges", s.interfaceEdges);
  out.set("constrainedVertices", s.constrainedVertices);
  out.set("loopsPerDomain", typedArray("Int32Array", s.loopsPerDomain));
  out.set("areaPerDomain", typedArray("Float64Array", s.areaPerDomain));
  out.set("minEdgeLength", s.minEdgeLength);
  out.set("maxEdgeLength", s.maxEdgeLength);
  out.set("minAngleDeg", s.minAngleDeg);
  out.set("maxAngleDeg", s.maxAngleDeg);
  out.set("obtuseOppositeConstrained", s.obtuseOppositeConstrained);
  out.set("narrowPassageEdges", s.narrowPassageEdges);
  out.set("narrowestPassage", s.narrowestPassage);
  out.set("narrowestPassageX", s.narrowestPassageAt.x());
  out.set("narrowestPassageY", s.narrowestPassageAt.y());
  return out;
}

/// Stage 1: build and check the P1 mesh with its adjacency; return its figures.
val analyzeTriangulation(val input) {
  return guarded([&] {
    const crossquad::TriangleMesh mesh(meshInputFrom(input));
    val out = val::object();
    out.set("ok", true);
    out.set("summary", summaryObject(crossquad::summarizeMesh(mesh)));
    return out;
  });
}

template <typename T>
T optionOr(const val& options, const char* name, T fallback) {
  if (options.isUndefined() || options.isNull()) return fallback;
  const val v = options[name];
  return (v.isUndefined() || v.isNull()) ? fallback : v.as<T>();
}

crossquad::Normalisation normalisationFrom(const std::string& name) {
  if (name == "newton") return crossquad::Normalisation::Newton;
  if (name == "paper-lagrange") return crossquad::Normalisation::PaperLagrange;
  if (name == "paper-tangent") return crossquad::Normalisation::PaperTangent;
  throw std::invalid_argument("field: unknown normalisation \"" + name +
                              "\" (newton, paper-lagrange or paper-tangent)");
}

val matrixRows(const Eigen::MatrixX2d& m) {
  std::vector<double> flat(2 * m.rows());
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    flat[2 * i] = m(i, 0);
    flat[2 * i + 1] = m(i, 1);
  }
  return typedArray("Float64Array", flat);
}

/// Polylines as one flat point array plus offsets: polyline i is points
/// offsets[i] .. offsets[i+1]-1 (in points, not numbers).
template <typename Range, typename GetPolyline>
void setPolylines(val& out, const char* pointsName, const char* offsetsName, const Range& items,
                  GetPolyline polylineOf) {
  std::vector<double> points;
  std::vector<std::uint32_t> offsets{0};
  for (const auto& item : items) {
    for (const Eigen::Vector2d& p : polylineOf(item)) {
      points.push_back(p.x());
      points.push_back(p.y());
    }
    offsets.push_back(static_cast<std::uint32_t>(points.size() / 2));
  }
  out.set(pointsName, typedArray("Float64Array", points));
  out.set(offsetsName, typedArray("Uint32Array", offsets));
}

const char* nodeKindName(crossquad::LayoutNodeKind k) {
  switch (k) {
    case crossquad::LayoutNodeKind::BoundaryCorner: return "boundary-corner";
    case crossquad::LayoutNodeKind::FieldSingularity: return "singularity";
    case crossquad::LayoutNodeKind::Crossing: return "crossing";
    case crossquad::LayoutNodeKind::BoundaryEnd: return "boundary-end";
    case crossquad::LayoutNodeKind::InterfaceCrossing: return "interface-crossing";
  }
  return "unknown";
}

val layoutObject(const crossquad::BlockLayout& layout, const crossquad::BlockLayoutDetails& details) {
  val out = val::object();
  out.set("ok", true);
  val nodes = val::array();
  for (const auto& n : layout.nodes) {
    val e = val::object();
    e.set("x", n.point.x());
    e.set("y", n.point.y());
    e.set("kind", std::string(nodeKindName(n.kind)));
    e.set("valence", n.valence);
    e.set("meshVertex", n.meshVertex);
    nodes.call<void>("push", e);
  }
  out.set("nodes", nodes);
  std::vector<std::int32_t> edgeFrom, edgeTo, edgeCurve, edgeSeparatrix;
  for (const auto& e : layout.edges) {
    edgeFrom.push_back(e.from);
    edgeTo.push_back(e.to);
    edgeCurve.push_back(e.curve);
    edgeSeparatrix.push_back(e.separatrix);
  }
  out.set("edgeFrom", typedArray("Int32Array", edgeFrom));
  out.set("edgeTo", typedArray("Int32Array", edgeTo));
  out.set("edgeCurve", typedArray("Int32Array", edgeCurve));
  out.set("edgeSeparatrix", typedArray("Int32Array", edgeSeparatrix));
  setPolylines(out, "edgePoints", "edgePointOffsets", layout.edges, [](const auto& e) { return e.polyline; });
  val blocks = val::array();
  for (const auto& b : layout.blocks) {
    val e = val::object();
    e.set("domain", b.domain);
    val corners = val::array();
    for (int c : b.corners) corners.call<void>("push", c);
    e.set("corners", corners);
    val sides = val::array();
    for (const auto& side : b.sides) {
      val sd = val::object();
      val edges = val::array(), reversed = val::array();
      for (int k : side.edges) edges.call<void>("push", k);
      for (bool r : side.reversed) reversed.call<void>("push", r);
      sd.set("edges", edges);
      sd.set("reversed", reversed);
      sides.call<void>("push", sd);
    }
    e.set("sides", sides);
    e.set("threeSided", b.threeSided());
    blocks.call<void>("push", e);
  }
  out.set("blocks", blocks);
  val separatrices = val::array();
  for (const auto& sx : layout.separatrices) {
    val e = val::object();
    e.set("startNode", sx.startNode);
    e.set("endNode", sx.endNode);
    e.set("endReason", sx.endReason);
    separatrices.call<void>("push", e);
  }
  out.set("separatrices", separatrices);
  setPolylines(out, "separatrixPoints", "separatrixPointOffsets", layout.separatrices,
               [](const auto& sx) { return sx.polyline; });
  val defects = val::array();
  for (const auto& d : layout.defects) {
    val e = val::object();
    e.set("kind", std::string(crossquad::layoutDefectKindName(d.kind)));
    e.set("what", d.what);
    e.set("x", d.where.x());
    e.set("y", d.where.y());
    e.set("repaired", d.repaired);
    defects.call<void>("push", e);
  }
  out.set("defects", defects);
  out.set("threeSided", details.threeSided);
  out.set("smallestBlockSide", details.smallestBlockSide);
  out.set("h", details.h);
  out.set("secondsSeparatrices", details.secondsSeparatrices);
  out.set("secondsLayout", details.secondsLayout);
  return out;
}

val statsObject(const crossquad::QualityStats& s) {
  val out = val::object();
  out.set("min", s.min);
  out.set("mean", s.mean);
  out.set("p5", s.p5);
  return out;
}

/// The figures of measureQuadQuality as the CoreQuadQuality object of crossquad.d.mts.
val qualityObject(const crossquad::QuadQuality& Q) {
  val quality = val::object();
  quality.set("quads", Q.quads);
  quality.set("triangles", Q.triangles);
  quality.set("vertices", Q.vertices);
  quality.set("boundaryVertices", Q.boundaryVertices);
  quality.set("irregularInterior", Q.irregularInterior);
  quality.set("inverted", Q.inverted);
  quality.set("conforming", Q.conforming);
  quality.set("nonConformingEdges", Q.nonConformingEdges);
  quality.set("minAngleDeg", statsObject(Q.minAngleDeg));
  quality.set("scaledJacobian", statsObject(Q.scaledJacobian));
  val domains = val::array();
  for (const auto& d : Q.domains) {
    val e = val::object();
    e.set("domain", d.domain);
    e.set("quads", d.quads);
    e.set("vertices", d.vertices);
    e.set("irregularInterior", d.irregularInterior);
    e.set("inverted", d.inverted);
    e.set("minAngleDeg", statsObject(d.minAngleDeg));
    e.set("scaledJacobian", statsObject(d.scaledJacobian));
    domains.call<void>("push", e);
  }
  quality.set("domains", domains);
  return quality;
}

/// The quality of any quad mesh, measured as the quad stage measures its own: the
/// boundary layers' strips (web/lib/boundary_layer/) join the method's mesh in
/// TypeScript and are measured here, so there is one definition of every figure.
/// input: {positions, quads, quadDomain, boundaryEdges (pairs that must bound one quad)}.
val measureQuadMesh(val input) {
  return guarded([&] {
    const std::vector<double> xy = arrayField<double>(input, "positions");
    const std::vector<std::uint32_t> q = arrayField<std::uint32_t>(input, "quads");
    const std::vector<std::int32_t> d = arrayField<std::int32_t>(input, "quadDomain");
    const std::vector<std::uint32_t> be = arrayField<std::uint32_t>(input, "boundaryEdges");
    std::vector<Eigen::Vector2d> vertices(xy.size() / 2);
    for (std::size_t i = 0; i < vertices.size(); ++i) vertices[i] = {xy[2 * i], xy[2 * i + 1]};
    std::vector<std::array<int, 4>> quads(q.size() / 4);
    for (std::size_t i = 0; i < quads.size(); ++i)
      for (int k = 0; k < 4; ++k) {
        if (q[4 * i + k] >= vertices.size())
          throw std::invalid_argument("measureQuadMesh: a quad's vertex index is out of range");
        quads[i][k] = static_cast<int>(q[4 * i + k]);
      }
    std::vector<std::array<int, 2>> boundary(be.size() / 2);
    for (std::size_t i = 0; i < boundary.size(); ++i)
      boundary[i] = {static_cast<int>(be[2 * i]), static_cast<int>(be[2 * i + 1])};
    const crossquad::QuadQuality Q =
        crossquad::measureQuadQuality(vertices, quads, std::vector<int>(d.begin(), d.end()), boundary);
    val out = val::object();
    out.set("ok", true);
    out.set("quality", qualityObject(Q));
    out.set("scaledJacobian", typedArray("Float64Array", Q.quadScaledJacobian));
    out.set("minAngleDeg", typedArray("Float64Array", Q.quadMinAngleDeg));
    out.set("valence", typedArray("Int32Array", std::vector<std::int32_t>(Q.valence.begin(), Q.valence.end())));
    return out;
  });
}

val quadMeshObject(const crossquad::QuadMesh& q) {
  val out = val::object();
  out.set("ok", true);
  std::vector<double> positions;
  positions.reserve(2 * q.vertices.size());
  for (const auto& v : q.vertices) {
    positions.push_back(v.x());
    positions.push_back(v.y());
  }
  std::vector<std::uint32_t> quads;
  quads.reserve(4 * q.quads.size());
  for (const auto& f : q.quads)
    for (int v : f) quads.push_back(static_cast<std::uint32_t>(v));
  std::vector<std::uint32_t> curveEdges;
  std::vector<std::int32_t> curveEdgeCurve;
  for (const auto& seg : q.curveSegments) {
    curveEdges.push_back(static_cast<std::uint32_t>(seg.vertices[0]));
    curveEdges.push_back(static_cast<std::uint32_t>(seg.vertices[1]));
    curveEdgeCurve.push_back(seg.curve);
  }
  out.set("positions", typedArray("Float64Array", positions));
  out.set("quads", typedArray("Uint32Array", quads));
  out.set("quadBlock", typedArray("Int32Array", std::vector<std::int32_t>(q.quadBlock.begin(), q.quadBlock.end())));
  out.set("quadDomain", typedArray("Int32Array", std::vector<std::int32_t>(q.quadDomain.begin(), q.quadDomain.end())));
  out.set("vertexCurve",
          typedArray("Int32Array", std::vector<std::int32_t>(q.vertexCurve.begin(), q.vertexCurve.end())));
  out.set("curveEdges", typedArray("Uint32Array", curveEdges));
  out.set("curveEdgeCurve", typedArray("Int32Array", curveEdgeCurve));
  out.set("scaledJacobian", typedArray("Float64Array", q.quality.quadScaledJacobian));
  out.set("minAngleDeg", typedArray("Float64Array", q.quality.quadMinAngleDeg));
  out.set("valence",
          typedArray("Int32Array", std::vector<std::int32_t>(q.quality.valence.begin(), q.quality.valence.end())));
  out.set("edgeSegments",
          typedArray("Int32Array", std::vector<std::int32_t>(q.edgeSegments.begin(), q.edgeSegments.end())));
  const val quality = qualityObject(q.quality);
  out.set("quality", quality);
  val blocks = val::array();
  for (const auto& b : q.blockGrids) {
    val e = val::object();
    e.set("block", b.block);
    e.set("domain", b.domain);
    e.set("threeSided", b.threeSided);
    e.set("pattern", std::string(patternKindName(b.pattern)));
    e.set("corners", b.corners);
    e.set("patternIrregular", b.patternIrregular);
    e.set("size0", b.size[0]);
    e.set("size1", b.size[1]);
    e.set("firstQuad", b.firstQuad);
    e.set("quads", b.quads);
    e.set("minScaledJacobianInterpolated", b.minScaledJacobianInterpolated);
    e.set("minScaledJacobian", b.minScaledJacobian);
    e.set("smoothed", b.smoothed);
    blocks.call<void>("push", e);
  }
  out.set("blockGrids", blocks);
  // The structured grids as flat arrays: grid g is block gridBlock[g], gridSize[2g] x
  // gridSize[2g+1] segments, its nodes gridNodes[gridNodeOffsets[g] ..].
  std::vector<std::int32_t> gridBlock, gridSize;
  std::vector<std::uint32_t> gridNodes, gridNodeOffsets{0};
  for (const auto& g : q.structuredGrids) {
    gridBlock.push_back(g.block);
    gridSize.push_back(g.M);
    gridSize.push_back(g.N);
    gridNodes.insert(gridNodes.end(), g.grid.begin(), g.grid.end());
    gridNodeOffsets.push_back(static_cast<std::uint32_t>(gridNodes.size()));
  }
  out.set("gridBlock", typedArray("Int32Array", gridBlock));
  out.set("gridSize", typedArray("Int32Array", gridSize));
  out.set("gridNodes", typedArray("Uint32Array", gridNodes));
  out.set("gridNodeOffsets", typedArray("Uint32Array", gridNodeOffsets));
  out.set("patternConversions", q.patternConversions);
  val warnings = val::array();
  for (const auto& w : q.warnings) warnings.call<void>("push", w);
  out.set("warnings", warnings);
  val t = val::object();
  t.set("intervals", q.timingsMs.intervals);
  t.set("discretise", q.timingsMs.discretise);
  t.set("interpolate", q.timingsMs.interpolate);
  t.set("smooth", q.timingsMs.smooth);
  t.set("smoothBlocks", q.timingsMs.smoothBlocks);
  t.set("smoothAcross", q.timingsMs.smoothAcross);
  t.set("smoothCorners", q.timingsMs.smoothCorners);
  t.set("smoothRepair", q.timingsMs.smoothRepair);
  t.set("quality", q.timingsMs.quality);
  t.set("total", q.timingsMs.total);
  out.set("timingsMs", t);
  return out;
}

/// One background mesh and the results of every stage run on it. Stage methods
/// return {ok: true, ...} or {ok: false, errorKind, error}; JS must delete() it.
class CoreSession {
 public:
  /// input: CoreMeshInput, with mirrorAxes for a fundamental domain (then the
  /// result's `mesh` is the unfolded full mesh).
  val load(val input) {
    return guarded([&] {
      const std::vector<crossquad::MirrorAxis> axes = mirrorAxesFrom(input);
      pipeline_ = std::make_unique<crossquad::Pipeline>(meshInputFrom(input), axes);
      val out = val::object();
      out.set("ok", true);
      out.set("summary", summaryObject(pipeline_->summary()));
      // Unfolded from a fundamental domain: the full mesh every later result refers to.
      if (!axes.empty()) out.set("mesh", meshInputObject(pipeline_->unfoldedMeshInput()));
      return out;
    });
  }

  /// options: {method, tolerance, maxIterations}; onIteration(info) may return false to cancel.
  val solveField(val options, val onIteration) {
    return guarded([&] {
      crossquad::CrossFieldOptions o;
      o.normalisation.method = normalisationFrom(optionOr<std::string>(options, "method", "newton"));
      o.normalisation.tolerance = optionOr<double>(options, "tolerance", o.normalisation.tolerance);
      const int maxIterations = optionOr<int>(options, "maxIterations", -1);
      if (maxIterations >= 0) o.normalisation.maxPaperIterations = o.normalisation.maxNewtonIterations = maxIterations;
      if (onIteration.typeOf().as<std::string>() == "function") {
        o.normalisation.onIteration = [&](const crossquad::IterationInfo& info) {
          val i = val::object();
          i.set("iteration", info.iteration);
          i.set("energy", info.energy);
          i.set("maxChange", info.maxChange);
          i.set("linearSolves", info.linearSolves);
          i.set("step", std::string(info.step));
          i.set("level", info.level);
          const val r = onIteration(i);
          return !(r.isFalse());
        };
      }
      const crossquad::CrossFieldResult& r = session().solveField(o);
      val out = val::object();
      out.set("ok", true);
      out.set("field", matrixRows(r.field));
      out.set("linearField", matrixRows(r.linearField));
      out.set("energyLinear", r.energyLinear);
      out.set("energyFinal", r.energyFinal);
      out.set("iterations", r.iterations);
      out.set("linearSolves", r.linearSolves);
      out.set("converged", r.converged);
      out.set("cancelled", r.cancelled);
      out.set("finalMaxChange", r.finalMaxChange);
      out.set("maxNormDeviation", r.maxNormDeviation);
      out.set("solver", r.solver);
      out.set("dirichletVertices", r.dirichletVertices);
      out.set("freeCorners", typedArray("Int32Array", r.freeCorners));
      out.set("energyHistory", typedArray("Float64Array", r.energyHistory));
      out.set("secondsLinear", r.secondsLinear);
      out.set("secondsNormalisation", r.secondsNormalisation);
      out.set("fineIterations", r.fineIterations);
      out.set("coarseIterations", r.coarseIterations);
      out.set("coarseLinearSolves", r.coarseLinearSolves);
      out.set("levelUnknowns",
              typedArray("Int32Array", std::vector<std::int32_t>(r.levelUnknowns.begin(), r.levelUnknowns.end())));
      return out;
    });
  }

  val findSingularities() {
    return guarded([&] {
      const crossquad::SingularityResult& r = session().findSingularities();
      val list = val::array();
      for (const auto& s : r.singularities) {
        val e = val::object();
        e.set("x", s.x);
        e.set("y", s.y);
        e.set("index", s.index);
        e.set("valence", s.valence);
        e.set("domain", s.domain);
        e.set("triangle", s.triangle);
        e.set("vertex", s.vertex);
        list.call<void>("push", e);
      }
      val corners = val::array();
      for (const auto& c : r.concaveCorners) {
        val e = val::object();
        e.set("x", c.x);
        e.set("y", c.y);
        e.set("angleDeg", c.angleDeg);
        e.set("domain", c.domain);
        e.set("vertex", c.vertex);
        corners.call<void>("push", e);
      }
      val loops = val::array();
      for (const auto& l : r.loops) {
        val e = val::object();
        e.set("domain", l.domain);
        e.set("loop", l.loop);
        e.set("discreteWinding", l.discreteWinding);
        e.set("geometricWinding", l.geometricWinding);
        e.set("ambiguousCorners", l.ambiguousCorners);
        e.set("resolved", l.resolved);
        loops.call<void>("push", e);
      }
      val out = val::object();
      out.set("ok", true);
      out.set("singularities", list);
      out.set("concaveCorners", corners);
      out.set("loops", loops);
      out.set("boundaryResolved", r.boundaryResolved);
      out.set("valence3", r.valence3);
      out.set("valence5", r.valence5);
      return out;
    });
  }

  /// options: {mode: 'joint' | 'separate'}.
  val buildLayout(val options) {
    return guarded([&] {
      crossquad::LayoutOptions o;
      const std::string mode = optionOr<std::string>(options, "mode", "joint");
      if (mode == "joint")
        o.mode = crossquad::LayoutMode::Joint;
      else if (mode == "separate")
        o.mode = crossquad::LayoutMode::Separate;
      else
        throw std::invalid_argument("layout: mode must be \"joint\" or \"separate\", got \"" + mode + "\"");
      session().buildLayout(o);
      return layoutObject(session().layout(), session().layoutDetails());
    });
  }

  /// options: {size, curveSizes?, domainSizes?, curveSegments?, curveGrading?, curveGradingBump?, curveStart?,
  /// sizeField?, kinkPoints?}; snapToCurves(curves: Int32Array,
  /// points: Float64Array) => Float64Array is called once with every point placed on
  /// a boundary or interface curve and returns them moved onto the exact curves.
  val meshBlocks(val options, val snapToCurves) {
    return guarded([&] {
      crossquad::QuadMeshOptions o;
      o.size = optionOr<double>(options, "size", 0.0);
      if (!(o.size > 0)) throw std::invalid_argument("quad mesh: size must be positive");
      if (!options["curveSizes"].isUndefined()) o.curveSizes = arrayField<double>(options, "curveSizes");
      if (!options["domainSizes"].isUndefined()) o.domainSizes = arrayField<double>(options, "domainSizes");
      if (!options["curveSegments"].isUndefined()) o.curveSegments = arrayField<int>(options, "curveSegments");
      if (!options["sizeField"].isUndefined()) {
        const val f = options["sizeField"];
        o.sizeFieldCurves = arrayField<int>(f, "curves");
        o.sizeField.sizeMin = optionOr<double>(f, "sizeMin", 0.0);
        o.sizeField.sizeMax = optionOr<double>(f, "sizeMax", 0.0);
        o.sizeField.distMin = optionOr<double>(f, "distMin", 0.0);
        o.sizeField.distMax = optionOr<double>(f, "distMax", 0.0);
        o.sizeFieldTransitions = optionOr<bool>(f, "transitions", false);
        if (!(o.sizeField.sizeMin > 0 && o.sizeField.sizeMax >= o.sizeField.sizeMin &&
              o.sizeField.distMax > o.sizeField.distMin && o.sizeField.distMin >= 0) ||
            o.sizeFieldCurves.empty())
          throw std::invalid_argument(
              "quad mesh: sizeField needs curves, 0 < sizeMin <= sizeMax and 0 <= distMin < distMax");
      }
      if (!options["curveGrading"].isUndefined()) {
        const std::vector<double> ratio = arrayField<double>(options, "curveGrading");
        const std::vector<int> bump = arrayField<int>(options, "curveGradingBump");
        const std::vector<double> start = arrayField<double>(options, "curveStart");
        if (start.size() != 2 * ratio.size() || (!bump.empty() && bump.size() != ratio.size()))
          throw std::invalid_argument(
              "quad mesh: curveGrading, curveGradingBump and curveStart (x, y) must be per curve");
        for (std::size_t c = 0; c < ratio.size(); ++c) {
          o.curveGrading.push_back({ratio[c] > 0 ? ratio[c] : 1.0, !bump.empty() && bump[c] != 0});
          o.curveStart.emplace_back(start[2 * c], start[2 * c + 1]);
        }
      }
      if (!options["kinkPoints"].isUndefined()) {
        const std::vector<double> xy = arrayField<double>(options, "kinkPoints");
        if (xy.size() % 2 != 0) throw std::invalid_argument("quad mesh: kinkPoints must hold x, y pairs");
        o.kinkPoints.emplace();
        for (std::size_t i = 0; i + 1 < xy.size(); i += 2) o.kinkPoints->emplace_back(xy[i], xy[i + 1]);
      }
      if (snapToCurves.typeOf().as<std::string>() == "function") {
        o.snapToCurves = [&](const std::vector<int>& curveOfPoint, std::vector<Eigen::Vector2d>& points) {
          std::vector<double> flat(2 * points.size());
          for (std::size_t i = 0; i < points.size(); ++i) {
            flat[2 * i] = points[i].x();
            flat[2 * i + 1] = points[i].y();
          }
          const std::vector<std::int32_t> curves(curveOfPoint.begin(), curveOfPoint.end());
          const val moved = snapToCurves(typedArray("Int32Array", curves), typedArray("Float64Array", flat));
          const std::vector<double> back = emscripten::convertJSArrayToNumberVector<double>(moved);
          if (back.size() != flat.size())
            throw std::runtime_error("quad mesh: snapToCurves returned the wrong number of coordinates");
          for (std::size_t i = 0; i < points.size(); ++i) points[i] = {back[2 * i], back[2 * i + 1]};
        };
      }
      const crossquad::QuadMesh& q = session().meshBlocks(o);
      return quadMeshObject(q);
    });
  }

  /// The layout as an SVG picture (boundary, separatrices, singularities, blocks).
  val layoutSvg() {
    return guarded([&] {
      val out = val::object();
      out.set("ok", true);
      out.set("svg", crossquad::layoutSvg(session().layout()));
      return out;
    });
  }

 private:
  crossquad::Pipeline& session() {
    if (!pipeline_) throw std::logic_error("session: load a triangulation first");
    return *pipeline_;
  }
  std::unique_ptr<crossquad::Pipeline> pipeline_;
};

}  // namespace

EMSCRIPTEN_BINDINGS(crossquad) {
  emscripten::function("analyzeTriangulation", &analyzeTriangulation);
  emscripten::function("measureQuadMesh", &measureQuadMesh);
  emscripten::class_<CoreSession>("CoreSession")
      .constructor<>()
      .function("load", &CoreSession::load)
      .function("solveField", &CoreSession::solveField)
      .function("findSingularities", &CoreSession::findSingularities)
      .function("buildLayout", &CoreSession::buildLayout)
      .function("layoutSvg", &CoreSession::layoutSvg)
      .function("meshBlocks", &CoreSession::meshBlocks);
}
