// Smoothing of a block whose transfinite interpolation folds or gives poor quads
// (curved sides, concave blocks). Both smoothers keep the grid structure (they move
// vertices, never change connectivity) and the block boundary (fixed).
//
// 1. Winslow (elliptic) smoothing of a structured grid: Gauss-Seidel on
//      alpha x_ii - 2 beta x_ij + gamma x_jj = 0,
//      alpha = |x_j|^2, beta = x_i . x_j, gamma = |x_i|^2
//    (Thompson, Warsi, Mastin, "Numerical grid generation", eq. 6-10). Its
//    continuous map is the inverse of a harmonic map onto the (convex) parameter
//    square, one to one by the Rado-Kneser-Choquet theorem, which is why it unfolds
//    concave blocks. Not monotone in the discrete quality: the caller keeps its
//    result only when the block's minimum scaled Jacobian improves.
// 2. Simultaneous untangling and smoothing (untangleAndSmooth below).
// 3. A guarded optimisation of the minimum scaled Jacobian, vertex by vertex
//    (Gauss-Seidel sweeps): for each free vertex the candidates are its Laplacian
//    position, a step along the gradient of the worst incident corner, and a step
//    along the steepest ascent of the minimum (the smallest vector in the hull of the
//    gradients of the corners near the worst, Freitag and Plassmann 2000: it raises
//    them together where the worst corner's gradient alone makes the next corner the
//    worst after a tiny step), each with a backtracking line search; a move is taken
//    only when it raises the minimum scaled Jacobian of the quads around the vertex.
//    The block's minimum can therefore never decrease, and no valid quad ever becomes inverted. Works on any
//    quad patch (three-sided blocks too) and untangles (it maximises the minimum
//    also when it is negative).
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "quad/worst_quad_repair.hpp"

namespace crossquad {

class ArclengthPolyline;

struct SmoothingOptions {
  bool enabled = true;
  /// A block whose minimum scaled Jacobian after interpolation is below this is smoothed.
  double smoothBelowScaledJacobian = 0.3;
  int winslowIterations = 500;
  /// Winslow stops when no vertex moves more than this times the mean grid spacing.
  double winslowTolerance = 1e-6;
  int untangleSweeps = 50;
  /// A vertex stays active while it moves more than this times its mean edge length.
  double untangleTolerance = 1e-3;
  int optimiserSweeps = 200;
  /// The optimiser moves the vertices that touch a quad whose scaled Jacobian is below this.
  double optimiseBelowScaledJacobian = 0.5;
  int lineSearchSteps = 12;  ///< backtracking halvings
  /// A move must raise the minimum scaled Jacobian around its vertex by this much.
  double minImprovement = 1e-4;
  /// The vertex optimisers (minimum and mean) never shorten an edge at a vertex below
  /// this fraction of the vertex's shortest edge when the pass began. The scaled
  /// Jacobian cannot see an edge shrinking to a point: a quad whose one edge has
  /// collapsed is a triangle, and its four corners can all be near 90 degrees
  /// (135, 135, 45, 45 for a right triangle), which scores better than an honest
  /// squeezed quad. Without the guard the minimum optimiser pulled a row of a glyph's
  /// bowl onto its boundary (corpus upper_B: 0.022, the row's edges 1e-5 long).
  double minEdgeFraction = 0.25;
  /// The minimum optimiser's ascent direction raises together every corner around
  /// the vertex within this of the worst one.
  double optimiserActiveBand = 1e-2;
  /// Sweeps of the final global smoothing (smoothMeanScaledJacobian) over every
  /// vertex off the curves, across block sides; 0 disables it.
  int globalSweeps = 20;
  /// A vertex stays active in the global smoothing while its move raises the sum of
  /// the scaled Jacobians around it by more than this.
  double globalTolerance = 1e-4;
  /// The global smoothing leaves alone a vertex whose quads are all better than this.
  double globalBelowScaledJacobian = 0.995;
  int globalLineSearchSteps = 5;
  /// The global smoothing also stops after a sweep that raised the mean scaled
  /// Jacobian by less than this.
  double globalStopMeanGain = 5e-5;
  /// Where the Laplacian step fails, the mean smoothing tries the gradient of the sum
  /// only around vertices whose worst quad is below this (near-perfect quads gain
  /// little from it and it is most of the pass's time).
  double globalGradientBelowScaledJacobian = 1.0;
  /// Before the mean smoothing, the minimum optimiser (optimiseMinScaledJacobian)
  /// runs once over the whole mesh, on the vertices off the curves around every quad
  /// below this; 0 disables it.
  double globalMinBelowScaledJacobian = 0.95;
  int globalMinSweeps = 200;
  /// Iterations of the final corner-energy smoothing (smoothByCornerEnergy,
  /// foldover_free_untangling.hpp) over the vertices off the curves, after the mean
  /// smoothing; 0 disables it. Kept only when no quad inverts, the minimum does not
  /// drop and the mean rises. 100: the disk at 7,800 quads reaches mean 0.9974 and p5
  /// 0.992 (200: 0.9976 and 0.993, 50: 0.9959 and 0.986) at half the cost of 200.
  int cornerEnergyIterations = 100;
  /// The corner-energy smoothing holds the vertices of the quads within this of the
  /// mesh's minimum scaled Jacobian, and one ring around them: those are where the
  /// minimum is made (a valence-3 or 5 vertex, a sharp corner), which squaring every
  /// corner would lower (disk: 0.866 -> 0.839 with nothing held).
  double cornerEnergyHoldBand = 0.01;
  /// No reference leg of the corner-energy smoothing below this fraction of the median
  /// leg. A floor tells a quad thinner than it to grow squarer (the aerofoil's thin
  /// rows lose up to 7x of their aspect ratio: a graded or boundary-layer mesh would
  /// suffer); without one the energy lets an already thin quad's short edge shrink
  /// further (the aerofoil's far-field sliver, shortest edge squared over area 4e-4 ->
  /// 3e-5, and its p5 0.943 -> 0.934). The untangler's quarter is kept until the
  /// acceptance test also looks at sizes.
  double cornerEnergyLegFloor = 0.25;
  /// The global smoothing also slides the vertices inside the layout edges on
  /// boundary and interface curves along their curve (then snaps them onto the exact
  /// curve); the layout nodes on curves (corners, line ends) stay.
  bool slideAlongCurves = true;
  /// The last pass: the quads still below worstQuadRepair.belowScaledJacobian and a
  /// few rings round them, smoothed by the corner energy with their boundary vertices
  /// sliding (worst_quad_repair.hpp); iterations 0 disables it.
  WorstQuadRepairOptions worstQuadRepair;
};

/// Structured grid, node (i, j) at j (M + 1) + i. Returns the number of iterations made.
///
/// The boundary nodes are not moved, except those given a curve in `slideAlong` (empty,
/// or one entry per grid node; nullptr = fixed): each of those slides along its curve
/// towards the foot of the node one step inside, so that the grid lines meet the curve
/// at right angles (orthogonality at the boundary by sliding, Thompson, Warsi, Mastin
/// ch. 6), keeping its order between its neighbours. Uniform arc length on the two
/// long sides of a bent band (a glyph's stroke) pairs points that are not opposite
/// (the outer side of a bend is longer): with the sides fixed the interior inherits
/// that shear (glyph 's': 80 quads at scaled Jacobian 0.18). The sliding nodes end on
/// the polyline, not on the exact curve: the caller snaps them.
int winslowSmooth(std::vector<Eigen::Vector2d>& grid, int M, int N, const SmoothingOptions& options,
                  const std::vector<const ArclengthPolyline*>& slideAlong = {});

struct PatchOptimisation {
  double minBefore = 0, minAfter = 0;  ///< minimum scaled Jacobian over the patch
  int sweeps = 0, moves = 0;
};

/// Simultaneous untangling and smoothing (Escobar, Rodriguez, Montenegro, Montero,
/// Gonzalez-Yuste 2003, for quads): each free vertex in turn takes a Newton step (with
/// backtracking) on the sum over its quads' corners of (|e1|^2 + |e2|^2) / (2 h(a)),
/// a = cross(e1, e2), h(a) = (a + sqrt(a^2 + 4 delta^2)) / 2, the inverse mean ratio of
/// the corner. delta = 0 where every corner around the vertex is valid (then the
/// objective is a barrier: no step can invert a corner) and > 0 around inverted
/// corners, so that they can be moved out; a step that would make a valid quad
/// inverted is refused in all cases.
PatchOptimisation untangleAndSmooth(std::vector<Eigen::Vector2d>& positions,
                                    const std::vector<std::array<int, 4>>& quads, const std::vector<int>& freeVertices,
                                    const SmoothingOptions& options);

/// Moves the `freeVertices` of `positions` (global vertex array) to raise the
/// minimum scaled Jacobian of `quads` (counter-clockwise, global indices). Never
/// lowers the minimum over the quads around any moved vertex.
PatchOptimisation optimiseMinScaledJacobian(std::vector<Eigen::Vector2d>& positions,
                                            const std::vector<std::array<int, 4>>& quads,
                                            const std::vector<int>& freeVertices, const SmoothingOptions& options);

struct PatchUntangling {
  double minAfter = 0;            ///< minimum scaled Jacobian over the patch at the end
  int moves = 0;                  ///< of the vertex-by-vertex untangler and the minimum optimiser
  bool barrierApplied = false;    ///< the global barrier untangler's result was kept
  bool barrierUntangled = false;  ///< ... and left no quad of the patch inverted
};

/// The untangling sequence of a folded or poor patch: untangleAndSmooth; where it
/// leaves a fold, the global barrier untangler (untangleFoldoverFree,
/// foldover_free_untangling.hpp: the vertex-by-vertex one stalls where a fold needs
/// many vertices to move together); then, below optimiseBelowScaledJacobian,
/// optimiseMinScaledJacobian. Used per block and across block sides.
PatchUntangling untangleThenOptimise(std::vector<Eigen::Vector2d>& positions,
                                     const std::vector<std::array<int, 4>>& quads, const std::vector<int>& freeVertices,
                                     const SmoothingOptions& options);

/// Final global smoothing of the whole mesh, keeping its structure (connectivity)
/// and its curves (only `freeVertices` move: the vertices off every boundary and
/// interface curve, block corners and separatrix vertices included, so that the
/// grid lines need not kink where they cross a block side). Gauss-Seidel sweeps;
/// each free vertex tries its Laplacian position (mean of its edge neighbours) and
/// a step along the gradient of the sum of the scaled Jacobians of its quads, with
/// backtracking, and takes a move only when the minimum scaled Jacobian of its quads
/// does not decrease AND their sum increases. The mesh minimum therefore never
/// decreases and the mean only rises; no quad is ever inverted by it.
///
/// `slideAlong` (empty, or one entry per free vertex): a free vertex with a polyline
/// moves along it only (every trial position is projected onto it: a vertex of a
/// boundary or interface curve slides along the curve), nullptr = moves in the plane.
PatchOptimisation smoothMeanScaledJacobian(std::vector<Eigen::Vector2d>& positions,
                                           const std::vector<std::array<int, 4>>& quads,
                                           const std::vector<int>& freeVertices, const SmoothingOptions& options,
                                           const std::vector<const std::vector<Eigen::Vector2d>*>& slideAlong = {});

struct CrossBlockUntangling {
  int rings = 0;         ///< the neighbourhood of the inverted quads finally used
  int freeVertices = 0;  ///< vertices moved in it (off the curves)
  int moves = 0;
  int invertedBefore = 0, invertedAfter = 0;
  int foldoverFreeRuns = 0;  ///< rounds in which the global barrier untangler was kept
};

/// Untangles the inverted quads of a whole conforming mesh, moving every vertex not
/// flagged `fixed` (the curves) within `rings` quad rings of an inverted quad: first 2
/// rings, then 4, then 8 while some quad is still inverted; each round is
/// untangleAndSmooth, then where it leaves a fold the global barrier untangler
/// (untangleFoldoverFree, foldover_free_untangling.hpp), then optimiseMinScaledJacobian
/// on the quads around the free vertices. It never ends with more inverted quads than it
/// started with (the barrier untangler's result is kept only when it has fewer). For blocks that their own
/// interior cannot unfold (the block's sides bend into it).
CrossBlockUntangling untangleAcrossBlocks(std::vector<Eigen::Vector2d>& positions,
                                          const std::vector<std::array<int, 4>>& quads, const std::vector<char>& fixed,
                                          const SmoothingOptions& options);

/// The minimum optimiser (optimiseMinScaledJacobian, moving the vertices around quads
/// below `below`, for `sweeps` sweeps at most) on the vertices not `fixed` within
/// `rings` quad rings of the quads below `below`, across block sides. Never lowers
/// the minimum around a vertex it moves.
PatchOptimisation optimiseMinAcrossBlocks(std::vector<Eigen::Vector2d>& positions,
                                          const std::vector<std::array<int, 4>>& quads, const std::vector<char>& fixed,
                                          double below, int rings, int sweeps, const SmoothingOptions& options);

}  // namespace crossquad
