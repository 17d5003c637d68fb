// The parsed, validated geometry model: what `parseGeometry` returns and what the
// background triangulation consumes. Raw JSON (CONTRACT.md section 1) goes in,
// this comes out; nothing downstream ever looks at the raw JSON again.

export type Vec2 = readonly [number, number];

/** A point on a smooth piece of a curve, evaluated from the exact curve (not from samples). */
export interface CurveSample {
  point: Vec2;
  /** Unit tangent in the direction of increasing parameter. */
  tangent: Vec2;
  /** Signed curvature (positive when the curve turns left, i.e. counter-clockwise). */
  curvature: number;
}

/**
 * A C1 piece of a curve between two corners. The parameter u runs over [0, 1];
 * it need not be proportional to arc length (the sampler builds its own table).
 */
export interface SmoothPiece {
  /** Arc length of the piece. */
  readonly length: number;
  /**
   * Parameters in (0, 1) where the piece bends without being a corner (a polyline
   * vertex turning less than cornerAngleDeg, a joint of svg segments): the exact
   * boundary passes through these points, so the sampler keeps them.
   */
  readonly knots?: readonly number[];
  evaluate(u: number): CurveSample;
}

export type CurveType = 'line' | 'polyline' | 'spline' | 'arc' | 'svg';

export interface Curve {
  /** The id from the input JSON ("<id>#1", "<id>#2", ... for the parts of a curve cut at a pinch). */
  readonly id: string;
  /** Position in `Geometry.curves`; the tag written on boundary edges. */
  readonly index: number;
  readonly type: CurveType;
  /** A closed curve (full circle, closed spline, closed svg path) forms a loop on its own. */
  readonly closed: boolean;
  /** Consecutive smooth pieces; the joints between pieces are corners of the curve. */
  readonly pieces: readonly SmoothPiece[];
  readonly length: number;
  /** Index into `Geometry.vertices` of the curve's start and end (equal when closed). */
  readonly startVertex: number;
  readonly endVertex: number;
  /** Optional target size from the input (`"size"` on the curve), else undefined. */
  readonly size: number | undefined;
  /**
   * Optional exact number of mesh edges along the whole curve (`"segments"`), kept by
   * the interval assignment, else undefined. Dropped from the parts of a curve cut at a pinch.
   */
  readonly segments: number | undefined;
  /**
   * Optional grading of its points (`"grading": r`: neighbouring segments in ratio r
   * from the curve's start; `{"bump": r}`: from both ends towards the middle), else undefined.
   */
  readonly grading: CurveGrading | undefined;
}

/** `"grading"` of a curve. */
export interface CurveGrading {
  readonly ratio: number;
  readonly bump: boolean;
}

/**
 * A geometric vertex: a curve end (shared by every curve that ends there) or, for a
 * closed curve, its start point. Curve ends are always kept as triangulation points.
 */
export interface GeometryVertex {
  readonly index: number;
  readonly point: Vec2;
  /** Indices of the curves that start or end here. */
  readonly curves: readonly number[];
}

/** A use of a curve in a loop, in the loop's running direction. */
export interface LoopCurve {
  readonly curve: number;
  /** True when the loop runs the curve from its end to its start. */
  readonly reversed: boolean;
}

export interface Loop {
  /** Curves in boundary order, chained end to end. */
  readonly curves: readonly LoopCurve[];
  /** Signed area enclosed as the loop runs (positive = counter-clockwise). */
  readonly signedArea: number;
  /** Position of the loop in its domain: 0 is the outer boundary, > 0 a hole. */
  readonly indexInDomain: number;
}

export interface Domain {
  /** The id from the input JSON ("<id>#2", ... for the further lobes of an outer loop split at a pinch). */
  readonly id: string;
  readonly index: number;
  /** loops[0] is the outer boundary, the others are holes. */
  readonly loops: readonly Loop[];
  readonly size: number | undefined;
}

export interface BoundingBox {
  readonly min: Vec2;
  readonly max: Vec2;
}

/** `"sizeField"`: size sizeMin within distMin of the curves, rising linearly to sizeMax at distMax. */
export interface SizeField {
  /** Curve indices (every part of a curve cut at a pinch). */
  readonly curves: readonly number[];
  readonly sizeMin: number;
  readonly sizeMax: number;
  readonly distMin: number;
  readonly distMax: number;
  /**
   * Whether a block where the field makes a sheet carry its fine spacing three times
   * too far may end it in a row of 3-to-1 transitions (default false; src/quad/block_pattern.hpp).
   */
  readonly transitions?: boolean;
}

/** One of `"boundaryLayers"`: layers of quads along whole loops of curves (boundary_layer/). */
export interface BoundaryLayer {
  /** Curve indices (every part of a curve cut at a pinch). */
  readonly curves: readonly number[];
  readonly firstHeight: number;
  readonly growth: number;
  readonly layers: number;
}

export interface Geometry {
  readonly name: string;
  /** The input's `"sizeField"`, if it has one. */
  readonly sizeField?: SizeField;
  /** The input's `"boundaryLayers"`, if it has any. */
  readonly boundaryLayers?: readonly BoundaryLayer[];
  /**
   * The input as read (a JSON value), kept when it has boundary layers: the domain
   * less the layers is built from it (boundary_layer/offset_loops.ts).
   */
  readonly input?: unknown;
  readonly curves: readonly Curve[];
  readonly vertices: readonly GeometryVertex[];
  readonly domains: readonly Domain[];
  readonly bbox: BoundingBox;
  /** Length of the bounding box diagonal: the scale every relative tolerance uses. */
  readonly diagonal: number;
}

/**
 * What the reader does with pinches, loops touching themselves or each other at an
 * isolated point that is a vertex of every passage through it (pinch.ts):
 * - 'split' (default): cut the curves there and split the loops into simple loops (an
 *   outer loop into lobes, one domain each: the first keeps the id, the others are
 *   appended as "<id>#2", ...; a cut curve becomes "<id>#1", "<id>#2", ...); loops of a
 *   domain may share such a vertex. A loop listed curve by curve that passes twice
 *   through one of its own curve ends stays a 'self-intersection' error;
 * - 'split-all': split that case too;
 * - 'refuse': every touching is an error.
 * Passages crossing at the point, or running on together, are always an error.
 */
export type PinchMode = 'split' | 'split-all' | 'refuse';

export interface GeometryOptions {
  /** A polyline or svg path vertex is a corner where the turn exceeds this (degrees). Default 30. */
  cornerAngleDeg?: number;
  /** Loops touching at isolated vertices (PinchMode). Default 'split'. */
  pinches?: PinchMode;
}

/** Which kind of fault an input has; `GeometryError.kind`. */
export type GeometryErrorKind =
  | 'syntax' // not JSON, wrong types, missing fields
  | 'empty' // no curves or no domains
  | 'duplicate-id'
  | 'unknown-id'
  | 'non-finite'
  | 'zero-length'
  | 'too-few-points'
  | 'bad-arc'
  | 'bad-svg'
  | 'open-loop'
  | 'loop-twice'
  | 'curve-used-thrice'
  | 'self-intersection'
  | 'hole-outside'
  | 'holes-overlap'
  | 'overlapping-domains'
  | 'too-large'
  | 'odd-segments'; // the fixed segment counts round a domain add up to an odd number

/** Bad input: the message names the curve, loop or domain at fault. */
export class GeometryError extends Error {
  readonly kind: GeometryErrorKind;
  constructor(kind: GeometryErrorKind, message: string) {
    super(message);
    this.name = 'GeometryError';
    this.kind = kind;
  }
}
