// A picture of a block layout for a person to look at: blocks filled one colour
// each, boundary and interface curves, separatrices, singularities (valence 3 and 5
// in two colours), block corners, and defects marked. y points up in the geometry
// and down in SVG, so the picture is flipped vertically.
#pragma once

#include <string>

#include "layout/block_layout.hpp"

namespace crossquad {

struct LayoutSvgOptions {
  double widthPx = 800;          ///< picture width; height follows the aspect ratio
  bool drawSeparatrices = true;  ///< the traced lines as well as the graph edges
  bool drawCorners = true;
  /// When viewLo < viewHi (both coordinates): draw only this window (a zoom).
  Eigen::Vector2d viewLo{0, 0}, viewHi{0, 0};
};

/// The SVG document (UTF-8 text) of `layout`.
std::string layoutSvg(const BlockLayout& layout, const LayoutSvgOptions& options = {});

}  // namespace crossquad
