// Geometric corners (web/lib/analysis/corners.ts): every loop is run with its domain on
// the left, so the corners and their interior angles must not depend on the direction
// the input gives a loop in (an outer loop clockwise, a hole counter-clockwise), nor on
// how it is split into curves, nor on the direction of each curve.
import { beforeAll, describe, expect, it } from 'vitest';

import { findGeometricCorners, type GeometricCorner } from '../../web/lib/analysis/corners.js';
import { createMesher, type Mesher } from '../../web/lib/index.js';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';
import { line, type P } from './geometry_helpers.js';

const polyline = (id: string, points: P[]) => ({ id, type: 'polyline', points });

/** A corner as a sortable key: where, which domain, angle to 1e-9 degrees. */
const key = (c: GeometricCorner) => `${c.domain} ${c.point[0].toFixed(9)} ${c.point[1].toFixed(9)} ${c.angleDeg.toFixed(9)} ${c.concave}`;
const sorted = (cs: GeometricCorner[]) => cs.map(key).sort();

/** The L-shape [0,2]x[0,1] + [0,1]x[1,2], counter-clockwise, closed. */
const L: P[] = [
  [0, 0],
  [2, 0],
  [2, 1],
  [1, 1],
  [1, 2],
  [0, 2],
  [0, 0],
];
const reversed = (pts: P[]) => [...pts].reverse();

function lShape(points: P[]) {
  return parseGeometry({ curves: [polyline('l', points)], domains: [{ id: 'L', loops: [['l']] }] });
}

/** The L-shape as six lines, listed in loop order, each line drawn either way. */
function lShapeLines(clockwise: boolean, flip: (i: number) => boolean) {
  const pts = clockwise ? reversed(L) : L;
  const curves = [];
  for (let i = 0; i + 1 < pts.length; i++) curves.push(flip(i) ? line(`e${i}`, pts[i + 1]!, pts[i]!) : line(`e${i}`, pts[i]!, pts[i + 1]!));
  return parseGeometry({ curves, domains: [{ id: 'L', loops: [curves.map((c) => c.id)] }] });
}

function expectLCorners(cs: GeometricCorner[]): void {
  expect(cs).toHaveLength(6);
  const concave = cs.filter((c) => c.concave);
  expect(concave).toHaveLength(1);
  expect(concave[0]!.point).toEqual([1, 1]);
  expect(concave[0]!.angleDeg).toBeCloseTo(270, 9);
  for (const c of cs.filter((x) => !x.concave)) expect(c.angleDeg).toBeCloseTo(90, 9);
}

describe('geometric corners whatever the direction of the loops', () => {
  it('an L-shape: 6 corners, 1 concave (270 degrees at (1, 1)), given counter-clockwise or clockwise', () => {
    const ccw = lShape(L);
    const cw = lShape(reversed(L));
    expect(ccw.domains[0]!.loops[0]!.signedArea).toBeCloseTo(3, 12);
    expect(cw.domains[0]!.loops[0]!.signedArea).toBeCloseTo(-3, 12);
    expectLCorners(findGeometricCorners(ccw));
    expectLCorners(findGeometricCorners(cw));
    expect(sorted(findGeometricCorners(cw))).toEqual(sorted(findGeometricCorners(ccw)));
  });

  it('the same L-shape given as lines, clockwise or not, each line drawn either way', () => {
    const want = sorted(findGeometricCorners(lShape(L)));
    for (const clockwise of [false, true]) {
      for (const flip of [() => false, () => true, (i: number) => i % 2 === 1, (i: number) => i === 2]) {
        const cs = findGeometricCorners(lShapeLines(clockwise, flip));
        expectLCorners(cs);
        expect(sorted(cs)).toEqual(want);
      }
    }
  });

  it('a clockwise L-shape started at its concave corner', () => {
    const start: P[] = [
      [1, 1],
      [2, 1],
      [2, 0],
      [0, 0],
      [0, 2],
      [1, 2],
      [1, 1],
    ];
    expectLCorners(findGeometricCorners(lShape(start)));
  });

  it('a hole given clockwise or counter-clockwise: the same corners and angles', () => {
    // A square plate with an L-shaped hole; on the domain's side the hole's convex
    // corners are concave (270 degrees) and its notch corner is convex (90 degrees).
    const outer = polyline('o', [
      [-1, -1],
      [4, -1],
      [4, 4],
      [-1, 4],
      [-1, -1],
    ]);
    const build = (outerPts: P[], holePts: P[]) =>
      parseGeometry({ curves: [polyline('o', outerPts), polyline('h', holePts)], domains: [{ id: 'plate', loops: [['o'], ['h']] }] });
    const O = outer.points as P[];
    const variants = [build(O, L), build(O, reversed(L)), build(reversed(O), L), build(reversed(O), reversed(L))];
    const want = sorted(findGeometricCorners(variants[0]!));
    for (const g of variants) {
      const cs = findGeometricCorners(g);
      expect(sorted(cs)).toEqual(want);
      expect(cs).toHaveLength(4 + 6);
      const inHole = (c: GeometricCorner) => c.point[0] >= 0 && c.point[1] >= 0 && c.point[0] <= 2 && c.point[1] <= 2;
      const hole = cs.filter(inHole);
      expect(hole).toHaveLength(6);
      expect(hole.filter((c) => c.concave)).toHaveLength(5);
      const notch = hole.find((c) => !c.concave)!;
      expect(notch.point).toEqual([1, 1]);
      expect(notch.angleDeg).toBeCloseTo(90, 9);
      for (const c of hole.filter((x) => x.concave)) expect(c.angleDeg).toBeCloseTo(270, 9);
      for (const c of cs.filter((x) => !inHole(x))) {
        expect(c.concave).toBe(false);
        expect(c.angleDeg).toBeCloseTo(90, 9);
      }
    }
  });

  it('a hole of lines and an arc, given either way: the corners where the arc meets the lines', () => {
    // A half-disc hole: its diameter and its arc meet at two corners of 90 degrees inside
    // the hole, 270 on the domain's side.
    const outer = polyline('o', [
      [-2, -2],
      [2, -2],
      [2, 2],
      [-2, 2],
      [-2, -2],
    ]);
    const arc = { id: 'arc', type: 'arc', center: [0, 0], radius: 1, start_deg: 0, end_deg: 180 };
    const diameter = line('dia', [-1, 0], [1, 0]);
    const ccw = parseGeometry({ curves: [outer, arc, diameter], domains: [{ id: 'p', loops: [['o'], ['arc', 'dia']] }] });
    // The diameter drawn from (1, 0) and listed first: the loop runs the arc backwards.
    const cw = parseGeometry({
      curves: [outer, arc, line('dia', [1, 0], [-1, 0])],
      domains: [{ id: 'p', loops: [['o'], ['dia', 'arc']] }],
    });
    expect(ccw.domains[0]!.loops[1]!.signedArea).toBeCloseTo(Math.PI / 2, 9);
    expect(cw.domains[0]!.loops[1]!.signedArea).toBeCloseTo(-Math.PI / 2, 9);
    const want = sorted(findGeometricCorners(ccw));
    expect(sorted(findGeometricCorners(cw))).toEqual(want);
    const hole = findGeometricCorners(ccw).filter((c) => Math.abs(c.point[0]) < 1.5);
    expect(hole).toHaveLength(2);
    for (const c of hole) {
      expect(c.concave).toBe(true);
      expect(c.angleDeg).toBeCloseTo(270, 6);
    }
  });
});

describe('what the mesher reports', () => {
  let mesher: Mesher;
  beforeAll(async () => {
    mesher = await createMesher();
  }, 600_000); // a hook's timeout is 10 s unless given: only a true hang

  it('a clockwise L-shape: report.input and result.corners count 6 corners, 1 concave, as counter-clockwise', () => {
    for (const points of [L, reversed(L)]) {
      const input = { curves: [polyline('l', points)], domains: [{ id: 'L', loops: [['l']] }] };
      const r = mesher.mesh(input);
      expect(r.report.input.corners).toBe(6);
      expect(r.report.input.concaveCorners).toBe(1);
      expectLCorners(r.corners);
    }
  });
});
