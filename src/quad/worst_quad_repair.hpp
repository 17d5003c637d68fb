// The last pass of the quad stage: the quads left below a quality threshold, each
// cluster of them with a few rings round it, smoothed together by the corner energy
// (corner_energy.hpp) with the vertices inside boundary layout edges sliding along
// their curves.
//
// Why a pass of its own: what stays bad after the vertex-by-vertex optimisers is a
// distortion that no single vertex can undo. A row of quads sheared along a boundary
// (grid lines meeting the curve at 15 degrees, nodedotjs of the corpus) gets better
// only if all its boundary vertices slide together; moving one of them opens one
// quad and closes the next. The corner energy sees each sheared corner as large
// (about 1 / sin of its angle), its barrier keeps every corner valid, and L-BFGS moves
// the whole cluster at once. The whole-mesh corner-energy smoothing (smoothByCornerEnergy)
// holds these very quads (it must not lower the minimum elsewhere) and keeps curve
// vertices fixed; here nothing outside the clusters moves, and a cluster's result is
// kept only when its own worst quad gets better.
#pragma once

#include <array>
#include <functional>
#include <vector>

#include <Eigen/Core>

#include "quad/arclength_polyline.hpp"

namespace crossquad {

struct WorstQuadRepairOptions {
  /// Quads below this scaled Jacobian are repaired (the corpus' quality floor is 0.3;
  /// a little above it so that a quad just over the floor is not left at it).
  double belowScaledJacobian = 0.5;
  /// Rounds, each with its rings of quads round each quad below the threshold that
  /// move with it (room for a sheared row to straighten). Each round finds the quads
  /// still below and their clusters again: a cluster that did not get better as a
  /// whole may, cut differently, in the next (android's worst, 0.15, stays with 4 rings
  /// and reaches 0.45 with 3).
  std::vector<int> ringsPerRound{4, 3, 6, 2, 5};
  int iterations = 200;    ///< L-BFGS iterations per cluster
  double legFloor = 0.25;  ///< as SmoothingOptions::cornerEnergyLegFloor
  /// The separatrix ends on smooth boundaries slide with their curves' vertices
  /// (sliding_chains.hpp); false: only the vertices inside boundary layout edges do.
  bool slideSeparatrixEnds = true;
  /// Each cluster is minimised once per power here (each corner's energy to that
  /// power, CornerEnergy::evaluate: the sum leans towards the worst corner as it
  /// grows) from the same start, and the best result is kept. No one power is best
  /// on the corpus: on soundcloud's worst cluster 1 and 2 leave it at 0.21 where 4
  /// reaches 0.51; on lamborghini's 2 reaches 0.22 where 4 stays at 0.07.
  std::vector<double> powers{1, 2, 4};
};

struct WorstQuadRepair {
  int quadsBelow = 0;                  ///< quads below the threshold at the start
  int clusters = 0;                    ///< connected groups of them (with their rings), over all rounds
  int rounds = 0;                      ///< rounds made
  int improved = 0;                    ///< clusters whose result was kept
  int iterations = 0;                  ///< L-BFGS iterations of the kept clusters
  int slidVertices = 0;                ///< curve vertices moved by the kept clusters
  double minBefore = 1, minAfter = 1;  ///< the mesh's smallest scaled Jacobian
};

/// Called with the curve vertices a kept cluster slid, to put them back onto the exact
/// curves (the polylines are chords); may be empty.
using SnapSlidVertices = std::function<void(const std::vector<int>& slid, std::vector<Eigen::Vector2d>& x)>;

/// Called on a cluster after its minimisation, before the snap: a smoother that must
/// not lower the cluster's local minima (the quad stage's mean smoother), given the
/// cluster's quads, its moving vertices and, per moving vertex, the polyline it slides
/// along or nullptr. The corner energy squares the worst corners at some cost to the
/// others; this gives the mean back (the aerofoil's one cluster: its worst 0.46 ->
/// 0.63, the mesh's 5th percentile kept).
using PolishCluster = std::function<void(std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 4>>& quads,
                                         const std::vector<int>& moving,
                                         const std::vector<const std::vector<Eigen::Vector2d>*>& slideAlong)>;

/// Repairs the quads of `quads` (counter-clockwise, indices into x) below the
/// threshold. `fixed[v]`: a vertex that must not move (on a curve, a layout node);
/// `slideAlong[v]` (empty, or one per vertex): a polyline that a fixed vertex may slide
/// along instead. A cluster's result is kept only if, after the polish and the snap,
/// its smallest scaled Jacobian is not lower, its quads below the threshold are better
/// (summed) and its mean is not lower; else its vertices go back.
WorstQuadRepair repairWorstQuads(std::vector<Eigen::Vector2d>& x, const std::vector<std::array<int, 4>>& quads,
                                 const std::vector<char>& fixed,
                                 const std::vector<const ArclengthPolyline*>& slideAlong,
                                 const WorstQuadRepairOptions& options = {}, const SnapSlidVertices& snap = {},
                                 const PolishCluster& polish = {});

}  // namespace crossquad
