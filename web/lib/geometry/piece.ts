// Smooth pieces: the one representation every curve type is reduced to. A piece
// knows its exact point/tangent/curvature (SmoothPiece) plus what the reader itself
// needs: end points, the Green's-theorem area term for loop areas, its total turning
// (for sampling density) and a dense sampling that keeps inner polyline vertices.

import type { CurveSample, SmoothPiece, Vec2 } from './types.js';
import { cross, dist, norm, normalize, sub, turnAngle } from './vec.js';

export interface PieceImpl extends SmoothPiece {
  readonly start: Vec2;
  readonly end: Vec2;
  /** Integral of (x dy - y dx) along the piece; half the sum over a loop is its area. */
  readonly areaTerm: number;
  /** Integral of |curvature| ds plus inner joint turns (radians). */
  readonly totalTurn: number;
  /** Points from start to end (both included) with chords at most maxLen long and turning at most maxTurn. */
  densePoints(maxLen: number, maxTurn: number): DensePoint[];
  /**
   * A compound piece's parts, in order (see compoundPiece): their joints are the
   * input's own points inside the piece (polyline vertices, spline points, svg segment
   * ends), where a pinch may cut the piece exactly. Absent on a leaf piece.
   */
  readonly parts?: readonly PieceImpl[];
  /**
   * The parameter of [ua, ub] nearest to p without a golden-section search, where the
   * piece has a way: a circle arc in closed form, a parametric piece (Bezier, svg arc)
   * by Newton steps, a compound piece through its part when the range lies within one;
   * else undefined. The range is a chord's span, turning by less than 180 degrees.
   */
  nearestParameter?(p: Vec2, ua: number, ub: number): number | undefined;
}

/**
 * On a straight stretch [ua, ub] of a piece, the parameter of the point nearest to p:
 * the projection onto the chord between the stretch's ends, clamped to it.
 */
export function chordParameter(piece: SmoothPiece, p: Vec2, ua: number, ub: number): number {
  const a = piece.evaluate(ua).point;
  const b = piece.evaluate(ub).point;
  const ex = b[0] - a[0];
  const ey = b[1] - a[1];
  const len2 = ex * ex + ey * ey;
  const t = len2 > 0 ? Math.min(1, Math.max(0, ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / len2)) : 0;
  return ua + t * (ub - ua);
}

/** A sample of the dense sampling, with where it lies on the exact curve (for refinement). */
export interface DensePoint {
  readonly p: Vec2;
  /** The non-compound piece the point lies on, at parameter u. */
  readonly leaf: PieceImpl;
  readonly u: number;
}

/** A piece given by its position and first two derivatives in u in [0, 1]. */
export interface ParamCurve {
  pos(u: number): Vec2;
  d1(u: number): Vec2;
  d2(u: number): Vec2;
}

const GAUSS_X = [0, -0.5384693101056831, 0.5384693101056831, -0.906179845938664, 0.906179845938664];
const GAUSS_W = [0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891, 0.2369268850561891];
/** Composite 5-point Gauss on `intervals` sub-intervals of [0, 1] (one interval is exact to degree 9). */
export function integrate01(f: (u: number) => number, intervals = 16): number {
  let sum = 0;
  const h = 1 / intervals;
  for (let i = 0; i < intervals; i++) {
    const mid = (i + 0.5) * h;
    for (let k = 0; k < GAUSS_X.length; k++) sum += GAUSS_W[k]! * f(mid + 0.5 * h * GAUSS_X[k]!);
  }
  return sum * 0.5 * h;
}

const clamp01 = (u: number): number => (u < 0 ? 0 : u > 1 ? 1 : Number.isNaN(u) ? 0 : u);

/** Uniform samples in u; n chords. */
function uniformPoints(pos: (u: number) => Vec2, leaf: PieceImpl, n: number): DensePoint[] {
  const out: DensePoint[] = [];
  for (let i = 0; i <= n; i++) out.push({ p: pos(i / n), leaf, u: i / n });
  return out;
}

/**
 * Relative slack of a chord count: a ratio within this above an integer is that
 * integer. A semicircle needs exactly 60 chords of 3 degrees, but the same arc at
 * another scale may turn one rounding step more, and 61 chords would move the dense
 * samples (and the bounding box and diagonal they give) with the scale.
 */
export const CHORD_COUNT_SLACK = 1e-12;

/** The chords `ratio` (length / max length, turn / max turn) asks for, stable under rounding. */
export const chordsFor = (ratio: number): number => Math.ceil(ratio * (1 - CHORD_COUNT_SLACK));

/** Chord count for a leaf piece so that chords respect both bounds. */
function chordCount(length: number, turn: number, maxLen: number, maxTurn: number, safety: number): number {
  const n = chordsFor(safety * Math.max(length / maxLen, turn / maxTurn, 1));
  return Math.min(n, 100000);
}

/**
 * Quadrature sub-intervals for length/turn and for the area term. A cubic's area
 * integrand is a degree-5 polynomial (one interval is exact) and its speed is
 * smooth, so cubics pass { quad: 4, areaQuad: 1 }: splines have many segments.
 */
export interface QuadratureOptions {
  readonly quad: number;
  readonly areaQuad: number;
}

export function makeParamPiece(c: ParamCurve, q: QuadratureOptions = { quad: 16, areaQuad: 16 }): PieceImpl {
  const start = c.pos(0);
  const end = c.pos(1);
  const length = integrate01((u) => norm(c.d1(u)), q.quad);
  const areaTerm = integrate01((u) => cross(c.pos(u), c.d1(u)), q.areaQuad);
  const totalTurn = integrate01((u) => {
    const d = c.d1(u);
    const s2 = d[0] * d[0] + d[1] * d[1];
    return s2 > 0 ? Math.abs(cross(d, c.d2(u))) / s2 : 0;
  }, q.quad);
  const evaluate = (uIn: number): CurveSample => {
    const u = clamp01(uIn);
    const point = c.pos(u);
    const d = c.d1(u);
    const speed = norm(d);
    // A vanishing derivative (a Bezier control point on its end point) has no
    // tangent of its own. At an end the curve leaves (u = 0) or reaches (u = 1) the
    // point along its second derivative, pos(u) ~ pos(0) + d2 u^2 / 2, so the tangent
    // is +d2 there and -d2 at u = 1; a finite difference of 1e-7 in u is below the
    // rounding of the coordinates there and gave noise (35 degrees off on an icon).
    // Inside the piece (a cusp) the direction of the curve through u, over a step
    // well above rounding.
    if (!(speed > 1e-12 * Math.max(length, 1e-300))) {
      const d2 = c.d2(u);
      const n2 = norm(d2);
      if ((u <= 0 || u >= 1) && n2 > 0) {
        const sign = u >= 1 ? -1 : 1;
        return { point, tangent: [(sign * d2[0]) / n2, (sign * d2[1]) / n2], curvature: 0 };
      }
      const du = 1e-4;
      const t = normalize(sub(c.pos(Math.min(1, u + du)), c.pos(Math.max(0, u - du))));
      return { point, tangent: t, curvature: 0 };
    }
    const curvature = cross(d, c.d2(u)) / (speed * speed * speed);
    return { point, tangent: [d[0] / speed, d[1] / speed], curvature };
  };
  // Newton on the squared distance's derivative from the range's middle, kept in the
  // range; a few steps on a chord's span (the caller checks the distance it gets).
  const nearestParameter = (p: Vec2, ua: number, ub: number): number => {
    const lo = Math.min(ua, ub);
    const hi = Math.max(ua, ub);
    let u = 0.5 * (lo + hi);
    for (let k = 0; k < 8; k++) {
      const q = c.pos(u);
      const d1 = c.d1(u);
      const d2 = c.d2(u);
      const ex = q[0] - p[0];
      const ey = q[1] - p[1];
      const slope = ex * d1[0] + ey * d1[1];
      const curvature = d1[0] * d1[0] + d1[1] * d1[1] + ex * d2[0] + ey * d2[1];
      if (!(curvature > 0)) break;
      const next = Math.min(hi, Math.max(lo, u - slope / curvature));
      if (Math.abs(next - u) <= 1e-15 * Math.max(1, Math.abs(u))) break;
      u = next;
    }
    return u;
  };
  const piece: PieceImpl = {
    length,
    start,
    end,
    areaTerm,
    totalTurn,
    evaluate,
    nearestParameter,
    // Uniform u is not uniform in arc length for a Bezier: sample twice as densely.
    densePoints: (maxLen, maxTurn) => uniformPoints(c.pos, piece, chordCount(length, totalTurn, maxLen, maxTurn, 2)),
  };
  return piece;
}

/** A straight segment a -> b. */
export function linePiece(a: Vec2, b: Vec2): PieceImpl {
  const length = dist(a, b);
  const tangent = normalize(sub(b, a));
  const pos = (u: number): Vec2 => [a[0] + (b[0] - a[0]) * u, a[1] + (b[1] - a[1]) * u];
  const piece: PieceImpl = {
    length,
    start: a,
    end: b,
    areaTerm: cross(a, b),
    totalTurn: 0,
    evaluate: (u) => ({ point: pos(clamp01(u)), tangent, curvature: 0 }),
    densePoints: (maxLen) => uniformPoints(pos, piece, chordCount(length, 0, maxLen, 1, 1)),
  };
  return piece;
}

/**
 * Several pieces run one after the other as one piece, u spread by arc length. Used
 * where the joints are not corners (polyline vertices with a small turn, spline
 * segments, smooth svg joints): at a joint evaluate() gives the later sub-piece.
 */
/** A joint turning less than this (radians, 0.5 degree) is smooth enough to cut by a chord. */
export const KNOT_MIN_TURN = (0.5 * Math.PI) / 180;

export function compoundPiece(parts: readonly PieceImpl[]): PieceImpl {
  if (parts.length === 1) return parts[0]!;
  const cum: number[] = [0];
  for (const p of parts) cum.push(cum[cum.length - 1]! + p.length);
  const length = cum[cum.length - 1]!;
  let turn = 0;
  let area = 0;
  for (let i = 0; i < parts.length; i++) {
    turn += parts[i]!.totalTurn;
    area += parts[i]!.areaTerm;
    if (i > 0) turn += Math.abs(jointTurn(parts[i - 1]!, parts[i]!));
  }
  // Binary search for the sub-piece holding arc length s.
  const partAt = (s: number): number => {
    let lo = 0;
    let hi = parts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (cum[mid]! <= s) lo = mid;
      else hi = mid - 1;
    }
    return lo;
  };
  const evaluate = (uIn: number): CurveSample => {
    const s = clamp01(uIn) * length;
    const lo = partAt(s);
    const part = parts[lo]!;
    const local = part.length > 0 ? (s - cum[lo]!) / part.length : 0;
    return part.evaluate(local);
  };
  const nearestParameter = (p: Vec2, ua: number, ub: number): number | undefined => {
    const sa = clamp01(Math.min(ua, ub)) * length;
    const sb = clamp01(Math.max(ua, ub)) * length;
    const k = partAt(sa);
    const part = parts[k]!;
    if (partAt(sb) !== k || !(part.length > 0)) return undefined;
    const la = (sa - cum[k]!) / part.length;
    const lb = (sb - cum[k]!) / part.length;
    const local = part.totalTurn === 0 ? chordParameter(part, p, la, lb) : part.nearestParameter?.(p, la, lb);
    if (local === undefined) return undefined;
    // Back to this piece's parameter, kept in the range despite the rounding of the map.
    return Math.min(Math.max((cum[k]! + local * part.length) / length, Math.min(ua, ub)), Math.max(ua, ub));
  };
  // The joints of the parts that bend (and the knots inside a part), in this piece's
  // parameter. Tangent-continuous joints (svg segments) need no sample of their own.
  const knots: number[] = [];
  for (let i = 0; i < parts.length; i++) {
    if (length <= 0) break;
    for (const k of parts[i]!.knots ?? []) knots.push((cum[i]! + k * parts[i]!.length) / length);
    if (i + 1 < parts.length && Math.abs(jointTurn(parts[i]!, parts[i + 1]!)) > KNOT_MIN_TURN) knots.push(cum[i + 1]! / length);
  }
  return {
    length,
    start: parts[0]!.start,
    end: parts[parts.length - 1]!.end,
    areaTerm: area,
    totalTurn: turn,
    knots,
    parts,
    evaluate,
    nearestParameter,
    densePoints: (maxLen, maxTurn) => {
      const out: DensePoint[] = [{ p: parts[0]!.start, leaf: parts[0]!, u: 0 }];
      for (const p of parts) {
        const pts = p.densePoints(maxLen, maxTurn);
        for (let k = 1; k < pts.length; k++) out.push(pts[k]!); // no spread: 10^5 arguments overflow
      }
      return out;
    },
  };
}

/** Signed tangent turn from the end of a to the start of b (radians). */
export function jointTurn(a: PieceImpl, b: PieceImpl): number {
  return turnAngle(a.evaluate(1).tangent, b.evaluate(0).tangent);
}

/**
 * Merge consecutive pieces into one wherever the joint turns by at most
 * cornerRad; the joints left between the returned pieces are the corners.
 */
export function splitAtCorners(parts: readonly PieceImpl[], cornerRad: number): PieceImpl[] {
  const groups: PieceImpl[][] = [];
  let current: PieceImpl[] = [];
  for (const p of parts) {
    const prev = current[current.length - 1];
    if (prev !== undefined && Math.abs(jointTurn(prev, p)) > cornerRad) {
      groups.push(current);
      current = [];
    }
    current.push(p);
  }
  if (current.length > 0) groups.push(current);
  return groups.map(compoundPiece);
}
