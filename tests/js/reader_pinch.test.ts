// Pinches (web/lib/geometry/pinch.ts): loops touching themselves or each other at an
// isolated point that is a vertex of every passage through it. The reader cuts the
// curves there and splits the loops: a figure-eight outline becomes two domains, a
// hole whose apex touches the outer boundary stays a hole sharing that vertex; both
// mesh. Passages crossing at the point, or running on together (touching along a
// segment), stay errors naming the curves and the point; so does a vertex lying on the
// smooth inside of another curve (no shared vertex, bad_input.test.ts).
import { beforeAll, describe, expect, it } from 'vitest';

import {
  createMesher,
  findMirrorAxes,
  fundamentalDomain,
  GeometryError,
  parseGeometry,
  type Geometry,
  type Mesher,
  type MeshResult,
} from '../../web/lib/index.js';
import { expectGeometryError, line, type P } from './geometry_helpers.js';

const polyline = (id: string, points: P[]) => ({ id, type: 'polyline', points });

/** Two unit squares meeting at (1, 1), as one closed polyline. */
const EIGHT: P[] = [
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
const eight = (points: P[] = EIGHT) => ({ curves: [polyline('eight', points)], domains: [{ id: 'd', loops: [['eight']] }] });

/** A 4 x 4 square with a triangular hole whose apex touches the bottom edge at (2, 0), a vertex of both. */
const APEX_SQUARE = polyline('square', [
  [0, 0],
  [2, 0],
  [4, 0],
  [4, 4],
  [0, 4],
  [0, 0],
]);
const APEX_TRIANGLE = polyline('triangle', [
  [2, 0],
  [3, 2],
  [1, 2],
  [2, 0],
]);
const apex = () => ({ curves: [APEX_SQUARE, APEX_TRIANGLE], domains: [{ id: 'plate', loops: [['square'], ['triangle']] }] });

const loopIds = (g: Geometry, d: number) => g.domains[d]!.loops.map((l) => l.curves.map((lc) => g.curves[lc.curve]!.id));

/** Area of every quad (counter-clockwise positive) from the returned arrays, and their sum. */
function quadAreas(r: MeshResult): { min: number; total: number; perDomain: Map<number, number> } {
  const p = r.quads.positions;
  const q = r.quads.quads;
  let min = Infinity;
  let total = 0;
  const perDomain = new Map<number, number>();
  for (let i = 0; i < q.length / 4; i++) {
    let a = 0;
    for (let k = 0; k < 4; k++) {
      const u = q[4 * i + k]!;
      const v = q[4 * i + ((k + 1) % 4)]!;
      a += p[2 * u]! * p[2 * v + 1]! - p[2 * v]! * p[2 * u + 1]!;
    }
    a /= 2;
    min = Math.min(min, a);
    total += a;
    const d = r.quads.quadDomain[i]!;
    perDomain.set(d, (perDomain.get(d) ?? 0) + a);
  }
  return { min, total, perDomain };
}

function expectValidQuads(r: MeshResult, area: number): ReturnType<typeof quadAreas> {
  const areas = quadAreas(r);
  expect(r.quads.quads.length / 4).toBeGreaterThan(10);
  expect(areas.min, 'every quad counter-clockwise, not degenerate').toBeGreaterThan(0);
  let sj = Infinity;
  for (const s of r.quads.scaledJacobian) sj = Math.min(sj, s);
  expect(sj, 'min scaled Jacobian').toBeGreaterThan(0);
  expect(Math.abs(areas.total - area) / area, `quad area ${areas.total} vs ${area}`).toBeLessThan(1e-6);
  return areas;
}

function thrown(f: () => unknown): GeometryError {
  try {
    f();
  } catch (e) {
    expect(e).toBeInstanceOf(GeometryError);
    return e as GeometryError;
  }
  throw new Error('expected a GeometryError');
}

describe('reading pinches', () => {
  it('a figure-eight polyline becomes two domains, one per lobe, sharing the pinch vertex', () => {
    const g = parseGeometry(eight());
    expect(g.domains.map((d) => d.id)).toEqual(['d', 'd#2']);
    expect(g.curves.map((c) => [c.id, c.closed])).toEqual([
      ['eight#1', true],
      ['eight#2', true],
    ]);
    expect(g.vertices).toHaveLength(1);
    expect(g.vertices[0]!.point).toEqual([1, 1]);
    expect(g.vertices[0]!.curves).toEqual([0, 1]);
    for (const d of g.domains) {
      expect(d.loops).toHaveLength(1);
      expect(d.loops[0]!.signedArea).toBeCloseTo(1, 14);
    }
  });

  it('the same whatever the start point and whether drawn as a polyline, an svg path or eight lines (split-all)', () => {
    const fromPinch = parseGeometry(
      eight([
        [1, 1],
        [2, 1],
        [2, 2],
        [1, 2],
        [1, 1],
        [0, 1],
        [0, 0],
        [1, 0],
        [1, 1],
      ]),
    );
    const svg = parseGeometry({
      curves: [{ id: 'icon', type: 'svg', d: 'M0 0 H1 V1 H2 V2 H1 V1 H0 Z' }],
      domains: [{ id: 'd', loops: [['icon']] }],
    });
    const lines = [
      line('a', [0, 0], [1, 0]),
      line('b', [1, 0], [1, 1]),
      line('c', [1, 1], [2, 1]),
      line('d', [2, 1], [2, 2]),
      line('e', [2, 2], [1, 2]),
      line('f', [1, 2], [1, 1]),
      line('g', [1, 1], [0, 1]),
      line('h', [0, 1], [0, 0]),
    ];
    const listed = parseGeometry(
      { curves: lines, domains: [{ id: 'd', loops: [['a', 'b', 'c', 'd', 'e', 'f', 'g', 'h']] }] },
      { pinches: 'split-all' },
    );
    for (const g of [fromPinch, svg, listed]) {
      expect(g.domains.map((d) => d.id)).toEqual(['d', 'd#2']);
      expect(g.domains.map((d) => d.loops[0]!.signedArea).sort()).toEqual([1, 1]);
    }
    expect(loopIds(listed, 0)).toEqual([['a', 'b', 'g', 'h']]);
    expect(loopIds(listed, 1)).toEqual([['c', 'd', 'e', 'f']]);
  });

  it('a hole touching the outer boundary at a shared vertex stays a hole of the domain', () => {
    const g = parseGeometry(apex());
    expect(g.domains).toHaveLength(1);
    expect(loopIds(g, 0)).toEqual([['square'], ['triangle']]);
    // The square is started at the pinch, now a vertex of both loops.
    expect(g.vertices.map((v) => v.point)).toEqual([[2, 0]]);
    expect(g.domains[0]!.loops.map((l) => Math.abs(l.signedArea))).toEqual([16, 2]);
    // As lines meeting there, and with the triangle's apex a curve end: the same loops.
    const lines = parseGeometry({
      curves: [
        line('b1', [0, 0], [2, 0]),
        line('b2', [2, 0], [4, 0]),
        line('r', [4, 0], [4, 4]),
        line('t', [4, 4], [0, 4]),
        line('l', [0, 4], [0, 0]),
        line('t1', [2, 0], [3, 2]),
        line('t2', [3, 2], [1, 2]),
        line('t3', [1, 2], [2, 0]),
      ],
      domains: [
        {
          id: 'plate',
          loops: [
            ['b1', 'b2', 'r', 't', 'l'],
            ['t1', 't2', 't3'],
          ],
        },
      ],
    });
    expect(loopIds(lines, 0)).toEqual([
      ['b1', 'b2', 'r', 't', 'l'],
      ['t1', 't2', 't3'],
    ]);
  });

  it('an outline that runs into itself around a hole (one polyline) reads as outer loop and hole', () => {
    const g = parseGeometry({
      curves: [
        polyline('o', [
          [0, 0],
          [2, 0],
          [1, 2],
          [3, 2],
          [2, 0],
          [4, 0],
          [4, 4],
          [0, 4],
          [0, 0],
        ]),
      ],
      domains: [{ id: 'd', loops: [['o']] }],
    });
    expect(g.domains).toHaveLength(1);
    expect(g.domains[0]!.loops.map((l) => l.signedArea)).toEqual([16, -2]);
  });

  it('two holes touching at a shared vertex stay two holes; a figure-eight hole becomes two', () => {
    const square = polyline('sq', [
      [0, 0],
      [4, 0],
      [4, 4],
      [0, 4],
      [0, 0],
    ]);
    const g = parseGeometry({
      curves: [
        square,
        polyline('h1', [
          [1, 1],
          [2, 2],
          [1, 3],
          [1, 1],
        ]),
        polyline('h2', [
          [2, 2],
          [3, 1],
          [3, 3],
          [2, 2],
        ]),
      ],
      domains: [{ id: 'd', loops: [['sq'], ['h1'], ['h2']] }],
    });
    expect(loopIds(g, 0)).toEqual([['sq'], ['h1'], ['h2']]);
    const eightHole = parseGeometry({
      curves: [
        square,
        polyline('h', [
          [1, 1],
          [2, 2],
          [3, 1],
          [3, 3],
          [2, 2],
          [1, 3],
          [1, 1],
        ]),
      ],
      domains: [{ id: 'd', loops: [['sq'], ['h']] }],
    });
    expect(loopIds(eightHole, 0)).toEqual([['sq'], ['h#1'], ['h#2']]);
  });

  it('a symmetric input with pinches off the axis: its half chains at the shared vertex', () => {
    const g = parseGeometry({
      curves: [
        polyline('sq', [
          [0, 0],
          [1, 0],
          [3, 0],
          [4, 0],
          [4, 4],
          [0, 4],
          [0, 0],
        ]),
        line('a1', [1, 0], [1.5, 1.5]),
        line('a2', [1.5, 1.5], [0.5, 1.5]),
        line('a3', [0.5, 1.5], [1, 0]),
        line('b1', [3, 0], [3.5, 1.5]),
        line('b2', [3.5, 1.5], [2.5, 1.5]),
        line('b3', [2.5, 1.5], [3, 0]),
      ],
      domains: [{ id: 'd', loops: [['sq'], ['a1', 'a2', 'a3'], ['b1', 'b2', 'b3']] }],
    });
    const axes = findMirrorAxes(g);
    expect(axes).toHaveLength(1);
    // The half's boundary runs on at the pinch along the edge of the same wedge (round the hole).
    const half = fundamentalDomain(g, axes).geometry;
    const loops = half.domains[0]!.loops;
    expect(loops.flatMap((l) => l.curves.map((lc) => lc.curve)).sort((a, b) => a - b)).toEqual(half.curves.map((c) => c.index));
    expect(loops.map((l) => l.signedArea).reduce((a, b) => a + b, 0)).toBeCloseTo(8 - 0.75, 9);
  });

  it('the pinch tolerance is the merge tolerance, relative to the size: 1e-10 of it off is one point, 1e-6 off is not', () => {
    for (const s of [1e-6, 1, 1e6]) {
      const near = EIGHT.map((p, i): P => (i === 6 ? [s * (p[0] + 1e-10), s * p[1]] : [s * p[0], s * p[1]]));
      expect(parseGeometry(eight(near)).domains, `scale ${s}`).toHaveLength(2);
      const far = EIGHT.map((p, i): P => (i === 6 ? [s * (p[0] + 1e-6), s * p[1]] : [s * p[0], s * p[1]]));
      expectGeometryError(eight(far), 'self-intersection', 'curve "eight"');
    }
  });
});

describe('what stays an error', () => {
  it('a bow-tie crossing between vertices names the curves and the point', () => {
    const bow = [line('a', [0, 0], [2, 2]), line('b', [2, 2], [2, 0]), line('c', [2, 0], [0, 2]), line('d', [0, 2], [0, 0])];
    expectGeometryError(
      { curves: bow, domains: [{ id: 'bow', loops: [['a', 'b', 'c', 'd']] }] },
      'self-intersection',
      '"a"',
      '"c"',
      '(1, 1)',
    );
    expectGeometryError(
      {
        curves: [
          polyline('bow', [
            [0, 0],
            [2, 2],
            [2, 0],
            [0, 2],
            [0, 0],
          ]),
        ],
        domains: [{ id: 'd', loops: [['bow']] }],
      },
      'self-intersection',
      'curve "bow"',
      '(1, 1)',
    );
  });

  it('a bow-tie crossing at a vertex of both passages is a crossing, not a pinch', () => {
    const e = expectGeometryError(
      {
        curves: [
          polyline('bow', [
            [0, 0],
            [1, 1],
            [2, 2],
            [2, 0],
            [1, 1],
            [0, 2],
            [0, 0],
          ]),
        ],
        domains: [{ id: 'd', loops: [['bow']] }],
      },
      'self-intersection',
      'loop 1 of domain "d"',
      'curve "bow"',
      'cross at (1, 1)',
    );
    expect(e.message).not.toContain('#');
    expectGeometryError(
      { curves: [{ id: 'icon', type: 'svg', d: 'M0 0 L1 1 L2 2 V0 L1 1 L0 2 Z' }], domains: [{ id: 'd', loops: [['icon']] }] },
      'self-intersection',
      'curve "icon"',
      'cross at (1, 1)',
    );
    const lines = [
      line('a', [0, 0], [1, 1]),
      line('b', [1, 1], [2, 2]),
      line('c', [2, 2], [2, 0]),
      line('d', [2, 0], [1, 1]),
      line('e', [1, 1], [0, 2]),
      line('f', [0, 2], [0, 0]),
    ];
    expectGeometryError(
      { curves: lines, domains: [{ id: 'x', loops: [['a', 'b', 'c', 'd', 'e', 'f']] }] },
      'self-intersection',
      'cross at (1, 1)',
      '"a"',
      '"b"',
      '"d"',
      '"e"',
    );
  });

  it('holes crossing each other or the outer boundary at a shared vertex', () => {
    const square = polyline('sq', [
      [0, 0],
      [4, 0],
      [4, 4],
      [0, 4],
      [0, 0],
    ]);
    // h1 runs straight through (2, 2); h2 leaves it on both sides of h1.
    const h1 = polyline('h1', [
      [1, 1],
      [2, 2],
      [3, 3],
      [1, 3],
      [1, 1],
    ]);
    const h2 = polyline('h2', [
      [2, 2],
      [3, 1],
      [1.5, 2.8],
      [2, 2],
    ]);
    expectGeometryError(
      { curves: [square, h1, h2], domains: [{ id: 'd', loops: [['sq'], ['h1'], ['h2']] }] },
      'holes-overlap',
      'holes 2 and 3 of domain "d"',
      'cross at (2, 2)',
      '"h1"',
      '"h2"',
    );
    // A hole through a vertex of the outer boundary, from inside to outside.
    const outer = polyline('sq', [
      [0, 0],
      [2, 0],
      [4, 0],
      [4, 4],
      [0, 4],
      [0, 0],
    ]);
    expectGeometryError(
      {
        curves: [
          outer,
          polyline('out', [
            [2, 0],
            [2.5, -1],
            [2.5, 1],
            [1.5, 1],
            [2, 0],
          ]),
        ],
        domains: [{ id: 'd', loops: [['sq'], ['out']] }],
      },
      'hole-outside',
      'loop 2 of domain "d"',
      'cross at (2, 0)',
      '"sq"',
      '"out"',
    );
  });

  it('touching along a segment is no pinch', () => {
    expectGeometryError(
      eight([
        [0, 0],
        [1, 0],
        [1, 1],
        [2, 1],
        [2, 2],
        [1, 2],
        [1, 1],
        [1, 0.5],
        [0, 0.5],
        [0, 0],
      ]),
      'self-intersection',
      'curve "eight"',
      'along a curve at (1, 1)',
    );
    // Two lobes tangent at the shared vertex (circular arcs meeting there in the same direction).
    const tangent = { id: 't', type: 'svg', d: 'M0 0 A1 1 0 0 1 2 0 A1 1 0 0 1 0 0 A0.5 0.5 0 0 0 -1 0 A0.5 0.5 0 0 0 0 0 Z' };
    expectGeometryError({ curves: [tangent], domains: [{ id: 'd', loops: [['t']] }] }, 'self-intersection', '"t"');
  });

  it('a vertex on the smooth inside of another curve is no shared vertex: still touching (as bad_input.test.ts asks)', () => {
    const square = polyline('square', [
      [0, 0],
      [4, 0],
      [4, 4],
      [0, 4],
      [0, 0],
    ]);
    expectGeometryError(
      { curves: [square, APEX_TRIANGLE], domains: [{ id: 'plate', loops: [['square'], ['triangle']] }] },
      'hole-outside',
      'loop 2 of domain "plate"',
      'touches',
      '(2, 0)',
    );
  });

  it('options: "refuse" reads no pinch, the default keeps a listed loop through its own curve end twice an error', () => {
    expect(parseGeometry(eight()).domains).toHaveLength(2);
    expect(thrown(() => parseGeometry(eight(), { pinches: 'refuse' })).message).toContain('crosses or touches itself near (1, 1)');
    const lines = [
      line('a', [0, 0], [1, 0]),
      line('b', [1, 0], [1, 1]),
      line('c', [1, 1], [2, 1]),
      line('d', [2, 1], [2, 2]),
      line('e', [2, 2], [1, 2]),
      line('f', [1, 2], [1, 1]),
      line('g', [1, 1], [0, 1]),
      line('h', [0, 1], [0, 0]),
    ];
    expectGeometryError(
      { curves: lines, domains: [{ id: 'p', loops: [['a', 'b', 'c', 'd', 'e', 'f', 'g', 'h']] }] },
      'self-intersection',
      'passes twice through (1, 1)',
      'split-all',
    );
    expect(thrown(() => parseGeometry(eight(), { pinches: 'sometimes' as never })).kind).toBe('syntax');
  });
});

describe('pinched inputs mesh', () => {
  let mesher: Mesher;
  beforeAll(async () => {
    mesher = await createMesher();
  }, 600_000); // a hook's timeout is 10 s unless given: only a true hang

  it('the figure-eight polyline: valid quads covering both squares', () => {
    const r = mesher.mesh(eight());
    const areas = expectValidQuads(r, 2);
    expect([...areas.perDomain.keys()].sort()).toEqual([0, 1]);
    for (const a of areas.perDomain.values()) expect(Math.abs(a - 1)).toBeLessThan(1e-6);
  });

  it('the square with a triangular hole whose apex touches the outer boundary', () => {
    expectValidQuads(mesher.mesh(apex()), 16 - 2);
  });

  it('the outline running into itself around the triangle', () => {
    const r = mesher.mesh({
      curves: [
        polyline('o', [
          [0, 0],
          [2, 0],
          [1, 2],
          [3, 2],
          [2, 0],
          [4, 0],
          [4, 4],
          [0, 4],
          [0, 0],
        ]),
      ],
      domains: [{ id: 'd', loops: [['o']] }],
    });
    expectValidQuads(r, 16 - 2);
  });
});
