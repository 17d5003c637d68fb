// An `arc` curve: circle arc from start_deg to end_deg, counter-clockwise as the
// contract says (end_deg below start_deg wraps once: 270 -> 0 is the quarter
// 270..360). A sweep of exactly 360 degrees is a full, closed circle. Evaluated exactly.

import { GeometryError, type Vec2 } from './types.js';
import type { CurveShape } from './curve_shape.js';
import type { DensePoint, PieceImpl } from './piece.js';
import { fmt } from './vec.js';

/** Circle arc from angle a0 over signed sweep (radians); sweep < 0 runs clockwise. */
export function circleArcPiece(center: Vec2, radius: number, a0: number, sweep: number): PieceImpl {
  const [cx, cy] = center;
  const sign = sweep >= 0 ? 1 : -1;
  const pos = (t: number): Vec2 => [cx + radius * Math.cos(t), cy + radius * Math.sin(t)];
  const angle = (u: number): number => a0 + (u < 0 ? 0 : u > 1 ? 1 : u) * sweep;
  const a1 = a0 + sweep;
  const length = radius * Math.abs(sweep);
  const densePoints = (maxLen: number, maxTurn: number): DensePoint[] => {
    const n = Math.min(100000, Math.ceil(Math.max(length / maxLen, Math.abs(sweep) / maxTurn, 1)));
    const out: DensePoint[] = [];
    for (let i = 0; i <= n; i++) out.push({ p: pos(a0 + (sweep * i) / n), leaf: piece, u: i / n });
    return out;
  };
  const piece: PieceImpl = {
    length,
    start: pos(a0),
    end: pos(a1),
    // Integral of x dy - y dx = r cx dsin - r cy dcos + r^2 dtheta, in closed form.
    areaTerm:
      radius * cx * (Math.sin(a1) - Math.sin(a0)) - radius * cy * (Math.cos(a1) - Math.cos(a0)) + radius * radius * sweep,
    totalTurn: Math.abs(sweep),
    evaluate(u) {
      const t = angle(u);
      return {
        point: pos(t),
        tangent: [-sign * Math.sin(t), sign * Math.cos(t)],
        curvature: sign / radius,
      };
    },
    densePoints,
  };
  return piece;
}

export function buildArc(
  id: string,
  center: Vec2,
  radius: number,
  startDeg: number,
  endDeg: number,
): CurveShape {
  if (!(radius > 0)) throw new GeometryError('bad-arc', `arc "${id}" has radius ${fmt(radius)}; it must be > 0`);
  let sweepDeg = endDeg - startDeg;
  if (Math.abs(sweepDeg) > 360) {
    throw new GeometryError(
      'bad-arc',
      `arc "${id}" sweeps ${fmt(sweepDeg)} degrees (start_deg ${fmt(startDeg)}, end_deg ${fmt(endDeg)}); at most 360 is allowed`,
    );
  }
  if (sweepDeg < 0) sweepDeg += 360;
  if (sweepDeg === 0) {
    throw new GeometryError('bad-arc', `arc "${id}" has zero sweep (start_deg ${fmt(startDeg)}, end_deg ${fmt(endDeg)})`);
  }
  const closed = sweepDeg === 360;
  const piece = circleArcPiece(center, radius, (startDeg * Math.PI) / 180, (sweepDeg * Math.PI) / 180);
  return { type: 'arc', closed, pieces: [piece] };
}
