// The run report of ../shared/CONTRACT.md section 3. Field names are binding; the
// sections of stages that have not run yet are absent rather than filled with zeros.

export interface MinMeanP5 {
  min: number;
  mean: number;
  p5: number;
}

export interface InputReport {
  domains: number;
  curves: number;
  corners: number;
  concaveCorners: number;
}

export interface TriangulationReport {
  vertices: number;
  triangles: number;
  minAngleDeg: number;
  /** Added: further quality figures of the background triangulation. */
  p1MinAngleDeg: number;
  maxAngleDeg: number;
  minEdgeOverH: number;
  maxEdgeOverH: number;
  obtuseOppositeConstrained: number;
  /** Added: free edges that span a passage of the domain (no vertex across it): the field is not resolved there. */
  narrowPassageEdges: number;
  /** Added: the shortest such edge over the background size (0 when there is none). */
  narrowestPassageOverH: number;
  boundaryVertices: number;
  constrainedEdges: number;
  interfaceEdges: number;
  refinementRounds: number;
  /**
   * Added: the finest edge length the gap grading asked for: the background size, or
   * 1.5 times the width of a narrow gap between two loops of a domain (not below
   * diagonal / 400), where it is graded (TriangulationOptions.gradeNarrowGaps). A
   * curve's or a domain's own size can ask for less.
   */
  finestSize: number;
}

export interface FieldReport {
  iterations: number;
  energyLinear: number;
  energyFinal: number;
  maxNormDeviation: number;
  linearSolves: number;
  solver: string;
  converged: boolean;
}

export interface SingularityEntry {
  x: number;
  y: number;
  valence: number;
  domain: string;
}

export interface SingularitiesReport {
  valence3: number;
  valence5: number;
  list: SingularityEntry[];
  /** Added: concave corners (geometric singularities) and whether every loop winds as it must. */
  concaveCorners: number;
  boundaryResolved: boolean;
}

export interface LayoutReport {
  blocks: number;
  threeSided: number;
  separatrices: number;
  /** Added: problems the partition found (repaired or not), and the smallest block side over h. */
  defects: number;
  unrepairedDefects: number;
  smallestBlockSideOverH: number;
  /**
   * Added: the defects counted per kind (the core's LayoutDefectKind: 'sliver',
   * 'repair-line', 'weak-corners', ...), repaired or not; kinds that did not occur are absent.
   */
  defectsByKind: Record<string, number>;
}

export interface QuadReport {
  quads: number;
  triangles: number;
  vertices: number;
  irregularInterior: number;
  /**
   * Added: the Poincare-Hopf minimum of irregularInterior (analysis/irregular_minimum.ts:
   * per domain |4 x Euler characteristic - sum over corners of (2 - round(angle / 90))|,
   * summed): irregularInterior - irregularMinimum is what the partition spent beyond it.
   */
  irregularMinimum: number;
  inverted: number;
  conforming: boolean;
  minAngleDeg: MinMeanP5;
  scaledJacobian: MinMeanP5;
  /** Added: the same figures per domain (by id), and what the interval assignment could not honour. */
  perDomain: Record<
    string,
    { quads: number; irregularInterior: number; inverted: number; minAngleDeg: MinMeanP5; scaledJacobian: MinMeanP5 }
  >;
  smoothedBlocks: number;
  /**
   * Added: per pattern (grid, midpoint, lens, corner-cut, ring-lens, transition), the blocks meshed
   * with it and the irregular interior vertices it added (its centres): those beyond the
   * field's singularities are the corner cuts' and ring lenses', and a size field's
   * transitions' (two valence-3 vertices per 3-to-1 template and the valence-6 ones
   * between templates inside the block; irregularInterior counts all).
   */
  patterns: Record<string, { faces: number; irregular: number }>;
  /** Added: blocks that took a more permissive pattern so that the interval assignment balances. */
  patternConversions: number;
}

/** Added: one boundary layer (geometry "boundaryLayers"), what was asked and what the strip achieved. */
export interface BoundaryLayerReport {
  /** The wall curves' ids. */
  curves: string[];
  firstHeight: number;
  growth: number;
  layers: number;
  /** firstHeight x (growth^layers - 1) / (growth - 1): how far the offset the method meshed against is from the wall. */
  thickness: number;
  /** The first layer's height over the wall, over every ray (on a mitre's bisector at a corner: over the two sides' lines). */
  firstHeightAchieved: { min: number; max: number };
  /** Largest ratio of neighbouring layer heights along a ray. */
  growthMax: number;
  /** Largest angle between a ray and the wall's normal at its foot, over the rays from smooth points of the wall. */
  orthogonalityMaxDeg: number;
  /** Largest ratio of the outer mesh's first edge inward from the offset to the last layer's height. */
  outerRatioMax: number;
  /** Rays (wall-to-offset lines of vertices), those from corners of the wall (a mitre's bisector, a fan's rays, a corner block's sides), fans, corner blocks (n x n grids where straight walls meet at a domain angle below 120 degrees), quads of the strip. */
  rays: number;
  cornerRays: number;
  fans: number;
  cornerBlocks: number;
  quads: number;
}

export interface OptionsReport {
  size: number;
  backgroundSize: number;
  mode: 'joint' | 'separate';
  /** Added: whether a mirror-symmetric input may be meshed on its half or quarter. */
  symmetry: boolean;
}

/** Added: the mirror axes a symmetric input was meshed with (its half or quarter solved, then reflected). */
export interface SymmetryReport {
  axes: { point: [number, number]; direction: [number, number] }[];
  /** Copies of the fundamental domain that make the domain (2 or 4). */
  copies: number;
  /** Triangles of the fundamental domain's triangulation, on which field and layout were solved. */
  fundamentalTriangles: number;
}

export interface TimingsReport {
  triangulate?: number;
  field?: number;
  singularities?: number;
  separatrices?: number;
  layout?: number;
  quads?: number;
  total: number;
  [stage: string]: number | undefined;
}

export interface Report {
  input: InputReport;
  triangulation?: TriangulationReport;
  field?: FieldReport;
  singularities?: SingularitiesReport;
  layout?: LayoutReport;
  quad?: QuadReport;
  symmetry?: SymmetryReport;
  /** Added: present when the geometry has boundary layers; the quad section then counts the strips' quads too. */
  boundaryLayers?: BoundaryLayerReport[];
  options: OptionsReport;
  timingsMs: TimingsReport;
  /** Problems that did not stop the run but that a user should know about. */
  warnings: string[];
  /** Present when a stage failed: the report then holds the stages before it. */
  error?: { message: string };
  /**
   * Added: the attempts that failed before this one, each on another background
   * triangulation (background_retry.ts); empty when the first attempt meshed. The
   * sections above are those of the last attempt (of the first one when all failed).
   */
  retries: { backgroundSize: number; stage: string; error: string }[];
  /**
   * Added: present when the first mesh had quads below the quality floor (0.3, less at
   * corners sharper than 17 degrees) and was meshed again on a background half as
   * fine: how many were below and the worst, how many below on the finer background
   * (absent when that run failed), and which mesh this report is of.
   */
  qualityRefinement?: {
    backgroundSize: number;
    below: number;
    worst?: { scaledJacobian: number; floor: number; at: [number, number] };
    finerBackgroundSize: number;
    finerBelow?: number;
    kept: 'first' | 'finer';
  };
}

/** The report of a run where every stage ran (what `Mesher.mesh` returns). */
export type CompleteReport = Report & Required<Pick<Report, 'triangulation' | 'field' | 'singularities' | 'layout' | 'quad'>>;
