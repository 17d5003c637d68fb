// The nearest points that the mirror search's test of every sample uses instead of a
// golden-section search (PieceImpl.nearestParameter, curve_foot.ts fastFoot): each must
// find the minimum of the distance over its range, or say it has none, so that "is
// the reflected sample within the tolerance" gets the answer the search gave.
import { describe, expect, it } from 'vitest';

import { circleArcPiece } from '../../web/lib/geometry/arc.js';
import { cubicPiece } from '../../web/lib/geometry/bezier.js';
import { footOnCurve, goldenMinimum, sampleCurve } from '../../web/lib/geometry/curve_foot.js';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';
import { compoundPiece, linePiece, type PieceImpl } from '../../web/lib/geometry/piece.js';
import { PointGrid } from '../../web/lib/geometry/point_grid.js';
import type { Vec2 } from '../../web/lib/geometry/types.js';

const distance2 = (piece: PieceImpl, p: Vec2, u: number): number => {
  const q = piece.evaluate(u).point;
  return (q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2;
};

/** The minimum by 200 golden-section steps, the reference. */
const reference = (piece: PieceImpl, p: Vec2, ua: number, ub: number): number =>
  goldenMinimum((u) => distance2(piece, p, u), ua, ub, 200)[1];

/** Points around a piece's range: near it on both sides, far off, beyond its ends. */
function probes(piece: PieceImpl, ua: number, ub: number): Vec2[] {
  const out: Vec2[] = [];
  for (const t of [-0.3, 0, 0.2, 0.5, 0.77, 1, 1.4]) {
    const u = ua + t * (ub - ua);
    const s = piece.evaluate(Math.min(1, Math.max(0, u)));
    const n: Vec2 = [-s.tangent[1], s.tangent[0]];
    for (const off of [-0.05, -1e-9, 0, 1e-9, 0.03]) out.push([s.point[0] + off * n[0], s.point[1] + off * n[1]]);
  }
  return out;
}

function expectMinimum(piece: PieceImpl, ranges: [number, number][]): void {
  for (const [ua, ub] of ranges) {
    for (const p of probes(piece, ua, ub)) {
      const u = piece.nearestParameter!(p, ua, ub);
      expect(u).toBeDefined();
      expect(u!).toBeGreaterThanOrEqual(Math.min(ua, ub));
      expect(u!).toBeLessThanOrEqual(Math.max(ua, ub));
      const found = distance2(piece, p, u!);
      const best = reference(piece, p, ua, ub);
      // Squared distances: equal to rounding, never above the search's minimum by more.
      expect(Math.sqrt(found)).toBeLessThanOrEqual(Math.sqrt(best) + 1e-12);
    }
  }
}

describe('nearest parameters without a golden-section search', () => {
  it('a circle arc, clockwise and counter-clockwise, across the angle wrap', () => {
    expectMinimum(circleArcPiece([0.3, -0.2], 2, (170 * Math.PI) / 180, (300 * Math.PI) / 180), [
      [0, 0.01],
      [0.3, 0.32],
      [0.55, 0.56],
      [0.99, 1],
    ]);
    expectMinimum(circleArcPiece([0, 0], 1e-3, 0.5, -2), [
      [0.2, 0.25],
      [0.8, 0.7],
    ]);
  });

  it('a cubic Bezier by Newton steps', () => {
    const piece = cubicPiece([0, 0], [1, 2], [2, -1], [3, 1]);
    expectMinimum(piece, [
      [0, 0.02],
      [0.4, 0.43],
      [0.7, 0.71],
      [0.98, 1],
    ]);
  });

  it('a compound piece through the part that holds the range, none across a joint', () => {
    const piece = compoundPiece([
      linePiece([0, 0], [1, 0]),
      circleArcPiece([1, 1], 1, -Math.PI / 2, Math.PI / 2),
      cubicPiece([2, 1], [2, 2], [1, 3], [0, 3]),
    ]);
    const joint1 = 1 / piece.length;
    const joint2 = (1 + Math.PI / 2) / piece.length;
    expectMinimum(piece, [
      [0.1 * joint1, 0.2 * joint1],
      [joint1 + 0.01, joint1 + 0.03],
      [joint2 + 0.02, joint2 + 0.04],
    ]);
    expect(piece.nearestParameter!([1, -0.1], joint1 - 0.01, joint1 + 0.01)).toBeUndefined();
  });

  it('footOnCurve answers "within the tolerance" as the golden-section search does', () => {
    const g = parseGeometry({
      name: 'rounded',
      curves: [
        {
          id: 'o',
          type: 'svg',
          d: 'M 0.4 0 H 3.6 A 0.4 0.4 0 0 1 4 0.4 V 1.6 C 4 2 3.8 2 3.6 2 H 0.4 A 0.4 0.4 0 0 1 0 1.6 V 0.4 Q 0 0 0.4 0 Z',
        },
      ],
      domains: [{ id: 'd', loops: [['o']] }],
    });
    const curve = g.curves[0]!;
    const sampling = sampleCurve(curve, 0.05, 0.1);
    const index = { curve, sampling, grid: new PointGrid(sampling.points, [0, 0], 0.05) };
    let within = 0;
    for (let k = 0; k < 400; k++) {
      const s = curve.pieces[0]!.evaluate((k + 0.37) / 400);
      const n: Vec2 = [-s.tangent[1], s.tangent[0]];
      for (const off of [0, 3e-8, 2e-7, 1e-3]) {
        const p: Vec2 = [s.point[0] + off * n[0], s.point[1] + off * n[1]];
        for (const tol of [1e-7, 1e-4]) {
          const fast = footOnCurve(index, p, 0.2, 60, tol);
          const golden = footOnCurve(index, p, 0.2, 200);
          expect((fast?.distance ?? Infinity) <= tol).toBe((golden?.distance ?? Infinity) <= tol);
          if ((fast?.distance ?? Infinity) <= tol) ++within;
        }
      }
    }
    expect(within).toBeGreaterThan(400);
  });
});
