// Debugging aid for the layout and quad stages: runs the native pipeline on a
// crossquad-mesh file (scripts/dump_mesh.mjs writes one from a geometry) and writes
// the layout picture, or with --quads the quad mesh (inverted quads red, bad ones
// orange), optionally zoomed on a window, plus one line per defect on stderr.
// Much faster than the WebAssembly build on large background meshes. With
// CQ_DEBUG=1 in the environment the layout stage prints its face walks too.
// --summary prints the layout as one JSON line on stdout (singularities, block
// corners), which tests/js/determinism.test.ts compares with the WebAssembly build.
//
//   crossquad_layout_picture MESH.cqmesh OUT.svg [--window XLO YLO XHI YHI]
//                            [--separate] [--quads [--size H]] [--summary]
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "io/mesh_input_file.hpp"
#include "layout/layout_svg.hpp"
#include "pipeline.hpp"
#include "quad/quad_mesh.hpp"
#include "quad/quad_quality.hpp"

namespace {

int usage() {
  std::cerr << "usage: crossquad_layout_picture MESH.cqmesh OUT.svg [--window XLO YLO XHI YHI] [--separate]"
               " [--quads [--size H]]\n";
  return 2;
}

/// The quads inside the window as SVG polygons, y up.
std::string quadSvg(const crossquad::QuadMesh& q, Eigen::Vector2d lo, Eigen::Vector2d hi) {
  if (!(lo.x() < hi.x() && lo.y() < hi.y())) {
    lo = Eigen::Vector2d::Constant(1e300);
    hi = Eigen::Vector2d::Constant(-1e300);
    for (const auto& v : q.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  }
  const double w = 1200, scale = w / (hi.x() - lo.x()), hpx = (hi.y() - lo.y()) * scale;
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << hpx << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (std::size_t k = 0; k < q.quads.size(); ++k) {
    const auto& quad = q.quads[k];
    const double sj = crossquad::quadScaledJacobian(q.vertices, quad);
    bool inside = false;
    for (int v : quad)
      inside |= (q.vertices[v].array() >= lo.array()).all() && (q.vertices[v].array() <= hi.array()).all();
    if (!inside) continue;
    out << "<polygon fill=\""
        << (sj <= 0    ? "#e33"
            : sj < 0.3 ? "#f93"
                       : "#cde")
        << "\" stroke=\"#333\" stroke-width=\"0.5\" points=\"";
    for (int v : quad)
      out << (q.vertices[v].x() - lo.x()) * scale << "," << (hi.y() - q.vertices[v].y()) * scale << " ";
    out << "\"/>\n";
  }
  out << "</svg>\n";
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) return usage();
  crossquad::LayoutOptions layoutOptions;
  crossquad::LayoutSvgOptions svg;
  svg.widthPx = 1200;
  bool quads = false, summary = false;
  double size = 0;
  for (int i = 3; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--separate") {
      layoutOptions.mode = crossquad::LayoutMode::Separate;
    } else if (a == "--summary") {
      summary = true;
    } else if (a == "--quads") {
      quads = true;
    } else if (a == "--size" && i + 1 < argc) {
      size = std::atof(argv[++i]);
    } else if (a == "--window" && i + 4 < argc) {
      svg.viewLo = {std::atof(argv[i + 1]), std::atof(argv[i + 2])};
      svg.viewHi = {std::atof(argv[i + 3]), std::atof(argv[i + 4])};
      i += 4;
    } else {
      return usage();
    }
  }
  try {
    crossquad::Pipeline pipeline(crossquad::readMeshInputFile(argv[1]));
    const auto& field = pipeline.solveField();
    const auto& singular = pipeline.findSingularities();
    const auto& layout = pipeline.buildLayout(layoutOptions);
    std::cerr << "field: " << field.iterations << " iterations, converged " << field.converged << "; singularities "
              << singular.singularities.size() << "; blocks " << layout.blocks.size() << "; defects "
              << layout.defects.size() << "\n";
    for (const auto& d : layout.defects)
      std::cerr << (d.repaired ? "  repaired: " : "  UNREPAIRED: ") << d.what << " at (" << d.where.x() << ", "
                << d.where.y() << ")\n";
    if (std::getenv("CQ_DEBUG"))
      for (std::size_t b = 0; b < layout.blocks.size(); ++b) {
        std::cerr << "  block " << b << " corners";
        for (int c : layout.blocks[b].corners)
          std::cerr << " (" << layout.nodes[c].point.x() << ", " << layout.nodes[c].point.y() << ")";
        std::cerr << "\n";
      }
    if (std::getenv("CQ_DEBUG"))
      for (std::size_t i = 0; i < layout.separatrices.size(); ++i) {
        const auto& sp = layout.separatrices[i];
        if (sp.polyline.empty()) continue;
        std::cerr << "  separatrix " << i << " (" << sp.endReason << ") " << sp.polyline.size() << " points from ("
                  << sp.polyline.front().x() << ", " << sp.polyline.front().y() << ") to (" << sp.polyline.back().x()
                  << ", " << sp.polyline.back().y() << ")\n";
      }
    if (summary) {
      std::cout.precision(17);
      std::cout << "{\"singularities\":[";
      for (std::size_t i = 0; i < singular.singularities.size(); ++i) {
        const auto& s = singular.singularities[i];
        std::cout << (i ? "," : "") << "[" << s.x << "," << s.y << "," << s.valence << "]";
      }
      std::cout << "],\"blocks\":[";
      for (std::size_t b = 0; b < layout.blocks.size(); ++b) {
        std::cout << (b ? "," : "") << "[";
        for (std::size_t k = 0; k < layout.blocks[b].corners.size(); ++k) {
          const auto& p = layout.nodes[layout.blocks[b].corners[k]].point;
          std::cout << (k ? "," : "") << "[" << p.x() << "," << p.y() << "]";
        }
        std::cout << "]";
      }
      std::cout << "]}\n";
    }
    if (!quads) {
      std::ofstream(argv[2]) << crossquad::layoutSvg(layout, svg);
      return 0;
    }
    crossquad::QuadMeshOptions qo;
    if (!(size > 0)) {  // the CLI's default: a fiftieth of the bounding box diagonal
      Eigen::Vector2d lo = Eigen::Vector2d::Constant(1e300), hi = -lo;
      for (int v = 0; v < pipeline.mesh().vertexCount(); ++v) {
        lo = lo.cwiseMin(pipeline.mesh().point(v));
        hi = hi.cwiseMax(pipeline.mesh().point(v));
      }
      size = (hi - lo).norm() / 50;
    }
    qo.size = size;
    qo.refuseInverted = false;
    // CQ_CORNER_ENERGY=N: the corner-energy smoothing's iterations (0 disables it).
    if (const char* e = std::getenv("CQ_CORNER_ENERGY")) qo.smoothing.cornerEnergyIterations = std::atoi(e);
    if (const char* e = std::getenv("CQ_LEG_FLOOR")) qo.smoothing.cornerEnergyLegFloor = std::atof(e);
    // CQ_REPAIR="threshold rings iterations [power]": the worst-quad repair (worst_quad_repair.hpp).
    if (const char* e = std::getenv("CQ_REPAIR")) {
      std::istringstream in(e);
      int rings = 0;
      in >> qo.smoothing.worstQuadRepair.belowScaledJacobian >> rings >> qo.smoothing.worstQuadRepair.iterations;
      if (rings > 0) qo.smoothing.worstQuadRepair.ringsPerRound = {rings};
      double power = 0;
      if (in >> power) qo.smoothing.worstQuadRepair.powers = {power};
    }
    const auto started = std::chrono::steady_clock::now();
    const crossquad::QuadMesh q = crossquad::meshBlocks(layout, qo);
    std::cerr << "quad stage "
              << std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count()
              << " ms (corner-energy iterations " << q.cornerEnergyIterations
              << "; repair: " << q.worstQuadRepair.quadsBelow << " quads below, " << q.worstQuadRepair.improved
              << " of " << q.worstQuadRepair.clusters << " clusters improved, " << q.worstQuadRepair.iterations
              << " iterations, min " << q.worstQuadRepair.minBefore << " -> " << q.worstQuadRepair.minAfter << ")\n";
    const crossquad::QuadMeshTimings& tq = q.timingsMs;
    std::cerr << "  ms: intervals " << tq.intervals << ", interpolate " << tq.interpolate << ", smooth " << tq.smooth
              << " (blocks " << tq.smoothBlocks << ", across " << tq.smoothAcross << ", corners " << tq.smoothCorners
              << ", repair " << tq.smoothRepair << "), quality " << tq.quality << "\n";
    for (const auto& w : q.warnings) std::cerr << "  quad warning: " << w << "\n";
    double thinnest = 1;  // shortest edge squared / area: about 1 / aspect ratio, 0 for a collapsed quad
    std::array<int, 4> thinnestAt{0, 0, 0, 0};
    for (const auto& quad : q.quads) {
      double shortest = 1e300, area2 = 0;
      for (int c = 0; c < 4; ++c) {
        const Eigen::Vector2d& a = q.vertices[quad[c]];
        const Eigen::Vector2d& b = q.vertices[quad[(c + 1) % 4]];
        shortest = std::min(shortest, (b - a).squaredNorm());
        area2 += a.x() * b.y() - a.y() * b.x();
      }
      if (shortest / (0.5 * area2) < thinnest) {
        thinnest = shortest / (0.5 * area2);
        thinnestAt = quad;
      }
    }
    std::cerr << "thinnest quad (shortest edge^2 / area) " << thinnest << ":";
    for (int v : thinnestAt) std::cerr << " (" << q.vertices[v].x() << ", " << q.vertices[v].y() << ")";
    std::cerr << "\n";
    std::cerr << "quads: " << q.quads.size() << "; scaled Jacobian min " << q.quality.scaledJacobian.min << " mean "
              << q.quality.scaledJacobian.mean << " p5 " << q.quality.scaledJacobian.p5 << "\n";
    // The worst quads, where they are.
    std::vector<std::pair<double, std::size_t>> worst;
    for (std::size_t k = 0; k < q.quads.size(); ++k) {
      const auto& v = q.quads[k];
      worst.push_back({crossquad::quadScaledJacobian(q.vertices, v), k});
    }
    std::sort(worst.begin(), worst.end());
    for (std::size_t i = 0; i < std::min<std::size_t>(5, worst.size()); ++i) {
      const auto& v = q.quads[worst[i].second];
      const Eigen::Vector2d c = (q.vertices[v[0]] + q.vertices[v[1]] + q.vertices[v[2]] + q.vertices[v[3]]) / 4;
      const int b = q.quadBlock[worst[i].second];
      std::cerr << "  quad at (" << c.x() << ", " << c.y() << "): scaled Jacobian " << worst[i].first << ", block " << b
                << (q.blockGrids[b].threeSided ? " (three-sided)" : "") << "\n";
    }
    std::ofstream(argv[2]) << quadSvg(q, svg.viewLo, svg.viewHi);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "crossquad_layout_picture: " << e.what() << "\n";
    return 1;
  }
}
