// Shared helpers for the geometry tests (not a test file itself).

import { expect } from 'vitest';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';
import { GeometryError, type GeometryErrorKind, type SmoothPiece, type Vec2 } from '../../web/lib/geometry/types.js';

export type P = [number, number];

export const line = (id: string, a: P, b: P) => ({ id, type: 'line', points: [a, b] });

/** Four lines around [x0, x1] x [y0, y1], counter-clockwise, ids prefixed. */
export function box(prefix: string, x0: number, y0: number, x1: number, y1: number) {
  return [
    line(`${prefix}b`, [x0, y0], [x1, y0]),
    line(`${prefix}r`, [x1, y0], [x1, y1]),
    line(`${prefix}t`, [x1, y1], [x0, y1]),
    line(`${prefix}l`, [x0, y1], [x0, y0]),
  ];
}
export const boxIds = (prefix: string) => [`${prefix}b`, `${prefix}r`, `${prefix}t`, `${prefix}l`];

export const circle = (id: string, c: P, r: number) => ({ id, type: 'arc', center: c, radius: r, start_deg: 0, end_deg: 360 });

/** Assert a GeometryError of this kind whose message contains every name. */
export function expectGeometryError(input: unknown, kind: GeometryErrorKind, ...names: string[]): GeometryError {
  let caught: unknown;
  try {
    parseGeometry(input);
  } catch (e) {
    caught = e;
  }
  expect(caught, `expected a '${kind}' error`).toBeInstanceOf(GeometryError);
  const err = caught as GeometryError;
  expect(err.kind, err.message).toBe(kind);
  for (const n of names) expect(err.message).toContain(n);
  return err;
}

export function expectVec(actual: Vec2, expected: readonly number[], digits = 12): void {
  expect(actual[0]).toBeCloseTo(expected[0]!, digits);
  expect(actual[1]).toBeCloseTo(expected[1]!, digits);
}

/** Distance from p to the piece, found by dense sampling then a ternary search (exact to ~1e-13). */
export function distanceToPiece(piece: SmoothPiece, p: Vec2): number {
  const d = (u: number) => {
    const q = piece.evaluate(u).point;
    return Math.hypot(q[0] - p[0], q[1] - p[1]);
  };
  const n = 4000;
  let best = 0;
  for (let i = 1; i <= n; i++) if (d(i / n) < d(best / n)) best = i;
  let lo = Math.max(0, (best - 1) / n);
  let hi = Math.min(1, (best + 1) / n);
  for (let k = 0; k < 200; k++) {
    const m1 = lo + (hi - lo) / 3;
    const m2 = hi - (hi - lo) / 3;
    if (d(m1) < d(m2)) hi = m2;
    else lo = m1;
  }
  return d((lo + hi) / 2);
}
