// Dense samples of a curve in its pieces' own parameters, and the nearest point of the
// exact curve to a given point. The mirror test measures reflected samples against the
// exact image curve: a chord polyline would be off by its sag, far above the tolerance.

import type { Curve, SmoothPiece, Vec2 } from './types.js';
import { chordParameter, type PieceImpl } from './piece.js';
import type { PointGrid } from './point_grid.js';

/** Samples of one curve, piece by piece (both ends of every piece included). */
export interface CurveSampling {
  readonly points: Vec2[];
  readonly piece: number[];
  readonly u: number[];
}

export const pieceTurn = (p: SmoothPiece): number => {
  const t = (p as Partial<PieceImpl>).totalTurn;
  return typeof t === 'number' && Number.isFinite(t) ? t : 2 * Math.PI;
};

/** Uniform in u per piece (a compound piece's u runs with arc length), fine in length and turn. */
export function sampleCurve(curve: Curve, maxLen: number, maxTurn: number): CurveSampling {
  const out: CurveSampling = { points: [], piece: [], u: [] };
  curve.pieces.forEach((p, k) => {
    const n = Math.min(20000, Math.max(8, Math.ceil(Math.max(p.length / maxLen, (2 * pieceTurn(p)) / maxTurn))));
    for (let i = 0; i <= n; i++) {
      out.points.push(p.evaluate(i / n).point);
      out.piece.push(k);
      out.u.push(i / n);
    }
  });
  return out;
}

/**
 * Minimum of f on [a, b] by golden-section search (f unimodal there); returns [x, f(x)].
 * The better interior value never increases from step to step (the kept interior
 * point is the best so far), so a caller that only asks "is the minimum <= enough"
 * gets the same answer when the search stops at the first value <= enough.
 */
export function goldenMinimum(f: (x: number) => number, a: number, b: number, iterations = 60, enough = -Infinity): [number, number] {
  const g = 0.5 * (Math.sqrt(5) - 1);
  let lo = a;
  let hi = b;
  let x1 = hi - g * (hi - lo);
  let x2 = lo + g * (hi - lo);
  let f1 = f(x1);
  let f2 = f(x2);
  for (let i = 0; i < iterations && hi - lo > 0; i++) {
    if (f1 <= enough) return [x1, f1];
    if (f2 <= enough) return [x2, f2];
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(x2);
    }
  }
  let best: [number, number] = f1 <= f2 ? [x1, f1] : [x2, f2];
  for (const x of [a, b]) {
    const fx = f(x);
    if (fx < best[1]) best = [x, fx];
  }
  return best;
}

/**
 * On a straight piece (no turn: a line, or a polyline segment) the nearest point of
 * the parameter range [ua, ub] in closed form, the projection onto its chord, instead
 * of 60 golden-section steps (each an evaluate() and its allocations: most of the
 * mirror search's time on polygons). The distance is measured at the returned
 * parameter, so it is exact for it whatever the parametrisation.
 */
function footOnStraightPiece(piece: SmoothPiece, p: Vec2, ua: number, ub: number): [number, number] {
  const u = chordParameter(piece, p, ua, ub);
  return [u, distance2At(piece, p, u)];
}

/** The squared distance from p to the piece's point at u. */
function distance2At(piece: SmoothPiece, p: Vec2, u: number): number {
  const q = piece.evaluate(u).point;
  return (q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2;
}

/**
 * For a test against `enough` only: the piece's own nearest parameter (closed form or
 * Newton, PieceImpl.nearestParameter) when the point there is within `enough`, else
 * undefined and the golden-section search decides. A "within" answer is so always
 * true, and a "not within" one always the search's own.
 */
function fastFoot(piece: SmoothPiece, p: Vec2, ua: number, ub: number, enough: number): [number, number] | undefined {
  if (!(enough >= 0)) return undefined;
  const u = (piece as Partial<PieceImpl>).nearestParameter?.(p, ua, ub);
  if (u === undefined) return undefined;
  const d2 = distance2At(piece, p, u);
  return d2 <= squaredBelow(enough) ? [u, d2] : undefined;
}

/** A squared-distance bound whose square root stays <= d despite rounding (-Infinity: none). */
const squaredBelow = (d: number): number => (d >= 0 ? (d * (1 - 1e-12)) ** 2 : -Infinity);

/** The nearest point of the exact curve: piece, parameter and distance. */
export interface Foot {
  readonly piece: number;
  readonly u: number;
  readonly distance: number;
}

/** Curve samples with their grid: what the nearest-point search on one curve needs. */
export interface CurveIndex {
  readonly curve: Curve;
  readonly sampling: CurveSampling;
  readonly grid: PointGrid;
}

/**
 * Nearest point of the exact curve to p: the nearest dense sample, then a
 * golden-section search of the parameter on the chords next to it (on both pieces at
 * a joint). A chord polyline would be off by its sag, far above the tolerance.
 * With `enough`, the first point found within that distance is returned instead: a
 * caller testing distance <= enough gets the same answer (see goldenMinimum) at a
 * fraction of the steps (a 1e-7 tolerance on a 1e-3 chord needs ~20 of 60), or with
 * none where the piece's own nearest parameter is within it (fastFoot: the mirror
 * search tests every sample of every curve so, and the golden-section steps were most
 * of its time). Without `enough` (the axis refinement's feet) the search is the
 * golden-section one on every curved piece, so that a refined axis stays the same to
 * the last bit.
 */
export function footOnCurve(index: CurveIndex, p: Vec2, reach: number, iterations = 60, enough = -Infinity): Foot | undefined {
  const { sampling: s, curve } = index;
  const m = index.grid.nearest(p, reach);
  if (m < 0) return undefined;
  const n = s.points.length;
  const around = [m];
  if (m > 0 && s.piece[m - 1] !== s.piece[m]) around.push(m - 1);
  if (m + 1 < n && s.piece[m + 1] !== s.piece[m]) around.push(m + 1);
  if (curve.closed && m === 0) around.push(n - 1);
  if (curve.closed && m === n - 1) around.push(0);
  let best: Foot | undefined;
  for (const i of around) {
    const k = s.piece[i]!;
    const ua = i > 0 && s.piece[i - 1] === k ? s.u[i - 1]! : s.u[i]!;
    const ub = i + 1 < n && s.piece[i + 1] === k ? s.u[i + 1]! : s.u[i]!;
    const piece = curve.pieces[k]!;
    const [u, d2] =
      pieceTurn(piece) === 0
        ? footOnStraightPiece(piece, p, ua, ub)
        : (fastFoot(piece, p, ua, ub, enough) ?? goldenMinimum((x) => distance2At(piece, p, x), ua, ub, iterations, squaredBelow(enough)));
    const d = Math.sqrt(d2);
    if (best === undefined || d < best.distance) best = { piece: k, u, distance: d };
    if (d <= enough) return best;
  }
  return best;
}
