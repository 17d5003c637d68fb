// Mirror symmetry: findMirrorAxes finds exactly the axes a shape has (rotated and
// mirrored copies give the transformed axes, a small perturbation gives none), and
// fundamentalDomain cuts the kept half or quarter out so that it triangulates, every
// point of its curves lies on the input curve it came from or on its axis, and its
// area is the right fraction of the input's.

import { readdirSync } from 'node:fs';

import { describe, expect, it } from 'vitest';
import { parseGeometry, type Geometry, type SmoothPiece, type Vec2 } from '../../web/lib/geometry/index.js';
import { reflectPoint, signedDistance } from '../../web/lib/geometry/axis_line.js';
import { findMirrorAxes, type MirrorAxis } from '../../web/lib/geometry/mirror_symmetry.js';
import { fundamentalDomain } from '../../web/lib/geometry/fundamental_domain.js';
import { triangulate } from '../../web/lib/triangulation/triangulate.js';
import { checkTriangulation } from './triangulation_checks.js';
import { distanceToPiece } from './geometry_helpers.js';
import { raw, transformed, type Transform } from './example_transforms.js';

type Json = Record<string, unknown>;
const load = (name: string): Geometry => parseGeometry(raw(name));

/** Area of the union of the domains: outer loops minus holes. */
const totalArea = (g: Geometry): number =>
  g.domains.reduce((s, d) => s + d.loops.reduce((t, l, i) => t + (i === 0 ? Math.abs(l.signedArea) : -Math.abs(l.signedArea)), 0), 0);

const angleDeg = (a: MirrorAxis): number => {
  const deg = (Math.atan2(a.direction[1], a.direction[0]) * 180) / Math.PI;
  return ((deg % 180) + 180) % 180;
};

// Rotated and mirrored copies: example_transforms.ts.

function transformPoint(t: Transform, [x0, y]: Vec2): Vec2 {
  const x = t.mirror ? -x0 : x0;
  const c = Math.cos((t.rot * Math.PI) / 180);
  const s = Math.sin((t.rot * Math.PI) / 180);
  return [t.offset[0] + t.scale * (c * x - s * y), t.offset[1] + t.scale * (s * x + c * y)];
}

/** Each found axis is the transform of one original axis (same line), and there are as many. */
function expectTransformedAxes(found: readonly MirrorAxis[], original: readonly MirrorAxis[], t: Transform, diagonal: number): void {
  expect(found).toHaveLength(original.length);
  const lines = original.map((a) => {
    const p = transformPoint(t, a.point);
    const q = transformPoint(t, [a.point[0] + a.direction[0], a.point[1] + a.direction[1]]);
    return { point: p, direction: [q[0] - p[0], q[1] - p[1]] as Vec2 };
  });
  for (const f of found) {
    const match = lines.filter(
      (l) =>
        Math.abs(f.direction[0] * l.direction[1] - f.direction[1] * l.direction[0]) < 1e-9 &&
        Math.abs(signedDistance({ point: l.point, direction: f.direction }, f.point)) < 1e-9 * diagonal,
    );
    expect(match, `axis at ${angleDeg(f).toFixed(6)} degrees through (${f.point.join(', ')})`).toHaveLength(1);
  }
}

// ---------------------------------------------------------------------------------
// Fundamental-domain checks

/** Triangulates at the examples' background size, and every vertex lies on the kept side of every axis. */
function expectTriangulatesOnKeptSide(g: Geometry, axes: readonly MirrorAxis[]): void {
  const half = fundamentalDomain(g, axes);
  const h = g.diagonal / 50;
  const tr = triangulate(half.geometry, { size: h });
  checkTriangulation(tr, half.geometry, { h, uniform: false, areaRelTol: 1e-6, minAngleDeg: 28 });
  let worst = Infinity;
  for (let i = 0; i < tr.positions.length; i += 2) {
    for (const a of axes) worst = Math.min(worst, signedDistance(a, [tr.positions[i]!, tr.positions[i + 1]!]));
  }
  expect(worst).toBeGreaterThanOrEqual(-1e-12 * g.diagonal);
}

/** Every sampled point of every curve of the fundamental domain lies on its source curve or on its axis. */
function expectCurvesOnSources(g: Geometry, axes: readonly MirrorAxis[]): void {
  const half = fundamentalDomain(g, axes);
  half.geometry.curves.forEach((c, i) => {
    const source = half.sourceCurve[i]!;
    for (const piece of c.pieces) {
      for (let k = 0; k <= 24; k++) {
        const p = piece.evaluate(k / 24).point;
        const d = source >= 0 ? distanceToCurve(g.curves[source]!.pieces, p) : Math.abs(signedDistance(axes[-source - 1]!, p));
        expect(d, `curve "${c.id}" at u = ${k / 24}`).toBeLessThan(1e-9 * g.diagonal);
      }
    }
  });
}

/** Exact distance to a curve: distanceToPiece on the two pieces whose coarse samples come nearest. */
function distanceToCurve(pieces: readonly SmoothPiece[], p: Vec2): number {
  const coarse = pieces.map((q, k) => {
    let d = Infinity;
    for (let i = 0; i <= 64; i++) {
      const e = q.evaluate(i / 64).point;
      d = Math.min(d, Math.hypot(e[0] - p[0], e[1] - p[1]));
    }
    return { k, d };
  });
  coarse.sort((a, b) => a.d - b.d);
  return Math.min(...coarse.slice(0, 2).map(({ k }) => distanceToPiece(pieces[k]!, p)));
}

/**
 * findMirrorAxes that fails the test when the search threw: it returns no axis then
 * (right for the mesher), and a crash must not pass as "no symmetry".
 */
function axesOf(g: Geometry, options: { relativeTolerance?: number } = {}): MirrorAxis[] {
  const errors: unknown[] = [];
  const axes = findMirrorAxes(g, { ...options, onError: (e) => errors.push(e) });
  expect(errors, `findMirrorAxes threw on "${g.name}"`).toEqual([]);
  return axes;
}

/** A regular n-gon on the unit circle with a vertex at angle 0: one closed polyline, or n line curves. */
function regularPolygon(n: number, as: 'polyline' | 'lines'): Geometry {
  const pts = Array.from({ length: n }, (_, k): [number, number] => [Math.cos((2 * Math.PI * k) / n), Math.sin((2 * Math.PI * k) / n)]);
  if (as === 'polyline') {
    return parseGeometry({
      name: `${n}-gon`,
      curves: [{ id: 'p', type: 'polyline', points: [...pts, pts[0]] }],
      domains: [{ id: 'd', loops: [['p']] }],
    });
  }
  const lines = pts.map((p, i) => ({ id: `e${i}`, type: 'line', points: [p, pts[(i + 1) % n]] }));
  return parseGeometry({ name: `${n}-gon`, curves: lines, domains: [{ id: 'd', loops: [lines.map((c) => c.id)] }] });
}

/** The axes and the time of one search (after a warm-up run), printed: the search must stay fast on many curves. */
function timedAxes(label: string, g: Geometry): MirrorAxis[] {
  axesOf(g);
  const t0 = performance.now();
  const axes = axesOf(g);
  console.log(
    `findMirrorAxes ${label}: ${(performance.now() - t0).toFixed(1)} ms, axes at ${JSON.stringify(axes.map((a) => Number(angleDeg(a).toFixed(9))))} degrees`,
  );
  return axes;
}

const idMirror = (g: Geometry, a: MirrorAxis): Record<string, string> =>
  Object.fromEntries(g.curves.map((c) => [c.id, g.curves[a.curveMirror[c.index]!]!.id]));

describe('findMirrorAxes', () => {
  it('symmetric_holes: the axes y = 1 and x = 2, with the holes paired', () => {
    const g = load('symmetric_holes');
    const axes = axesOf(g);
    expect(axes).toHaveLength(2);
    const [horizontal, vertical] = axes as [MirrorAxis, MirrorAxis];
    expect(Math.abs(horizontal.direction[1])).toBeLessThan(1e-9);
    expect(horizontal.point[1]).toBeCloseTo(1, 9);
    expect(Math.abs(vertical.direction[0])).toBeLessThan(1e-9);
    expect(vertical.point[0]).toBeCloseTo(2, 9);
    expect(idMirror(g, horizontal)).toEqual({
      outline: 'outline',
      hole1: 'hole3',
      hole2: 'hole4',
      hole3: 'hole1',
      hole4: 'hole2',
      hole_centre: 'hole_centre',
    });
    expect(idMirror(g, vertical)).toEqual({
      outline: 'outline',
      hole1: 'hole2',
      hole2: 'hole1',
      hole3: 'hole4',
      hole4: 'hole3',
      hole_centre: 'hole_centre',
    });
  });

  // Expected by the shapes: a disk, a square (with or without a centred hole) have the
  // x and y axes (the diagonals of a square run through corners); the rectangle with two
  // equal quarter circles and the U only the vertical one; two domains split by an
  // S-shaped spline are point-symmetric, not mirror-symmetric; the L and the triangle
  // have axes only through corners; the others none.
  it.each([
    ['disk', [0, 90]],
    ['plate_with_hole', [0, 90]],
    ['unit_square', [0, 90]],
    ['rect_two_quarter_circles_sym', [90]],
    ['u_shape', [90]],
    ['two_domains_shared_curve', []],
    ['rect_two_quarter_circles_asym_13', []],
    ['rect_two_quarter_circles_asym_16', []],
    ['aerofoil_3element', []],
    ['l_shape', []],
    ['triangle', []],
  ] as const)('%s: axes at %j degrees', (name, expected) => {
    const g = load(name);
    const axes = axesOf(g);
    expect(axes.map((a) => Number(angleDeg(a).toFixed(9)))).toEqual([...expected]);
    for (const a of axes) {
      // The image of each curve is a curve of the same length, and the map is an involution.
      g.curves.forEach((c) => {
        const m = a.curveMirror[c.index]!;
        expect(a.curveMirror[m]).toBe(c.index);
        expect(g.curves[m]!.length).toBeCloseTo(c.length, 9);
      });
    }
    if (axes.length > 0) expectTriangulatesOnKeptSide(g, axes);
  });

  it('the x axis of rect_two_quarter_circles_sym maps the arcs onto each other', () => {
    const g = load('rect_two_quarter_circles_sym');
    const [axis] = axesOf(g) as [MirrorAxis];
    expect(axis.point[0]).toBeCloseTo(2, 12);
    expect(idMirror(g, axis)).toMatchObject({ arc_left: 'arc_right', left: 'right', bottom: 'bottom', top: 'top' });
  });

  it.each([
    ['symmetric_holes', 17],
    ['symmetric_holes', 45],
    ['plate_with_hole', 17],
    ['plate_with_hole', 45],
  ] as const)('%s rotated by %d degrees about a point: the rotated axes', (name, rot) => {
    const original = axesOf(load(name));
    const t: Transform = { rot, mirror: false, scale: 1, offset: [0.37, -1.21] };
    const g = transformed(name, t);
    expectTransformedAxes(axesOf(g), original, t, g.diagonal);
  });

  it.each(['symmetric_holes', 'plate_with_hole'])('%s mirrored (and rotated by 17 degrees): the mirrored axes', (name) => {
    const original = axesOf(load(name));
    for (const rot of [0, 17]) {
      const t: Transform = { rot, mirror: true, scale: 1, offset: [2.5, 0.75] };
      const g = transformed(name, t, 11);
      expectTransformedAxes(axesOf(g), original, t, g.diagonal);
    }
  });

  it('a rotated copy still gives a quarter that triangulates on the kept side', () => {
    const g = transformed('symmetric_holes', { rot: 17, mirror: false, scale: 1, offset: [0.37, -1.21] });
    const axes = axesOf(g);
    expect(axes).toHaveLength(2);
    expectTriangulatesOnKeptSide(g, axes);
    expect(totalArea(fundamentalDomain(g, axes).geometry) / totalArea(g)).toBeCloseTo(0.25, 9);
  });

  it('a perturbation of 1e-4 of the diagonal on one curve leaves no axis; 1e-10 keeps them', () => {
    const perturbed = (name: string, curve: string, edit: (c: Json, d: number) => void, relative: number): Geometry => {
      const json = raw(name);
      const d = load(name).diagonal * relative;
      edit(
        (json.curves as Json[]).find((c) => c.id === curve)!,
        d,
      );
      return parseGeometry(json);
    };
    const grow = (c: Json, d: number): void => void (c.radius = (c.radius as number) + d);
    const shift = (c: Json, d: number): void => {
      const [x, y] = c.center as [number, number];
      c.center = [x + d / Math.SQRT2, y + d / Math.SQRT2];
    };
    expect(axesOf(perturbed('symmetric_holes', 'hole1', grow, 1e-4))).toHaveLength(0);
    expect(axesOf(perturbed('plate_with_hole', 'hole', shift, 1e-4))).toHaveLength(0);
    expect(axesOf(perturbed('symmetric_holes', 'hole_centre', shift, 1e-4))).toHaveLength(0);
    expect(axesOf(perturbed('symmetric_holes', 'hole1', grow, 1e-10))).toHaveLength(2);
  });

  it('an axis through a shallow corner is rejected (a roof apex of 20 degrees: a vertex, or a knot of a polyline)', () => {
    const pts: [number, number][] = [
      [0, 0],
      [2, 0],
      [2, 1],
      [1, 1.18],
      [0, 1],
    ];
    const lines = pts.map((p, i) => ({ id: `e${i}`, type: 'line', points: [p, pts[(i + 1) % pts.length]] }));
    const house = parseGeometry({ name: 'house', curves: lines, domains: [{ id: 'd', loops: [lines.map((c) => c.id)] }] });
    expect(axesOf(house)).toEqual([]);
    const closed = { id: 'p', type: 'polyline', points: [...pts, pts[0]] };
    const knotted = parseGeometry({ name: 'house', curves: [closed], domains: [{ id: 'd', loops: [['p']] }] });
    expect(knotted.curves[0]!.pieces.some((p) => (p.knots ?? []).length > 0)).toBe(true);
    expect(axesOf(knotted)).toEqual([]);
    // Control: with a rounded roof (a smooth arc over the axis) the vertical axis is accepted.
    const arcs = [
      {
        id: 'b',
        type: 'line',
        points: [
          [0, 1],
          [0, 0],
        ],
      },
      {
        id: 'c',
        type: 'line',
        points: [
          [0, 0],
          [2, 0],
        ],
      },
      {
        id: 'd',
        type: 'line',
        points: [
          [2, 0],
          [2, 1],
        ],
      },
      { id: 'roof', type: 'svg', d: 'M 2 1 A 1.5 1.5 0 0 1 0 1' },
    ];
    const rounded = parseGeometry({ name: 'rounded', curves: arcs, domains: [{ id: 'd', loops: [['b', 'c', 'd', 'roof']] }] });
    expect(axesOf(rounded).map(angleDeg)).toEqual([90]);
  });

  it('a bad tolerance option or a degenerate geometry gives no error', () => {
    const g = load('unit_square');
    expect(axesOf(g, { relativeTolerance: Number.NaN })).toHaveLength(2);
    const broken = { ...g, curves: g.curves.map((c) => ({ ...c, pieces: [] })) } as Geometry;
    expect(axesOf(broken)).toEqual([]);
    expect(axesOf({ ...g, domains: [] })).toEqual([]);
  });

  it('the reflection of every sampled boundary point of gear12 lies on the boundary', () => {
    const g = load('gear12');
    const axes = axesOf(g);
    expect(axes).toHaveLength(2);
    const outline = g.curves[0]!;
    for (const a of axes) {
      for (let k = 0; k < outline.pieces.length; k += 5) {
        const p = reflectPoint(a, outline.pieces[k]!.evaluate(0.3).point);
        expect(distanceToCurve(outline.pieces, p)).toBeLessThan(1e-9 * g.diagonal);
      }
    }
  });
  // Axes of a regular n-gon: through a vertex (and, n even, the opposite vertex; n odd,
  // the opposite edge midpoint) and, n even, through two opposite edge midpoints. An
  // axis through a vertex is rejected like one through any corner, even through a
  // polyline knot turning 1.44 degrees: the boundary meets it at (180 - 1.44) / 2
  // degrees on each side, not at the right angle the axis-aligned cross field needs.
  // A perpendicular pair of edge-midpoint axes needs n divisible by 4, so the 250-gon
  // has one usable axis (the smallest angle, 180 / 250 degrees) and the 2000-gon a pair.
  it('a regular 250-gon as one closed polyline (inner vertices are knots): the axis through the first edge midpoint', () => {
    const g = regularPolygon(250, 'polyline');
    expect(g.curves[0]!.pieces).toHaveLength(1);
    expect(g.curves[0]!.pieces[0]!.knots).toHaveLength(249);
    expect(timedAxes('250-gon, one polyline', g).map((a) => Number(angleDeg(a).toFixed(9)))).toEqual([0.72]);
  });

  it('a disk with three round holes 120 degrees apart: an axis through a hole centre (the centres are the only clue)', () => {
    // Isotropic area, no corner anywhere: without the holes' centres as candidate
    // directions, only the arbitrary start points of the circles would be tried.
    const holes = [90, 210, 330].map((deg, i) => ({
      id: `h${i}`,
      type: 'arc',
      center: [0.5 * Math.cos((deg * Math.PI) / 180), 0.5 * Math.sin((deg * Math.PI) / 180)],
      radius: 0.15,
      start_deg: 17 * i + 5,
      end_deg: 17 * i + 365,
    }));
    const g = parseGeometry({
      name: 'three_holes',
      curves: [{ id: 'rim', type: 'arc', center: [0, 0], radius: 1, start_deg: 11, end_deg: 371 }, ...holes],
      domains: [{ id: 'd', loops: [['rim'], ['h0'], ['h1'], ['h2']] }],
    });
    const axes = axesOf(g);
    // Axes at 30, 90 and 150 degrees, no perpendicular pair: the smallest one.
    expect(axes.map((a) => Number(angleDeg(a).toFixed(6)))).toEqual([30]);
  });

  it('a regular 249-gon as one closed polyline: no axis (every axis runs through a vertex or knot)', () => {
    expect(timedAxes('249-gon, one polyline', regularPolygon(249, 'polyline'))).toEqual([]);
  });

  it.each([
    [250, [0.72]],
    [2000, [0.09, 90.09]],
  ] as const)('a regular %d-gon of line curves: axes at %j degrees, the curves paired by the reflection', (n, expected) => {
    const g = regularPolygon(n, 'lines');
    const axes = timedAxes(`${n}-gon, ${n} line curves`, g);
    expect(axes.map((a) => Number(angleDeg(a).toFixed(9)))).toEqual([...expected]);
    // The axis at k * 180 / n degrees (k odd) maps edge i (from vertex i to i + 1) onto edge k - 1 - i.
    for (const a of axes) {
      const k = Math.round((angleDeg(a) * n) / 180);
      g.curves.forEach((c, i) => expect(a.curveMirror[c.index]).toBe((((k - 1 - i) % n) + n) % n));
    }
  });

  it('symmetric_holes: time of the search (printed), and every example without an error', () => {
    timedAxes('symmetric_holes', load('symmetric_holes'));
    for (const file of readdirSync(new URL('../../examples/', import.meta.url))) {
      if (file.endsWith('.json')) axesOf(load(file.replace(/\.json$/, '')));
    }
  });

  it('an error inside the search is passed to onError, and no axis is returned', () => {
    const g = load('unit_square');
    const failure = new Error('evaluate failed');
    const failing = {
      ...g,
      curves: g.curves.map((c) => ({
        ...c,
        pieces: c.pieces.map((p) => ({
          ...p,
          length: p.length,
          evaluate: (): never => {
            throw failure;
          },
        })),
      })),
    } as Geometry;
    const errors: unknown[] = [];
    expect(findMirrorAxes(failing, { onError: (e) => errors.push(e) })).toEqual([]);
    expect(errors).toEqual([failure]);
    // Without onError it stays silent: the mesher then meshes the input whole.
    expect(findMirrorAxes(failing)).toEqual([]);
  });
});

describe('fundamentalDomain', () => {
  it('symmetric_holes: the quarter x <= 2, y >= 1, a quarter of the area, triangulated inside it', () => {
    const g = load('symmetric_holes');
    const axes = findMirrorAxes(g);
    const quarter = fundamentalDomain(g, axes);
    expect(Math.abs(totalArea(quarter.geometry) / totalArea(g) - 0.25)).toBeLessThan(0.25e-9);
    // hole3 is kept whole, the centre hole's quarter joins the outer loop.
    const ids = quarter.geometry.curves.map((c) => c.id).sort();
    expect(ids).toEqual(['hole3', 'hole_centre#1', 'mirror-axis-0#1', 'mirror-axis-1#1', 'outline#1']);
    expect(quarter.geometry.domains[0]!.loops).toHaveLength(2);
    expect(quarter.geometry.domains[0]!.loops[0]!.signedArea).toBeGreaterThan(0);
    for (const v of quarter.geometry.vertices) {
      expect(v.point[0]).toBeLessThanOrEqual(2 + 1e-12);
      expect(v.point[1]).toBeGreaterThanOrEqual(1 - 1e-12);
    }
    expectTriangulatesOnKeptSide(g, axes);
  });

  it.each(['symmetric_holes', 'disk', 'plate_with_hole', 'unit_square', 'rect_two_quarter_circles_sym', 'u_shape', 'gear12'])(
    '%s: its curves lie on their sources or axes, its area is the right fraction, curve ids and sizes kept',
    (name) => {
      const g = load(name);
      const axes = findMirrorAxes(g);
      expect(axes.length).toBeGreaterThan(0);
      const half = fundamentalDomain(g, axes);
      expect(totalArea(half.geometry) / totalArea(g)).toBeCloseTo(1 / 2 ** axes.length, 9);
      expectCurvesOnSources(g, axes);
      half.geometry.curves.forEach((c, i) => {
        const s = half.sourceCurve[i]!;
        if (s >= 0) {
          expect(c.id.split('#')[0]).toBe(g.curves[s]!.id);
          expect(c.size).toBe(g.curves[s]!.size);
        } else expect(c.id).toMatch(new RegExp(`^mirror-axis-${-s - 1}#\\d+$`));
      });
      // Loops close on shared vertices.
      for (const d of half.geometry.domains) {
        for (const l of d.loops) {
          const ends = l.curves.map((lc) => {
            const c = half.geometry.curves[lc.curve]!;
            return lc.reversed ? [c.endVertex, c.startVertex] : [c.startVertex, c.endVertex];
          });
          ends.forEach((e, k) => expect(ends[(k + 1) % ends.length]![0]).toBe(e[1]));
        }
      }
    },
  );

  it('no axes: the geometry itself; axes that do not fit: an error naming the problem', () => {
    const g = load('l_shape');
    expect(fundamentalDomain(g, []).geometry).toBe(g);
    // The diagonal of the L runs through two corners.
    const diagonal: MirrorAxis = { point: [0, 0], direction: [Math.SQRT1_2, Math.SQRT1_2], curveMirror: new Int32Array(g.curves.length) };
    expect(() => fundamentalDomain(g, [diagonal])).toThrow(/corner/);
    const sq = load('unit_square');
    const [a, b] = findMirrorAxes(sq) as [MirrorAxis, MirrorAxis];
    expect(() => fundamentalDomain(sq, [a, a])).toThrow(/perpendicular/);
    expect(() => fundamentalDomain(sq, [a, b, a])).toThrow(/at most 2/);
  });
});
