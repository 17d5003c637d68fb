// Issue 20 item 2: a distance size field ("sizeField": Gmsh's Distance + Threshold):
// every layout edge cut by equidistribution of 1 / size, its target count the integral,
// the interval assignment balancing them; the block interiors follow the graded sides.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { beforeAll, describe, expect, it } from 'vitest';

import { createMesher, GeometryError, type Mesher, type MeshResult } from '../../web/lib/index.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const plate = (): Record<string, unknown> & { curves: { id: string }[] } =>
  JSON.parse(readFileSync(join(repo, 'examples/plate_with_hole.json'), 'utf8'));
const field = { type: 'distance', curves: ['hole'], sizeMin: 0.015, sizeMax: 0.12, distMin: 0.05, distMax: 0.6 };

let mesher: Mesher;
beforeAll(async () => {
  mesher = await createMesher();
});

/** Mean length of the mesh edges on curve `id`, and the mean area of the quads with a vertex on it. */
function along(r: MeshResult, id: string): { edge: number; quadArea: number } {
  const c = r.geometry.curves.findIndex((x) => x.id === id);
  const { curveEdges, curveEdgeCurve, positions: P, quads } = r.quads;
  const on = new Set<number>();
  let sum = 0,
    n = 0;
  for (let i = 0; i < curveEdgeCurve.length; ++i) {
    if (curveEdgeCurve[i] !== c) continue;
    const a = curveEdges[2 * i]!,
      b = curveEdges[2 * i + 1]!;
    on.add(a).add(b);
    sum += Math.hypot(P[2 * a]! - P[2 * b]!, P[2 * a + 1]! - P[2 * b + 1]!);
    ++n;
  }
  let area = 0,
    m = 0;
  for (let k = 0; k < quads.length; k += 4) {
    if (![0, 1, 2, 3].some((j) => on.has(quads[k + j]!))) continue;
    let a2 = 0;
    for (let j = 0; j < 4; ++j) {
      const p = quads[k + j]!,
        q = quads[k + ((j + 1) % 4)]!;
      a2 += P[2 * p]! * P[2 * q + 1]! - P[2 * q]! * P[2 * p + 1]!;
    }
    area += a2 / 2;
    ++m;
  }
  return { edge: sum / n, quadArea: area / m };
}

describe('"sizeField" (distance)', () => {
  it('the plate, fine at the hole: short edges and small quads there, coarse away, valid', () => {
    const uniform = mesher.mesh(plate(), { symmetry: false });
    const g = plate();
    g.sizeField = field;
    const r = mesher.mesh(g);
    expect(r.report.quad.inverted).toBe(0);
    expect(r.report.quad.conforming).toBe(true);
    expect(r.report.quad.scaledJacobian.min).toBeGreaterThan(0.5);
    const hole = along(r, 'hole'),
      holeUniform = along(uniform, 'hole');
    // sizeMin 0.015 at the hole; the balance with the sheets to the outer boundary keeps it near that.
    expect(hole.edge).toBeLessThan(2 * field.sizeMin);
    expect(hole.edge).toBeLessThan(0.5 * holeUniform.edge);
    // The rings round the hole graded: its quads far smaller than the mesh's mean.
    const meanArea = 4 - Math.PI * 0.4 * 0.4;
    expect(hole.quadArea).toBeLessThan(meanArea / r.report.quad.quads / 3);
    expect(r.report.quad.quads).toBeGreaterThan(uniform.report.quad.quads);
  });

  it('with "transitions": true ends the sheets that carry the hole\'s spacing to the outer edges in 3-to-1 transitions', () => {
    // As grids (the default) the sheets from the hole carry about 30 segments to the
    // middle of each outer edge, where the field asks for 6: outer blocks become transitions.
    const g = plate();
    g.sizeField = { ...field, transitions: true };
    const r = mesher.mesh(g);
    const grids = plate();
    grids.sizeField = field;
    const g0 = mesher.mesh(grids);
    const off = plate();
    off.sizeField = { ...field, transitions: false };
    expect(mesher.mesh(off).report.quad.quads).toBe(g0.report.quad.quads);
    const t = r.report.quad.patterns['transition'];
    expect(t?.faces).toBeGreaterThanOrEqual(2);
    expect(g0.report.quad.patterns['transition']).toBeUndefined();
    expect(r.report.quad.inverted).toBe(0);
    expect(r.report.quad.conforming).toBe(true);
    // The templates are reported (two valence-3 vertices each, and valence 6 between them).
    expect(t!.irregular).toBeGreaterThan(0);
    expect(r.report.quad.irregularInterior).toBeGreaterThanOrEqual(t!.irregular);
    expect(r.report.quad.irregularInterior - t!.irregular).toBeLessThanOrEqual(g0.report.quad.irregularInterior + 16);
    // A template's corners are 45 degrees or more before the smoothing.
    expect(r.report.quad.scaledJacobian.min).toBeGreaterThan(0.65);
    // Along the outer boundary the edges are closer to the size asked there (0.12): the
    // bottom in 33 segments where the grids gave it 51 (its two corner pieces keep 9
    // segments each where 5.2 and 5.5 are asked: their blocks tie them to 9 where 12.6
    // and 12.9 are asked, less than 3 to 1).
    const outer = along(r, 'bottom'),
      outerGrids = along(g0, 'bottom');
    expect(outer.edge).toBeGreaterThan(1.4 * outerGrids.edge);
    expect(outer.edge).toBeGreaterThan(0.45 * field.sizeMax);
    // At the hole both keep the size asked.
    expect(along(r, 'hole').edge).toBeLessThan(2 * field.sizeMin);
  });

  it('refuses a field without its type, on an unknown curve, with sizes or distances out of order, or a transitions flag that is not a boolean', () => {
    const cases: [unknown, RegExp][] = [
      [{ ...field, type: 'box' }, /"sizeField": "type" must be "distance"/],
      [{ ...field, curves: ['nowhere'] }, /"sizeField": curve "nowhere" is not defined/],
      [{ ...field, sizeMin: 0.2 }, /needs 0 < "sizeMin" <= "sizeMax"/],
      [{ ...field, distMax: 0.01 }, /needs 0 <= "distMin" < "distMax"/],
      [{ ...field, curves: [] }, /"curves" must be a non-empty array/],
      [{ ...field, transitions: 'yes' }, /"transitions" must be true or false/],
    ];
    for (const [bad, message] of cases) {
      const g = plate();
      g.sizeField = bad;
      let error: unknown;
      try {
        mesher.mesh(g);
      } catch (e) {
        error = e;
      }
      expect(error, JSON.stringify(bad)).toBeInstanceOf(GeometryError);
      expect((error as Error).message).toMatch(message);
    }
  });
});
