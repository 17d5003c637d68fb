// The geometry reader is scale-free: every length tolerance is relative to the input's
// extent and every other one is an angle, so the same shape with all coordinates and
// radii multiplied by 1e-6 ... 1e6 reads identically (curves, vertices, loops,
// corners, domains) and meshes to the same number of quads. And arcs: a sweep of 360
// degrees to rounding is a full circle whatever the start angle (a full circle of
// radius 3e-4 was refused as "does not close", 172.151 -> 532.151 as "sweeps 360
// degrees"); a sweep truly above 360 stays an error.
import { beforeAll, describe, expect, it } from 'vitest';

import { createMesher, findGeometricCorners, parseGeometry, type Geometry, type Mesher } from '../../web/lib/index.js';
import { expectGeometryError, type P } from './geometry_helpers.js';

const SCALES = [1e-6, 1e-3, 1, 1e3, 1e6];

const sp = (p: P, s: number): P => [p[0] * s, p[1] * s];
const line = (id: string, a: P, b: P, s: number) => ({ id, type: 'line', points: [sp(a, s), sp(b, s)] });
const arc = (id: string, c: P, r: number, s: number, start = 0, end = 360) => ({
  id,
  type: 'arc',
  center: sp(c, s),
  radius: r * s,
  start_deg: start,
  end_deg: end,
});

/** The README's plate: a 2 x 2 square with a full-circle hole of radius 0.4. */
function plate(s: number) {
  return {
    name: 'plate_with_hole',
    curves: [
      line('bottom', [0, 0], [2, 0], s),
      line('right', [2, 0], [2, 2], s),
      line('top', [2, 2], [0, 2], s),
      line('left', [0, 2], [0, 0], s),
      arc('hole', [1, 1], 0.4, s),
    ],
    domains: [{ id: 'plate', loops: [['bottom', 'right', 'top', 'left'], ['hole']] }],
  };
}

/**
 * Every curve type: a polyline (one vertex below the corner angle) and a line as the
 * outer boundary, a closed spline hole, a small full-circle hole given as 172.151 ->
 * 532.151 (the rounding case), and a second domain across the line whose hole is a full
 * circle of radius about 3e-4 of the box (the size that was refused).
 */
function mixed(s: number) {
  return {
    name: 'mixed',
    curves: [
      {
        id: 'outline',
        type: 'polyline',
        points: [
          [4, 3],
          [0, 3],
          [0, 0],
          [2, 0],
          [4, 0.1],
        ].map((p) => sp(p as P, s)),
      },
      {
        id: 'blob',
        type: 'spline',
        points: [
          [1, 1],
          [1.6, 0.8],
          [2, 1.3],
          [1.5, 2],
          [0.9, 1.7],
          [1, 1],
        ].map((p) => sp(p as P, s)),
      },
      arc('ring', [3, 2], 0.3, s, 172.151, 532.151),
      line('shared', [4, 0.1], [4, 3], s),
      line('e1', [4, 3], [5, 3], s),
      line('e2', [5, 3], [5, 0.1], s),
      line('e3', [5, 0.1], [4, 0.1], s),
      arc('pin', [4.5, 1.5], 3e-4 * 5, s, 234.09, 594.09),
    ],
    domains: [
      { id: 'left', loops: [['outline', 'shared'], ['blob'], ['ring']] },
      { id: 'right', loops: [['shared', 'e1', 'e2', 'e3'], ['pin']] },
    ],
  };
}

/** Scale the numbers of an svg path: ['M', 0, 0, 'A', [1, 1], 0, 1, 0, ...] with [n] scaled too, flags and angles as given. */
function svgD(tokens: readonly (string | number | [number])[], s: number): string {
  return tokens.map((t) => (typeof t === 'string' ? t : Array.isArray(t) ? String(t[0]) : String(t * s))).join(' ');
}

/**
 * An svg outline with L, H, V, C, S, Q, T, A and relative commands, and an svg hole
 * drawn as two arcs. Arc flags and the rotation are not lengths: written as [n].
 */
function svgShape(s: number) {
  const outline = svgD(
    [
      'M',
      0,
      0,
      'L',
      3,
      0,
      'q',
      1,
      0,
      1,
      1,
      'V',
      2,
      'C',
      4,
      3,
      3,
      3.5,
      2,
      3,
      'S',
      0.5,
      3,
      0,
      2.5,
      'a',
      0.5,
      0.5,
      [0],
      [0],
      [1],
      0,
      -1,
      'T',
      0,
      0.5,
      'Z',
    ],
    s,
  );
  const hole = svgD(['M', 2.6, 1.5, 'A', 0.6, 0.6, [0], [0], [1], 1.4, 1.5, 'A', 0.6, 0.6, [0], [0], [1], 2.6, 1.5, 'Z'], s);
  return {
    name: 'svg',
    curves: [
      { id: 'outline', type: 'svg', d: outline },
      { id: 'hole', type: 'svg', d: hole },
    ],
    domains: [{ id: 'shape', loops: [['outline'], ['hole']] }],
  };
}

/** A pinch (pinch.ts): a polyline figure-eight, two squares meeting at one corner. */
function eight(s: number) {
  const pts: P[] = [
    [0, 0],
    [1, 0],
    [1, 1],
    [2, 1],
    [2, 2],
    [1, 2],
    [1, 1],
    [0, 1],
    [0, 0],
  ];
  return {
    name: 'eight',
    curves: [{ id: 'eight', type: 'polyline', points: pts.map((p) => sp(p, s)) }],
    domains: [{ id: 'd', loops: [['eight']] }],
  };
}

/** What must not depend on the scale: topology exactly, geometry divided by the scale to 1e-9. */
function structure(g: Geometry) {
  return {
    curves: g.curves.map((c) => ({
      id: c.id,
      type: c.type,
      closed: c.closed,
      pieces: c.pieces.length,
      start: c.startVertex,
      end: c.endVertex,
    })),
    vertices: g.vertices.map((v) => v.curves),
    domains: g.domains.map((d) => ({ id: d.id, loops: d.loops.map((l) => ({ curves: l.curves, ccw: l.signedArea > 0 })) })),
    corners: findGeometricCorners(g).map((c) => ({ domain: c.domain, angle: Number(c.angleDeg.toFixed(6)), concave: c.concave })),
  };
}

function expectRelative(actual: number, expected: number, what: string): void {
  expect(Math.abs(actual - expected), `${what}: ${actual} vs ${expected}`).toBeLessThanOrEqual(1e-9 * Math.max(Math.abs(expected), 1e-300));
}

/** Parse the shape at every scale: the same structure, and lengths, areas and points in proportion. */
function expectScaleFree(make: (s: number) => object): Geometry {
  const base = parseGeometry(make(1));
  const want = structure(base);
  for (const s of SCALES) {
    const g = parseGeometry(make(s));
    expect(structure(g), `scale ${s}`).toEqual(want);
    expectRelative(g.diagonal / s, base.diagonal, `diagonal at scale ${s}`);
    g.curves.forEach((c, i) => expectRelative(c.length / s, base.curves[i]!.length, `length of "${c.id}" at scale ${s}`));
    g.domains.forEach((d, di) =>
      d.loops.forEach((l, li) =>
        expectRelative(
          l.signedArea / (s * s),
          base.domains[di]!.loops[li]!.signedArea,
          `area of loop ${li + 1} of "${d.id}" at scale ${s}`,
        ),
      ),
    );
    g.vertices.forEach((v, i) => {
      const b = base.vertices[i]!.point;
      // Points near 0 have no relative digits: compare to the diagonal.
      for (const k of [0, 1] as const)
        expect(Math.abs(v.point[k] / s - b[k]), `vertex ${i} at scale ${s}`).toBeLessThanOrEqual(1e-12 * base.diagonal);
    });
  }
  return base;
}

describe('the reader is scale-free (1e-6 ... 1e6)', () => {
  it('the plate with a full-circle hole', () => {
    const g = expectScaleFree(plate);
    expect(g.domains[0]!.loops).toHaveLength(2);
    expect(g.curves[4]!.closed).toBe(true);
  });

  it('every curve type, two domains, full circles of radius 3e-4 of the box and from 172.151 to 532.151', () => {
    const g = expectScaleFree(mixed);
    expect(g.domains.map((d) => d.loops.length)).toEqual([3, 2]);
    for (const id of ['blob', 'ring', 'pin']) expect(g.curves.find((c) => c.id === id)!.closed, id).toBe(true);
  });

  it('an svg path with every command, and an svg hole of two arcs', () => {
    const g = expectScaleFree(svgShape);
    expect(g.curves.map((c) => c.closed)).toEqual([true, true]);
    expect(findGeometricCorners(g).length).toBeGreaterThan(2);
  });

  it('a pinch (a figure-eight polyline) splits the same way at every scale', () => {
    const g = expectScaleFree(eight);
    expect(g.domains.map((d) => d.id)).toEqual(['d', 'd#2']);
  });

  it('at 1e-6 a near touch 1e-4 of the size away is no touch, as at 1 (tolerances are not absolute)', () => {
    for (const s of [1e-6, 1, 1e6]) {
      const p = plate(s);
      // The hole moved to 1e-4 (of the plate) off the bottom edge.
      p.curves[4] = arc('hole', [1, 0.9001], 0.9, s);
      expect(() => parseGeometry(p), `scale ${s}`).not.toThrow();
      p.curves[4] = arc('hole', [1, 0.9], 0.9, s);
      expectGeometryError(p, 'hole-outside', '"hole"');
    }
  });
});

describe('the mesh does not depend on the scale', () => {
  let mesher: Mesher;
  beforeAll(async () => {
    mesher = await createMesher();
  }, 600_000); // a hook's timeout is 10 s unless given: only a true hang

  it('the plate at 1e-6 and 1e6 meshes to as many quads as at 1', () => {
    const quads = (s: number): number => {
      const r = mesher.mesh(plate(s));
      const n = r.quads.quads.length / 4;
      let min = Infinity;
      for (const sj of r.quads.scaledJacobian) min = Math.min(min, sj);
      expect(min, `min scaled Jacobian at scale ${s}`).toBeGreaterThan(0);
      return n;
    };
    const n1 = quads(1);
    expect(n1).toBeGreaterThan(100);
    expect(quads(1e-6)).toBe(n1);
    expect(quads(1e6)).toBe(n1);
  });
});

describe('arcs: any start angle, a sweep of 360 to rounding is a full circle', () => {
  const STARTS = [-720, -33.3, 0, 172.151, 359.9, 1e4];
  const rad = (d: number) => (d * Math.PI) / 180;
  const c: P = [1, 2];
  const r = 0.5;
  const at = (deg: number): P => [c[0] + r * Math.cos(rad(deg)), c[1] + r * Math.sin(rad(deg))];
  const fullCircle = (start: number, end: number) =>
    parseGeometry({
      curves: [{ id: 'a', type: 'arc', center: c, radius: r, start_deg: start, end_deg: end }],
      domains: [{ id: 'd', loops: [['a']] }],
    });
  /** A sector: the arc and two lines through the centre. */
  const sector = (start: number, end: number) =>
    parseGeometry({
      curves: [
        { id: 'a', type: 'arc', center: c, radius: r, start_deg: start, end_deg: end },
        { id: 'in', type: 'line', points: [at(end), c] },
        { id: 'out', type: 'line', points: [c, at(start)] },
      ],
      domains: [{ id: 'd', loops: [['a', 'in', 'out']] }],
    });

  it.each(STARTS)('start %s: start .. start + 360 is one closed curve starting at its start angle', (start) => {
    const g = fullCircle(start, start + 360);
    const a = g.curves[0]!;
    expect(a.closed).toBe(true);
    expect(g.vertices).toHaveLength(1);
    expect(Math.hypot(g.vertices[0]!.point[0] - at(start)[0], g.vertices[0]!.point[1] - at(start)[1])).toBeLessThan(1e-12);
    expect(a.length).toBeCloseTo(2 * Math.PI * r, 12);
    expect(g.domains[0]!.loops[0]!.signedArea).toBeCloseTo(Math.PI * r * r, 12);
  });

  it.each(STARTS)('start %s: a full circle given one rounding step off 360, either way, and as start - 360', (start) => {
    for (const end of [
      start + 360 + 1e-12 * Math.max(1, Math.abs(start)),
      start + 360 - 1e-12 * Math.max(1, Math.abs(start)),
      start - 360,
    ]) {
      const g = fullCircle(start, end);
      expect(g.curves[0]!.closed, `end ${end}`).toBe(true);
      expect(g.domains[0]!.loops[0]!.signedArea).toBeCloseTo(Math.PI * r * r, 12);
    }
  });

  it.each(STARTS)('start %s: quarter arcs, also wrapping (end below start)', (start) => {
    for (const end of [start + 90, start + 90 - 360]) {
      const g = sector(start, end);
      const a = g.curves[0]!;
      expect(a.closed).toBe(false);
      expect(a.length).toBeCloseTo((Math.PI * r) / 2, 12);
      expect(g.domains[0]!.loops[0]!.signedArea).toBeCloseTo((Math.PI * r * r) / 4, 12);
      const p = a.pieces[0]!.evaluate(0.5).point;
      expect(Math.hypot(p[0] - at(start + 45)[0], p[1] - at(start + 45)[1])).toBeLessThan(1e-12);
    }
  });

  it('the reported cases: 172.151 -> 532.151, and radius 3e-4 in a 1e-3 box', () => {
    expect(fullCircle(172.151, 532.151).curves[0]!.closed).toBe(true);
    const small = plate(1e-3);
    small.curves[4] = arc('hole', [1, 1], 0.3, 1e-3, 234.09, 594.09);
    expect(parseGeometry(small).curves[4]!.closed).toBe(true);
  });

  it('a sweep truly above 360 stays an error naming the arc, whatever the start', () => {
    for (const start of STARTS) {
      expectGeometryError(
        {
          curves: [{ id: 'big', type: 'arc', center: c, radius: r, start_deg: start, end_deg: start + 361 }],
          domains: [{ id: 'd', loops: [['big']] }],
        },
        'bad-arc',
        'arc "big"',
        'sweeps 361',
        'at most 360',
      );
      expectGeometryError(
        {
          curves: [{ id: 'neg', type: 'arc', center: c, radius: r, start_deg: start, end_deg: start - 361 }],
          domains: [{ id: 'd', loops: [['neg']] }],
        },
        'bad-arc',
        'arc "neg"',
        'sweeps -361',
      );
      expectGeometryError(
        {
          curves: [{ id: 'dot', type: 'arc', center: c, radius: r, start_deg: start, end_deg: start }],
          domains: [{ id: 'd', loops: [['dot']] }],
        },
        'bad-arc',
        'arc "dot"',
        'zero sweep',
      );
    }
  });
});
