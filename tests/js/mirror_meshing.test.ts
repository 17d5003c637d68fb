// Mirror-symmetric inputs through the whole pipeline (issue 4): the front end finds
// the axes, triangulates the half or quarter, the core solves there and reflects.
// The layout and the quad mesh must be mirror images of themselves to rounding (not
// "within h": that is what the whole-domain solve gave, 47 of 126 block corners of the
// multi-hole plate farther than h from a mirrored corner), with the same blocks on
// both sides, and `symmetry: false` must give back the whole-domain solve.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { beforeAll, describe, expect, it } from 'vitest';

import { createMesher, findMirrorAxes, fundamentalDomain, parseGeometry, type Mesher, type MeshResult } from '../../web/lib/index.js';
import { transformedJson } from './example_transforms.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const example = (name: string): string => readFileSync(join(repo, 'examples', name), 'utf8');

type Axis = { point: [number, number]; direction: [number, number] };
const reflect = (a: Axis, x: number, y: number): [number, number] => {
  const rx = x - a.point[0],
    ry = y - a.point[1];
  const d = rx * a.direction[0] + ry * a.direction[1];
  return [a.point[0] + 2 * d * a.direction[0] - rx, a.point[1] + 2 * d * a.direction[1] - ry];
};

/** Largest distance from a reflected point to the nearest point of the set (brute force on a grid hash). */
function mirrorGap(points: ArrayLike<number>, axis: Axis): number {
  const cell = 1e-3;
  const key = (x: number, y: number): string => `${Math.round(x / cell)},${Math.round(y / cell)}`;
  const grid = new Map<string, number[]>();
  for (let i = 0; i < points.length; i += 2) {
    const k = key(points[i]!, points[i + 1]!);
    (grid.get(k) ?? grid.set(k, []).get(k)!).push(i);
  }
  let worst = 0;
  for (let i = 0; i < points.length; i += 2) {
    const [x, y] = reflect(axis, points[i]!, points[i + 1]!);
    let best = Infinity;
    const cx = Math.round(x / cell),
      cy = Math.round(y / cell);
    for (let dx = -1; dx <= 1; ++dx)
      for (let dy = -1; dy <= 1; ++dy)
        for (const j of grid.get(`${cx + dx},${cy + dy}`) ?? []) best = Math.min(best, Math.hypot(points[j]! - x, points[j + 1]! - y));
    worst = Math.max(worst, best);
  }
  return worst;
}

function blockCorners(r: MeshResult): number[] {
  const out: number[] = [];
  for (const b of r.layout.blocks) for (const c of b.corners) out.push(r.layout.nodes[c]!.x, r.layout.nodes[c]!.y);
  return out;
}

/** Blocks whose corner centroid lies strictly on each side of the axis. */
function blocksPerSide(r: MeshResult, axis: Axis): [number, number] {
  let left = 0,
    right = 0;
  for (const b of r.layout.blocks) {
    let x = 0,
      y = 0;
    for (const c of b.corners) {
      x += r.layout.nodes[c]!.x / b.corners.length;
      y += r.layout.nodes[c]!.y / b.corners.length;
    }
    const side = axis.direction[0] * (y - axis.point[1]) - axis.direction[1] * (x - axis.point[0]);
    if (side > 1e-9) ++left;
    else if (side < -1e-9) ++right;
  }
  return [left, right];
}

let mesher: Mesher;
beforeAll(async () => {
  mesher = await createMesher();
}, 600_000); // a hook's timeout is 10 s unless given: only a true hang

describe('mirror-symmetric inputs (issue 4)', () => {
  it('the multi-hole plate is meshed on its quarter and its layout and quads are exact mirror images', () => {
    const r = mesher.mesh(example('symmetric_holes.json'));
    const s = r.report.symmetry;
    expect(s?.copies).toBe(4);
    const axes = s!.axes;
    const vertical = axes.find((a) => Math.abs(a.direction[0]) < 1e-12)!;
    const horizontal = axes.find((a) => Math.abs(a.direction[1]) < 1e-12)!;
    expect(vertical.point[0]).toBeCloseTo(2, 9);
    expect(horizontal.point[1]).toBeCloseTo(1, 9);
    const h = r.layout.h;
    for (const axis of axes) {
      expect(mirrorGap(blockCorners(r), axis)).toBeLessThan(1e-9 * 4);
      expect(mirrorGap(r.quads.positions, axis)).toBeLessThan(1e-9 * 4);
      const [left, right] = blocksPerSide(r, axis);
      expect(left).toBe(right);
      expect(mirrorGap(Float64Array.from(r.singularities.singularities.flatMap((p) => [p.x, p.y])), axis)).toBeLessThan(1e-9);
    }
    expect(r.report.layout.unrepairedDefects).toBe(0);
    expect(r.report.quad.inverted).toBe(0);
    expect(r.report.quad.conforming).toBe(true);
    expect(r.report.quad.triangles).toBe(0);
    expect(r.report.layout.smallestBlockSideOverH).toBeGreaterThanOrEqual(0.5);
    expect(h).toBeGreaterThan(0);
    // The whole background is there (the field and views refer to it).
    expect(r.triangulation.triangles.length / 3).toBe(r.report.triangulation.triangles);
    expect(r.field.field.length).toBe(r.triangulation.positions.length);
  });

  it.each([17, 45])('the multi-hole plate rotated by %i degrees: the rotated axes, the same blocks, exact mirror images', (deg) => {
    const base = mesher.mesh(example('symmetric_holes.json'));
    const r = mesher.mesh(transformedJson('symmetric_holes', { rot: deg, mirror: false, scale: 1.3, offset: [0.7, -2.1] }));
    expect(r.report.symmetry?.copies).toBe(4);
    expect(r.report.layout.blocks).toBe(base.report.layout.blocks);
    expect(r.report.layout.threeSided).toBe(base.report.layout.threeSided);
    expect(r.report.singularities.valence3).toBe(base.report.singularities.valence3);
    expect(r.report.singularities.valence5).toBe(base.report.singularities.valence5);
    const scale = Math.hypot(r.geometry.diagonal, 1);
    for (const axis of r.report.symmetry!.axes) {
      const angle = (Math.atan2(axis.direction[1], axis.direction[0]) * 180) / Math.PI;
      const offAxis = (((angle - deg) % 90) + 90) % 90;
      expect(Math.min(offAxis, 90 - offAxis)).toBeLessThan(1e-6);
      expect(mirrorGap(blockCorners(r), axis)).toBeLessThan(1e-8 * scale);
      expect(mirrorGap(r.quads.positions, axis)).toBeLessThan(1e-8 * scale);
    }
    expect(r.report.quad.inverted).toBe(0);
    expect(r.report.quad.conforming).toBe(true);
  });

  it('symmetry: false solves the whole domain, as before', () => {
    const r = mesher.mesh(example('symmetric_holes.json'), { symmetry: false });
    expect(r.report.symmetry).toBeUndefined();
    expect(r.report.options.symmetry).toBe(false);
    const axis: Axis = { point: [2, 0], direction: [0, 1] };
    // Not exact: the whole-domain field is pinned by an asymmetric mesh.
    expect(mirrorGap(blockCorners(r), axis)).toBeGreaterThan(1e-6);
  });

  it('the package exports the symmetry search and the fundamental domain', () => {
    const g = parseGeometry(JSON.parse(example('symmetric_holes.json')));
    const axes = findMirrorAxes(g);
    expect(axes).toHaveLength(2);
    const quarter = fundamentalDomain(g, axes);
    const area = (x: typeof g): number =>
      x.domains.reduce((s, d) => s + d.loops.reduce((t, l, i) => t + (i === 0 ? 1 : -1) * Math.abs(l.signedArea), 0), 0);
    expect(area(quarter.geometry) / area(g)).toBeCloseTo(0.25, 8);
    expect(quarter.sourceCurve.length).toBe(quarter.geometry.curves.length);
  });

  it('an input without a mirror axis is meshed whole', () => {
    const r = mesher.mesh(example('aerofoil_3element.json'), { retries: 0 });
    expect(r.report.symmetry).toBeUndefined();
  });
});
