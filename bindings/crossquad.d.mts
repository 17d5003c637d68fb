// The one description of the data crossing the WebAssembly boundary: the types of
// the Embind module (Emscripten 3.1.6 cannot emit them). bindings/embind.cpp builds
// these objects; tests/js/core_shapes.test.ts checks every object a run returns
// against the declarations here, key by key (no undeclared key, none missing, typed
// arrays of the declared constructor), so a change on one side fails until the other
// follows. docs/format.md says where each piece is specified.

export interface CoreMeshInput {
  positions: Float64Array;
  triangles: Uint32Array;
  triangleDomain: Int32Array;
  constrainedEdges: Uint32Array;
  constrainedEdgeCurve: Int32Array;
  tangentVertex: Uint32Array;
  tangentCurve: Int32Array;
  tangentDirection: Float64Array;
  cornerVertices: Uint32Array;
  domainCount: number;
  curveCount: number;
  /** For a triangulation of the fundamental domain of a mirror-symmetric input (see src/symmetry). */
  mirrorAxes?: CoreMirrorAxis[];
}

/** A mirror axis: the fundamental mesh's edges of curve `curve` lie on it (curve >= the input's curve count). */
export interface CoreMirrorAxis {
  point: [number, number];
  direction: [number, number];
  curve: number;
  /** Per input curve: the curve it is reflected onto. */
  curveMirror: Int32Array;
}

export interface CoreMeshSummary {
  vertices: number;
  triangles: number;
  edges: number;
  constrainedEdges: number;
  interfaceEdges: number;
  constrainedVertices: number;
  loopsPerDomain: Int32Array;
  areaPerDomain: Float64Array;
  minEdgeLength: number;
  maxEdgeLength: number;
  minAngleDeg: number;
  maxAngleDeg: number;
  obtuseOppositeConstrained: number;
  /** Free edges joining two boundary vertices far apart along the boundary: passages with no vertex across. */
  narrowPassageEdges: number;
  /** Length of the shortest such edge (0 when there is none) and its midpoint. */
  narrowestPassage: number;
  narrowestPassageX: number;
  narrowestPassageY: number;
}

export interface CoreFailure {
  ok: false;
  /** 'input': the data handed in is wrong; 'internal': the core failed. */
  errorKind: 'input' | 'internal';
  error: string;
}

export type CoreResult<T> = ({ ok: true } & T) | CoreFailure;

export interface FieldSolveOptions {
  /** 'newton' (default, fast), 'paper-lagrange' (eq. 7), 'paper-tangent' (same step, tangent form). */
  method?: 'newton' | 'paper-lagrange' | 'paper-tangent';
  /** Converged when the largest change of the field in one iteration is below this. Default 1e-6. */
  tolerance?: number;
  maxIterations?: number;
}

export interface FieldIterationInfo {
  iteration: number;
  energy: number;
  maxChange: number;
  linearSolves: number;
  step: string;
  /** 0 on the background mesh, l > 0 on the l-th coarse level of the multilevel Newton. */
  level: number;
}

export interface CoreField {
  /** n unit representation vectors (cos 4t, sin 4t), interleaved. */
  field: Float64Array;
  /** The linear step's field (section 2.3), |u| <= 1. */
  linearField: Float64Array;
  energyLinear: number;
  energyFinal: number;
  iterations: number;
  linearSolves: number;
  converged: boolean;
  cancelled: boolean;
  finalMaxChange: number;
  maxNormDeviation: number;
  solver: string;
  dirichletVertices: number;
  freeCorners: Int32Array;
  /** J after the first normalisation, then after every iteration. */
  energyHistory: Float64Array;
  secondsLinear: number;
  secondsNormalisation: number;
  /** Multilevel Newton: iterations on the background mesh and on the coarse levels, solves there, unknowns per level (finest first). */
  fineIterations: number;
  coarseIterations: number;
  coarseLinearSolves: number;
  levelUnknowns: Int32Array;
}

export interface CoreSingularity {
  x: number;
  y: number;
  index: number;
  valence: number;
  domain: number;
  triangle: number;
  vertex: number;
}

export interface CoreConcaveCorner {
  x: number;
  y: number;
  angleDeg: number;
  domain: number;
  vertex: number;
}

export interface CoreLoopWinding {
  domain: number;
  loop: number;
  discreteWinding: number;
  geometricWinding: number;
  ambiguousCorners: number;
  resolved: boolean;
}

export interface CoreSingularities {
  singularities: CoreSingularity[];
  concaveCorners: CoreConcaveCorner[];
  loops: CoreLoopWinding[];
  boundaryResolved: boolean;
  valence3: number;
  valence5: number;
}

export type LayoutNodeKind = 'boundary-corner' | 'singularity' | 'crossing' | 'boundary-end' | 'interface-crossing';

/** What a layout defect is (LayoutDefectKind in src/layout/block_layout.hpp), by the step that found it. */
export type LayoutDefectKind =
  | 'separatrix-start'
  | 'twin-separatrix'
  | 'limit-cycle-cut'
  | 'degenerate-separatrix'
  | 'stopped-separatrix'
  | 'line-into-sharp-tip'
  | 'dangling-end'
  | 'sliver'
  | 'crossing'
  | 'repair-line'
  | 'lens'
  | 'singularity-without-lines'
  | 'not-simply-connected'
  | 'mixed-domains'
  | 'cut-open-face'
  | 'weak-corners'
  | 'corners-taken-back'
  | 'too-few-corners'
  | 'short-side';

export interface CoreLayoutDefect {
  kind: LayoutDefectKind;
  /** The same in words, with where and how much. */
  what: string;
  x: number;
  y: number;
  repaired: boolean;
}

export interface CoreLayoutNode {
  x: number;
  y: number;
  kind: LayoutNodeKind;
  valence: number;
  meshVertex: number;
}

export interface CoreBlockSide {
  /** Layout edge indices along the side, and whether each is run backwards. */
  edges: number[];
  reversed: boolean[];
}

export interface CoreBlock {
  domain: number;
  /** Layout node indices, counter-clockwise: 4, or 3 for a three-sided block. */
  corners: number[];
  sides: CoreBlockSide[];
  threeSided: boolean;
}

export interface CoreLayout {
  nodes: CoreLayoutNode[];
  edgeFrom: Int32Array;
  edgeTo: Int32Array;
  /** Input curve of each edge, or -1 for a separatrix edge. */
  edgeCurve: Int32Array;
  edgeSeparatrix: Int32Array;
  /** Edge e's polyline is points edgePointOffsets[e] .. edgePointOffsets[e+1]-1 of edgePoints (x, y interleaved). */
  edgePoints: Float64Array;
  edgePointOffsets: Uint32Array;
  blocks: CoreBlock[];
  separatrices: { startNode: number; endNode: number; endReason: string }[];
  separatrixPoints: Float64Array;
  separatrixPointOffsets: Uint32Array;
  defects: CoreLayoutDefect[];
  threeSided: number;
  smallestBlockSide: number;
  h: number;
  secondsSeparatrices: number;
  secondsLayout: number;
}

export interface QualityStats {
  min: number;
  mean: number;
  p5: number;
}

export interface CoreQuadQuality {
  quads: number;
  triangles: number;
  vertices: number;
  boundaryVertices: number;
  irregularInterior: number;
  inverted: number;
  conforming: boolean;
  nonConformingEdges: number;
  minAngleDeg: QualityStats;
  scaledJacobian: QualityStats;
  domains: {
    domain: number;
    quads: number;
    vertices: number;
    irregularInterior: number;
    inverted: number;
    minAngleDeg: QualityStats;
    scaledJacobian: QualityStats;
  }[];
}

export interface CoreQuadMesh {
  positions: Float64Array;
  /** 4 vertex indices per quad, counter-clockwise. */
  quads: Uint32Array;
  quadBlock: Int32Array;
  quadDomain: Int32Array;
  /** Per vertex: its curve, -1 off curves and at corners of several curves. */
  vertexCurve: Int32Array;
  curveEdges: Uint32Array;
  curveEdgeCurve: Int32Array;
  scaledJacobian: Float64Array;
  minAngleDeg: Float64Array;
  valence: Int32Array;
  /** Segments per layout edge (the interval assignment). */
  edgeSegments: Int32Array;
  quality: CoreQuadQuality;
  blockGrids: {
    block: number;
    domain: number;
    threeSided: boolean;
    /** How the block was meshed: "grid", "midpoint", "lens", "corner-cut", "ring-lens" or "transition". */
    pattern: string;
    corners: number;
    /** Interior vertices of valence other than 4 that its pattern added. */
    patternIrregular: number;
    size0: number;
    size1: number;
    firstQuad: number;
    quads: number;
    minScaledJacobianInterpolated: number;
    minScaledJacobian: number;
    smoothed: boolean;
  }[];
  /**
   * The structured grids (a four-sided block's grid, a pattern block's sub-grids): grid g
   * belongs to block gridBlock[g], has gridSize[2g] x gridSize[2g+1] segments and its
   * (M + 1)(N + 1) nodes, node (i, j) at j (M + 1) + i, are gridNodes[gridNodeOffsets[g] ..].
   * Empty for a mesh unfolded from a mirror-symmetric part.
   */
  gridBlock: Int32Array;
  gridSize: Int32Array;
  gridNodes: Uint32Array;
  gridNodeOffsets: Uint32Array;
  /** Blocks given a more permissive pattern than their default so that the interval assignment balances. */
  patternConversions: number;
  warnings: string[];
  /**
   * Milliseconds; smoothBlocks, smoothAcross, smoothCorners and smoothRepair are the parts
   * of smooth (each block on its own, the passes across block sides, the corner-energy
   * smoothing of the whole mesh, the worst-quad repair).
   */
  timingsMs: {
    intervals: number;
    discretise: number;
    interpolate: number;
    smooth: number;
    smoothBlocks: number;
    smoothAcross: number;
    smoothCorners: number;
    smoothRepair: number;
    quality: number;
    total: number;
  };
}

export interface QuadMeshCoreOptions {
  size: number;
  curveSizes?: Float64Array;
  domainSizes?: Float64Array;
  /** By curve: the exact segment count of the whole curve ("segments" in the geometry JSON), 0 where free. */
  curveSegments?: Int32Array;
  /** By curve: the grading ratio between neighbouring segments ("grading"), 0 or 1 where uniform; with curveStart. */
  curveGrading?: Float64Array;
  /** By curve: 1 where the grading is a bump (fine at both ends). */
  curveGradingBump?: Int32Array;
  /** By curve: x, y of its start, where its grading starts. */
  curveStart?: Float64Array;
  /**
   * A distance size field ("sizeField"): size sizeMin within distMin of the curves (indices), rising linearly to
   * sizeMax at distMax; transitions (default false): blocks may become 3-to-1 transitions.
   */
  sizeField?: { curves: Int32Array; sizeMin: number; sizeMax: number; distMin: number; distMax: number; transitions?: boolean };
  /** x, y pairs: where the exact curves bend without a corner (knots of their smooth pieces); the mesh puts a point on each where it can. */
  kinkPoints?: Float64Array;
}

/** One background mesh and every stage's result on it. Call delete() when done. */
export interface CoreSession {
  /** With input.mirrorAxes, `mesh` is the unfolded full mesh the later results refer to. */
  load(input: CoreMeshInput): CoreResult<{ summary: CoreMeshSummary; mesh?: CoreMeshInput }>;
  solveField(options: FieldSolveOptions, onIteration?: (info: FieldIterationInfo) => boolean | void): CoreResult<CoreField>;
  findSingularities(): CoreResult<CoreSingularities>;
  buildLayout(options: { mode?: 'joint' | 'separate' }): CoreResult<CoreLayout>;
  layoutSvg(): CoreResult<{ svg: string }>;
  meshBlocks(
    options: QuadMeshCoreOptions,
    snapToCurves?: (curves: Int32Array, points: Float64Array) => Float64Array,
  ): CoreResult<CoreQuadMesh>;
  delete(): void;
}

export interface CoreQuadMeshInput {
  positions: Float64Array;
  /** 4 vertex indices per quad, counter-clockwise. */
  quads: Uint32Array;
  quadDomain: Int32Array;
  /** Mesh edges (pairs of vertex indices) that must bound exactly one quad: the conformity check's boundary. */
  boundaryEdges: Uint32Array;
}

export interface CoreQuadMeasurement {
  quality: CoreQuadQuality;
  /** Per quad. */
  scaledJacobian: Float64Array;
  minAngleDeg: Float64Array;
  /** Per vertex. */
  valence: Int32Array;
}

export interface CrossquadModule {
  CoreSession: new () => CoreSession;
  analyzeTriangulation(input: CoreMeshInput): CoreResult<{ summary: CoreMeshSummary }>;
  /** The quality of any quad mesh, measured as the quad stage measures its own (the boundary layers' strips). */
  measureQuadMesh(input: CoreQuadMeshInput): CoreResult<CoreQuadMeasurement>;
  HEAP8: Int8Array;
}

export interface CrossquadModuleOptions {
  wasmBinary?: ArrayBuffer | Uint8Array;
  locateFile?: (path: string, prefix: string) => string;
  instantiateWasm?: (imports: WebAssembly.Imports, done: (instance: WebAssembly.Instance) => void) => object;
}

declare function createCrossquadModule(options?: CrossquadModuleOptions): Promise<CrossquadModule>;
export default createCrossquadModule;
