// Where a geometry's boundary meets a mirror axis: the cuts inside each curve and, per
// domain, the crossings in axis order. The axis search accepts an axis only when these
// are all right-angled crossings at smooth points; fundamental_domain.ts cuts there.

import type { Geometry, SmoothPiece, Vec2 } from './types.js';
import { signedDistance, type AxisLine } from './axis_line.js';
import { goldenMinimum, pieceTurn } from './curve_foot.js';
import { dot, sub } from './vec.js';

/** A point this close to an axis (relative to the diagonal) lies on it: below the reader's own merge tolerance. */
export const ON_AXIS_RELATIVE = 1e-9;
/** A crossing tangent may deviate this much (radians) from the axis normal: a true symmetric crossing is exact to rounding. */
const RIGHT_ANGLE_TOLERANCE = 1e-6;

/** A point of a curve on the axis, strictly inside the curve: piece `piece` at parameter u (u = 0: the joint before it). */
export interface AxisCut {
  readonly piece: number;
  readonly u: number;
  readonly point: Vec2;
  /** Identity of the point, shared with the AxisCrossing of the same point. */
  readonly key: string;
}

/** A point where a domain's boundary crosses the axis. */
export interface AxisCrossing {
  /** dot(point - axis.point, axis.direction) */
  readonly position: number;
  readonly point: Vec2;
  /** `v${vertex}` at a geometry vertex, else the key of the curve's AxisCut. */
  readonly key: string;
}

export interface AxisCrossings {
  /** Per curve, the cuts inside it in curve order (empty for curves no loop uses). */
  readonly cuts: readonly (readonly AxisCut[])[];
  readonly vertexOnAxis: readonly boolean[];
  /** Per domain, its boundary crossings in axis order: inside the domain between the 2i-th and (2i+1)-th. */
  readonly domainCrossings: readonly (readonly AxisCrossing[])[];
}

export type CrossingResult = { readonly ok: true; readonly crossings: AxisCrossings } | { readonly ok: false; readonly reason: string };

/** Zeros of the signed distance inside one piece, and the sides its ends leave towards. */
interface PieceZeros {
  readonly zeros: { u: number; point: Vec2 }[];
  /** Sign of the distance just after u = 0 and just before u = 1. */
  readonly firstSign: number;
  readonly lastSign: number;
}

class CrossingFailure extends Error {}

const cutKey = (curve: number, piece: number, u: number): string => `c${curve}:${piece}:${u}`;

/** The piece's zeros by sign changes of dense samples, each bisected to rounding; touching and running along fail. */
function pieceZeros(
  piece: SmoothPiece,
  axis: AxisLine,
  ends: readonly [boolean, boolean],
  zeroTol: number,
  touchTol: number,
  maxLen: number,
  what: string,
): PieceZeros {
  const n = Math.min(20000, Math.max(16, Math.ceil(Math.max(piece.length / maxLen, (2 * pieceTurn(piece)) / 0.035))));
  const sd = (u: number): number => signedDistance(axis, piece.evaluate(u).point);
  const s: number[] = [];
  for (let i = 0; i <= n; i++) s.push(sd(i / n));
  for (const [i, on] of [
    [0, ends[0]],
    [n, ends[1]],
  ] as const) {
    if (on) s[i] = 0;
    else if (Math.abs(s[i]!) <= touchTol) throw new CrossingFailure(`${what} has a joint within the tolerance of the axis`);
  }
  const sign = s.map((v) => (Math.abs(v) <= zeroTol ? 0 : Math.sign(v)));
  if ((sign[0] === 0 && sign[1] === 0) || (sign[n] === 0 && sign[n - 1] === 0)) throw new CrossingFailure(`${what} runs along the axis`);
  const zeros: { u: number; point: Vec2 }[] = [];
  let last = -1;
  for (let i = 0; i <= n; i++) {
    if (sign[i] === 0) continue;
    if (last >= 0) {
      if (i - last > 2) throw new CrossingFailure(`${what} runs along the axis`);
      if (sign[last] !== sign[i]) zeros.push(bisectZero(piece, axis, last / n, s[last]!, i / n, s[i]!, what));
      else if (i - last === 2) throw new CrossingFailure(`${what} touches the axis`);
    }
    last = i;
  }
  if (last < 0) throw new CrossingFailure(`${what} lies on the axis`);
  // A dip towards the axis between samples without a sign change: a tangential touch.
  for (let i = 0; i <= n; i++) {
    if (sign[i] === 0 || Math.abs(s[i]!) > maxLen) continue;
    const prev = i > 0 ? Math.abs(s[i - 1]!) : Infinity;
    const next = i < n ? Math.abs(s[i + 1]!) : Infinity;
    if (Math.abs(s[i]!) > prev || Math.abs(s[i]!) > next) continue;
    if ((i > 0 && sign[i - 1] !== sign[i]) || (i < n && sign[i + 1] !== sign[i])) continue;
    const [, m] = goldenMinimum((u) => Math.abs(sd(u)), Math.max(0, i - 1) / n, Math.min(n, i + 1) / n);
    if (m <= touchTol) throw new CrossingFailure(`${what} touches the axis`);
  }
  const firstSign = sign.find((v) => v !== 0) ?? 0;
  const lastSign = [...sign].reverse().find((v) => v !== 0) ?? 0;
  return { zeros, firstSign, lastSign };
}

/** Bisection of the sign change in [ua, ub] to rounding; the tangent on both sides of the zero must be normal to the axis. */
function bisectZero(
  piece: SmoothPiece,
  axis: AxisLine,
  ua: number,
  sa: number,
  ub: number,
  sb: number,
  what: string,
): { u: number; point: Vec2 } {
  let a = ua;
  let b = ub;
  let fa = sa;
  let fb = sb;
  for (let k = 0; k < 200; k++) {
    const m = 0.5 * (a + b);
    if (!(m > a && m < b)) break;
    const fm = signedDistance(axis, piece.evaluate(m).point);
    if (fm === 0) {
      a = b = m;
      fa = fb = 0;
      break;
    }
    if (Math.sign(fm) === Math.sign(fa)) {
      a = m;
      fa = fm;
    } else {
      b = m;
      fb = fm;
    }
  }
  // A knot at the zero puts a and b on different sub-pieces: both tangents are checked.
  for (const u of [a, b]) {
    if (Math.abs(dot(piece.evaluate(u).tangent, axis.direction)) > RIGHT_ANGLE_TOLERANCE) {
      throw new CrossingFailure(`${what} crosses the axis not at a right angle (a corner or an oblique crossing)`);
    }
  }
  const u = Math.abs(fa) <= Math.abs(fb) ? a : b;
  if (!(u > 0 && u < 1)) throw new CrossingFailure(`${what} crosses the axis at a joint`);
  return { u, point: piece.evaluate(u).point };
}

/** Tangent of a piece at its start (atEnd false) or end, in the running direction. */
function runningTangent(piece: SmoothPiece, reversed: boolean, atEnd: boolean): Vec2 {
  const t = piece.evaluate(atEnd !== reversed ? 1 : 0).tangent;
  return reversed ? [-t[0], -t[1]] : t;
}

/**
 * Where every loop crosses the axis. Fails (with the reason) where the boundary meets
 * the axis other than by crossing it at a right angle at a smooth point: at a corner,
 * obliquely, tangentially, or running along it.
 */
export function axisCrossings(geometry: Geometry, axis: AxisLine, tol: number): CrossingResult {
  try {
    return { ok: true, crossings: crossingsOrThrow(geometry, axis, tol) };
  } catch (e) {
    if (e instanceof CrossingFailure) return { ok: false, reason: e.message };
    throw e;
  }
}

function crossingsOrThrow(geometry: Geometry, axis: AxisLine, tol: number): AxisCrossings {
  const zeroTol = ON_AXIS_RELATIVE * geometry.diagonal;
  const maxLen = geometry.diagonal / 1000;
  const used = new Array<boolean>(geometry.curves.length).fill(false);
  for (const d of geometry.domains) for (const l of d.loops) for (const lc of l.curves) used[lc.curve] = true;
  const vertexOnAxis = geometry.vertices.map((v) => Math.abs(signedDistance(axis, v.point)) <= zeroTol);
  /** Per curve: is the point at joint j (0 = start, np = end) on the axis. */
  const jointOn = geometry.curves.map((c) =>
    c.pieces
      .map((p, j) => (j === 0 ? vertexOnAxis[c.startVertex]! : Math.abs(signedDistance(axis, p.evaluate(0).point)) <= zeroTol))
      .concat([vertexOnAxis[c.endVertex]!]),
  );
  const zeros: PieceZeros[][] = geometry.curves.map((c, ci) =>
    used[ci]
      ? c.pieces.map((p, k) => pieceZeros(p, axis, [jointOn[ci]![k]!, jointOn[ci]![k + 1]!], zeroTol, tol, maxLen, `curve "${c.id}"`))
      : [],
  );
  const cuts: AxisCut[][] = geometry.curves.map((c, ci) => {
    const out: AxisCut[] = [];
    if (!used[ci]) return out;
    c.pieces.forEach((p, k) => {
      if (k > 0 && jointOn[ci]![k]) out.push({ piece: k, u: 0, point: p.evaluate(0).point, key: cutKey(ci, k, 0) });
      for (const z of zeros[ci]![k]!.zeros) out.push({ piece: k, u: z.u, point: z.point, key: cutKey(ci, k, z.u) });
    });
    return out;
  });
  const position = (p: Vec2): number => dot(sub(p, axis.point), axis.direction);
  const domainCrossings = geometry.domains.map((d) => {
    const list: AxisCrossing[] = [];
    for (const loop of d.loops) {
      // The loop as one chain of directed pieces; a joint on the axis is checked once per loop.
      const chain: { curve: number; piece: number; reversed: boolean }[] = [];
      for (const lc of loop.curves) {
        const np = geometry.curves[lc.curve]!.pieces.length;
        for (let q = 0; q < np; q++) chain.push({ curve: lc.curve, piece: lc.reversed ? np - 1 - q : q, reversed: lc.reversed });
      }
      chain.forEach((cur, i) => {
        const curve = geometry.curves[cur.curve]!;
        for (const z of zeros[cur.curve]![cur.piece]!.zeros) {
          list.push({ position: position(z.point), point: z.point, key: cutKey(cur.curve, cur.piece, z.u) });
        }
        // The joint at the start of this piece in running order.
        const prev = chain[(i + chain.length - 1) % chain.length]!;
        const j = cur.reversed ? cur.piece + 1 : cur.piece;
        if (!jointOn[cur.curve]![j]) return;
        const tin = runningTangent(geometry.curves[prev.curve]!.pieces[prev.piece]!, prev.reversed, true);
        const tout = runningTangent(curve.pieces[cur.piece]!, cur.reversed, false);
        const name = `curve "${curve.id}"`;
        if (
          Math.abs(dot(tin, axis.direction)) > RIGHT_ANGLE_TOLERANCE ||
          Math.abs(dot(tout, axis.direction)) > RIGHT_ANGLE_TOLERANCE ||
          dot(tin, tout) <= 0
        ) {
          throw new CrossingFailure(`${name} meets the axis at a corner or not at a right angle`);
        }
        const zp = zeros[prev.curve]![prev.piece]!;
        const zc = zeros[cur.curve]![cur.piece]!;
        const before = prev.reversed ? zp.firstSign : zp.lastSign;
        const after = cur.reversed ? zc.lastSign : zc.firstSign;
        if (before === after) throw new CrossingFailure(`${name} touches the axis at a joint`);
        const np = curve.pieces.length;
        const atVertex = j === 0 || j === np;
        const vertex = j === 0 ? curve.startVertex : curve.endVertex;
        const point = atVertex ? geometry.vertices[vertex]!.point : curve.pieces[j]!.evaluate(0).point;
        list.push({ position: position(point), point, key: atVertex ? `v${vertex}` : cutKey(cur.curve, j, 0) });
      });
    }
    list.sort((a, b) => a.position - b.position || (a.key < b.key ? -1 : a.key > b.key ? 1 : 0));
    if (list.length % 2 !== 0) throw new CrossingFailure(`domain "${d.id}" crosses the axis an odd number of times`);
    return list;
  });
  return { cuts, vertexOnAxis, domainCrossings };
}
