// A `line` curve: one straight piece between its two points.

import { GeometryError, type Vec2 } from './types.js';
import type { CurveShape, BuildContext } from './curve_shape.js';
import { linePiece } from './piece.js';
import { dist, fmtPoint } from './vec.js';

export function buildLine(id: string, points: readonly Vec2[], ctx: BuildContext): CurveShape {
  if (points.length !== 2) {
    throw new GeometryError('syntax', `curve "${id}": a line needs exactly 2 points, got ${points.length}`);
  }
  const [a, b] = points as [Vec2, Vec2];
  if (dist(a, b) <= ctx.tol) {
    throw new GeometryError('zero-length', `curve "${id}" has zero length: both points are ${fmtPoint(a)}`);
  }
  return { type: 'line', closed: false, pieces: [linePiece(a, b)] };
}
