// Dense polygonal approximations of curves and loops, for the reader's own checks
// (crossings, containment, bounding box). Not the mesher's boundary sampling.

import type { LoopCurve, Vec2 } from './types.js';
import type { DensePoint, PieceImpl } from './piece.js';

/** Chords turn at most this much: the sag stays below ~1/900 of a chord. */
export const DENSE_MAX_TURN = (3 * Math.PI) / 180;
/** Chords are at most this fraction of the extent, which also bounds the grid cells they cover. */
export const DENSE_LENGTH_FRACTION = 1 / 200;

export function denseCurvePoints(pieces: readonly PieceImpl[], maxLen: number): DensePoint[] {
  const out: DensePoint[] = [];
  for (const p of pieces) {
    const pts = p.densePoints(maxLen, DENSE_MAX_TURN);
    // A loop, not push(...pts): a spread of 10^5 arguments overflows the stack.
    for (let k = out.length === 0 ? 0 : 1; k < pts.length; k++) out.push(pts[k]!);
  }
  return out;
}

/** The loop as a closed polygon (last point not repeated), in running order. */
export function loopPolygon(curvePoints: readonly (readonly Vec2[])[], loop: readonly LoopCurve[]): Vec2[] {
  const out: Vec2[] = [];
  for (const lc of loop) {
    const pts = curvePoints[lc.curve]!;
    const run = lc.reversed ? [...pts].reverse() : pts;
    for (let k = 0; k + 1 < run.length; k++) out.push(run[k]!);
  }
  return out;
}

/** Even-odd point in polygon; callers only ask for points away from the boundary. */
export function pointInPolygon(p: Vec2, poly: readonly Vec2[]): boolean {
  let inside = false;
  const [x, y] = p;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const [xi, yi] = poly[i]!;
    const [xj, yj] = poly[j]!;
    if (yi > y !== yj > y && x < ((xj - xi) * (y - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}
