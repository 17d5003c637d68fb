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
  const dx = a[0] - b[0], dy = a[1] - b[1];
  return dx * dx + dy * dy;
}

/** Golden-section search of the distance to p over [lo, hi] of the piece: the best point found. */
function refine(evaluate: (u: number) => Vec2, p: Vec2, lo: number, hi: number): { point: Vec2; d: number } {
  const g = (Math.sqrt(5) - 1) / 2;
  let a = hi - g * (hi - lo), b = lo + g * (hi - lo);
  let fa = distanceSquared(evaluate(a), p);
  let fb = distanceSquared(evaluate(b), p);
  for (let i = 0; i < REFINE_ITERATIONS && hi - lo > 1e-15; ++i) {
    if (fa < fb) {
      hi = b; b = a; fb = fa;
      a = hi - g * (hi - lo);
      fa = distanceSquared(evaluate(a), p);
    } else {
      lo = a; a = b; fa = fb;
      b = lo + g * (hi - lo);
      fb = distanceSquared(evaluate(b), p);
    }
  }
  const point = evaluate(0.5 * (lo + hi));
  return { point, d: distanceSquared(point, p) };
}

/**
 * The point of `curve` closest to `p` (exact up to the curve's own evaluation): the
 * best of the samples and of the golden-section refinements around the best few
 * local minima of the sampled distance, so never farther than the nearest sample.
 */
export function projectToCurve(curve: Curve, p: Vec2): Vec2 {
  let best: Vec2 = curve.pieces[0]!.evaluate(0).point;
  let bestD = Infinity;
  for (const piece of curve.pieces) {
    const at = (u: number): Vec2 => piece.evaluate(u).point;
    const n = COARSE_SAMPLES;
    const d: number[] = [];
    for (let k = 0; k <= n; ++k) {
      const q = at(k / n);
      d.push(distanceSquared(q, p));
      if (d[k]! < bestD) {
        bestD = d[k]!;
        best = q;
      }
    }
    const minima: number[] = [];
    for (let k = 0; k <= n; ++k)
      if ((k === 0 || d[k]! <= d[k - 1]!) && (k === n || d[k]! <= d[k + 1]!)) minima.push(k);
    minima.sort((x, y) => d[x]! - d[y]!);
    for (const k of minima.slice(0, REFINED_MINIMA)) {
      const r = refine(at, p, Math.max(0, (k - 1) / n), Math.min(1, (k + 1) / n));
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
