import { describe, expect, it } from 'vitest';
import { triangulate, TriangulationError } from '../../web/lib/triangulation/triangulate.js';
import { arcPiece, buildGeometry, FIXTURE_NAMES, linePiece, makeFixture, type FixtureName } from './triangulation_fixtures.js';
import { checkTriangulation } from './triangulation_checks.js';

const SHARP: Partial<Record<FixtureName, number>> = { wedge10: 10 };

describe('triangulate on hand-made fixtures', () => {
  for (const name of FIXTURE_NAMES) {
    it(`${name}: invariants`, () => {
      const f = makeFixture(name);
      const tr = triangulate(f.geometry, { size: f.h });
      checkTriangulation(tr, f.geometry, {
        h: f.h,
        areas: f.areas,
        uniform: f.uniform,
        minAngleDeg: SHARP[name] !== undefined ? SHARP[name]! - 1e-6 : 28,
      });
      expect(tr.quality.refinementRounds).toBeLessThanOrEqual(80);
      if (!f.curved) expect(tr.quality.minAngleDeg).toBeGreaterThan(0);
    });
  }

  it('wedge10: only triangles at the 10 degree apex go below 28 degrees', () => {
    const f = makeFixture('wedge10');
    const tr = triangulate(f.geometry, { size: f.h });
    const P = tr.positions;
    const T = tr.triangles;
    for (let t = 0; t < T.length / 3; t++) {
      let mn = 180;
      let atApex = false;
      for (let k = 0; k < 3; k++) {
        const a = T[3 * t + k]!,
          b = T[3 * t + ((k + 1) % 3)]!,
          c = T[3 * t + ((k + 2) % 3)]!;
        if (Math.hypot(P[2 * c]!, P[2 * c + 1]!) < 1e-12) atApex = true;
        const ux = P[2 * a]! - P[2 * c]!,
          uy = P[2 * a + 1]! - P[2 * c + 1]!;
        const wx = P[2 * b]! - P[2 * c]!,
          wy = P[2 * b + 1]! - P[2 * c + 1]!;
        mn = Math.min(mn, (Math.abs(Math.atan2(ux * wy - uy * wx, ux * wx + uy * wy)) * 180) / Math.PI);
      }
      if (!atApex) expect(mn).toBeGreaterThanOrEqual(28);
    }
    expect(tr.quality.minAngleDeg).toBeGreaterThan(9.99);
  });

  it('narrow gaps: the sampling is graded down to the gap, quality kept', () => {
    const f = makeFixture('narrow_gaps');
    const tr = triangulate(f.geometry, { size: f.h });
    const gap = f.h / 6;
    // chords of the holes next to the gap between h1 and h2 (at x = 2 + gap/2, y = 1)
    const P = tr.positions;
    let shortest = Infinity;
    for (let i = 0; i < tr.constrainedEdgeCurve.length; i++) {
      const a = tr.constrainedEdges[2 * i]!,
        b = tr.constrainedEdges[2 * i + 1]!;
      const mx = 0.5 * (P[2 * a]! + P[2 * b]!),
        my = 0.5 * (P[2 * a + 1]! + P[2 * b + 1]!);
      if (Math.hypot(mx - (2 + gap / 2), my - 1) < 2 * gap) {
        shortest = Math.min(shortest, Math.hypot(P[2 * b]! - P[2 * a]!, P[2 * b + 1]! - P[2 * a + 1]!));
      }
    }
    expect(shortest).toBeLessThanOrEqual(2 * gap);
    expect(tr.quality.minAngleDeg).toBeGreaterThanOrEqual(28);
    expect(tr.quality.refinementRounds).toBeGreaterThan(0);
  });

  it('is scale and offset invariant', () => {
    for (const name of [
      'square',
      'plate_with_hole',
      'two_domains_shared_curve',
      'narrow_gaps',
      'wedge10',
      'nested_disk',
    ] as FixtureName[]) {
      const base = makeFixture(name);
      const n0 = triangulate(base.geometry, { size: base.h }).quality.triangles;
      for (const tr of [
        { scale: 1e-6, offset: [0, 0] as const },
        { scale: 1e6, offset: [0, 0] as const },
        { scale: 1, offset: [1e6, -1e6] as const },
      ]) {
        const f = makeFixture(name, tr);
        const t = triangulate(f.geometry, { size: f.h });
        expect(t.quality.triangles, `${name} x${tr.scale} +${tr.offset[0]}`).toBe(n0);
        checkTriangulation(t, f.geometry, {
          h: f.h,
          areas: f.areas,
          uniform: f.uniform,
          areaRelTol: 1e-6,
          minAngleDeg: name === 'wedge10' ? 9.99 : 28,
        });
      }
      // tiny and far away: only the input precision (1e-16 x 1e6 vs h ~ 1e-8) limits the output
      const far = makeFixture(name, { scale: 1e-6, offset: [1e6, 3e6] });
      const tf = triangulate(far.geometry, { size: far.h }).quality;
      expect(Math.abs(tf.triangles - n0)).toBeLessThanOrEqual(0.01 * n0);
      expect(tf.minAngleDeg).toBeGreaterThanOrEqual(name === 'wedge10' ? 9.9 : 28);
    }
  });

  it('is deterministic', () => {
    for (const name of ['two_domains_shared_curve', 'narrow_gaps'] as FixtureName[]) {
      const f = makeFixture(name);
      const a = triangulate(f.geometry, { size: f.h });
      const b = triangulate(makeFixture(name).geometry, { size: f.h });
      expect(Array.from(b.positions)).toEqual(Array.from(a.positions));
      expect(Array.from(b.triangles)).toEqual(Array.from(a.triangles));
      expect(Array.from(b.triangleDomain)).toEqual(Array.from(a.triangleDomain));
      expect(Array.from(b.constrainedEdges)).toEqual(Array.from(a.constrainedEdges));
      expect(Array.from(b.tangentDirection)).toEqual(Array.from(a.tangentDirection));
    }
  });

  it('honours maxTurnDeg and the lattice rotation', () => {
    const f = makeFixture('plate_with_hole');
    for (const maxTurnDeg of [5, 10, 30]) {
      const tr = triangulate(f.geometry, { size: f.h * 2, maxTurnDeg });
      checkTriangulation(tr, f.geometry, { h: f.h * 2, areas: f.areas, uniform: false, maxTurnDeg, minAngleDeg: 28 });
    }
    for (const latticeRotation of [0, 0.1, 1.0]) {
      const tr = triangulate(f.geometry, { size: f.h, latticeRotation });
      checkTriangulation(tr, f.geometry, { h: f.h, areas: f.areas, uniform: true, minAngleDeg: 28 });
    }
  });

  it('is consistent at a fine size (~5e4 triangles)', () => {
    const f = makeFixture('two_domains_shared_curve');
    const h = f.geometry.diagonal / 200;
    const tr = triangulate(f.geometry, { size: h });
    expect(tr.quality.triangles).toBeGreaterThan(3e4);
    checkTriangulation(tr, f.geometry, { h, areas: f.areas, uniform: true, minAngleDeg: 28 });
  });
});

describe('triangulate errors', () => {
  it('rejects bad options', () => {
    const f = makeFixture('square');
    for (const size of [0, -1, NaN, Infinity]) expect(() => triangulate(f.geometry, { size })).toThrow(TriangulationError);
    expect(() => triangulate(f.geometry, { size: f.h, maxTurnDeg: 0 })).toThrow(/maxTurnDeg/);
    expect(() => triangulate(f.geometry, { size: f.geometry.diagonal * 1e-7 })).toThrow(TriangulationError);
    expect(() => triangulate(f.geometry, { size: f.geometry.diagonal * 2e-5 })).toThrow(/lattice points|too many/);
  });

  it('reports crossing curves instead of hanging', () => {
    const cs = [
      { id: 'a', pieces: [linePiece([0, 0], [1, 0])] },
      { id: 'b', pieces: [linePiece([1, 0], [1, 1])] },
      { id: 'c', pieces: [linePiece([1, 1], [0, 1])] },
      { id: 'd', pieces: [linePiece([0, 1], [0, 0])] },
      { id: 'hole', closed: true, pieces: [arcPiece([0.95, 0.5], 0.2, 0, 2 * Math.PI)] },
    ];
    const g = buildGeometry('bad', cs, [{ id: 'p', loops: [['a', 'b', 'c', 'd'], ['-hole']] }]);
    let err: unknown;
    try {
      triangulate(g, { size: g.diagonal / 50 });
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(TriangulationError);
    expect((err as TriangulationError).kind).toBe('intersection');
    expect((err as Error).message).toMatch(/curves '(b|hole)' and '(b|hole)'/);
  });

  it('rejects an empty geometry', () => {
    const f = makeFixture('square');
    expect(() => triangulate({ ...f.geometry, domains: [] }, { size: f.h })).toThrow(TriangulationError);
  });
});
