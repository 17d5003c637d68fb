// Retrying a failed run on a different background triangulation.
//
// The block layout is built from the singularities and separatrices of a field
// solved on one triangulation, and most of the ways it fails are accidents of that
// triangulation rather than of the shape: two valence-5 singularities that land
// 0.004 apart at a trailing edge, a separatrix that passes a singularity at a
// hundredth of an edge, a line that grazes a corner. Moved by a fraction of an edge
// (another background size moves every lattice vertex), the accident is gone.
// Measured on 720 fuzz cases (seed 7): 101 failed at the default background size;
// 93 meshed at one of the sizes below, 2 at none of them. The shape's own limits (a
// passage narrower than any edge) do not go away this way and still fail, with the
// first attempt's message.
//
// Every retry is reported (MeshResult.report.retries and a warning): the mesh the
// caller gets is then a mesh of the same geometry with its field solved on another
// triangulation, which is a valid result, not a silent one.
import { InputError, InternalError } from './errors.js';
import { GeometryError } from './geometry/types.js';

/**
 * Background sizes tried after the first, as factors of the first, in order. The
 * order is by how often each rescued a failing fuzz case (0.85 about 40% of them,
 * 1.2 about 20%), with the finer (slower) ones spread out; the factors are not
 * simple ratios of each other, so the lattices of two attempts do not share rows.
 */
export const BACKGROUND_RETRY_FACTORS: readonly number[] = [0.85, 1.2, 0.7, 0.92, 1.1, 0.55, 0.95, 0.8, 0.62, 1.3, 0.75, 0.88];

/** The default number of retries: the whole ladder. */
export const DEFAULT_RETRIES = BACKGROUND_RETRY_FACTORS.length;

/**
 * The retries of one run together may triangulate about this many background
 * triangles (estimated from the first attempt's count and the sizes, triangles
 * growing like 1 / size^2); a retry that would pass it is skipped (a cheaper, coarser
 * one later in the ladder may still fit). A run of up to about 21,000 triangles gets
 * the whole ladder; a large one (the fuzz harness's narrow-gap cases of 130,000
 * triangles and 8 s per attempt ran past its 90 s bound with the whole ladder) gets a
 * few. A count, not a clock, so that a run gives the same result on any machine.
 */
export const RETRY_TRIANGLE_BUDGET = 400_000;

/**
 * Whether a retry at `size` fits the budget after `spent` estimated triangles, the
 * first attempt (at `first`) having had `firstTriangles`; returns the new total, or
 * undefined when it does not fit.
 */
export function retryFits(first: number, firstTriangles: number, size: number, spent: number): number | undefined {
  const estimate = firstTriangles * (first / size) ** 2;
  return spent + estimate <= RETRY_TRIANGLE_BUDGET ? spent + estimate : undefined;
}

/** One failed attempt, as the report lists it. */
export interface RetryAttempt {
  backgroundSize: number;
  /** The stage that failed (MeshStage names). */
  stage: string;
  error: string;
}

/**
 * The background sizes to try, the first one first: `first`, then up to `retries`
 * sizes of the ladder, leaving out those finer than `finest` (the floor the options
 * allow).
 */
export function backgroundSizeLadder(first: number, retries: number, finest: number): number[] {
  const sizes = [first];
  for (const k of BACKGROUND_RETRY_FACTORS.slice(0, Math.max(0, retries))) if (first * k >= finest) sizes.push(first * k);
  return sizes;
}

/**
 * Whether a failure may be an accident of the triangulation, worth another: not an
 * input error (the geometry or the options are wrong whatever the triangulation),
 * not a WebAssembly trap or out-of-memory (the module's state is then unknown; it
 * must not run again as if nothing happened).
 */
export function isRetriable(error: unknown): boolean {
  if (error instanceof InputError || error instanceof GeometryError) return false;
  if (error instanceof InternalError && error.retriable === false) return false;
  if (typeof WebAssembly !== 'undefined' && error instanceof WebAssembly.RuntimeError) return false;
  if (error instanceof RangeError) return false; // e.g. "Array buffer allocation failed"
  return true;
}

/** The `retries` option, checked. */
export function resolveRetries(retries: number | undefined): number {
  if (retries === undefined) return DEFAULT_RETRIES;
  if (!Number.isInteger(retries) || retries < 0)
    throw new InputError(`option retries must be a non-negative integer, got ${String(retries)}`);
  return Math.min(retries, BACKGROUND_RETRY_FACTORS.length);
}

/** The warning that says a mesh came from a retry. */
export function retryWarning(attempts: readonly RetryAttempt[], used: number): string {
  const first = attempts[0]!;
  const digits = (x: number): string => x.toPrecision(3);
  return (
    `meshed with background size ${digits(used)} after ${attempts.length} failed attempt(s) ` +
    `(${attempts.map((a) => digits(a.backgroundSize)).join(', ')}); the first failed in stage ${first.stage}: ${first.error}`
  );
}
