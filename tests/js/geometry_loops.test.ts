// Loops: chaining in either direction, signed areas, holes, vertices, domains
// sharing an interface curve, tolerances.

import { describe, it, expect } from 'vitest';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';
import { box, boxIds, circle, expectGeometryError, line } from './geometry_helpers.js';

describe('loops', () => {
  it('chain curves listed in either direction; the area sign follows the running direction', () => {
    const g = parseGeometry({
      curves: [line('a', [0, 0], [2, 0]), line('b', [2, 1], [2, 0]), line('c', [2, 1], [0, 1]), line('d', [0, 0], [0, 1])],
      domains: [{ id: 'r', loops: [['a', 'b', 'c', 'd']] }],
    });
    const loop = g.domains[0]!.loops[0]!;
    expect(loop.curves.map((lc) => lc.reversed)).toEqual([false, true, false, true]);
    expect(loop.signedArea).toBeCloseTo(2, 14);
    expect(loop.indexInDomain).toBe(0);
  });

  it('reverses the first curve when only that chains', () => {
    const g = parseGeometry({
      curves: [line('a', [2, 0], [0, 0]), line('b', [2, 0], [2, 1]), line('c', [2, 1], [0, 1]), line('d', [0, 1], [0, 0])],
      domains: [{ id: 'r', loops: [['a', 'b', 'c', 'd']] }],
    });
    const loop = g.domains[0]!.loops[0]!;
    expect(loop.curves.map((lc) => lc.reversed)).toEqual([true, false, false, false]);
    expect(loop.signedArea).toBeCloseTo(2, 14);
  });

  it('a clockwise loop has negative area', () => {
    const g = parseGeometry({
      curves: box('', 0, 0, 1, 1),
      domains: [{ id: 'cw', loops: [['l', 't', 'r', 'b']] }],
    });
    expect(g.domains[0]!.loops[0]!.signedArea).toBeCloseTo(-1, 14);
  });

  it('shares vertices between curves that meet, each listing its curves', () => {
    const g = parseGeometry({ curves: box('', 0, 0, 1, 1), domains: [{ id: 's', loops: [boxIds('')] }] });
    expect(g.vertices).toHaveLength(4);
    for (const v of g.vertices) expect(v.curves).toHaveLength(2);
    for (const c of g.curves) expect(g.vertices[c.endVertex]!.curves).toContain(c.index);
    expect(g.curves[0]!.endVertex).toBe(g.curves[1]!.startVertex);
    expect(g.bbox).toEqual({ min: [0, 0], max: [1, 1] });
    expect(g.diagonal).toBeCloseTo(Math.SQRT2, 14);
    expect(g.name).toBe('geometry');
  });

  it('joins ends that differ by less than 1e-9 of the diagonal, not more', () => {
    const curves = box('', 0, 0, 1, 1);
    curves[1] = line('r', [1 + 1e-12, 0], [1, 1]);
    expect(parseGeometry({ curves, domains: [{ id: 's', loops: [boxIds('')] }] }).vertices).toHaveLength(4);
    curves[1] = line('r', [1 + 1e-6, 0], [1, 1]);
    expectGeometryError({ curves, domains: [{ id: 's', loops: [boxIds('')] }] }, 'open-loop', 'loop 1 of domain "s"', '"b"', '"r"');
  });

  it('is scale and offset invariant', () => {
    for (const [s, o] of [
      [1e-9, 0],
      [1e9, 0],
      [1, 1e6],
    ] as const) {
      const g = parseGeometry({
        curves: [...box('', o, o, o + 2 * s, o + 2 * s), circle('h', [o + s, o + s], 0.4 * s)],
        domains: [{ id: 'p', loops: [boxIds(''), ['h']] }],
      });
      expect(g.domains[0]!.loops[0]!.signedArea / (s * s)).toBeCloseTo(4, 6);
      expect(g.domains[0]!.loops[1]!.signedArea / (s * s)).toBeCloseTo(0.16 * Math.PI, 6);
    }
  });

  it('holes: loops[0] outer, the others holes with their own areas', () => {
    const g = parseGeometry({
      name: 'plate',
      curves: [...box('', 0, 0, 4, 2), circle('h1', [1, 1], 0.5), { ...circle('h2', [3, 1], 0.25), size: 0.05 }],
      domains: [{ id: 'p', loops: [boxIds(''), ['h1'], ['h2']], size: 0.1 }],
    });
    const d = g.domains[0]!;
    expect(g.name).toBe('plate');
    expect(d.loops.map((l) => l.indexInDomain)).toEqual([0, 1, 2]);
    expect(d.loops[1]!.signedArea).toBeCloseTo(0.25 * Math.PI, 13);
    expect(d.loops[2]!.signedArea).toBeCloseTo(0.0625 * Math.PI, 13);
    expect(d.size).toBe(0.1);
    expect(g.curves.find((c) => c.id === 'h2')!.size).toBe(0.05);
    expect(g.curves[0]!.size).toBeUndefined();
  });

  it('two domains share an interface curve, run in opposite directions', () => {
    const g = parseGeometry({
      curves: [
        line('bl', [0, 0], [1, 0]),
        line('tl', [1, 1], [0, 1]),
        line('l', [0, 1], [0, 0]),
        line('br', [1, 0], [2, 0]),
        line('r', [2, 0], [2, 1]),
        line('tr', [2, 1], [1, 1]),
        { id: 'iface', type: 'arc', center: [0.5, 0.5], radius: Math.SQRT1_2, start_deg: -45, end_deg: 45 },
      ],
      domains: [
        { id: 'left', loops: [['bl', 'iface', 'tl', 'l']] },
        { id: 'right', loops: [['br', 'r', 'tr', 'iface']] },
      ],
    });
    const [left, right] = g.domains;
    const use = (d: typeof left) => d!.loops[0]!.curves.find((lc) => g.curves[lc.curve]!.id === 'iface')!;
    expect(use(left).reversed).toBe(false);
    expect(use(right).reversed).toBe(true);
    const total = left!.loops[0]!.signedArea + right!.loops[0]!.signedArea;
    expect(total).toBeCloseTo(2, 13);
    const segment = (Math.PI / 4) * 0.5 - 0.25; // circular segment beyond x = 1
    expect(left!.loops[0]!.signedArea).toBeCloseTo(1 + segment, 13);
    // the interface ends are T-junctions: three curves each
    const iface = g.curves.find((c) => c.id === 'iface')!;
    expect(g.vertices[iface.startVertex]!.curves).toHaveLength(3);
    expect(g.vertices[iface.endVertex]!.curves).toHaveLength(3);
  });

  it('a disk domain may sit in the hole of a plate, sharing the circle', () => {
    const g = parseGeometry({
      curves: [...box('', 0, 0, 2, 2), circle('c', [1, 1], 0.5)],
      domains: [
        { id: 'plate', loops: [boxIds(''), ['c']] },
        { id: 'disk', loops: [['c']] },
      ],
    });
    expect(g.domains).toHaveLength(2);
  });

  it('accepts a JSON string as well as an object', () => {
    const input = { curves: box('', 0, 0, 1, 1), domains: [{ id: 's', loops: [boxIds('')] }] };
    const a = parseGeometry(JSON.stringify(input));
    const b = parseGeometry(input);
    expect(a.domains[0]!.loops[0]!.signedArea).toBe(b.domains[0]!.loops[0]!.signedArea);
  });

  it('a sharp wedge (2 degrees) is valid, not a self-intersection', () => {
    const t = (2 * Math.PI) / 180;
    const g = parseGeometry({
      curves: [line('a', [0, 0], [1, 0]), line('b', [1, 0], [Math.cos(t), Math.sin(t)]), line('c', [Math.cos(t), Math.sin(t)], [0, 0])],
      domains: [{ id: 'w', loops: [['a', 'b', 'c']] }],
    });
    expect(g.domains[0]!.loops[0]!.signedArea).toBeGreaterThan(0);
  });
});
