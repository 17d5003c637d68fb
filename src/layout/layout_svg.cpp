#include "layout/layout_svg.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace crossquad {

namespace {

/// A colour per block: golden-angle hues, so neighbours differ.
std::string blockColour(std::size_t i) {
  const double hue = std::fmod(i * 137.50776, 360.0);
  std::ostringstream s;
  s << "hsl(" << static_cast<int>(hue) << ",65%,78%)";
  return s.str();
}

/// Writes a pixel coordinate with at most 3 decimals (trailing zeros dropped). A
/// layout picture holds some ten thousand of them and the stream's number formatting
/// was most of its time (5 ms of every mesh() call in WebAssembly on the paper case).
struct Pixel {
  double value;
};
std::ostream& operator<<(std::ostream& out, Pixel p) {
  if (!std::isfinite(p.value)) return out << p.value;
  char buf[32];
  char* end = buf + sizeof buf;
  char* at = end;
  long long v = std::llround(std::abs(p.value) * 1000.0);
  const bool negative = p.value < 0 && v != 0;
  int frac = static_cast<int>(v % 1000);
  v /= 1000;
  if (frac != 0) {
    int digits = 3;
    while (frac % 10 == 0) {
      frac /= 10;
      --digits;
    }
    for (int k = 0; k < digits; ++k, frac /= 10) *--at = static_cast<char>('0' + frac % 10);
    *--at = '.';
  }
  do {
    *--at = static_cast<char>('0' + v % 10);
    v /= 10;
  } while (v > 0 && at > buf + 1);
  if (negative) *--at = '-';
  return out.write(at, end - at);
}

}  // namespace

std::string layoutSvg(const BlockLayout& layout, const LayoutSvgOptions& options) {
  Eigen::Vector2d lo(1e300, 1e300), hi(-1e300, -1e300);
  auto grow = [&](const Eigen::Vector2d& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  };
  for (const auto& e : layout.edges)
    for (const auto& p : e.polyline) grow(p);
  for (const auto& s : layout.separatrices)
    for (const auto& p : s.polyline) grow(p);
  if (!(lo.x() <= hi.x())) {
    lo = {0, 0};
    hi = {1, 1};
  }
  if (options.viewLo.x() < options.viewHi.x() && options.viewLo.y() < options.viewHi.y()) {
    lo = options.viewLo;
    hi = options.viewHi;
  }
  const double extent = std::max({hi.x() - lo.x(), hi.y() - lo.y(), 1e-12});
  const double margin = 0.04 * extent;
  lo -= Eigen::Vector2d(margin, margin);
  hi += Eigen::Vector2d(margin, margin);
  const double scale = options.widthPx / (hi.x() - lo.x());
  const double heightPx = (hi.y() - lo.y()) * scale;
  auto X = [&](const Eigen::Vector2d& p) { return Pixel{(p.x() - lo.x()) * scale}; };
  auto Y = [&](const Eigen::Vector2d& p) { return Pixel{(hi.y() - p.y()) * scale}; };
  const double stroke = std::max(1.0, options.widthPx / 600);

  std::ostringstream s;
  s.precision(6);
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << options.widthPx << "\" height=\"" << heightPx
    << "\" viewBox=\"0 0 " << options.widthPx << " " << heightPx << "\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<g id=\"blocks\" stroke=\"none\">\n";
  for (std::size_t b = 0; b < layout.blocks.size(); ++b) {
    const Block& block = layout.blocks[b];
    s << "<path fill=\"" << blockColour(b) << "\" data-block=\"" << b << "\" data-corners=\"" << block.corners.size()
      << "\" d=\"";
    bool first = true;
    for (const BlockSide& side : block.sides)
      for (std::size_t k = 0; k < side.edges.size(); ++k) {
        const auto& poly = layout.edges[side.edges[k]].polyline;
        const std::size_t n = poly.size();
        for (std::size_t i = 0; i < n; ++i) {
          const Eigen::Vector2d& p = side.reversed[k] ? poly[n - 1 - i] : poly[i];
          s << (first ? "M" : "L") << X(p) << " " << Y(p) << " ";
          first = false;
        }
      }
    s << "Z\"/>\n";
    if (block.threeSided()) {
      Eigen::Vector2d c(0, 0);
      for (int n : block.corners) c += layout.nodes[n].point;
      c /= static_cast<double>(block.corners.size());
      s << "<text x=\"" << X(c) << "\" y=\"" << Y(c) << "\" font-size=\"" << 10 * stroke
        << "\" text-anchor=\"middle\">3</text>\n";
    }
  }
  s << "</g>\n";
  auto polyline = [&](const std::vector<Eigen::Vector2d>& pts, const char* colour, double width, const char* extra) {
    s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"" << width << "\" " << extra
      << " points=\"";
    for (const auto& p : pts) s << X(p) << "," << Y(p) << " ";
    s << "\"/>\n";
  };
  if (options.drawSeparatrices) {
    s << "<g id=\"separatrices\">\n";
    for (const auto& sep : layout.separatrices)
      polyline(sep.polyline, "#c03030", 0.8 * stroke, "stroke-opacity=\"0.5\"");
    s << "</g>\n";
  }
  s << "<g id=\"edges\">\n";
  for (const auto& e : layout.edges) {
    if (e.curve >= 0)
      polyline(e.polyline, "black", 2 * stroke, "");
    else
      polyline(e.polyline, "#c03030", 1.2 * stroke, "");
  }
  s << "</g>\n<g id=\"nodes\">\n";
  for (const auto& n : layout.nodes) {
    if (n.kind == LayoutNodeKind::FieldSingularity) {
      const char* colour = n.valence == 3 ? "#1f5fd0" : n.valence == 5 ? "#20a040" : "#a020a0";
      s << "<circle cx=\"" << X(n.point) << "\" cy=\"" << Y(n.point) << "\" r=\"" << 4 * stroke << "\" fill=\""
        << colour << "\" data-valence=\"" << n.valence << "\"/>\n";
    }
  }
  if (options.drawCorners) {
    for (const Block& b : layout.blocks)
      for (int c : b.corners) {
        const Eigen::Vector2d& p = layout.nodes[c].point;
        s << "<circle cx=\"" << X(p) << "\" cy=\"" << Y(p) << "\" r=\"" << 1.8 * stroke << "\" fill=\"black\"/>\n";
      }
  }
  s << "</g>\n<g id=\"defects\">\n";
  for (const auto& d : layout.defects) {
    s << "<circle cx=\"" << X(d.where) << "\" cy=\"" << Y(d.where) << "\" r=\"" << 7 * stroke
      << "\" fill=\"none\" stroke=\"" << (d.repaired ? "orange" : "red") << "\" stroke-width=\"" << 1.5 * stroke
      << "\"><title>";
    for (char ch : d.what) {
      if (ch == '<')
        s << "&lt;";
      else if (ch == '>')
        s << "&gt;";
      else if (ch == '&')
        s << "&amp;";
      else
        s << ch;
    }
    s << "</title></circle>\n";
  }
  s << "</g>\n</svg>\n";
  return s.str();
}

}  // namespace crossquad
