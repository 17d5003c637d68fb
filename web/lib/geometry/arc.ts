// An `arc` curve: circle arc from start_deg to end_deg, counter-clockwise as the
// contract says (end_deg below start_deg wraps once: 270 -> 0 is the quarter
// 270..360). A sweep of 360 degrees (to rounding, FULL_CIRCLE_RELATIVE) is a full,
// closed circle, for any start angle. Evaluated exactly.

import { GeometryError, type Vec2 } from './types.js';
import type { CurveShape } from './curve_shape.js';
import { chordsFor, type DensePoint, type PieceImpl } from './piece.js';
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
    const n = Math.min(100000, chordsFor(Math.max(length / maxLen, Math.abs(sweep) / maxTurn, 1)));
    const out: DensePoint[] = [];
    for (let i = 0; i <= n; i++) out.push({ p: pos(a0 + (sweep * i) / n), leaf: piece, u: i / n });
    return out;
  };
  const piece: PieceImpl = {
    length,
    start: pos(a0),
    end: pos(a1),
    // Integral of x dy - y dx = r cx dsin - r cy dcos + r^2 dtheta, in closed form.
    areaTerm: radius * cx * (Math.sin(a1) - Math.sin(a0)) - radius * cy * (Math.cos(a1) - Math.cos(a0)) + radius * radius * sweep,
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
    // The nearest point of a circle lies on the ray from the centre through p: that
    // angle, taken within half a turn of the range's middle, clamped to the range.
    nearestParameter(p, ua, ub) {
      const um = 0.5 * (ua + ub);
      const d = Math.atan2(p[1] - cy, p[0] - cx) - angle(um);
      const u = um + Math.atan2(Math.sin(d), Math.cos(d)) / sweep;
      return Math.min(Math.max(u, Math.min(ua, ub)), Math.max(ua, ub));
    },
  };
  return piece;
}

/**
 * A sweep within this fraction of the angles' magnitude (at least 360) of +-360
 * degrees is a full circle, and within it of 0 a zero sweep: end_deg - start_deg
 * carries the rounding of both angles (172.151 -> 532.151 is 360.00000000000006), which
 * grows with their magnitude, never with the radius or the position. Scale-free.
 */
export const FULL_CIRCLE_RELATIVE = 1e-9;

export function buildArc(id: string, center: Vec2, radius: number, startDeg: number, endDeg: number): CurveShape {
  if (!(radius > 0)) throw new GeometryError('bad-arc', `arc "${id}" has radius ${fmt(radius)}; it must be > 0`);
  const angles = `start_deg ${fmt(startDeg)}, end_deg ${fmt(endDeg)}`;
  const slack = FULL_CIRCLE_RELATIVE * Math.max(360, Math.abs(startDeg), Math.abs(endDeg));
  let sweepDeg = endDeg - startDeg;
  if (Math.abs(sweepDeg) > 360 + slack) {
    throw new GeometryError('bad-arc', `arc "${id}" sweeps ${fmt(sweepDeg)} degrees (${angles}); at most 360 is allowed`);
  }
  // 360 within rounding, either way round, and a wrap that lands there, is the full circle.
  if (Math.abs(Math.abs(sweepDeg) - 360) <= slack) sweepDeg = 360;
  if (sweepDeg < 0) sweepDeg += 360;
  if (Math.abs(sweepDeg - 360) <= slack) sweepDeg = 360;
  if (sweepDeg <= slack) {
    throw new GeometryError('bad-arc', `arc "${id}" has zero sweep (${angles})`);
  }
  const closed = sweepDeg === 360;
  // A start outside [0, 360) reduced into it first (% is exact): a large angle in radians
  // loses digits. One inside is taken as it is, to the bit.
  let start = startDeg % 360;
  if (start < 0) start += 360;
  const piece = circleArcPiece(center, radius, (start * Math.PI) / 180, (sweepDeg * Math.PI) / 180);
  return { type: 'arc', closed, pieces: [piece] };
}
