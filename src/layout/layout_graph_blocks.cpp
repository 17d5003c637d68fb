// LayoutGraph, faces to blocks: the live graph becomes the BlockLayout's nodes and
// edges, and every face of 2 to 6 corners a block (quad/block_pattern.hpp meshes
// each by its pattern: a grid for 4, the midpoint subdivision for 3, 5 and 6, two
// triangles for a lens of 2). Faces that cannot be blocks are refused, an unrepaired
// defect each: a face round a hole no line reaches, one that spans domains, one of
// fewer than 2 corners.
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "layout/layout_graph.hpp"
#include "layout/layout_tolerances.hpp"
#include "layout/plane_geometry.hpp"
#include "layout/point_text.hpp"

namespace crossquad {

BlockLayout LayoutGraph::extractBlocks(std::vector<LayoutDefect>& defects) {
  const std::vector<Face> fs = faces();
  BlockLayout layout;
  const std::vector<int> edgeIndex = exportGraph(layout);
  reportLoneSingularities(defects);
  const std::vector<bool> refused = refuseFacesAroundHoles(fs, defects);
  for (std::size_t i = 0; i < fs.size(); ++i) {
    const Face& f = fs[i];
    if (f.exterior || f.area <= 0) continue;
    const Eigen::Vector2d where = f.polygon.front();
    if (f.mixedDomains) {
      defects.push_back({LayoutDefectKind::MixedDomains,
                         "face at " + pointText(where) + " spans several domains, refused", where, false});
      continue;
    }
    if (f.usesBothSides) {
      // A line runs into the face and back (a bridge to a hole no other line
      // reaches): cut open along it, the face is a disk whose boundary runs the line
      // twice, once each way, and meshes as one (an annulus cut along a radius is a
      // grid; the line's points are shared by the quads on its two sides).
      defects.push_back({LayoutDefectKind::CutOpenFace,
                         "face at " + pointText(where) +
                             " is not simply connected (a line runs into it and back): meshed cut open along that line",
                         where, true});
    }
    if (refused[i]) continue;
    const Corners c = faceCorners(f, true);
    if (!c.weakRepair.empty())
      defects.push_back({LayoutDefectKind::WeakCorners,
                         "face of domain " + std::to_string(f.domain) + " at " + pointText(where) + " " + c.weakRepair,
                         where, true});
    const std::vector<std::size_t> at = capCorners(f, c, defects);
    const int nc = static_cast<int>(at.size());
    if (nc < 2) {
      defects.push_back({LayoutDefectKind::TooFewCorners,
                         "face of domain " + std::to_string(f.domain) + " at " + pointText(where) + " has " +
                             std::to_string(nc) + " corner(s) (width " +
                             std::to_string(2 * f.area / f.perimeter / size(halfOrigin(f.half[0]))) + " h, " +
                             std::to_string(f.half.size()) + " edges), refused",
                         where, false});
      continue;
    }
    Block b = assembleBlock(f, at, edgeIndex);
    reportShortSide(f, b, at, layout, defects);
    layout.blocks.push_back(std::move(b));
  }
  layout.defects = defects;
  return layout;
}

std::vector<int> LayoutGraph::exportGraph(BlockLayout& layout) {
  finalIndex_.assign(nodes_.size(), -1);
  std::vector<int> edgeIndex(edges_.size(), -1);
  for (std::size_t k = 0; k < edges_.size(); ++k) {
    Edge& e = edges_[k];
    if (!e.alive) continue;
    for (int n : {e.from, e.to})
      if (finalIndex_[n] < 0) {
        finalIndex_[n] = static_cast<int>(layout.nodes.size());
        layout.nodes.push_back(nodes_[n]);
      }
    LayoutEdge le;
    le.from = finalIndex_[e.from];
    le.to = finalIndex_[e.to];
    le.polyline = e.pts;
    le.curve = e.curve;
    le.separatrix = e.separatrix;
    edgeIndex[k] = static_cast<int>(layout.edges.size());
    layout.edges.push_back(std::move(le));
  }
  return edgeIndex;
}

void LayoutGraph::reportLoneSingularities(std::vector<LayoutDefect>& defects) const {
  // Isolated nodes worth reporting (a singularity all of whose lines were removed).
  for (std::size_t n = 0; n < nodes_.size(); ++n)
    if (find(static_cast<int>(n)) == static_cast<int>(n) && finalIndex_[n] < 0 &&
        nodes_[n].kind == LayoutNodeKind::FieldSingularity) {
      // Its lines merged with others (slivers, twins): the face around it is meshed by
      // its pattern, whose own irregular vertex stands for it.
      defects.push_back({LayoutDefectKind::SingularityWithoutLines,
                         "singularity at " + pointText(nodes_[n].point) +
                             " has no separatrix left: the face around it is meshed without it",
                         nodes_[n].point, true});
    }
}

std::vector<bool> LayoutGraph::refuseFacesAroundHoles(const std::vector<Face>& fs,
                                                      std::vector<LayoutDefect>& defects) const {
  // Holes left: cycles of a domain running clockwise. The face around one (the
  // smallest of its domain that contains it) is not simply connected: refused.
  std::vector<bool> refused(fs.size(), false);
  for (std::size_t i = 0; i < fs.size(); ++i) {
    const Face& f = fs[i];
    if (f.exterior || f.area > 0 || f.polygon.empty()) continue;
    int around = -1;
    double aroundArea = 1e300;
    for (std::size_t j = 0; j < fs.size(); ++j) {
      const Face& g = fs[j];
      if (g.exterior || g.area <= 0 || g.domain != f.domain) continue;
      if (g.area < aroundArea && plane::pointInPolygon(f.polygon.front(), g.polygon)) {
        aroundArea = g.area;
        around = static_cast<int>(j);
      }
    }
    defects.push_back({LayoutDefectKind::NotSimplyConnected,
                       "face of domain " + std::to_string(f.domain) + " around " + pointText(f.polygon.front()) +
                           " is not simply connected (no separatrix reaches this curve), refused",
                       f.polygon.front(), false});
    if (around >= 0) refused[around] = true;
  }
  return refused;
}

std::vector<std::size_t> LayoutGraph::capCorners(const Face& f, const Corners& c,
                                                 std::vector<LayoutDefect>& defects) const {
  // A face of more corners than a pattern takes gives back its flattest ones
  // (|angle - 180| smallest; they become kinks of a side, as a T-junction does) until
  // kMaxBlockCorners are left: a hexagon's centre of valence 6 is the worst vertex a
  // pattern adds, and the taken-back corners keep two quads each.
  const double pi = plane::kPi;
  std::vector<std::size_t> at;
  // A reflex corner (a concave corner no line left) cannot be a block corner: the one
  // quad there would take its whole angle, an inverted quad whatever the smoothing
  // does. Given back as a kink of a side, it gets two quads of half its angle each.
  std::vector<std::size_t> reflex;
  for (std::size_t k : c.at) (c.angle[k] >= pi + opt_.cornerAngle ? reflex : at).push_back(k);
  if (!reflex.empty()) {
    std::ostringstream what;
    what << "had " << reflex.size() << " reflex corner(s) (";
    for (std::size_t i = 0; i < reflex.size(); ++i)
      what << (i ? ", " : "") << std::lround(plane::degrees(c.angle[reflex[i]])) << " degrees";
    what << "): taken back as kinks of a side, two quads each";
    const Eigen::Vector2d where = f.polygon.front();
    defects.push_back({LayoutDefectKind::CornersTakenBack,
                       "face of domain " + std::to_string(f.domain) + " at " + pointText(where) + " " + what.str(),
                       where, true});
  }
  if (at.size() <= layout_tol::kMaxBlockCorners) return at;
  std::vector<std::size_t> byTurn = at;  // reflex ones are gone already
  std::sort(byTurn.begin(), byTurn.end(),
            [&](std::size_t x, std::size_t y) { return std::abs(c.angle[x] - pi) < std::abs(c.angle[y] - pi); });
  byTurn.resize(at.size() - layout_tol::kMaxBlockCorners);
  std::ostringstream what;
  what << "had " << at.size() << " corners; the " << byTurn.size() << " flattest (";
  for (std::size_t i = 0; i < byTurn.size(); ++i)
    what << (i ? ", " : "") << std::lround(plane::degrees(c.angle[byTurn[i]])) << " degrees";
  what << ") taken back as kinks of a side, meshed as a hexagon";
  const Eigen::Vector2d where = f.polygon.front();
  defects.push_back({LayoutDefectKind::CornersTakenBack,
                     "face of domain " + std::to_string(f.domain) + " at " + pointText(where) + " " + what.str(), where,
                     true});
  std::vector<std::size_t> kept;
  for (std::size_t k : at)
    if (std::find(byTurn.begin(), byTurn.end(), k) == byTurn.end()) kept.push_back(k);
  return kept;
}

Block LayoutGraph::assembleBlock(const Face& f, const std::vector<std::size_t>& at,
                                 const std::vector<int>& edgeIndex) const {
  // Corner i is the origin of half-edge at[i]; side i runs the half-edges from there
  // to corner i + 1.
  const std::size_t m = f.half.size();
  const int nc = static_cast<int>(at.size());
  Block b;
  b.domain = f.domain;
  for (int ci = 0; ci < nc; ++ci) {
    const std::size_t k0 = at[ci], k1 = at[(ci + 1) % nc];
    const int h0 = f.half[k0];
    b.corners.push_back(finalIndex_[halfOrigin(h0)]);
    BlockSide side;
    std::size_t k = k0;
    do {
      side.edges.push_back(edgeIndex[f.half[k] / 2]);
      side.reversed.push_back(f.half[k] % 2 == 1);
      k = (k + 1) % m;
    } while (k != k1);
    b.sides.push_back(std::move(side));
  }
  return b;
}

void LayoutGraph::reportShortSide(const Face& f, const Block& b, const std::vector<std::size_t>& at,
                                  const BlockLayout& layout, std::vector<LayoutDefect>& defects) const {
  // Slivers are reported (the clean-up should have left none): a side shorter than
  // kShortBlockSide local h that is not itself an input feature (one curve edge).
  const std::size_t nc = at.size();
  const Eigen::Vector2d where = f.polygon.front();
  for (std::size_t si = 0; si < b.sides.size(); ++si) {
    const BlockSide& side = b.sides[si];
    double len = 0;
    bool feature = side.edges.size() == 1 && layout.edges[side.edges[0]].curve >= 0;
    for (int e : side.edges) len += layout.edges[e].length();
    const double local = std::min(size(halfOrigin(f.half[at[si]])), size(halfOrigin(f.half[at[(si + 1) % nc]])));
    if (len < layout_tol::kShortBlockSide * local && !feature) {
      defects.push_back({LayoutDefectKind::ShortSide,
                         "block at " + pointText(where) + " has a side of length " + std::to_string(len / local) +
                             " local h (sliver)",
                         where, false});
      break;
    }
  }
}

}  // namespace crossquad
