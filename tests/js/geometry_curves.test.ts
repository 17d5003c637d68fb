// Curve evaluation: exact points, tangents and curvatures of every curve type.

import { describe, it, expect } from 'vitest';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';
import type { Curve, Geometry } from '../../web/lib/geometry/types.js';
import { distanceToPiece, expectVec, line, type P } from './geometry_helpers.js';

/** Parse a single closed curve (or a set of curves forming one loop) and return its curves. */
function loopOf(curves: object[], options?: { cornerAngleDeg?: number }): Geometry {
  const ids = curves.map((c) => (c as { id: string }).id);
  return parseGeometry({ curves, domains: [{ id: 'd', loops: [ids] }] }, options);
}
const only = (curves: object[], options?: { cornerAngleDeg?: number }): Curve => loopOf(curves, options).curves[0]!;

/** A polyline to test, closed by two lines back to its start. */
function openCurveInLoop(curve: object, first: P, last: P, back: P): Curve {
  const g = loopOf([curve, line('back1', last, back), line('back2', back, first)]);
  return g.curves[0]!;
}

describe('line', () => {
  it('has length, a constant unit tangent and zero curvature', () => {
    const c = openCurveInLoop(line('l', [1, 1], [4, 5]), [1, 1], [4, 5], [0, 5]);
    expect(c.length).toBeCloseTo(5, 14);
    expect(c.pieces).toHaveLength(1);
    const s = c.pieces[0]!.evaluate(0.4);
    expectVec(s.point, [2.2, 2.6]);
    expectVec(s.tangent, [0.6, 0.8]);
    expect(s.curvature).toBe(0);
  });
});

describe('arc', () => {
  const arc = { id: 'a', type: 'arc', center: [1, 2], radius: 2, start_deg: 30, end_deg: 120 };
  const rad = (d: number) => (d * Math.PI) / 180;
  const c = openCurveInLoop(arc, [1 + Math.sqrt(3), 3], [0, 2 + Math.sqrt(3)], [1, 2]);

  it('evaluates exact points, tangents and curvature 1/r', () => {
    for (const u of [0, 0.25, 0.5, 1]) {
      const t = rad(30 + 90 * u);
      const s = c.pieces[0]!.evaluate(u);
      expectVec(s.point, [1 + 2 * Math.cos(t), 2 + 2 * Math.sin(t)], 14);
      expectVec(s.tangent, [-Math.sin(t), Math.cos(t)], 14);
      expect(s.curvature).toBeCloseTo(0.5, 14);
    }
    expect(c.length).toBeCloseTo(Math.PI, 14);
    expect(c.closed).toBe(false);
  });

  it('runs counter-clockwise even when end_deg < start_deg (270 -> 0 is a quarter)', () => {
    const q = { id: 'q', type: 'arc', center: [0, 0], radius: 1, start_deg: 270, end_deg: 0 };
    const c2 = openCurveInLoop(q, [0, -1], [1, 0], [0, 0]);
    expect(c2.length).toBeCloseTo(Math.PI / 2, 14);
    expectVec(c2.pieces[0]!.evaluate(1).point, [1, 0], 14);
    expectVec(c2.pieces[0]!.evaluate(0).tangent, [1, 0], 14);
  });

  it('0..360 is one closed curve with one vertex at its start', () => {
    const g = loopOf([{ id: 'c', type: 'arc', center: [3, 0], radius: 0.5, start_deg: 90, end_deg: 450 }]);
    const k = g.curves[0]!;
    expect(k.closed).toBe(true);
    expect(k.startVertex).toBe(k.endVertex);
    expect(g.vertices).toHaveLength(1);
    expectVec(g.vertices[0]!.point, [3, 0.5], 14);
    expect(g.domains[0]!.loops[0]!.signedArea).toBeCloseTo(Math.PI * 0.25, 13);
  });
});

describe('polyline', () => {
  const pts: P[] = [
    [0, 0],
    [1, 0],
    [2, 0.1],
    [2, 1],
  ];
  const pl = { id: 'p', type: 'polyline', points: pts };

  it('is split only at turns above cornerAngleDeg (default 30)', () => {
    const c = openCurveInLoop(pl, [0, 0], [2, 1], [0, 1]);
    expect(c.pieces).toHaveLength(2);
    expect(c.pieces[0]!.length).toBeCloseTo(1 + Math.hypot(1, 0.1), 14);
    expect(c.pieces[1]!.length).toBeCloseTo(0.9, 14);
    expect(c.length).toBeCloseTo(1 + Math.hypot(1, 0.1) + 0.9, 14);
  });

  it('a smaller turn stays inside a piece with a segment tangent and zero curvature', () => {
    const p0 = openCurveInLoop(pl, [0, 0], [2, 1], [0, 1]).pieces[0]!;
    const a = p0.evaluate(0.2);
    expectVec(a.tangent, [1, 0]);
    expect(a.curvature).toBe(0);
    const b = p0.evaluate(0.9);
    const n = Math.hypot(1, 0.1);
    expectVec(b.tangent, [1 / n, 0.1 / n]);
    expect(b.curvature).toBe(0);
    expectVec(p0.evaluate(1).point, [2, 0.1]);
    // u is spread by arc length over the segments
    expectVec(p0.evaluate(1 / (1 + n)).point, [1, 0]);
  });

  it('honours the cornerAngleDeg option', () => {
    const g = parseGeometry(
      { curves: [pl, line('b1', [2, 1], [0, 1]), line('b2', [0, 1], [0, 0])], domains: [{ id: 'd', loops: [['p', 'b1', 'b2']] }] },
      { cornerAngleDeg: 3 },
    );
    expect(g.curves[0]!.pieces).toHaveLength(3);
  });

  it('is closed when its first and last points coincide', () => {
    const g = loopOf([
      {
        id: 'tri',
        type: 'polyline',
        points: [
          [0, 0],
          [1, 0],
          [0, 1],
          [0, 0],
        ],
      },
    ]);
    expect(g.curves[0]!.closed).toBe(true);
    expect(g.curves[0]!.pieces).toHaveLength(3);
    expect(g.vertices).toHaveLength(1);
    expect(g.domains[0]!.loops[0]!.signedArea).toBeCloseTo(0.5, 14);
  });
});

describe('spline', () => {
  const pts: P[] = [
    [0, 0],
    [1, 0.5],
    [2, -0.2],
    [3.5, 0.3],
    [4, 0],
  ];
  const c = openCurveInLoop({ id: 's', type: 'spline', points: pts }, [0, 0], [4, 0], [2, -3]);

  it('passes through every one of its points', () => {
    for (const p of pts) expect(distanceToPiece(c.pieces[0]!, p)).toBeLessThan(1e-10);
    expectVec(c.pieces[0]!.evaluate(0).point, [0, 0]);
    expectVec(c.pieces[0]!.evaluate(1).point, [4, 0]);
  });

  it('is one C1 piece: the tangent is continuous across the points', () => {
    expect(c.pieces).toHaveLength(1);
    const piece = c.pieces[0]!;
    let worst = 0;
    for (let i = 1; i < 2000; i++) {
      const a = piece.evaluate((i - 0.5) / 2000).tangent;
      const b = piece.evaluate((i + 0.5) / 2000).tangent;
      worst = Math.max(worst, Math.hypot(a[0] - b[0], a[1] - b[1]));
      expect(Math.hypot(a[0], a[1])).toBeCloseTo(1, 12);
    }
    expect(worst).toBeLessThan(0.02);
  });

  it('through points on a circle has curvature close to +1/r (counter-clockwise)', () => {
    const r = 2;
    const arcPts: P[] = [];
    for (let k = 0; k <= 12; k++) arcPts.push([r * Math.cos((k * Math.PI) / 12), r * Math.sin((k * Math.PI) / 12)]);
    const s = openCurveInLoop({ id: 'ccw', type: 'spline', points: arcPts }, arcPts[0]!, arcPts[12]!, [0, 0]);
    for (const u of [0.3, 0.5, 0.7]) expect(s.pieces[0]!.evaluate(u).curvature).toBeCloseTo(1 / r, 1);
    expect(s.length).toBeCloseTo(Math.PI * r, 2);
  });

  it('is closed and smooth at its start when first == last point', () => {
    const ring: P[] = [];
    for (let k = 0; k < 8; k++) ring.push([Math.cos((k * Math.PI) / 4), Math.sin((k * Math.PI) / 4)]);
    ring.push(ring[0]!);
    const g = loopOf([{ id: 'ring', type: 'spline', points: ring }]);
    const k = g.curves[0]!;
    expect(k.closed).toBe(true);
    const t0 = k.pieces[0]!.evaluate(0).tangent;
    const t1 = k.pieces[0]!.evaluate(1).tangent;
    expectVec(t0, t1, 12);
    expect(g.domains[0]!.loops[0]!.signedArea).toBeGreaterThan(2.8);
    expect(g.domains[0]!.loops[0]!.signedArea).toBeLessThan(Math.PI + 0.05);
  });
});

describe('svg cubic whose control point sits on its end point', () => {
  it('has the tangent of its second derivative there, not a finite-difference guess', () => {
    // M 0 0 C 0 0 1 1 2 0 Z...: the first control point is the start, so d1(0) = 0 and
    // the curve leaves (0, 0) along d2(0) = 6 (c2 - p0) = (6, 6); at the end, with c2 on
    // it, it arrives along -d2(1).
    const g = parseGeometry({
      curves: [
        { id: 'a', type: 'svg', d: 'M 0 0 C 0 0 1 1 2 0' },
        { id: 'b', type: 'svg', d: 'M 2 0 C 2 -1 0 -1 0 0' },
      ],
      domains: [{ id: 'd', loops: [['a', 'b']] }],
    } as never);
    const a = g.curves.find((c: Curve) => c.id === 'a')!;
    expectVec(a.pieces[0]!.evaluate(0).tangent, [Math.SQRT1_2, Math.SQRT1_2], 12);
    const b = parseGeometry({
      curves: [
        { id: 'a', type: 'svg', d: 'M 0 0 C 1 1 2 0 2 0' },
        { id: 'b', type: 'svg', d: 'M 2 0 C 2 -1 0 -1 0 0' },
      ],
      domains: [{ id: 'd', loops: [['a', 'b']] }],
    } as never).curves.find((c: Curve) => c.id === 'a')!;
    // d2(1) = 6 (c1 - 2 c2 + p3) = 6 ((1, 1) - (4, 0) + (2, 0)) = (-6, 6): arriving along (1, -1) / sqrt 2.
    expectVec(b.pieces[0]!.evaluate(1).tangent, [Math.SQRT1_2, -Math.SQRT1_2], 12);
  });
});
