// The svg path curve: commands, shorthands, arcs via the endpoint -> centre conversion.

import { describe, it, expect } from 'vitest';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';
import { parseSvgPath } from '../../web/lib/geometry/svg_path.js';
import type { Curve, Geometry } from '../../web/lib/geometry/types.js';
import { expectGeometryError, expectVec, line } from './geometry_helpers.js';

const svgLoop = (d: string, options?: { cornerAngleDeg?: number }): Geometry =>
  parseGeometry({ curves: [{ id: 'p', type: 'svg', d }], domains: [{ id: 'd', loops: [['p']] }] }, options);

/** An open svg curve closed by a line back to its start (through `via` when given). */
function openSvg(d: string, from: [number, number], to: [number, number], via?: [number, number]): Curve {
  const back = via === undefined ? [line('back', to, from)] : [line('back', to, via), line('back2', via, from)];
  return parseGeometry({
    curves: [{ id: 'p', type: 'svg', d }, ...back],
    domains: [{ id: 'd', loops: [['p', ...back.map((b) => b.id)]] }],
  }).curves[0]!;
}

describe('svg path', () => {
  it('a circle from two A commands has curvature 1/r, length 2 pi r and one smooth piece', () => {
    const g = svgLoop('M 2.5 3 A 0.5 0.5 0 0 1 1.5 3 A 0.5 0.5 0 0 1 2.5 3 Z');
    const c = g.curves[0]!;
    expect(c.closed).toBe(true);
    expect(c.pieces).toHaveLength(1);
    expect(c.length).toBeCloseTo(Math.PI, 12);
    for (const u of [0, 0.1, 0.37, 0.5, 0.8, 1]) {
      const s = c.pieces[0]!.evaluate(u);
      expect(s.curvature).toBeCloseTo(2, 10);
      expect(Math.hypot(s.point[0] - 2, s.point[1] - 3)).toBeCloseTo(0.5, 13);
      // tangent is perpendicular to the radius, turning counter-clockwise
      const rx = s.point[0] - 2;
      const ry = s.point[1] - 3;
      expect(rx * s.tangent[1] - ry * s.tangent[0]).toBeCloseTo(0.5, 12);
    }
    expect(g.domains[0]!.loops[0]!.signedArea).toBeCloseTo(Math.PI * 0.25, 12);
  });

  it('sweep flag 0 runs clockwise: negative curvature and area', () => {
    const g = svgLoop('M 1 0 A 1 1 0 0 0 -1 0 A 1 1 0 0 0 1 0 Z');
    expect(g.curves[0]!.pieces[0]!.evaluate(0.3).curvature).toBeCloseTo(-1, 10);
    expect(g.domains[0]!.loops[0]!.signedArea).toBeCloseTo(-Math.PI, 12);
  });

  it('relative h/v/z rectangle: four corner pieces, area 2', () => {
    const g = svgLoop('m 1 1 h 2 v 1 h -2 z');
    expect(g.curves[0]!.pieces).toHaveLength(4);
    expect(g.domains[0]!.loops[0]!.signedArea).toBeCloseTo(2, 14);
    expect(g.vertices).toHaveLength(1);
    expectVec(g.vertices[0]!.point, [1, 1]);
  });

  it('cubic C is evaluated exactly', () => {
    const c = openSvg('M0 0 C 0 1 1 1 1 0', [0, 0], [1, 0]);
    const p = c.pieces[0]!;
    expectVec(p.evaluate(0.5).point, [0.5, 0.75]);
    expectVec(p.evaluate(0).tangent, [0, 1]);
    expect(p.evaluate(0).curvature).toBeCloseTo(-2 / 3, 12);
    expectVec(p.evaluate(1).tangent, [0, -1]);
  });

  it('S and T shorthands reflect the previous control point', () => {
    const segs = parseSvgPath('M0 0 Q 1 1 2 0 T 4 0', 'x').segments;
    expect(segs[1]).toMatchObject({ kind: 'Q', c: [3, -1], to: [4, 0] });
    const c = openSvg('M0 0 Q 1 1 2 0 T 4 0', [0, 0], [4, 0], [2, -3]);
    expect(c.pieces).toHaveLength(1); // the joint is smooth
    expectVec(c.pieces[0]!.evaluate(0.75).point, [3, -0.5]);
    const s = parseSvgPath('M0 0 C 0 1 1 1 1 0 s 1 -1 1 0', 'x').segments;
    expect(s[1]).toMatchObject({ kind: 'C', c1: [1, -1], c2: [2, -1], to: [2, 0] });
  });

  it('reads compact numbers and arc flags without separators', () => {
    const segs = parseSvgPath('M0,0l1-1.5.5e1 2a1 1 0 011 1', 'x').segments;
    expect(segs).toHaveLength(3);
    expect(segs[1]).toMatchObject({ kind: 'L', to: [6, 0.5] });
    expect(segs[2]).toMatchObject({ kind: 'A', largeArc: false, sweep: true, to: [7, 1.5] });
  });

  it('a rotated elliptical arc stays on its ellipse', () => {
    // Half ellipse, semi-axes 2 and 1, rotated 30 degrees about the origin.
    const phi = Math.PI / 6;
    const at = (t: number): [number, number] => {
      const x = 2 * Math.cos(t);
      const y = Math.sin(t);
      return [Math.cos(phi) * x - Math.sin(phi) * y, Math.sin(phi) * x + Math.cos(phi) * y];
    };
    const a = at(0);
    const b = at(Math.PI);
    const c = openSvg(`M ${a[0]} ${a[1]} A 2 1 30 0 1 ${b[0]} ${b[1]}`, a, b);
    const top = c.pieces[0]!.evaluate(0.5);
    expectVec(top.point, at(Math.PI / 2), 12);
    expect(top.curvature).toBeCloseTo(1 / 4, 10); // b / a^2 at the end of the minor axis
    expect(c.pieces[0]!.evaluate(0).curvature).toBeCloseTo(2, 10); // a / b^2 at the end of the major axis
  });

  it('a second subpath is a bad-svg error naming the curve', () => {
    expectGeometryError(
      { curves: [{ id: 'twice', type: 'svg', d: 'M0 0 L1 0 L0 1 Z M 5 5 L 6 5 L5 6 Z' }], domains: [{ id: 'd', loops: [['twice']] }] },
      'bad-svg',
      '"twice"',
      'subpath',
    );
  });
});
