// The fixed tolerances and limits of the layout stage, each with its reason. The
// ones a caller may want to change are LayoutOptions (build_block_layout.hpp, with
// their reasons there); these are the numbers inside the algorithms. Lengths are in
// units of h (the mean background edge length) or of the local size (the mean edge
// length at the nearest background vertex, LocalSizeField) where the name says so;
// the few absolute ones say so too.
#pragma once

#include <cstddef>

#include "layout/plane_geometry.hpp"

namespace crossquad::layout_tol {

// --- Rounding: equalities and intersections of floating-point points ---------------

/// Points closer than this (in h) are the same point: a crossing at a line's end is
/// that end, two crossings of one pair of lines that close are one, a repair line
/// ending there ends at that node. Far below any geometric feature (the background
/// mesh resolves nothing under 1e-3 h), far above the rounding of coordinates.
inline constexpr double kSamePoint = 1e-7;
/// Two segments r, s with |r x s| <= this |r| |s| are parallel: no transversal
/// crossing (nearly coincident lines are merged by the sliver clean-up instead).
inline constexpr double kParallel = 1e-12;
/// A crossing of two separatrix segments may lie this far outside [0, 1] in either
/// segment parameter (the meeting at a shared polyline point, computed from either
/// segment, must be found once at least; duplicates are merged by kSamePoint).
inline constexpr double kCrossingSlack = 1e-9;
/// The same for a repair line against the graph edges, wider: a repair line is
/// traced until it reaches a curve, so its last point lies on a curve edge only up to
/// the rounding of the tracer's own intersection, and that meeting must not be missed.
inline constexpr double kRepairHitSlack = 1e-7;
/// A repair line meets the graph at its seed point itself (in h): meetings within
/// this of its start are not its end.
inline constexpr double kRepairStartSkip = 1e-9;
/// A repair line meeting an edge segment within this (segment parameter) of one of
/// its ends splits the edge at that polyline point instead of adding a point next to it.
inline constexpr double kSplitSnap = 1e-9;
/// Slack of the bounding-box test before exact segment tests (absolute length): a
/// segment that touches the box only up to rounding is still tested.
inline constexpr double kBoxSlack = 1e-12;
/// Two edge lengths within this (absolute) are equal when the sliver removal picks
/// the longest separatrix edge: the later separatrix goes, so that the choice does not
/// depend on rounding.
inline constexpr double kLengthTie = 1e-12;

// --- Spatial grids (lookup only) -----------------------------------------------------

/// Cell of the grid the separatrix segments are binned in to find crossings (in h):
/// a segment is shorter than a triangle, so it touches few cells of 2 h.
inline constexpr double kCrossingGridCell = 2;
/// At most this many cells along each axis of that grid (a bound on its memory for a
/// line that runs far out).
inline constexpr int kCrossingGridMaxCells = 4096;
/// Segments per bounding box when a stopped separatrix is tested against the lines
/// (pruning only: every segment in a box that overlaps is tested).
inline constexpr std::size_t kCrossingChunk = 16;
/// Cell of the local-size grid, in mean vertex spacings (sqrt(area / vertices)): two
/// spacings put a few vertices in each cell.
inline constexpr double kLocalSizeGridCell = 2;
/// Guards of that grid against a degenerate mesh (all vertices on a line or a point):
/// the smallest bounding-box area (absolute) and cell size (absolute).
inline constexpr double kLocalSizeMinArea = 1e-300;
inline constexpr double kLocalSizeMinCell = 1e-12;

// --- Separatrices before the graph ---------------------------------------------------

/// A separatrix traced from both of its singularities is a twin when no point of the
/// later one is farther from the earlier one than this fraction of its length: two
/// genuinely different connections (round a hole) are much farther apart.
inline constexpr double kTwinSpread = 0.25;
/// A separatrix stopped by the length or step bound (a limit cycle) is cut where it
/// first crosses a line beyond this arc length from its start (in local h at the
/// start): the lines it leaves from are not the ones it ends on.
inline constexpr double kCycleCutStart = 1;
/// ... or where it crosses its own part more than this arc length back (in local h):
/// its neighbouring segments always touch.
inline constexpr double kCycleSelfGap = 2;
/// A separatrix that ends at a convex corner of interior angle below this (degrees)
/// is dropped: such a corner takes one quad, so no line belongs there, and in a horn
/// this narrow the field is aligned with both sides, so every line that enters it
/// follows the axis to the tip (the corpus' medium, at 22 degrees: three blocks
/// converging, scaled Jacobian 0.13). Below 45 degrees a corner takes one quad by
/// round(a / 90) as well; 60 leaves the tip quad a corner of at most sin 60.
inline constexpr double kSharpTipDegrees = 60;

// --- The graph: directions, faces, corners -------------------------------------------

/// A direction at a node is measured at most this fraction of the edge along it
/// (LayoutOptions::tangentReach is the distance, in local h): on a short edge, the
/// middle, before the far end's own turn.
inline constexpr double kTangentReachMaxFraction = 0.5;
/// Two half-edges leaving a node within this angle (radians, 20 degrees) are
/// ordered by their directions further along (the reach doubled, up to
/// kTangentReachMaxScale times). Lines of a sound layout meet at 45 degrees or more
/// (72 at a valence-5 point, 90 at a crossing); closer ones have usually not yet
/// separated: a singularity merged onto a boundary node a fraction of h away, whose
/// lines' first legs all run back to where it was (cfd/dfg_cylinder: 9 degrees
/// between a line along the cylinder and one leaving it, in the wrong order).
inline constexpr double kDirectionTieRad = 0.35;
inline constexpr double kTangentReachMaxScale = 8;
/// A face with three corners and a perimeter below this (in local h along the face:
/// sides of 1.5 local h on average, three lines crossing almost at one point near a
/// singularity) is no block: meshed, it is a corner of one or two quads that adds an
/// irregular vertex and a bad quad. It goes like a sliver.
inline constexpr double kTinyFacePerimeter = 4.5;
/// A step of a curve (a reflex corner next to a convex one) shorter than this (in the
/// local size along the face) is one convex corner at the scale of the mesh: as a
/// block corner the reflex end would be a quad no smoothing can unfold.
inline constexpr double kCurveStep = 1.0;
/// A face with 5 convex corners, two of them closer than the local size (a singularity
/// within about h of a curve), gives back the end of that short side turning less when
/// it turns by less than LayoutOptions::repairCornerAngleDeg plus this (degrees): a
/// right angle stays a corner.
inline constexpr double kShortFifthSideExtraTurnDeg = 20;
/// Rounds of taking back corners closer together than nodeMerge local h (each takes
/// back one; a bound, the loop ends when the face has 4 corners or none is that close).
inline constexpr int kMaxCornerClusterRounds = 64;

// --- Blocks ---------------------------------------------------------------------------

/// The most corners a block may have: the patterns of the quad stage mesh 2 to 6
/// (a hexagon's centre of valence 6 is the worst vertex a pattern adds).
inline constexpr std::size_t kMaxBlockCorners = 6;
/// A block side whose tangent turns by more than this (net, radians) is split by a
/// field line across its face: a Coons patch of a side turning 225 degrees or more
/// folds (a half annulus, 180 degrees, still meshes well).
inline constexpr double kMaxSideTurn = 1.25 * plane::kPi;
/// A block side shorter than this (in local h at its ends) that is not an input
/// feature (one curve edge) is a sliver, reported as an unrepaired defect: the smallest
/// block side the clean-up keeps (LayoutOptions::nodeMerge, sliverWidth) is h / 2.
inline constexpr double kShortBlockSide = 0.5;

// --- Repair lines ---------------------------------------------------------------------

/// A repair line leaves its seed next to the edges there: meetings with an edge at
/// the seed node (or the seed's own edge) closer than this arc length (in local h at
/// the seed) are not its end.
inline constexpr double kRepairSeedReach = 0.5;
/// A repair line from a node that runs within this of one of the edges already there
/// (in local h at the seed: a separatrix from a singularity that exists) adds nothing
/// but a lens: that seed is skipped.
inline constexpr double kRepairAlongLine = 0.25;
/// Crossings of two edges without a node made nodes in one clean-up at most (a
/// bound on the work; a layout has a handful).
inline constexpr int kPlanariseMaxCrossings = 64;
/// Rounds of planarising and contracting again in one clean-up.
inline constexpr int kPlanariseRounds = 3;
/// Lines from a node that cross near it are ordered where they leave the disk of
/// this many times the distance of their farthest crossing (orderBeyondCrossings).
inline constexpr double kBeyondCrossings = 1.25;
/// Length bound of a repair line, in bounding-box diagonals of the mesh: a field line
/// across the domain is shorter; one that winds round for ever is stopped.
inline constexpr double kRepairTraceLength = 2;
/// A line's loop (an edge from a node back to it) whose enclosed area is at most this
/// times the square of its extent encloses nothing (out and back along one chord): it
/// is dropped (dropTinyLoops). A real loop round something, a circle of radius r, has
/// pi r^2 against (2r)^2: 0.79.
inline constexpr double kFlatLoopArea = 1e-3;

}  // namespace crossquad::layout_tol
