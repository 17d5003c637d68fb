// crossquad_bench: the cross field (issue 3, item 7) on one background triangulation
// file, printing one JSON object on stdout. Driven by bench/field_bench.mjs, which runs
// the WebAssembly build on the same file in the same run.
//   crossquad_bench FILE.cqmesh [--method newton|paper-tangent|paper-lagrange]
//                   [--tolerance T] [--max-iterations N] [--singularities] [--trace]
//                   [--linear-only]
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <stdexcept>
#include <string>

#include "field/cross_field.hpp"
#include "field/singularities.hpp"
#include "io/mesh_input_file.hpp"
#include "mesh/triangle_mesh.hpp"

namespace {

crossquad::Normalisation methodFrom(const std::string& s) {
  if (s == "newton") return crossquad::Normalisation::Newton;
  if (s == "paper-tangent") return crossquad::Normalisation::PaperTangent;
  if (s == "paper-lagrange") return crossquad::Normalisation::PaperLagrange;
  throw std::invalid_argument("unknown method " + s);
}

}  // namespace

int main(int argc, char** argv) {
  using Clock = std::chrono::steady_clock;
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: crossquad_bench FILE.cqmesh [--method newton|paper-tangent|paper-lagrange]\n"
                 "       [--tolerance T] [--max-iterations N] [--singularities] [--trace] [--linear-only]\n");
    return 2;
  }
  try {
    const std::string file = argv[1];
    crossquad::CrossFieldOptions options;
    bool singularities = false, trace = false, linearOnly = false;
    std::string method = "newton";
    for (int i = 2; i < argc; ++i) {
      const std::string a = argv[i];
      auto next = [&]() -> std::string {
        if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
        return argv[++i];
      };
      if (a == "--method")
        method = next();
      else if (a == "--tolerance")
        options.normalisation.tolerance = std::stod(next());
      else if (a == "--max-iterations") {
        const int n = std::stoi(next());
        options.normalisation.maxNewtonIterations = options.normalisation.maxPaperIterations = n;
      } else if (a == "--step-angle")
        options.normalisation.maxStepAngle = std::stod(next());
      else if (a == "--first-shift")
        options.normalisation.firstShift = std::stod(next());
      else if (a == "--warmup")
        options.normalisation.newtonWarmupPaperSteps = std::stoi(next());
      else if (a == "--no-multilevel")
        options.normalisation.multilevel = false;
      else if (a == "--coarsest")
        options.normalisation.coarsestUnknowns = std::stoi(next());
      else if (a == "--coarse-tolerance")
        options.normalisation.coarseTolerance = std::stod(next());
      else if (a == "--newton-coarse-unknowns")
        options.normalisation.newtonCoarseUnknowns = std::stoi(next());
      else if (a == "--large-coarse-steps")
        options.normalisation.largeCoarseLevelSteps = std::stoi(next());
      else if (a == "--smoothing")
        options.normalisation.prolongationSmoothing = std::stod(next());
      else if (a == "--drop")
        options.normalisation.dropCoupling = std::stod(next());
      else if (a == "--singularities")
        singularities = true;
      else if (a == "--trace")
        trace = true;
      else if (a == "--linear-only")
        linearOnly = true;
      else
        throw std::invalid_argument("unknown option " + a);
    }
    options.normalisation.method = methodFrom(method);
    if (linearOnly) options.normalisation.maxNewtonIterations = options.normalisation.maxPaperIterations = 0;
    if (trace)
      options.normalisation.onIteration = [start = Clock::now()](const crossquad::IterationInfo& info) {
        const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
        std::fprintf(stderr, "it %4d  level %d  J %.12g  change %.3e  solves %d  %8.2f ms  %s\n", info.iteration,
                     info.level, info.energy, info.maxChange, info.linearSolves, ms, info.step);
        return true;
      };

    const auto t0 = Clock::now();
    const crossquad::TriangleMesh mesh(crossquad::readMeshInputFile(file));
    const auto t1 = Clock::now();
    const crossquad::CrossFieldResult r = crossquad::computeCrossField(mesh, options);
    const auto t2 = Clock::now();

    std::printf(
        "{\"file\": \"%s\", \"method\": \"%s\", \"solver\": \"%s\", \"vertices\": %d, \"triangles\": %d,"
        " \"secondsRead\": %.6f, \"secondsLinear\": %.6f, \"secondsNormalisation\": %.6f,"
        " \"secondsField\": %.6f, \"linearSolves\": %d, \"iterations\": %d, \"converged\": %s,"
        " \"finalMaxChange\": %.3e, \"newtonSteps\": %d, \"shiftedSteps\": %d, \"paperSteps\": %d,"
        " \"fineIterations\": %d, \"coarseIterations\": %d, \"coarseLinearSolves\": %d,"
        " \"cgIterations\": %d, \"directFallbacks\": %d, \"energyLinear\": %.12g, \"energyFinal\": %.12g",
        file.c_str(), method.c_str(), r.solver.c_str(), mesh.vertexCount(), mesh.triangleCount(),
        std::chrono::duration<double>(t1 - t0).count(), r.secondsLinear, r.secondsNormalisation,
        std::chrono::duration<double>(t2 - t1).count(), r.linearSolves, r.iterations, r.converged ? "true" : "false",
        r.finalMaxChange, r.newtonSteps, r.shiftedSteps, r.paperSteps, r.fineIterations, r.coarseIterations,
        r.coarseLinearSolves, r.cgIterations, r.directFallbacks, r.energyLinear, r.energyFinal);
    std::printf(", \"levelUnknowns\": [");
    for (std::size_t k = 0; k < r.levelUnknowns.size(); ++k) std::printf("%s%d", k ? ", " : "", r.levelUnknowns[k]);
    std::printf("]");
    if (singularities) {
      const crossquad::SingularityResult s = crossquad::computeSingularities(mesh, r.field);
      std::printf(
          ", \"valence3\": %d, \"valence5\": %d, \"concaveCorners\": %zu, \"boundaryResolved\": %s,"
          " \"indexSum\": [",
          s.valence3, s.valence5, s.concaveCorners.size(), s.boundaryResolved ? "true" : "false");
      for (std::size_t d = 0; d < s.domainIndexSum.size(); ++d) std::printf("%s%d", d ? ", " : "", s.domainIndexSum[d]);
      std::printf("], \"singularities\": [");
      for (std::size_t k = 0; k < s.singularities.size(); ++k)
        std::printf("%s[%.6g, %.6g, %d]", k ? ", " : "", s.singularities[k].x, s.singularities[k].y,
                    s.singularities[k].valence);
      std::printf("]");
    }
    std::printf("}\n");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "crossquad_bench: %s\n", e.what());
    std::printf("{\"error\": \"%s\"}\n", e.what());
    return 1;
  }
}
