// A smooth piece restricted to a parameter interval and reparametrised to [0, 1]: the
// part of an input piece between two axis cuts, as fundamental_domain.ts keeps it. Its
// length, area term and turn are measured numerically, since the restricted parameter
// need not run with arc length.

import type { SmoothPiece, Vec2 } from './types.js';
import { chordsFor, type DensePoint, type PieceImpl } from './piece.js';
import { cross, turnAngle } from './vec.js';

/** Chords of the fine sampling that measures a restricted piece (length, area term, turn). */
const MEASURE_CHORDS = 4096;

/**
 * The piece over [u0, u1], reparametrised to [0, 1], with its end points pinned to
 * `start` and `end` (the cut points the axis segments share). Length, area term and
 * turn are measured numerically: the parameter need not run with arc length.
 */
export function restrictPiece(piece: SmoothPiece, u0: number, u1: number, start: Vec2, end: Vec2): PieceImpl {
  const span = u1 - u0;
  const at = (v: number): number => u0 + span * (v < 0 ? 0 : v > 1 ? 1 : v);
  const evaluate = (v: number): ReturnType<SmoothPiece['evaluate']> => {
    const e = piece.evaluate(at(v));
    if (v <= 0) return { ...e, point: start };
    if (v >= 1) return { ...e, point: end };
    return e;
  };
  const m = 2 * MEASURE_CHORDS;
  const pts: Vec2[] = [];
  for (let i = 0; i <= m; i++) pts.push(evaluate(i / m).point);
  let fine = 0;
  let coarse = 0;
  let area = 0;
  let turn = 0;
  for (let i = 0; i < m; i++) fine += Math.hypot(pts[i + 1]![0] - pts[i]![0], pts[i + 1]![1] - pts[i]![1]);
  for (let i = 0; i < m; i += 2) {
    coarse += Math.hypot(pts[i + 2]![0] - pts[i]![0], pts[i + 2]![1] - pts[i]![1]);
    area += quadraticAreaTerm(pts[i]!, pts[i + 1]!, pts[i + 2]!);
  }
  for (let i = 1; i < m; i++) {
    const a: Vec2 = [pts[i]![0] - pts[i - 1]![0], pts[i]![1] - pts[i - 1]![1]];
    const b: Vec2 = [pts[i + 1]![0] - pts[i]![0], pts[i + 1]![1] - pts[i]![1]];
    if (Math.hypot(...a) > 0 && Math.hypot(...b) > 0) turn += Math.abs(turnAngle(a, b));
  }
  // Richardson on the chord sums: O(h^2) -> O(h^4).
  const length = (4 * fine - coarse) / 3;
  const knots = (piece.knots ?? [])
    .filter((k) => k > u0 && k < u1)
    .map((k) => (k - u0) / span)
    .filter((k) => k > 1e-12 && k < 1 - 1e-12);
  const restricted: PieceImpl = {
    length,
    start,
    end,
    areaTerm: area,
    totalTurn: turn,
    knots,
    evaluate,
    densePoints: (maxLen, maxTurn) => {
      // Twice the bound: the parameter is not arc length. Knots are kept as samples.
      const n = Math.min(100000, chordsFor(2 * Math.max(length / maxLen, turn / maxTurn, 1)));
      const vs = [...Array.from({ length: n + 1 }, (_, i) => i / n), ...knots].sort((a, b) => a - b);
      const out: DensePoint[] = [];
      for (const v of vs) if (out.length === 0 || v > out[out.length - 1]!.u) out.push({ p: evaluate(v).point, leaf: restricted, u: v });
      return out;
    },
  };
  return restricted;
}

/** Integral of x dy - y dx along the quadratic through a, m, b (Simpson's rule is exact for it). */
function quadraticAreaTerm(a: Vec2, m: Vec2, b: Vec2): number {
  // x dy - y dx of a quadratic is a quadratic polynomial in t: Simpson is exact.
  const d0: Vec2 = [4 * m[0] - 3 * a[0] - b[0], 4 * m[1] - 3 * a[1] - b[1]];
  const d1: Vec2 = [b[0] - a[0], b[1] - a[1]];
  const d2: Vec2 = [3 * b[0] + a[0] - 4 * m[0], 3 * b[1] + a[1] - 4 * m[1]];
  return (cross(a, d0) + 4 * cross(m, d1) + cross(b, d2)) / 6;
}
