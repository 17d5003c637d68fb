// Debugging aid for the layout stage: runs the native pipeline up to the block
// layout on a crossquad-mesh file (scripts/dump_mesh.mjs writes one from a geometry)
// and writes the layout picture, optionally zoomed on a window, plus one line per
// defect. Much faster than the WebAssembly build on large background meshes.
//
//   crossquad_layout_picture MESH.cqmesh OUT.svg [xlo ylo xhi yhi] [--separate]
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>

#include "io/mesh_input_file.hpp"
#include "layout/layout_svg.hpp"
#include "pipeline.hpp"

int main(int argc, char** argv) {
  if (argc != 3 && argc != 4 && argc != 7 && argc != 8) {
    std::cerr << "usage: crossquad_layout_picture MESH.cqmesh OUT.svg [xlo ylo xhi yhi] [--separate]\n";
    return 2;
  }
  try {
    crossquad::Pipeline pipeline(crossquad::readMeshInputFile(argv[1]));
    const auto& field = pipeline.solveField();
    const auto& singular = pipeline.findSingularities();
    crossquad::LayoutOptions layoutOptions;
    if (std::string(argv[argc - 1]) == "--separate") layoutOptions.mode = crossquad::LayoutMode::Separate;
    const auto& layout = pipeline.buildLayout(layoutOptions);
    std::cerr << "field: " << field.iterations << " iterations, converged " << field.converged
              << "; singularities " << singular.singularities.size() << "; blocks " << layout.blocks.size()
              << "; defects " << layout.defects.size() << "\n";
    for (const auto& d : layout.defects)
      std::cerr << (d.repaired ? "  repaired: " : "  UNREPAIRED: ") << d.what << " at (" << d.where.x() << ", "
                << d.where.y() << ")\n";
    if (std::getenv("CQ_DEBUG"))
      for (std::size_t i = 0; i < layout.separatrices.size(); ++i) {
        const auto& sp = layout.separatrices[i];
        if (sp.polyline.empty()) continue;
        std::cerr << "  separatrix " << i << " (" << sp.endReason << ") " << sp.polyline.size() << " points from ("
                  << sp.polyline.front().x() << ", " << sp.polyline.front().y() << ") to (" << sp.polyline.back().x()
                  << ", " << sp.polyline.back().y() << ")\n";
      }
    crossquad::LayoutSvgOptions svg;
    svg.widthPx = 1200;
    if (argc >= 7) {
      svg.viewLo = {std::atof(argv[3]), std::atof(argv[4])};
      svg.viewHi = {std::atof(argv[5]), std::atof(argv[6])};
    }
    std::ofstream(argv[2]) << crossquad::layoutSvg(layout, svg);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "crossquad_layout_picture: " << e.what() << "\n";
    return 1;
  }
}
