// Find two chords of the dense sampling that cross or touch (closer than eps) and do
// not merely meet at a shared sample point (consecutive chords, curves meeting at a
// vertex). Chords meeting at a shared point still conflict when they fold back onto
// each other. Chords closer than their possible sag are re-measured on the exact
// curves, so a circle tangent to a line is caught although its chords never touch
// the line. A uniform grid keeps this near linear.

import type { Vec2 } from './types.js';
import type { PieceImpl } from './piece.js';
import { cross, dist, dot, sub } from './vec.js';

export interface Chord {
  readonly a: Vec2;
  readonly b: Vec2;
  /** Sample point ids; shared ids mean the chords meet by construction. */
  readonly ia: number;
  readonly ib: number;
  readonly curve: number;
  /** The exact curve under the chord: `leaf` on [u0, u1]. */
  readonly leaf: PieceImpl;
  readonly u0: number;
  readonly u1: number;
}

export interface Conflict {
  readonly curveA: number;
  readonly curveB: number;
  readonly near: Vec2;
}

function closestOnSegment(p: Vec2, a: Vec2, b: Vec2): Vec2 {
  const ab = sub(b, a);
  const l2 = dot(ab, ab);
  const t = l2 > 0 ? Math.min(1, Math.max(0, dot(sub(p, a), ab) / l2)) : 0;
  return [a[0] + ab[0] * t, a[1] + ab[1] * t];
}

/** Distance between segments and a point where they come closest. */
function segmentGap(c: Chord, d: Chord): { gap: number; near: Vec2 } {
  const o1 = cross(sub(c.b, c.a), sub(d.a, c.a));
  const o2 = cross(sub(c.b, c.a), sub(d.b, c.a));
  const o3 = cross(sub(d.b, d.a), sub(c.a, d.a));
  const o4 = cross(sub(d.b, d.a), sub(c.b, d.a));
  if (o1 * o2 < 0 && o3 * o4 < 0) {
    const t = o3 / (o3 - o4);
    return { gap: 0, near: [c.a[0] + (c.b[0] - c.a[0]) * t, c.a[1] + (c.b[1] - c.a[1]) * t] };
  }
  let best = { gap: Infinity, near: c.a as Vec2 };
  const tryPoint = (p: Vec2, a: Vec2, b: Vec2): void => {
    const q = closestOnSegment(p, a, b);
    const g = dist(p, q);
    if (g < best.gap) best = { gap: g, near: p };
  };
  tryPoint(c.a, d.a, d.b);
  tryPoint(c.b, d.a, d.b);
  tryPoint(d.a, c.a, c.b);
  tryPoint(d.b, c.a, c.b);
  return best;
}

/** Chords sharing one point: they conflict only if one folds back along the other. */
function foldsBack(c: Chord, d: Chord, shared: number, eps: number): boolean {
  const cFar = c.ia === shared ? c.b : c.a;
  const dFar = d.ia === shared ? d.b : d.a;
  return dist(cFar, closestOnSegment(cFar, d.a, d.b)) < eps || dist(dFar, closestOnSegment(dFar, c.a, c.b)) < eps;
}

function pairConflict(c: Chord, d: Chord, eps: number): Vec2 | undefined {
  const sharedA = c.ia === d.ia || c.ia === d.ib;
  const sharedB = c.ib === d.ia || c.ib === d.ib;
  if (sharedA && sharedB) return c.a; // the same chord twice: the curves overlap
  if (sharedA || sharedB) {
    const s = sharedA ? c.ia : c.ib;
    return foldsBack(c, d, s, eps) ? (sharedA ? c.a : c.b) : undefined;
  }
  const { gap, near } = segmentGap(c, d);
  if (gap < eps) return near;
  // A chord turning <= 3 degrees sags < 1% of its length; 5% leaves room for uneven Bezier sampling.
  const sag = 0.05 * (dist(c.a, c.b) + dist(d.a, d.b));
  if (gap >= eps + sag) return undefined;
  const exact = exactGap(c, d);
  return exact.gap < eps ? exact.near : undefined;
}

/**
 * Smallest distance between the exact curves under two chords: a 9 x 9 grid of
 * parameter pairs, zoomed around the best pair 40 times (a local search, which is
 * what a near-touch needs: the chords are already known to be close).
 */
function exactGap(c: Chord, d: Chord): { gap: number; near: Vec2 } {
  const at = (ch: Chord, s: number): Vec2 => ch.leaf.evaluate(ch.u0 + (ch.u1 - ch.u0) * s).point;
  let [a0, a1, b0, b1] = [0, 1, 0, 1];
  let best = { gap: Infinity, near: c.a as Vec2 };
  const N = 8;
  for (let iter = 0; iter < 40; iter++) {
    let bi = 0;
    let bj = 0;
    let round = Infinity; // this round's best: the zoom must follow it, not an older one
    const pa = Array.from({ length: N + 1 }, (_, i) => at(c, a0 + ((a1 - a0) * i) / N));
    const pb = Array.from({ length: N + 1 }, (_, j) => at(d, b0 + ((b1 - b0) * j) / N));
    for (let i = 0; i <= N; i++) {
      for (let j = 0; j <= N; j++) {
        const g = dist(pa[i]!, pb[j]!);
        if (g < round) {
          round = g;
          bi = i;
          bj = j;
        }
        if (g < best.gap) best = { gap: g, near: pa[i]! };
      }
    }
    const ha = (a1 - a0) / N;
    const hb = (b1 - b0) / N;
    [a0, a1] = [Math.max(0, a0 + (bi - 1) * ha), Math.min(1, a0 + (bi + 1) * ha)];
    [b0, b1] = [Math.max(0, b0 + (bj - 1) * hb), Math.min(1, b0 + (bj + 1) * hb)];
  }
  return best;
}

/**
 * Grid cell: about the mean chord, so a cell holds a few chords, but at least an
 * eighth of the longest so that no chord's box covers more than ~64 cells.
 */
function cellSize(chords: readonly Chord[], eps: number): number {
  let sum = 0;
  let max = 0;
  for (const c of chords) {
    const l = dist(c.a, c.b);
    sum += l;
    max = Math.max(max, l);
  }
  return Math.max(sum / Math.max(1, chords.length), max / 8, 4 * eps, Number.MIN_VALUE);
}

export function findChordConflict(chords: readonly Chord[], eps: number): Conflict | undefined {
  const cell = cellSize(chords, eps);
  let x0 = Infinity;
  let y0 = Infinity;
  for (const c of chords) {
    x0 = Math.min(x0, c.a[0], c.b[0]);
    y0 = Math.min(y0, c.a[1], c.b[1]);
  }
  // Numeric keys (column * 2^26 + row) relative to the lower-left corner: far cheaper than strings.
  const grid = new Map<number, number[]>();
  const seen = new Int32Array(chords.length).fill(-1);
  for (let i = 0; i < chords.length; i++) {
    const c = chords[i]!;
    const cx0 = Math.floor((Math.min(c.a[0], c.b[0]) - eps - x0) / cell) + 1;
    const cx1 = Math.floor((Math.max(c.a[0], c.b[0]) + eps - x0) / cell) + 1;
    const cy0 = Math.floor((Math.min(c.a[1], c.b[1]) - eps - y0) / cell) + 1;
    const cy1 = Math.floor((Math.max(c.a[1], c.b[1]) + eps - y0) / cell) + 1;
    for (let x = cx0; x <= cx1; x++) {
      for (let y = cy0; y <= cy1; y++) {
        const key = x * 67108864 + y;
        const list = grid.get(key);
        if (list === undefined) {
          grid.set(key, [i]);
          continue;
        }
        for (const j of list) {
          if (seen[j] === i) continue; // already compared via another shared cell
          seen[j] = i;
          const near = pairConflict(chords[j]!, c, eps);
          if (near !== undefined) return { curveA: chords[j]!.curve, curveB: c.curve, near };
        }
        list.push(i);
      }
    }
  }
  return undefined;
}
