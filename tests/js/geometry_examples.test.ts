// Every file in examples/ parses, and the paper's cases have the shape they claim.

import { describe, it, expect } from 'vitest';
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';
import type { Geometry } from '../../web/lib/geometry/types.js';

const dir = fileURLToPath(new URL('../../examples/', import.meta.url));
const files = readdirSync(dir)
  .filter((f) => f.endsWith('.json'))
  .sort();
const load = (name: string): Geometry => parseGeometry(readFileSync(join(dir, name), 'utf8'));
const area = (g: Geometry, d = 0): number =>
  g.domains[d]!.loops.reduce((s, l, i) => s + (i === 0 ? Math.abs(l.signedArea) : -Math.abs(l.signedArea)), 0);

describe('examples', () => {
  it('the required examples exist', () => {
    for (const f of [
      'unit_square',
      'disk',
      'l_shape',
      'rect_two_quarter_circles_sym',
      'rect_two_quarter_circles_asym_13',
      'rect_two_quarter_circles_asym_16',
      'plate_with_hole',
      'aerofoil_3element',
      'two_domains_shared_curve',
      'symmetric_holes',
      'u_shape',
      'triangle',
      'gear12',
    ])
      expect(files).toContain(`${f}.json`);
  });

  it.each(files)('%s parses', (f) => {
    const g = load(f);
    expect(g.curves.length).toBeGreaterThan(0);
    for (const d of g.domains) expect(area(g, g.domains.indexOf(d))).toBeGreaterThan(0);
    expect(g.name).toBe(f.replace(/\.json$/, ''));
  });

  it('areas of the paper cases', () => {
    expect(area(load('unit_square.json'))).toBeCloseTo(1, 12);
    expect(area(load('disk.json'))).toBeCloseTo(Math.PI, 12);
    expect(area(load('l_shape.json'))).toBeCloseTo(3, 12);
    expect(area(load('plate_with_hole.json'))).toBeCloseTo(4 - 0.16 * Math.PI, 12);
    expect(area(load('rect_two_quarter_circles_sym.json'))).toBeCloseTo(8 - Math.PI / 2, 5);
    expect(area(load('rect_two_quarter_circles_asym_13.json'))).toBeCloseTo(8 - (Math.PI / 4) * (1 + 1.69), 5);
    expect(area(load('rect_two_quarter_circles_asym_16.json'))).toBeCloseTo(8 - (Math.PI / 4) * (1 + 2.56), 5);
    expect(area(load('triangle.json'))).toBeCloseTo(Math.sqrt(3) / 4, 5);
    const two = load('two_domains_shared_curve.json');
    expect(area(two, 0) + area(two, 1)).toBeCloseTo(6, 12);
  });

  it('aerofoil: three elements, sharp trailing edges, a slat nose radius of about 0.0024', () => {
    const g = load('aerofoil_3element.json');
    const d = g.domains[0]!;
    expect(d.loops).toHaveLength(4);
    expect(g.bbox.max[0] - g.bbox.min[0]).toBeCloseTo(6, 12);
    expect(g.bbox.max[1] - g.bbox.min[1]).toBeCloseTo(4, 12);
    for (const name of ['slat', 'main', 'flap']) {
      const up = g.curves.find((c) => c.id === `${name}_upper`)!;
      const lo = g.curves.find((c) => c.id === `${name}_lower`)!;
      // trailing edge: upper starts where lower ends, with a sharp turn
      expect(up.startVertex).toBe(lo.endVertex);
      const tIn = lo.pieces[0]!.evaluate(1).tangent;
      const tOut = up.pieces[0]!.evaluate(0).tangent;
      expect(Math.acos(tIn[0] * tOut[0] + tIn[1] * tOut[1])).toBeGreaterThan((150 * Math.PI) / 180);
      // the other joint (on the lower surface) is smooth
      const a = up.pieces[0]!.evaluate(1).tangent;
      const b = lo.pieces[0]!.evaluate(0).tangent;
      expect(a[0] * b[0] + a[1] * b[1]).toBeCloseTo(1, 9);
    }
    const slat = g.curves.find((c) => c.id === 'slat_upper')!.pieces[0]!;
    let kMax = 0;
    for (let i = 0; i <= 20000; i++) kMax = Math.max(kMax, Math.abs(slat.evaluate(i / 20000).curvature));
    expect(1 / kMax).toBeGreaterThan(0.0015);
    expect(1 / kMax).toBeLessThan(0.0035);
  });

  it('gear12 has 48 corner pieces; symmetric_holes has five holes', () => {
    expect(load('gear12.json').curves[0]!.pieces).toHaveLength(48);
    expect(load('symmetric_holes.json').domains[0]!.loops).toHaveLength(6);
  });
});
