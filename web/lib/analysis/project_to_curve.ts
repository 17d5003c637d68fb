// Closest point on the exact curve: used to put mesh points that the core placed on
// boundary chords back onto the true arc / spline (issue 5: "side points on the
// exact curves rather than on chords").
import type { Curve, Vec2 } from '../geometry/types.js';

/**
 * Samples per piece for the coarse search before refinement. A piece can be a whole
 * closed Catmull-Rom spline of dozens of points, so 64 samples put two or three on a
 * span and the distance between them is no longer unimodal: the refinement then
 * converged to a point 90 times farther than the true foot (fuzz arcs_splines-s1-i264).
 */
const COARSE_SAMPLES = 512;
/** Local minima of the sampled distance refined, best first. */
const REFINED_MINIMA = 3;
/** Golden-section iterations: shrinks the bracket by 0.618^60, below double precision. */
const REFINE_ITERATIONS = 60;

function distanceSquared(a: Vec2, b: Vec2): number {
  const dx = a[0] - b[0],
    dy = a[1] - b[1];
  return dx * dx + dy * dy;
}

/** Golden-section search of the distance to p over [lo, hi] of the piece: the best point found. */
function refine(evaluate: (u: number) => Vec2, p: Vec2, lo: number, hi: number): { point: Vec2; d: number } {
  const g = (Math.sqrt(5) - 1) / 2;
  let a = hi - g * (hi - lo),
    b = lo + g * (hi - lo);
  let fa = distanceSquared(evaluate(a), p);
  let fb = distanceSquared(evaluate(b), p);
  for (let i = 0; i < REFINE_ITERATIONS && hi - lo > 1e-15; ++i) {
    if (fa < fb) {
      hi = b;
      b = a;
      fb = fa;
      a = hi - g * (hi - lo);
      fa = distanceSquared(evaluate(a), p);
    } else {
      lo = a;
      a = b;
      fa = fb;
      b = lo + g * (hi - lo);
      fb = distanceSquared(evaluate(b), p);
    }
  }
  const point = evaluate(0.5 * (lo + hi));
  return { point, d: distanceSquared(point, p) };
}

/**
 * A piece's coarse samples, computed once per curve (a batch projects hundreds of
 * points onto the same few curves: gear12's first mesh spent 480 ms evaluating the
 * same samples again for every point, and most of its collections on their objects),
 * with a box that holds the whole piece.
 */
interface SampledPiece {
  readonly at: (u: number) => Vec2;
  /** x0, y0, x1, y1, ... of the COARSE_SAMPLES + 1 samples. */
  readonly xy: Float64Array;
  /**
   * The samples' box grown by the longest chord between two samples. A point of the
   * piece between two samples is within half the arc between them of one of them,
   * which at 512 samples of a smooth piece is within that chord: not a proof for a
   * piece that turns sharply between two samples, and pruning is only as safe as that.
   */
  readonly box: readonly [number, number, number, number];
}

const sampleTables = new WeakMap<Curve, readonly SampledPiece[]>();

function sampledPieces(curve: Curve): readonly SampledPiece[] {
  let table = sampleTables.get(curve);
  if (table) return table;
  table = curve.pieces.map((piece) => {
    const at = (u: number): Vec2 => piece.evaluate(u).point;
    const n = COARSE_SAMPLES;
    const xy = new Float64Array(2 * (n + 1));
    let x0 = Infinity,
      y0 = Infinity,
      x1 = -Infinity,
      y1 = -Infinity,
      chord = 0;
    for (let k = 0; k <= n; ++k) {
      const q = at(k / n);
      xy[2 * k] = q[0];
      xy[2 * k + 1] = q[1];
      x0 = Math.min(x0, q[0]);
      y0 = Math.min(y0, q[1]);
      x1 = Math.max(x1, q[0]);
      y1 = Math.max(y1, q[1]);
      if (k > 0) chord = Math.max(chord, Math.hypot(q[0] - xy[2 * k - 2]!, q[1] - xy[2 * k - 1]!));
    }
    return { at, xy, box: [x0 - chord, y0 - chord, x1 + chord, y1 + chord] as const };
  });
  sampleTables.set(curve, table);
  return table;
}

/** Squared distance from p to the box (0 inside). */
function boxDistanceSquared(box: readonly [number, number, number, number], p: Vec2): number {
  const dx = Math.max(box[0] - p[0], 0, p[0] - box[2]);
  const dy = Math.max(box[1] - p[1], 0, p[1] - box[3]);
  return dx * dx + dy * dy;
}

const distances = new Float64Array(COARSE_SAMPLES + 1);

/**
 * The point of `curve` closest to `p` (exact up to the curve's own evaluation): the
 * best of the samples and of the golden-section refinements around the best few
 * local minima of the sampled distance, so never farther than the nearest sample.
 * Pieces are visited nearest box first; one whose box is farther than the best
 * point found cannot hold a closer point and ends the search.
 */
export function projectToCurve(curve: Curve, p: Vec2): Vec2 {
  const pieces = sampledPieces(curve);
  let best: Vec2 = [pieces[0]!.xy[0]!, pieces[0]!.xy[1]!];
  let bestD = Infinity;
  const order = pieces.map((piece, i) => ({ i, d: boxDistanceSquared(piece.box, p) })).sort((a, b) => a.d - b.d || a.i - b.i);
  for (const { i, d: boxD } of order) {
    if (boxD > bestD) break;
    const piece = pieces[i]!;
    const n = COARSE_SAMPLES;
    const xy = piece.xy;
    for (let k = 0; k <= n; ++k) {
      const dx = xy[2 * k]! - p[0],
        dy = xy[2 * k + 1]! - p[1];
      const dk = dx * dx + dy * dy;
      distances[k] = dk;
      if (dk < bestD) {
        bestD = dk;
        best = [xy[2 * k]!, xy[2 * k + 1]!];
      }
    }
    const minima: number[] = [];
    for (let k = 0; k <= n; ++k)
      if ((k === 0 || distances[k]! <= distances[k - 1]!) && (k === n || distances[k]! <= distances[k + 1]!)) minima.push(k);
    minima.sort((x, y) => distances[x]! - distances[y]! || x - y);
    for (const k of minima.slice(0, REFINED_MINIMA)) {
      const r = refine(piece.at, p, Math.max(0, (k - 1) / n), Math.min(1, (k + 1) / n));
      if (r.d < bestD) {
        bestD = r.d;
        best = r.point;
      }
    }
  }
  return best;
}

/** Batched form for the core's snapToCurves hook: moves points[i] onto curves[curveOfPoint[i]]. */
export function projectPointsToCurves(curves: readonly Curve[], curveOfPoint: Int32Array, points: Float64Array): Float64Array {
  const out = new Float64Array(points.length);
  for (let i = 0; i < curveOfPoint.length; ++i) {
    const curve = curves[curveOfPoint[i]!];
    const p: Vec2 = [points[2 * i]!, points[2 * i + 1]!];
    const q = curve ? projectToCurve(curve, p) : p;
    out[2 * i] = q[0];
    out[2 * i + 1] = q[1];
  }
  return out;
}
