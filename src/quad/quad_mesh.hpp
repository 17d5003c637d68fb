// The block-structured quad mesh of a block layout (paper section 4), in order:
//   interval assignment (interval_assignment.hpp) -> points on every layout edge,
//   once, snapped onto the exact curves (edge_discretisation.hpp) -> one Coons patch
//   per four-sided block, three patches per three-sided block (transfinite_
//   interpolation.hpp, three_sided_block.hpp) -> smoothing of the blocks that fold or
//   are poor (smoothing.hpp) -> untangling across block sides where a block is still
//   folded (untangleAcrossBlocks) -> the no-inversion check -> across block sides, a
//   minimum pass around the poor quads (optimiseMinScaledJacobian) and a mean pass
//   that slides curve vertices along their curves (smoothMeanScaledJacobian; both
//   never lower a local minimum; the slid vertices are snapped onto the exact curves
//   again) -> quality (quad_quality.hpp).
// One global vertex array: layout nodes, then edge interiors, then block interiors;
// a vertex on a shared edge exists once because the edge is discretised once, so the
// mesh conforms by construction (no merging by tolerance).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "layout/block_layout.hpp"
#include "quad/block_pattern.hpp"
#include "quad/curve_grading.hpp"
#include "quad/edge_discretisation.hpp"
#include "quad/quad_quality.hpp"
#include "quad/size_field.hpp"
#include "quad/smoothing.hpp"

namespace crossquad {

struct QuadMeshOptions {
  double size = 0;                 ///< target quad edge length (> 0)
  std::vector<double> curveSizes;  ///< by input curve index; 0 or absent = unset
  /// Where the exact curves bend without a corner (knots of their smooth pieces: a
  /// polyline's vertices, joints of svg segments); the mesh has a point on each where
  /// it can (polyline_kinks.hpp). Not given: found from the edges' polylines.
  std::optional<std::vector<Eigen::Vector2d>> kinkPoints;
  std::vector<double> domainSizes;   ///< by domain index; 0 or absent = unset
  double sizeTolerance = 0.3;        ///< see IntervalAssignmentOptions
  std::vector<int> fixedSegments;    ///< by layout edge, see IntervalAssignmentOptions
  std::vector<int> minimumSegments;  ///< by layout edge: least counts (see curvedEdgesToRefine)
  /// By input curve: the exact segment count of the whole curve (0 or absent: free);
  /// see IntervalAssignmentOptions::curveSegments. Those edges are left out of the
  /// coarsening rounds below and of curvedEdgesToRefine: the user's count stands.
  std::vector<int> curveSegments;
  /// By input curve: grading of its points (curve_grading.hpp; absent: uniform), and
  /// where each curve starts (the grading runs from there). Graded curves' vertices
  /// never slide in the smoothing, which would undo the spacing.
  std::vector<CurveGrading> curveGrading;
  std::vector<Eigen::Vector2d> curveStart;
  /// A size field (size_field.hpp): every layout edge not fixed or graded cut by
  /// equidistribution of 1 / size; the curve vertices then never slide. Its curves:
  /// sizeFieldCurves (the pipeline fills sizeField.segments from them).
  DistanceSizeField sizeField;
  std::vector<int> sizeFieldCurves;
  /// With a size field: a four-sided block whose side gets, meshed as a grid, at
  /// least 3 times its target count while the opposite side asks for at least twice
  /// as many is meshed as a 3-to-1 transition (block_pattern.hpp, quad_mesh.cpp
  /// chooseTransitions), so that the fine sheet ends there. Off by default ("sizeField":
  /// {"transitions": true} turns it on): on the corpus with a size field they lowered
  /// the minimum of 43 of the 70 shapes that took them and raised it in 12
  /// (bench/corpus/size_field_transitions.mjs), the templates' corners being 45
  /// degrees at best and the counts they change moving poor quads elsewhere.
  bool sizeFieldTransitions = false;
  /// A curved layout edge (on a curve, turning by more than 20 degrees along it)
  /// that balancing makes more than this many times coarser than its target gets at
  /// least its target count, and the counts are solved again (the mesh boundary
  /// would otherwise cut across the curve: fuzz arcs_splines-s7-i39, an arc of 29
  /// target segments cut into 5, 0.5% of the area lost). Still that coarse after the
  /// thin-block rounds, the layout is refused (throw). A straight edge so coarsened
  /// is only a warning (the quads along it are long, the mesh is still exact). Edges
  /// of fewer than this many target segments are left alone. 0 disables it.
  double maxCoarsening = 4.0;
  int maxBranchNodes = 20000;
  SnapToCurves snapToCurves;  ///< optional: every point placed on a curve, then those the smoothing slid
  SmoothingOptions smoothing;
  /// false only for debugging tools (tools/layout_picture): a block left with
  /// inverted quads is then a warning, and the mesh is returned to be looked at.
  bool refuseInverted = true;
};

/// What was done to one block.
struct BlockGrid {
  int block = -1, domain = -1;
  bool threeSided = false;
  PatternKind pattern = PatternKind::Grid;  ///< how it was meshed (block_pattern.hpp)
  int corners = 4;
  int patternIrregular = 0;                  ///< interior vertices of valence != 4 its pattern added (its centres)
  std::array<int, 2> size{0, 0};             ///< grid: segments along side 0 (and 2), side 1 (and 3)
  std::array<int, 3> spokes{0, 0, 0};        ///< three-sided: s_a, s_b, s_c
  int firstQuad = 0, quads = 0;              ///< its quads are [firstQuad, firstQuad + quads)
  double minScaledJacobianInterpolated = 0;  ///< after the interpolation
  double minScaledJacobian = 0;              ///< final
  bool smoothed = false;
  int winslowIterations = 0;  ///< 0 when Winslow was not run or not kept
  int optimiserMoves = 0;
  /// Its own smoothing left it folded and the global barrier untangler unfolded it
  /// (foldover_free_untangling.hpp).
  bool foldoverFreeUntangled = false;
};

/// A mesh edge along a boundary or interface curve (for the .msh 1D elements).
struct CurveSegment {
  std::array<int, 2> vertices{-1, -1};
  int curve = -1;
  int layoutEdge = -1;
};

struct QuadMeshTimings {
  double intervals = 0, discretise = 0, interpolate = 0, smooth = 0, quality = 0, total = 0;  ///< milliseconds
  /// The parts of `smooth`: each block on its own (Winslow, untangling, its minimum),
  /// the passes across block sides (untangling, minimum, mean), the corner-energy
  /// smoothing of the whole mesh, the worst-quad repair.
  double smoothBlocks = 0, smoothAcross = 0, smoothCorners = 0, smoothRepair = 0;
};

struct QuadMesh {
  std::vector<Eigen::Vector2d> vertices;
  std::vector<std::array<int, 4>> quads;  ///< counter-clockwise vertex indices
  std::vector<int> quadBlock, quadDomain;
  std::vector<int> vertexCurve;  ///< per vertex: its curve, -1 off curves and at corners of several curves
  std::vector<CurveSegment> curveSegments;
  std::vector<int> edgeSegments;      ///< per layout edge (interval assignment)
  std::vector<BlockGrid> blockGrids;  ///< per block
  /// Every structured grid of the mesh: a four-sided block's one grid, a pattern
  /// block's sub-grids (for multi-block output, .p3d). Empty for a mesh unfolded
  /// from a mirror-symmetric part.
  struct StructuredGrid {
    int block = -1;
    int M = 0, N = 0;       ///< segments along i and j
    std::vector<int> grid;  ///< (M + 1)(N + 1) vertex indices, node (i, j) at j (M + 1) + i
  };
  std::vector<StructuredGrid> structuredGrids;
  QuadQuality quality;
  std::vector<std::string> warnings;
  int globalSmoothingSweeps = 0, globalSmoothingMoves = 0;  ///< the final global smoothing
  int crossBlockUntangleMoves = 0;     ///< moves of the untangling across block sides (0: not needed)
  int crossBlockFoldoverFreeRuns = 0;  ///< rounds of it in which the global barrier untangler was kept
  int slidVertices = 0;                ///< curve vertices the global smoothing moved along their curve
  int globalMinMoves = 0;              ///< moves of the minimum pass across block sides (before the mean smoothing)
  int cornerEnergyIterations = 0;      ///< of the final corner-energy smoothing, when kept (0: not run or not kept)
  WorstQuadRepair worstQuadRepair;     ///< the last pass, on the quads still below its threshold
  /// Blocks given a more permissive pattern than their default (a corner cut, a ring
  /// lens) because no interval assignment balanced them otherwise.
  int patternConversions = 0;
  /// Times the quad stage ran again because a block stayed folded (with that block's
  /// next pattern).
  int foldRemeshes = 0;
  QuadMeshTimings timingsMs;
};

/// Throws std::invalid_argument for bad options or a malformed layout (the message
/// names the block) and std::runtime_error when no balanced interval assignment
/// exists even with corner cuts, or a quad is still inverted after smoothing (naming
/// the block and where).
QuadMesh meshBlocks(const BlockLayout& layout, const QuadMeshOptions& options);

/// Least segment counts by layout edge for meshing `layout` again when its mesh
/// `mesh` loses area along curves: every curve edge whose chords pass farther from
/// the curve than a chord turning by 27 degrees would (the warning of meshBlocks) gets
/// twice its count; empty when there is none.
std::vector<int> curvedEdgesToRefine(const BlockLayout& layout, const QuadMesh& mesh,
                                     const std::vector<int>& curveSegments = {});

}  // namespace crossquad
