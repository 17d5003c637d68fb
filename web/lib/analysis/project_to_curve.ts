// Closest point on the exact curve: used to put mesh points that the core placed on
// boundary chords back onto the true arc / spline (issue 5: "side points on the
// exact curves rather than on chords").
import type { Curve, Vec2 } from '../geometry/types.js';

/** Samples per piece for the coarse search before refinement. */
const COARSE_SAMPLES = 64;
/** Golden-section iterations: shrinks the bracket by 0.618^60, below double precision. */
const REFINE_ITERATIONS = 60;

function distanceSquared(a: Vec2, b: Vec2): number {
  const dx = a[0] - b[0], dy = a[1] - b[1];
  return dx * dx + dy * dy;
}

/** The point of `curve` closest to `p` (exact up to the curve's own evaluation). */
export function projectToCurve(curve: Curve, p: Vec2): Vec2 {
  let best: Vec2 = curve.pieces[0]!.evaluate(0).point;
  let bestD = Infinity;
  for (const piece of curve.pieces) {
    const samples = Math.max(COARSE_SAMPLES, 8);
    let bestK = 0;
    let pieceBest = Infinity;
    for (let k = 0; k <= samples; ++k) {
      const d = distanceSquared(piece.evaluate(k / samples).point, p);
      if (d < pieceBest) {
        pieceBest = d;
        bestK = k;
      }
    }
    // Golden-section search on the bracket around the best sample: the distance is
    // unimodal there for points near the curve (within the sample spacing).
    let lo = Math.max(0, (bestK - 1) / samples);
    let hi = Math.min(1, (bestK + 1) / samples);
    const g = (Math.sqrt(5) - 1) / 2;
    let a = hi - g * (hi - lo), b = lo + g * (hi - lo);
    let fa = distanceSquared(piece.evaluate(a).point, p);
    let fb = distanceSquared(piece.evaluate(b).point, p);
    for (let i = 0; i < REFINE_ITERATIONS && hi - lo > 1e-15; ++i) {
      if (fa < fb) {
        hi = b; b = a; fb = fa;
        a = hi - g * (hi - lo);
        fa = distanceSquared(piece.evaluate(a).point, p);
      } else {
        lo = a; a = b; fa = fb;
        b = lo + g * (hi - lo);
        fb = distanceSquared(piece.evaluate(b).point, p);
      }
    }
    const u = 0.5 * (lo + hi);
    const q = piece.evaluate(u).point;
    const d = distanceSquared(q, p);
    if (d < bestD) {
      bestD = d;
      best = q;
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
