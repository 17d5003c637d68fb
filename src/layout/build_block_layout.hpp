// The block layout of paper section 3.3, end to end from the cross field: separatrix
// starts (eq. 11 and concave corners), tracing (3.2), the planar graph of boundary
// curves, interfaces and separatrices with all their crossings, its faces as blocks,
// and the clean-up that numerics make necessary. Every tolerance is relative to h,
// the mean edge length of the background triangulation, and explained below (the
// options) or in layout_tolerances.hpp (the fixed ones inside the steps).
#pragma once

#include <string>

#include "field/cross_field.hpp"
#include "field/singularities.hpp"
#include "layout/block_layout.hpp"
#include "mesh/triangle_mesh.hpp"
#include "topology/separatrix_starts.hpp"
#include "topology/trace_separatrix.hpp"

namespace crossquad {

enum class LayoutMode {
  Joint,     ///< separatrices go on through interfaces into the next domain (Fig. 15)
  Separate,  ///< separatrices end on interfaces (Fig. 14)
};

struct LayoutOptions {
  LayoutMode mode = LayoutMode::Joint;
  /// A line passing within this of a singular point ends there (in h). The converged
  /// field is pinned by the mesh at about one edge length, so a separatrix aimed at a
  /// neighbouring singularity arrives within about h of it; a line that passes closer
  /// than h without being that separatrix would bound a block thinner than h anyway.
  double singularitySnap = 1.0;
  /// A line meeting the boundary within this of a corner ends at the corner (in h):
  /// a block side shorter than h/2 next to the corner would be a sliver.
  double cornerSnap = 0.5;
  /// A separatrix whose tangent has turned a full turn (round a hole, where field
  /// lines close or spiral) ends on its own earlier part once it passes within this
  /// of it (in local h): a T-junction there instead of a spiral whose bands are
  /// blocks a fraction of h wide winding round the hole (the glyphs 6, 9, a, e).
  /// 3 local h: the pitch of the spirals the converged field gives on those glyphs;
  /// the connecting piece is a block side like any short one. 0 disables it.
  double selfReturnGap = 3.0;
  /// Graph edges shorter than this are contracted (in h): two crossings, a crossing
  /// and a line end, or two line ends on the boundary closer than h/2 become one node,
  /// which is what merges nearly coincident lines and keeps every block side >= h/2.
  /// Two boundary corners are never merged (input features smaller than h stay).
  double nodeMerge = 0.5;
  /// A face of width 2 area / perimeter below this (in h) is a sliver between nearly
  /// coincident lines (or a line and a curve): its longest separatrix edge is removed,
  /// which merges the two there. h/2 matches the smallest block side we accept.
  double sliverWidth = 0.5;
  /// A node of a face is a block corner when the face's interior angle there differs
  /// from 180 degrees by more than this: 90 at crossings and line ends, 120 at valence
  /// 3, 72 at valence 5, boundary corners sharper than 140 degrees, but not the 180
  /// degree T-junctions nor the small turns of a polyline on a curved boundary.
  double cornerAngleDeg = 40.0;
  /// A face with 5 or more corners whose surplus corners each turn by less than this
  /// (|angle - 180|, degrees) is repaired by taking those back as T-junctions: below
  /// 60 degrees they are no singularity corner (72 for valence 5 is the sharpest a
  /// field corner gets after 90) but a line meeting another at a slant.
  double repairCornerAngleDeg = 60.0;
  /// Directions at a node are measured this far along each edge (in h, at most half
  /// the edge), past the first tiny polyline segments.
  double tangentReach = 0.5;
  /// Length bound of one separatrix (absolute; <= 0: twice the total boundary length).
  double maxSeparatrixLength = 0;
  /// Heun step as a fraction of the longest edge of the triangle.
  double stepFraction = 0.5;
  /// Rounds of sliver removal (each removes at least one edge or stops).
  int maxRepairRounds = 50;
  /// Field lines the repairs may add (a curve no line reaches, a face a line runs
  /// into and back, a face with 5+ corners with a reflex one: at most one line per
  /// reflex corner, and none on a face bounded by such a line); 0 disables them.
  int maxRepairLines = 100;
  /// Seed points tried along a curve that no line reaches (the shortest line wins).
  int repairCandidates = 16;
  SeparatrixStartOptions starts;
};

/// Everything the layout stage computed, for tests, reports and pictures.
struct BlockLayoutDetails {
  SeparatrixStarts starts;
  TracedSeparatrices traced;
  double h = 0;  ///< mean edge length of the background triangulation
  int threeSided = 0;
  double smallestBlockSide = 0;  ///< over all blocks (arc length of a side)
  double secondsSeparatrices = 0, secondsLayout = 0;
};

/// The block layout of the cross field. `field.field` is the converged unit
/// representation field, `singularities` its singular points and concave corners.
/// Problems (missing exits, lines on the length bound, faces with 2 or 5+ corners,
/// faces that are not simply connected, slivers) become LayoutDefects: repaired ones
/// are marked, the others refuse the face (it is not among the blocks).
/// Throws std::invalid_argument for a field of the wrong size or with NaN.
BlockLayout buildBlockLayout(const TriangleMesh& mesh, const CrossFieldResult& field,
                             const SingularityResult& singularities, const LayoutOptions& options = {},
                             BlockLayoutDetails* details = nullptr);

/// The block figures of `details` (threeSided, smallestBlockSide) from `layout`.
void measureBlocks(const BlockLayout& layout, BlockLayoutDetails& details);

}  // namespace crossquad
