// A `spline` curve: centripetal Catmull-Rom through the points (no cusps, no
// self-intersections within a segment). Open ends use mirrored phantom points;
// closed (first == last point) wraps around. Each segment becomes an exact cubic
// Bezier; the tangent is continuous at the points, so the whole spline is one piece.

import type { Vec2 } from './types.js';
import type { CurveShape, BuildContext } from './curve_shape.js';
import { cubicPiece } from './bezier.js';
import { compoundPiece, type PieceImpl } from './piece.js';
import { closedPointList } from './polyline.js';
import { dist } from './vec.js';

/** Tangent (per unit of segment parameter) at p1 for the knot spacing of p0, p1, p2. */
function tangentAt(p0: Vec2, p1: Vec2, p2: Vec2, segmentKnot: number): Vec2 {
  const t01 = Math.sqrt(dist(p0, p1));
  const t12 = Math.sqrt(dist(p1, p2));
  const out: [number, number] = [0, 0];
  for (const i of [0, 1] as const) {
    const v = (p1[i] - p0[i]) / t01 - (p2[i] - p0[i]) / (t01 + t12) + (p2[i] - p1[i]) / t12;
    out[i] = v * segmentKnot;
  }
  return out;
}

/** Segment p1 -> p2 with neighbours p0 and p3, as a cubic Bezier. */
function catmullRomSegment(p0: Vec2, p1: Vec2, p2: Vec2, p3: Vec2): PieceImpl {
  const knot = Math.sqrt(dist(p1, p2));
  const m1 = tangentAt(p0, p1, p2, knot);
  const m2 = tangentAt(p1, p2, p3, knot);
  const b1: Vec2 = [p1[0] + m1[0] / 3, p1[1] + m1[1] / 3];
  const b2: Vec2 = [p2[0] - m2[0] / 3, p2[1] - m2[1] / 3];
  return cubicPiece(p1, b1, b2, p2);
}

const mirror = (p: Vec2, about: Vec2): Vec2 => [2 * about[0] - p[0], 2 * about[1] - p[1]];

export function buildSpline(id: string, points: readonly Vec2[], ctx: BuildContext): CurveShape {
  const { points: pts, closed } = closedPointList(id, 'spline', points, ctx.tol, 3);
  const n = pts.length; // for a closed list pts[n-1] === pts[0]
  const at = (i: number): Vec2 => {
    if (closed) return pts[((i % (n - 1)) + (n - 1)) % (n - 1)]!;
    if (i < 0) return mirror(pts[1]!, pts[0]!);
    if (i >= n) return mirror(pts[n - 2]!, pts[n - 1]!);
    return pts[i]!;
  };
  const segments: PieceImpl[] = [];
  for (let i = 0; i + 1 < n; i++) segments.push(catmullRomSegment(at(i - 1), at(i), at(i + 1), at(i + 2)));
  return { type: 'spline', closed, pieces: [compoundPiece(segments)] };
}
