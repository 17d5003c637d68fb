// The fuzz harness itself: cases are replayable from (seed, index), every generated
// domain is valid for the library's reader, and the classifier catches what it must
// (an inverted quad, a missing block, a triangle turned clockwise) on doctored results.
import { describe, expect, it } from 'vitest';

import { createMesher, parseGeometry } from '../../web/lib/index.js';
// @ts-expect-error plain ESM of the harness, no declarations
import { FAMILIES, makeCase } from '../../bench/fuzz/families.mjs';
// @ts-expect-error plain ESM of the harness, no declarations
import { checkResult } from '../../bench/fuzz/classify.mjs';

interface Case {
  id: string;
  family: string;
  geometry: { curves: unknown[]; domains: unknown[] } | null;
  options: Record<string, number>;
}
type Check = { failures: string[]; stages: Record<string, string> };
const make = makeCase as (seed: number, index: number) => Case;
const check = checkResult as (g: unknown, r: unknown) => Check;

describe('fuzz harness', () => {
  it('replays a case byte for byte from (seed, index)', () => {
    for (let i = 0; i < 18; i++) expect(JSON.stringify(make(7, i))).toBe(JSON.stringify(make(7, i)));
    expect(JSON.stringify(make(7, 3))).not.toBe(JSON.stringify(make(8, 3)));
  });

  it('makes only domains the library reads as valid', () => {
    for (let i = 0; i < 2 * (FAMILIES as string[]).length; i++) {
      const c = make(11, i);
      expect(c.geometry, c.id).not.toBeNull();
      expect(() => parseGeometry(c.geometry), c.id).not.toThrow();
    }
  });

  it('classifies a good result valid and doctored ones invalid', async () => {
    const mesher = await createMesher();
    const line = (id: string, a: number[], b: number[]) => ({ id, type: 'line', points: [a, b] });
    const geometry = {
      curves: [
        line('b', [0, 0], [4, 0]),
        line('r', [4, 0], [4, 2]),
        line('t', [4, 2], [0, 2]),
        line('l', [0, 2], [0, 0]),
        { id: 'hole', type: 'arc', center: [1, 1], radius: 0.5 },
      ],
      domains: [{ id: 'plate', loops: [['b', 'r', 't', 'l'], ['hole']] }],
    };
    const result = mesher.mesh(geometry, { backgroundSize: 0.1, size: 0.2 });
    const good = check(geometry, result);
    expect(good.failures).toEqual([]);
    expect(good.stages['triangulation']).toBe('ok');

    // A triangle turned clockwise.
    const t = result.triangulation.triangles;
    const flipped = { ...result, triangulation: { ...result.triangulation, triangles: Uint32Array.from(t) } };
    [flipped.triangulation.triangles[1], flipped.triangulation.triangles[2]] = [t[2]!, t[1]!];
    expect(check(geometry, flipped).failures.join()).toMatch(/triangulation: 1 triangles not counter-clockwise/);

    // A missing triangle: a hole in the mesh.
    const fewer = {
      ...result,
      triangulation: { ...result.triangulation, triangles: t.slice(3), triangleDomain: result.triangulation.triangleDomain.slice(1) },
    };
    expect(check(geometry, fewer).failures.join()).toMatch(/triangulation: .*(area|boundary edges)/);

    const quads = (result as { quads?: { quads: Uint32Array; quadDomain: Int32Array; scaledJacobian: Float64Array } }).quads;
    if (quads) {
      // An inverted quad (reversed), a missing quad.
      const q = Uint32Array.from(quads.quads);
      [q[1], q[3]] = [q[3]!, q[1]!];
      expect(check(geometry, { ...result, quads: { ...quads, quads: q } }).failures.join()).toMatch(/quads: .*scaled Jacobian <= 0/);
      const gone = {
        ...quads,
        quads: quads.quads.slice(4),
        quadDomain: quads.quadDomain.slice(1),
        scaledJacobian: quads.scaledJacobian.slice(1),
      };
      expect(check(geometry, { ...result, quads: gone }).failures.join()).toMatch(/quads: .*(area|off the input curves)/);
    }
  });
});
