// Tight bends of icon outlines: a Bezier control point on its own end point (svg
// "C x1 y1 x y x y", common in simple-icons) has a vanishing derivative there. Many
// parameter values then map to almost one point: the sampler put a sample a fair
// parameter step from a knot (a smooth svg joint) onto the knot's point, two point ids
// at one position on the 2^-32 snap grid, a zero-length chord whose neighbours
// "touch" and that no split separates, and the triangulation refused the curve as
// crossing or touching itself (icons github, soundcloud, lamborghini, evernote of
// bench/corpus/icons, at the default background size or some of its retry sizes: 12
// of the 268 x 13 runs over examples/ and bench/corpus at those sizes). Now
// samples are compared by the distance between their exact points (includeKnots,
// dropCoincidentSamples) and a chord split is checked on the exact curve
// (splitOnCurve). A curve that really touches itself is still refused.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

import { BACKGROUND_RETRY_FACTORS } from '../../web/lib/background_retry.js';
import { cubicPiece } from '../../web/lib/geometry/bezier.js';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';
import type { Geometry, Vec2 } from '../../web/lib/geometry/types.js';
import { defaultBackgroundSize } from '../../web/lib/mesher.js';
import { dropCoincidentSamples, includeKnots, MIN_SAMPLE_GAP, splitOnCurve } from '../../web/lib/triangulation/sample_curves.js';
import { triangulate, TriangulationError } from '../../web/lib/triangulation/triangulate.js';
import type { Triangulation } from '../../web/lib/triangulation/types.js';
import { checkTriangulation, domainAreasFromLoops } from './triangulation_checks.js';
import { buildGeometry, linePiece } from './triangulation_fixtures.js';

const icon = (name: string): Geometry =>
  parseGeometry(JSON.parse(readFileSync(new URL(`../../bench/corpus/icons/${name}.json`, import.meta.url), 'utf8')));

/** The background sizes the mesher tries: the default, then the retry ladder. */
const ladder = (g: Geometry): number[] => [1, ...BACKGROUND_RETRY_FACTORS].map((f) => f * defaultBackgroundSize(g));

/** A quick validity check for many runs: triangles counter-clockwise, every chord an edge, the area right (to the 1% checkTriangulation allows at most). */
function expectSound(tr: Triangulation, g: Geometry, what: string): void {
  const P = tr.positions;
  const T = tr.triangles;
  const nv = P.length / 2;
  const edges = new Set<number>();
  const areas = new Float64Array(g.domains.length);
  let bad = 0;
  for (let t = 0; t < T.length / 3; t++) {
    const [a, b, c] = [T[3 * t]!, T[3 * t + 1]!, T[3 * t + 2]!];
    const ar =
      0.5 * ((P[2 * b]! - P[2 * a]!) * (P[2 * c + 1]! - P[2 * a + 1]!) - (P[2 * b + 1]! - P[2 * a + 1]!) * (P[2 * c]! - P[2 * a]!));
    if (!(ar > 0)) bad++;
    areas[tr.triangleDomain[t]!]! += ar;
    for (const [x, y] of [
      [a, b],
      [b, c],
      [c, a],
    ] as const)
      edges.add(x < y ? x * nv + y : y * nv + x);
  }
  expect(bad, `${what}: inverted triangles`).toBe(0);
  let missing = 0;
  const E = tr.constrainedEdges;
  for (let i = 0; i < E.length; i += 2) {
    const [x, y] = [E[i]!, E[i + 1]!];
    if (x === y || !edges.has(x < y ? x * nv + y : y * nv + x)) missing++;
  }
  expect(missing, `${what}: constrained edges missing or of zero length`).toBe(0);
  const exact = domainAreasFromLoops(g);
  for (let d = 0; d < exact.length; d++)
    expect(Math.abs(areas[d]! - exact[d]!) / exact[d]!, `${what}: area of domain ${d}`).toBeLessThan(1e-2);
}

/** No two boundary vertices of the triangulation at one point (normalised distance). */
function expectDistinctBoundaryPoints(tr: Triangulation, g: Geometry, what: string): void {
  const E = tr.constrainedEdges;
  const P = tr.positions;
  let shortest = Infinity;
  for (let i = 0; i < E.length; i += 2) {
    const [a, b] = [E[i]!, E[i + 1]!];
    shortest = Math.min(shortest, Math.hypot(P[2 * b]! - P[2 * a]!, P[2 * b + 1]! - P[2 * a + 1]!) / g.diagonal);
  }
  expect(shortest, `${what}: shortest boundary chord`).toBeGreaterThan(MIN_SAMPLE_GAP / 2);
}

describe('icons with control points on their end points triangulate', () => {
  for (const name of ['github', 'soundcloud']) {
    it(`${name}: at the default background size and at every retry size`, () => {
      const g = icon(name);
      for (const size of ladder(g)) {
        const tr = triangulate(g, { size });
        expectSound(tr, g, `${name} at ${size}`);
        expectDistinctBoundaryPoints(tr, g, `${name} at ${size}`);
      }
    });
  }

  it('lamborghini: at the default size and at the retry size where it failed (0.85 of it)', () => {
    const g = icon('lamborghini');
    for (const size of [1, 0.85].map((f) => f * defaultBackgroundSize(g))) {
      const tr = triangulate(g, { size });
      expectSound(tr, g, `lamborghini at ${size}`);
      expectDistinctBoundaryPoints(tr, g, `lamborghini at ${size}`);
    }
  });

  it('evernote: at the retry sizes where it failed too (1.1, 0.55 and 0.75 of the default)', () => {
    const g = icon('evernote');
    for (const size of [1.1, 0.55, 0.75].map((f) => f * defaultBackgroundSize(g))) {
      const tr = triangulate(g, { size });
      expectSound(tr, g, `evernote at ${size}`);
      expectDistinctBoundaryPoints(tr, g, `evernote at ${size}`);
    }
  });

  it('the triangulations that failed pass every triangulation check', () => {
    for (const [name, factor, maxTurnDeg] of [
      ['github', 1, undefined],
      ['soundcloud', 0.88, undefined],
      ['lamborghini', 0.85, 36],
    ] as const) {
      const g = icon(name);
      const h = factor * defaultBackgroundSize(g);
      const tr = triangulate(g, { size: h });
      // lamborghini: the tangent the geometry reader gives at (0.31, 0.534917), the start
      // of a cubic whose first control point is its start point, is off by 35 degrees
      // (web/lib/geometry/piece.ts takes it from a finite difference of 1e-7 in u, below
      // the rounding of the coordinates there): the chord-turn checks allow that one.
      checkTriangulation(tr, g, { h, uniform: false, areaRelTol: 1e-6, ...(maxTurnDeg !== undefined ? { maxTurnDeg } : {}) });
    }
  });

  it('a blob of cubics, each ending on its second control point, at the sizes where it was refused', () => {
    // Smooth joints (turning a few degrees: knots, no corners) right at the vanishing
    // derivatives. These 7 were refused before (of 144 runs: 6 shapes, 4 rotations, 6 sizes).
    const blob = (n: number, alphaDeg: number, rot: number): string => {
      const v = Array.from({ length: n }, (_, i): Vec2 => [Math.cos(rot + (2 * Math.PI * i) / n), Math.sin(rot + (2 * Math.PI * i) / n)]);
      const f = (x: number): string => x.toFixed(6);
      const a = (-alphaDeg * Math.PI) / 180;
      let d = `M${f(v[0]![0])} ${f(v[0]![1])}`;
      for (let i = 0; i < n; i++) {
        const [p, q] = [v[i]!, v[(i + 1) % n]!];
        const [cx, cy] = [q[0] - p[0], q[1] - p[1]];
        const c1: Vec2 = [p[0] + 0.4 * (Math.cos(a) * cx - Math.sin(a) * cy), p[1] + 0.4 * (Math.sin(a) * cx + Math.cos(a) * cy)];
        d += ` C${f(c1[0])} ${f(c1[1])} ${f(q[0])} ${f(q[1])} ${f(q[0])} ${f(q[1])}`;
      }
      return `${d} Z`;
    };
    const refused = [
      [5, 43, 0.3, 90],
      [5, 43, 1.1, 130],
      [7, 30, 0, 90],
      [7, 28, 1.1, 90],
      [7, 31, 0, 90],
      [7, 31, 0.3, 130],
      [7, 31, 1.1, 100],
    ] as const;
    for (const [n, alpha, rot, k] of refused) {
      const g = parseGeometry({ curves: [{ id: 'c1', type: 'svg', d: blob(n, alpha, rot) }], domains: [{ id: 'd', loops: [['c1']] }] });
      expect(g.curves[0]!.pieces, 'one smooth piece: the joints are knots').toHaveLength(1);
      const what = `blob ${n} ${alpha} ${rot} at diagonal / ${k}`;
      const tr = triangulate(g, { size: g.diagonal / k });
      expectSound(tr, g, what);
      expectDistinctBoundaryPoints(tr, g, what);
    }
  });
});

describe('the sampler compares samples by the distance between their points', () => {
  const byParameter = (a: number, b: number): number => Math.abs(b - a);

  it('includeKnots: a sample close to a knot in distance moves onto it, however far in the parameter', () => {
    // Next to a vanishing derivative at u = 0.45 the point moves like (0.45 - u)^2.
    const g = (u: number): number => (u <= 0.45 ? 0.45 - (0.45 - u) ** 2 : u);
    const distance = (a: number, b: number): number => Math.abs(g(b) - g(a));
    expect(includeKnots([0.4, 0.6], [0.45])).toEqual([0.4, 0.45, 0.6]);
    expect(includeKnots([0.4, 0.6], [0.45], distance)).toEqual([0.45, 0.6]);
    // The default is the parameter: as before.
    expect(includeKnots([0.25, 0.5, 0.75], [0.49], byParameter)).toEqual([0.25, 0.49, 0.75]);
  });

  it('dropCoincidentSamples: drops samples on a neighbour, keeps knots and the minimum count', () => {
    const tiny = MIN_SAMPLE_GAP / 2;
    expect(dropCoincidentSamples([0.2, 0.2 + tiny, 0.6], [], byParameter)).toEqual([0.2, 0.6]);
    // An ordinary sample just before a knot goes, the knot stays.
    expect(dropCoincidentSamples([0.3, 0.3 + tiny, 0.7], [0.3 + tiny], byParameter)).toEqual([0.3 + tiny, 0.7]);
    // Two knots stay however close.
    expect(dropCoincidentSamples([0.3, 0.3 + tiny], [0.3, 0.3 + tiny], byParameter)).toEqual([0.3, 0.3 + tiny]);
    // Next to the piece's start and end.
    expect(dropCoincidentSamples([tiny, 0.5, 1 - tiny], [], byParameter)).toEqual([0.5]);
    expect(dropCoincidentSamples([tiny], [], byParameter, 1)).toEqual([tiny]);
    expect(dropCoincidentSamples([0.1, 0.5, 0.9], [0.5], byParameter)).toEqual([0.1, 0.5, 0.9]);
  });

  it('splitOnCurve: a split near a vanishing derivative lands between the chord ends', () => {
    // The cubic ends on its second control point: near u = 1 the point moves like (1 - u)^2.
    const piece = cubicPiece([0, 0], [0.3, 1], [1, 1], [1, 1]);
    const [u0, u1] = [1 - 1e-3, 1];
    const p0 = piece.evaluate(u0).point;
    const p1 = piece.evaluate(u1).point;
    // The parameter midpoint is a quarter of the way in distance, off the wanted half.
    const u = splitOnCurve(piece, u0, u1, 0.5 * (u0 + u1), 0.5);
    const p = piece.evaluate(u).point;
    const a = Math.hypot(p[0] - p0[0], p[1] - p0[1]);
    const b = Math.hypot(p[0] - p1[0], p[1] - p1[1]);
    expect(a / (a + b)).toBeCloseTo(0.5, 6);
    // A split that is good enough stays as it is.
    const line = cubicPiece([0, 0], [1, 0], [2, 0], [3, 0]);
    expect(splitOnCurve(line, 0.2, 0.4, 0.31, 0.5)).toBe(0.31);
  });
});

describe('a curve that really touches itself is still refused', () => {
  const expectSelfTouch = (g: Geometry): void => {
    let err: unknown;
    try {
      triangulate(g, { size: g.diagonal / 50 });
    } catch (e) {
      err = e;
    }
    expect(err).toBeInstanceOf(TriangulationError);
    expect((err as TriangulationError).kind).toBe('intersection');
    expect((err as Error).message).toContain("curve 'c1' crosses or touches itself near");
  };

  it('a notch whose tip touches the same curve inside a straight piece', () => {
    const pts: Vec2[] = [
      [0, 0],
      [4, 0],
      [4, 4],
      [2.5, 4],
      [2, 0],
      [1.5, 4],
      [0, 4],
      [0, 0],
    ];
    const pieces = pts.slice(1).map((q, i) => linePiece(pts[i]!, q));
    expectSelfTouch(buildGeometry('notch', [{ id: 'c1', closed: true, pieces }], [{ id: 'd', loops: [['c1']] }]));
  });

  it('the same notch drawn with tight bends: cubics ending and starting on their control points at the tip', () => {
    const pieces = [
      linePiece([0, 0], [4, 0]),
      linePiece([4, 0], [4, 4]),
      linePiece([4, 4], [2.5, 4]),
      cubicPiece([2.5, 4], [2.4, 2], [2, 0], [2, 0]),
      cubicPiece([2, 0], [2, 0], [1.6, 2], [1.5, 4]),
      linePiece([1.5, 4], [0, 4]),
      linePiece([0, 4], [0, 0]),
    ];
    expectSelfTouch(buildGeometry('notch', [{ id: 'c1', closed: true, pieces }], [{ id: 'd', loops: [['c1']] }]));
  });

  it('a cubic loop crossing itself', () => {
    const pieces = [
      cubicPiece([0, 0], [3, 3], [-2, 3], [1, 0]),
      linePiece([1, 0], [1, -1]),
      linePiece([1, -1], [0, -1]),
      linePiece([0, -1], [0, 0]),
    ];
    expectSelfTouch(buildGeometry('loop', [{ id: 'c1', closed: true, pieces }], [{ id: 'd', loops: [['c1']] }]));
  });
});
