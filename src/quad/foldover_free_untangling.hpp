// Untangling of a quad patch with a fixed boundary by the regularised barrier of
// Garanzha, Kaporin, Kudryavtseva, Protais, Ray, Sokolov, "Foldover-free maps in 50
// lines of code" (ACM TOG 40(4), 2021), applied to quad corners.
//
// Every corner of every quad is an element: its Jacobian J maps a reference right
// angle (legs the quad's mean side lengths, so a thin quad keeps its aspect ratio)
// onto the corner's two edges. The energy is
//     sum over corners of  w [ (1 - theta) |J|^2 / chi(det J, eps) + theta (1 + det^2 J) / chi(det J, eps) ],
//     chi(D, eps) = (D + sqrt(eps^2 + D^2)) / 2,
// a shape term (the inverse of the corner's mean ratio) and an area term. For
// eps > 0 it is finite for every position, inverted corners included, so a
// quasi-Newton method (L-BFGS) moves all free vertices together; eps is lowered after
// each minimisation by the paper's rule, and as eps -> 0 the energy becomes a barrier
// that keeps every corner valid. Unlike a vertex-by-vertex untangler
// (untangleAndSmooth in smoothing.hpp) it does not stall when a fold can only be
// undone by moving many vertices at once (a ring-lens block in a non-convex face).
//
// The reference areas are scaled so that they add up to the patch's area (the sum of
// the signed quad areas, which moving the interior vertices does not change): then
// det J = 1 is reachable on average, as the method assumes.
#pragma once

#include <array>
#include <vector>

#include <Eigen/Core>

#include "quad/lbfgs_minimiser.hpp"

namespace crossquad {

struct FoldoverFreeOptions {
  double theta = 1.0 / 128.0;  ///< weight of the area term (the paper's value)
  /// Minimisations, each at one eps. A patch that a valid position exists for is
  /// untangled in 2 to 4 (the tests' scrambled grids); the bound is for the others,
  /// which the fold ladder then remeshes with another pattern; the stall test below
  /// ends most of those early (12 minimisations of 150 steps were too few for fuzz
  /// corners-s2-i537's ring lens).
  int outerIterations = 30;
  LbfgsOptions inner{200, 7, 1e-5, 40, 1e-4, 1e-10};
  /// Stops once nothing is inverted and one minimisation changed the energy by less
  /// than this fraction.
  double energyTolerance = 1e-4;
  /// Stops, folded, when the smallest corner det has not risen by this fraction of
  /// its size over `stallIterations` minimisations (no valid position within reach:
  /// a fixed boundary that no interior can fit).
  double stallTolerance = 1e-3;
  int stallIterations = 5;
};

struct FoldoverFreeResult {
  int invertedBefore = 0, invertedAfter = 0;  ///< quads with a corner of det <= 0
  double minDetBefore = 0, minDetAfter = 0;   ///< smallest normalised corner det
  int outerIterations = 0, innerIterations = 0;
  bool untangled = false;  ///< no quad of the patch inverted at the end
  bool applied = false;    ///< positions were changed (only when fewer quads are inverted)
};

/// Moves `freeVertices` of `positions` to untangle `quads` (counter-clockwise, global
/// indices; every quad touching a free vertex must be among them). The positions are
/// kept only when the result has fewer inverted quads than the start (otherwise they
/// are restored).
FoldoverFreeResult untangleFoldoverFree(std::vector<Eigen::Vector2d>& positions,
                                        const std::vector<std::array<int, 4>>& quads,
                                        const std::vector<int>& freeVertices, const FoldoverFreeOptions& options = {});

struct CornerEnergySmoothing {
  int iterations = 0;  ///< L-BFGS iterations made
  int inverted = 0;    ///< quads with a corner of det <= 0 at the end (the caller then restores)
};

/// The same corner energy used as a smoother of a valid mesh: one L-BFGS minimisation
/// (at most `iterations`) at eps far below every det, where it is a barrier, over all
/// `freeVertices` together. The reference legs are each quad's own mean side lengths
/// (none below `legFloor` x the median), so it squares the corners and keeps, above
/// that floor, the sizes and aspect ratios the interval assignment gave. A vertex-by-vertex smoother moves a global
/// distortion (the disk's blocks bent round the circle) one ring per sweep; this moves it at once: disk at 7,800 quads,
/// mean scaled Jacobian 0.988 -> 0.997, p5 0.950 -> 0.992 in 100 iterations. It does not look at the minimum (a
/// valence-3 vertex's quads lose some of it): the caller holds the worst quads' vertices and checks the result.
CornerEnergySmoothing smoothByCornerEnergy(std::vector<Eigen::Vector2d>& positions,
                                           const std::vector<std::array<int, 4>>& quads,
                                           const std::vector<int>& freeVertices, int iterations, double legFloor,
                                           double theta = 1.0 / 128.0);

}  // namespace crossquad
