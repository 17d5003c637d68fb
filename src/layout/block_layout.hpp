// The block layout (paper section 3.3): the planar graph made of boundary curves,
// interfaces and separatrices, and its faces, the four-sided blocks. This is the
// interface between the partition stage (layout/) and the quad stage (quad/).
#pragma once

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "layout/plane_geometry.hpp"

namespace crossquad {

enum class LayoutNodeKind {
  BoundaryCorner,    ///< a C0 corner of a domain boundary or a curve end
  FieldSingularity,  ///< a valence 3 or 5 singularity of the cross field
  Crossing,          ///< two separatrices cross
  BoundaryEnd,       ///< a separatrix ends on a boundary or interface curve
  InterfaceCrossing  ///< joint mode: a separatrix crosses an interface curve
};

/// A node of that kind lies on a boundary or interface curve.
inline bool isOnCurve(LayoutNodeKind k) {
  return k == LayoutNodeKind::BoundaryCorner || k == LayoutNodeKind::BoundaryEnd ||
         k == LayoutNodeKind::InterfaceCrossing;
}

struct LayoutNode {
  Eigen::Vector2d point;
  LayoutNodeKind kind = LayoutNodeKind::BoundaryCorner;
  int valence = 4;      ///< 3 or 5 for a field singularity, else 4
  int meshVertex = -1;  ///< background mesh vertex when the node is one (corners), else -1
};

/// An edge of the layout graph: a polyline between two nodes, with no node inside.
struct LayoutEdge {
  int from = -1, to = -1;                 ///< node indices
  std::vector<Eigen::Vector2d> polyline;  ///< from the `from` point to the `to` point, inclusive
  int curve = -1;       ///< input curve index when the edge runs along a boundary / interface curve, else -1
  int separatrix = -1;  ///< the separatrix it is part of, else -1
  double length() const { return plane::polylineLength(polyline); }
  /// The total turn of the polyline's tangent, absolute turns summed (degrees).
  double tangentTurnDeg() const {
    double turn = 0;
    for (std::size_t i = 2; i < polyline.size(); ++i) {
      const Eigen::Vector2d a = polyline[i - 1] - polyline[i - 2], b = polyline[i] - polyline[i - 1];
      if (a.squaredNorm() == 0 || b.squaredNorm() == 0) continue;
      turn += std::abs(plane::turnAngle(a, b));
    }
    return plane::degrees(turn);
  }
};

/// A side of a block: consecutive layout edges from one block corner to the next.
struct BlockSide {
  std::vector<int> edges;      ///< layout edge indices, in order along the side
  std::vector<bool> reversed;  ///< true where the side runs the edge from `to` to `from`
};

/// A face of the layout graph that is meshed as one structured grid.
struct Block {
  int domain = -1;
  /// Block corners counter-clockwise: 4 for a quadrilateral block, 3 for a
  /// three-sided block (Prop. 2), given as layout node indices.
  std::vector<int> corners;
  /// sides[i] runs from corners[i] to corners[(i + 1) % corners.size()]; as many
  /// sides as corners.
  std::vector<BlockSide> sides;
  bool threeSided() const { return corners.size() == 3; }
};

/// A traced separatrix: a polyline from a singularity or concave corner to where it ends.
struct Separatrix {
  std::vector<Eigen::Vector2d> polyline;
  int startNode = -1, endNode = -1;
  std::string endReason;  ///< "boundary", "singularity", "corner", "interface", "length-bound", ...
};

/// What kind of problem a LayoutDefect is, by the step of the layout stage that
/// found it (in pipeline order). `what` says the same in words, with the numbers.
enum class LayoutDefectKind {
  // Separatrices, before the graph (build_block_layout, prepare_separatrices):
  SeparatrixStart,  ///< a singularity or concave corner with other exits than its valence (traced with those found)
  TwinSeparatrix,   ///< a separatrix traced from both of its singularities: the later one dropped
  LimitCycleCut,    ///< a line stopped by the length or step bound, cut where it first crosses a line
  DegenerateSeparatrix,  ///< a traced line of fewer than two points: dropped
  StoppedSeparatrix,     ///< a line stopped by a bound that crosses nothing: a free end (unrepaired)
  LineIntoSharpTip,      ///< a line ending at a convex corner sharper than kSharpTipDegrees: dropped
  // Clean-up of the graph (layout_graph_cleanup):
  DanglingEnd,  ///< a separatrix piece ending at no junction: removed back to its last one
  Sliver,       ///< a face thinner than sliverWidth (or a tiny triangle): a separatrix edge removed
  Crossing,     ///< two edges crossing with no node (a merge moved a line's end): a node put there
  // Repairs (layout_graph_repairs):
  RepairLine,  ///< a field line added (a curve no line reaches, a bridge, 5+ corners, a winding side)
  Lens,        ///< a face of 2 corners between two lines: the longer separatrix edge removed
  // Faces to blocks (layout_graph_blocks):
  SingularityWithoutLines,  ///< a singularity whose lines all merged away: its face is meshed without it
  NotSimplyConnected,       ///< a face round a hole no line reaches: refused (unrepaired)
  MixedDomains,             ///< a face spanning several domains: refused (unrepaired)
  CutOpenFace,              ///< a face a line runs into and back: meshed cut open along that line
  WeakCorners,              ///< corners taken back as kinks or T-junctions (steps of a curve, weak or close corners)
  CornersTakenBack,  ///< a face of more than 6 corners (the flattest taken back) or with a reflex corner (taken back)
  TooFewCorners,     ///< a face of fewer than 2 corners: refused (unrepaired)
  ShortSide,         ///< a block side shorter than half the local size (unrepaired)
};

/// The kind's name as the bindings and the report give it ("sliver", "repair-line", ...).
inline const char* layoutDefectKindName(LayoutDefectKind kind) {
  switch (kind) {
    case LayoutDefectKind::SeparatrixStart: return "separatrix-start";
    case LayoutDefectKind::TwinSeparatrix: return "twin-separatrix";
    case LayoutDefectKind::LimitCycleCut: return "limit-cycle-cut";
    case LayoutDefectKind::DegenerateSeparatrix: return "degenerate-separatrix";
    case LayoutDefectKind::StoppedSeparatrix: return "stopped-separatrix";
    case LayoutDefectKind::LineIntoSharpTip: return "line-into-sharp-tip";
    case LayoutDefectKind::DanglingEnd: return "dangling-end";
    case LayoutDefectKind::Sliver: return "sliver";
    case LayoutDefectKind::Crossing: return "crossing";
    case LayoutDefectKind::RepairLine: return "repair-line";
    case LayoutDefectKind::Lens: return "lens";
    case LayoutDefectKind::SingularityWithoutLines: return "singularity-without-lines";
    case LayoutDefectKind::NotSimplyConnected: return "not-simply-connected";
    case LayoutDefectKind::MixedDomains: return "mixed-domains";
    case LayoutDefectKind::CutOpenFace: return "cut-open-face";
    case LayoutDefectKind::WeakCorners: return "weak-corners";
    case LayoutDefectKind::CornersTakenBack: return "corners-taken-back";
    case LayoutDefectKind::TooFewCorners: return "too-few-corners";
    case LayoutDefectKind::ShortSide: return "short-side";
  }
  return "unknown";
}

/// Something the partition found wrong and what it did about it (never silent).
struct LayoutDefect {
  LayoutDefectKind kind;  ///< what it is, for grouping (the message varies with the numbers)
  std::string what;       ///< e.g. "face with 5 corners"
  Eigen::Vector2d where;  ///< a point near the defect
  bool repaired = false;
};

struct BlockLayout {
  std::vector<LayoutNode> nodes;
  std::vector<LayoutEdge> edges;
  std::vector<Block> blocks;
  std::vector<Separatrix> separatrices;
  std::vector<LayoutDefect> defects;
};

/// Per layout edge: how many block sides use it (1 on the boundary of the blocks, 2
/// between two blocks).
inline std::vector<int> blockSideUses(const BlockLayout& layout) {
  std::vector<int> uses(layout.edges.size(), 0);
  for (const Block& b : layout.blocks)
    for (const BlockSide& side : b.sides)
      for (int e : side.edges) ++uses[e];
  return uses;
}

}  // namespace crossquad
