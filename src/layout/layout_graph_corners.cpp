// LayoutGraph, face corners: a node of a face is a block corner when the face's
// interior angle there differs from 180 degrees by more than cornerAngle; then, in
// order, corners that are one corner (or none) at the scale of the mesh are taken
// back as kinks of a side or T-junctions: the steps of a curve, weak surplus corners,
// the short fifth side of a singularity next to a curve, clusters of close corners.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "layout/layout_graph.hpp"
#include "layout/layout_tolerances.hpp"
#include "layout/plane_geometry.hpp"

namespace crossquad {

namespace {

using plane::kPi;

/// c.at from c.corner, after some were taken back.
void collectCorners(std::vector<bool>& corner, std::vector<std::size_t>& at) {
  at.clear();
  for (std::size_t k = 0; k < corner.size(); ++k)
    if (corner[k]) at.push_back(k);
}

long roundedDegrees(double radians) { return std::lround(plane::degrees(radians)); }

/// A convex corner sharper than kSharpTipDegrees takes one quad: as a kink of a side
/// or a T-junction it would be a side's inner vertex, with two quads of at most the
/// sine of half its angle (the Americas' Cape Cod, 36 degrees: 0.26).
bool isSharpTip(double angle) { return angle < plane::radians(layout_tol::kSharpTipDegrees); }

}  // namespace

LayoutGraph::Corners LayoutGraph::faceCorners(const Face& f, bool lastResort) const {
  Corners c = measureCorners(f);
  if (c.at.size() > 3) takeBackCurveSteps(f, lastResort, c);
  if (c.at.size() > 4) takeBackWeakCorners(c);
  if (c.at.size() == 5) takeBackShortFifthSide(f, c);
  takeBackCornerClusters(f, c);
  return c;
}

LayoutGraph::Corners LayoutGraph::measureCorners(const Face& f) const {
  Corners c;
  const std::size_t m = f.half.size();
  c.corner.assign(m, false);
  c.angle.assign(m, kPi);
  for (std::size_t k = 0; k < m; ++k) {
    const int hin = f.half[(k + m - 1) % m], hout = f.half[k];
    const Eigen::Vector2d a = halfDirection(hout);
    const Eigen::Vector2d b = halfDirection(hin ^ 1);
    double th = plane::turnAngle(a, b);
    if (th <= 0) th += 2 * kPi;
    if (hin == (hout ^ 1)) th = 2 * kPi;
    c.angle[k] = th;
    c.corner[k] = std::abs(th - kPi) > opt_.cornerAngle;
  }
  for (std::size_t k = 0; k < m; ++k)
    if (c.corner[k]) c.at.push_back(k);
  return c;
}

void LayoutGraph::takeBackCurveSteps(const Face& f, bool lastResort, Corners& c) const {
  // A small step of a curve (a reflex corner next to a convex one, the side between
  // them shorter than the local size) is one convex corner at the scale of the
  // mesh: as a block corner the reflex end would be a quad that no smoothing can
  // unfold (its corner angle is the curve's), so it is taken back as a kink of a side.
  // When the two turn back to about straight (their angles sum to 360 degrees within
  // cornerAngle: a step in a side, fuzz holes-s1-i3989), the face has more than 4
  // corners and no repair line is left to try (`lastResort`: a line from the reflex
  // corner gives far better quads, aerofoil p5 0.89 against 0.55), both are kinks of
  // one side.
  const std::size_t na = c.at.size();
  // The scale of the face: the local size weighted by edge length along it, at least
  // the mean background edge length: around a step far below the mesh size the
  // background mesh is refined to the step itself.
  const double local = std::max(meanSizeAlong(f), h_);
  const double stepLength = layout_tol::kCurveStep * local;
  std::vector<bool> drop(na, false);
  std::size_t remaining = na;
  for (std::size_t i = 0; i < na; ++i) {
    const std::size_t k = c.at[i];
    if (c.angle[k] < kPi + opt_.cornerAngle) continue;
    for (const std::size_t j : {(i + na - 1) % na, (i + 1) % na}) {
      const std::size_t kj = c.at[j];
      if (drop[j] || c.angle[kj] > kPi - opt_.cornerAngle) continue;
      const std::size_t from = j == (i + 1) % na ? k : kj, to = j == (i + 1) % na ? kj : k;
      const double len = runLength(f, from, to);
      const double merged = c.angle[k] + c.angle[kj] - kPi;
      if (len < stepLength && merged < kPi - opt_.cornerAngle) {
        drop[i] = true;
        --remaining;
        break;
      }
      // Two fewer corners must leave four at least (with five, the weak-corner
      // repair below takes one back instead: aerofoil, a 238 degree corner).
      if (lastResort && len < stepLength && remaining >= 6 && std::abs(merged - kPi) < opt_.cornerAngle &&
          !isSharpTip(c.angle[kj])) {
        drop[i] = drop[j] = true;
        remaining -= 2;
        break;
      }
    }
  }
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < na; ++i) {
    if (drop[i]) {
      c.corner[c.at[i]] = false;
      std::ostringstream what;
      if (c.angle[c.at[i]] > kPi)
        what << "had a reflex corner (" << roundedDegrees(c.angle[c.at[i]])
             << " deg) at a step of a curve shorter than the local size: taken as a kink of a side";
      else
        what << "had a corner (" << roundedDegrees(c.angle[c.at[i]])
             << " deg) at the end of a step shorter than the local size: taken as a kink of a side";
      c.weakRepair += (c.weakRepair.empty() ? "" : "; ") + what.str();
    } else {
      kept.push_back(c.at[i]);
    }
  }
  c.at = kept;
}

void LayoutGraph::takeBackWeakCorners(Corners& c) const {
  // Repair of a face with 5 or more corners when the extra ones are weak: the
  // corners turning least are taken back as T-junctions (a slightly kinked side)
  // while they turn by less than repairCornerAngle; reported as repaired.
  std::vector<std::size_t> byTurn = c.at;
  std::sort(byTurn.begin(), byTurn.end(),
            [&](std::size_t x, std::size_t y) { return std::abs(c.angle[x] - kPi) < std::abs(c.angle[y] - kPi); });
  const std::size_t extra = c.at.size() - 4;
  bool weak = true;
  for (std::size_t k = 0; k < extra; ++k) weak &= std::abs(c.angle[byTurn[k]] - kPi) < opt_.repairCornerAngle;
  if (!weak) return;
  std::ostringstream what;
  what << "had " << c.at.size() << " corners; the " << extra << " turning least (";
  for (std::size_t k = 0; k < extra; ++k) {
    c.corner[byTurn[k]] = false;
    what << (k ? ", " : "") << roundedDegrees(c.angle[byTurn[k]]) << " deg";
  }
  what << ") taken as T-junctions";
  c.weakRepair = what.str();
  collectCorners(c.corner, c.at);
}

void LayoutGraph::takeBackShortFifthSide(const Face& f, Corners& c) const {
  // A face with 5 convex corners two of which are joined by a side shorter than the
  // local size: a singularity (or crossing) lying within about h of a curve, its
  // short line to the curve being the fifth side. No line can split such a face
  // into quads (no reflex corner to start one from); the end of the short side that
  // turns less is taken back as a T-junction when it is no right angle (turn below
  // repairCornerAngle + kShortFifthSideExtraTurnDeg), so the short side becomes part
  // of a longer one.
  bool reflex = false;
  for (std::size_t k : c.at) reflex |= c.angle[k] > kPi + opt_.cornerAngle;
  double shortest = 1e300;
  std::size_t si = 0;
  for (std::size_t i = 0; i < 5; ++i) {
    const double len = runLength(f, c.at[i], c.at[(i + 1) % 5]);
    if (len < shortest) {
      shortest = len;
      si = i;
    }
  }
  const std::size_t k0 = c.at[si], k1 = c.at[(si + 1) % 5];
  const double local = std::min(size(halfOrigin(f.half[k0])), size(halfOrigin(f.half[k1])));
  const std::size_t weaker = std::abs(c.angle[k0] - kPi) < std::abs(c.angle[k1] - kPi) ? k0 : k1;
  const double turn = std::abs(c.angle[weaker] - kPi);
  if (reflex || !(shortest < local) ||
      !(turn < opt_.repairCornerAngle + plane::radians(layout_tol::kShortFifthSideExtraTurnDeg)))
    return;
  c.corner[weaker] = false;
  std::ostringstream what;
  what << "had 5 corners, two of them " << shortest / local << " h apart; the one turning less ("
       << roundedDegrees(c.angle[weaker]) << " deg) taken as a T-junction";
  c.weakRepair = what.str();
  collectCorners(c.corner, c.at);
}

void LayoutGraph::takeBackCornerClusters(const Face& f, Corners& c) const {
  // Corners closer together than nodeMerge local h along the face (a cluster of
  // crossings and singularities that the contraction kept apart: two singularities
  // are never merged) are one corner at the scale of the mesh: while the face has
  // more than 4 corners, the end turning less of the shortest such side is taken
  // back as a T-junction. A block side that short would be a sliver anyway; sides
  // between two boundary corners (input features) and reflex corners are kept.
  const std::size_t m = f.half.size();
  for (int guard = 0; c.at.size() > 4 && guard < layout_tol::kMaxCornerClusterRounds; ++guard) {
    const std::size_t na = c.at.size();
    double shortest = 1e300;
    std::size_t drop = m;
    for (std::size_t i = 0; i < na; ++i) {
      const std::size_t k0 = c.at[i], k1 = c.at[(i + 1) % na];
      const int n0 = halfOrigin(f.half[k0]), n1 = halfOrigin(f.half[k1]);
      if (nodes_[n0].kind == LayoutNodeKind::BoundaryCorner && nodes_[n1].kind == LayoutNodeKind::BoundaryCorner)
        continue;
      const double len = runLength(f, k0, k1);
      // At least the mean background edge: the background mesh is refined around
      // small features, far below the scale of the blocks.
      const double local = opt_.nodeMerge * std::max(std::min(size(n0), size(n1)), h_);
      if (len >= local || len >= shortest) continue;
      const bool reflex0 = c.angle[k0] > kPi + opt_.cornerAngle, reflex1 = c.angle[k1] > kPi + opt_.cornerAngle;
      std::size_t weaker = std::abs(c.angle[k0] - kPi) < std::abs(c.angle[k1] - kPi) ? k0 : k1;
      if ((weaker == k0 && reflex0) || (weaker == k1 && reflex1)) weaker = weaker == k0 ? k1 : k0;
      if ((weaker == k0 && reflex0) || (weaker == k1 && reflex1) || isSharpTip(c.angle[weaker])) continue;
      shortest = len;
      drop = weaker;
    }
    if (drop == m) break;
    c.corner[drop] = false;
    std::ostringstream what;
    what << "had " << c.at.size() << " corners, two of them " << shortest / h_ << " h apart; the one turning less ("
         << roundedDegrees(c.angle[drop]) << " deg) taken as a T-junction";
    c.weakRepair = what.str();
    collectCorners(c.corner, c.at);
  }
}

}  // namespace crossquad
