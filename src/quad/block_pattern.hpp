// How one block of the layout is cut into sub-polygons that each mesh without
// irregular vertices of their own but one: the block's "pattern". A pattern only
// describes topology and counts; interval_assignment.hpp turns it into linear rows
// over integer counts, pattern_block.hpp into quads.
//
//   Grid       4 corners, one structured grid: opposite sides equal.
//   Midpoint   3, 5 or 6 corners: the midpoint subdivision, one patch per corner
//              around a centre of valence N, spokes w_i from the centre to the split
//              point of side i; side i = w_{i-1} + w_{i+1} (for N = 3 the "triangle
//              primitive" of Mitchell's interval assignment, three_sided_block.hpp).
//              The centre is the one irregular vertex a face of N corners needs
//              (Poincare-Hopf: 4 - N when every corner keeps one quad).
//   Lens       2 corners: a cut from a split point of side 0 to one of side 1 makes
//              two three-sided midpoint polygons (two valence-3 centres, again the
//              minimum 4 - 2).
//   CornerCut  any N >= 3, at corner k: a cut from a split point of side k-1 to one
//              of side k leaves a triangle at corner k and an (N+1)-gon (a grid when
//              N + 1 = 4, else a midpoint polygon). It adds a valence-3 and a
//              valence-(N+1) centre, and lets opposite sides of a four-sided block
//              differ: a ring of four-sided blocks that no count can balance (a ring
//              closed through a T-junction) is broken by cutting one of its blocks
//              so (quad_mesh.cpp).
//   RingLens   any N >= 2: a ring of quads t layers thick along the whole boundary
//              (grid strips and t x t corner grids; side i = t + inner_i + t), and
//              inside it the inner N-gon meshed as a lens between two of its corners
//              (its other corners flattened: two quads there, which the ring turns
//              into interior vertices of valence 5; Takayama, Panozzo, Sorkine-Hornung
//              2014 pad their patterns the same way). It adds 2 valence-3 and N - 2
//              valence-5 vertices, and it accepts ANY side counts with an even total
//              once they are large enough (the lens takes any two sides whose sum is
//              even, and all rows are homogeneous, so a multiple of a solution is one).
//              That is why the interval assignment cannot stay infeasible: a
//              conflict always contains a block that is not yet a RingLens, because
//              blocks that all are balance with every edge at one large even count.
//   Transition 4 corners, fine side s and the side opposite it: side s = 3 x side
//              s+2, sides s+1 and s+3 equal. One row of 3-to-1 templates along side s
//              (each coarse segment of the row takes three of side s in four quads
//              round two valence-3 vertices; the row's inner vertices between two
//              templates get valence 6), a grid over the rest. Not on the ladder
//              below: chosen where a size field asks for three times as many
//              segments on one side of a block as on the opposite one (quad_mesh.cpp),
//              so that a sheet fine at a curve ends there instead of carrying its
//              spacing across the domain.
//
// Every count of a pattern is an integer variable of the interval assignment: the
// parts a block side is split into, the cuts, the spokes; each sub-polygon side is a
// sum of whole block sides and such variables.
#pragma once

#include <string>
#include <vector>

namespace crossquad {

enum class PatternKind { Grid, Midpoint, Lens, CornerCut, RingLens, Transition };

/// The report's name of a pattern kind ("grid", "midpoint", "lens", "corner-cut",
/// "ring-lens", "transition").
const char* patternKindName(PatternKind kind);

/// One term of a sub-polygon side: a whole block side, or a pattern variable.
struct PatternTerm {
  int blockSide = -1;     ///< the block side, run from its start corner to its end corner
  int variable = -1;      ///< or a variable of the pattern
  bool reversed = false;  ///< a cut run from its end to its start
};

enum class PatternVariableRole {
  SidePart,  ///< part `part` (0 from the side's start corner, 1 to its end) of a block side
  Cut,       ///< a straight cut from the split point of block side `side` to that of `toSide`
  Spoke,     ///< from a midpoint polygon's centre to the split point of its side `polygonSide`
  Free,      ///< any other count (ring thickness, inner sides, lens parts): tied only by `rows`
};

struct PatternVariable {
  PatternVariableRole role = PatternVariableRole::Spoke;
  int side = -1, part = 0;             ///< SidePart (side, part); Cut: from side's split point
  int toSide = -1;                     ///< Cut: to this block side's split point
  int polygon = -1, polygonSide = -1;  ///< Spoke: of this sub-polygon side
  /// Where a split point sits before the counts are known (fraction of the block
  /// side's arc length from its start), for the targets: SidePart only.
  double splitFraction = 0.5;
};

/// A sub-polygon, counter-clockwise: sides[i] runs from its corner i to corner i+1.
struct PatternPolygon {
  std::vector<std::vector<PatternTerm>> sides;
  bool grid = false;        ///< 4 sides meshed as one grid (no centre)
  std::vector<int> spokes;  ///< midpoint: the spoke variable of each side
};

/// An explicit row of a pattern: sum of coefficient * count of its terms = 0.
struct PatternRow {
  std::vector<std::pair<PatternTerm, int>> terms;
};

struct BlockPattern {
  PatternKind kind = PatternKind::Grid;
  int corners = 4;
  int cutCorner = -1;  ///< CornerCut: the corner cut off
  int fineSide = -1;   ///< Transition: the side with three times the segments of its opposite
  std::vector<PatternVariable> variables;
  std::vector<PatternPolygon> polygons;
  std::vector<PatternRow> rows;
  /// RingLens: the ring thickness, the inner side counts, the two corners the lens
  /// runs between, and where the lens's own variables (those of defaultPattern(2),
  /// in that order, its sides the inner chains from lensCorners[0] to [1] and back)
  /// start.
  int ringVariable = -1;
  std::vector<int> innerSideVariables;
  int lensCorners[2] = {-1, -1};
  int lensFirstVariable = -1;
  /// The interior vertices of valence other than 4 it adds (its centres: every
  /// midpoint polygon's centre of valence != 4). A transition's depend on its counts
  /// and rows (meshPatternBlock returns them): 0 here.
  int irregularVertices() const;
};

/// The default pattern of a block with `corners` corners: Grid (4), Midpoint (3, 5, 6),
/// Lens (2). Throws std::invalid_argument for other counts.
BlockPattern defaultPattern(int corners);

/// The block with `corners` corners cut at corner `corner` (a triangle there).
/// Throws std::invalid_argument for corners < 3 or corner out of range.
BlockPattern cornerCutPattern(int corners, int corner);

/// The block ringed and meshed inside as a lens between corners `a` and `b` (a != b).
/// Throws std::invalid_argument for corners < 2 or bad corners.
BlockPattern ringLensPattern(int corners, int a, int b);

/// The transition of a four-sided block whose side `fineSide` has three times the
/// segments of the side opposite it. Throws std::invalid_argument for a side out of
/// range.
BlockPattern transitionPattern(int fineSide);

/// Checks the pattern's structure (every variable used, sides and spokes consistent);
/// an empty string when it is sound, else what is wrong. For tests and guards.
std::string checkPattern(const BlockPattern& pattern);

}  // namespace crossquad
