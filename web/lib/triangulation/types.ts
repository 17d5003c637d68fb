// The background triangulation T_h (paper section 1.2): what `triangulate` returns
// and what crosses to the C++ core as flat typed arrays (no call per element).

import type { LoopGap } from '../analysis/loop_gap.js';

export interface TriangulationOptions {
  /** Target edge length h of the background triangles. */
  size: number;
  /** The boundary tangent may turn by at most this much between samples (degrees). Default 20. */
  maxTurnDeg?: number;
  /** Smallest angle the refinement aims for (degrees). Default 30. */
  minAngleDeg?: number;
  /** Bound on batched refinement rounds. Default 80. */
  maxRefinementRounds?: number;
  /** Rotation of the interior hexagonal lattice (radians). Default 0.38. */
  latticeRotation?: number;
  /**
   * Finer triangles in the gaps between two loops of a domain narrower than size / 1.5
   * (an aerofoil's slots, a hole next to the outer boundary): 1.5 times the gap's width
   * there (not below diagonal / 400), graded back to size at slope 0.3
   * (background_size.ts). Default true; false: uniform at size everywhere.
   */
  gradeNarrowGaps?: boolean;
  /**
   * The gap sites to grade at (input coordinates; loopGapSites of analysis/loop_gap.ts).
   * Default: found on the geometry triangulated. The mirror-symmetry path passes the
   * whole input's: a hole that straddles the axis joins the outer boundary in one loop
   * of the half, where no gap between two loops is left to find.
   */
  gapSites?: readonly LoopGap[];
}

export interface TriangulationQuality {
  vertices: number;
  triangles: number;
  /** Smallest angle over all triangles (degrees). */
  minAngleDeg: number;
  /** 1st percentile of the per-triangle minimum angle (degrees). */
  p1MinAngleDeg: number;
  /** Largest angle over all triangles (degrees). */
  maxAngleDeg: number;
  /** Shortest and longest edge divided by h. */
  minEdgeOverH: number;
  maxEdgeOverH: number;
  /** Triangles with an angle > 90 degrees opposite a boundary or interface edge (should be 0). */
  obtuseOppositeConstrained: number;
  /** Boundary samples and constrained edges. */
  boundaryVertices: number;
  constrainedEdges: number;
  refinementRounds: number;
  /** The h used. */
  size: number;
  /**
   * The finest size the gap grading asks for: size, or less in a narrow gap
   * (gradeNarrowGaps). A curve's or a domain's own size can ask for less.
   */
  finestSize: number;
}

export interface Triangulation {
  /** n vertices, interleaved x, y, in the input's coordinates. */
  positions: Float64Array;
  /** m triangles, 3 vertex indices each, counter-clockwise (y up). */
  triangles: Uint32Array;
  /** Domain index (Geometry.domains) of each triangle. */
  triangleDomain: Int32Array;
  /** k constrained edges (every boundary and interface edge), 2 vertex indices each. */
  constrainedEdges: Uint32Array;
  /** Curve index (Geometry.curves) of each constrained edge. */
  constrainedEdgeCurve: Int32Array;
  /**
   * Exact boundary tangents, one entry per (vertex, curve piece meeting there): a
   * smooth boundary point has one, a corner two (three at an interface T-junction).
   * Taken from the exact curve, not from the chords. Unit vectors, sign arbitrary.
   */
  tangentVertex: Uint32Array;
  tangentCurve: Int32Array;
  tangentDirection: Float64Array;
  /** Added: index of the piece (Curve.pieces) of each tangent entry. */
  tangentPiece: Int32Array;
  /** Vertices that are geometric vertices or piece joints (curve ends, polyline corners). */
  cornerVertices: Uint32Array;
  quality: TriangulationQuality;
}
