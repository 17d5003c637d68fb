// The only file that knows Embind. Thin: typed arrays in (one bulk copy each),
// plain JS objects with typed arrays out (copied, never views into the heap), and
// every C++ exception turned into {ok: false, errorKind, error} so the module never
// aborts and stays usable after a failure (TOOLCHAIN.md section 3).
#include <emscripten/bind.h>
#include <emscripten/val.h>

#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

#include "mesh/mesh_summary.hpp"
#include "mesh/triangle_mesh.hpp"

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

}  // namespace

EMSCRIPTEN_BINDINGS(crossquad) {
  emscripten::function("analyzeTriangulation", &analyzeTriangulation);
}
