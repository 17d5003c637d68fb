// The library end to end through the WebAssembly core, on the paper's examples: the
// field converges and its singularities are those the geometry implies (issue 3).
import { readFileSync } from 'node:fs';

import { beforeAll, describe, expect, it } from 'vitest';

import { createMesher, type Mesher, type MeshOptions, type PipelineRun } from '../../web/lib/index.js';

const example = (name: string): unknown => JSON.parse(readFileSync(new URL(`../../examples/${name}.json`, import.meta.url), 'utf8'));

let mesher: Mesher;
beforeAll(async () => {
  mesher = await createMesher();
}, 600_000); // a hook's timeout is 10 s unless given: only a true hang

/** The field stages only (the layout and quads are tested elsewhere). */
function fieldOf(name: string, options: MeshOptions = {}): PipelineRun {
  const run = mesher.start(example(name), options);
  try {
    run.triangulate();
    run.solveField(options.field ?? {}, options.onFieldIteration);
    run.findSingularities();
  } finally {
    run.dispose();
  }
  return run;
}

function counts(r: PipelineRun): { v3: number; v5: number; concave: number } {
  return { v3: r.singularities!.valence3, v5: r.singularities!.valence5, concave: r.singularities!.concaveCorners.length };
}

describe('cross field and singularities through the .wasm', () => {
  it.each([
    ['unit_square', { v3: 0, v5: 0, concave: 0 }],
    ['l_shape', { v3: 0, v5: 0, concave: 1 }],
    ['u_shape', { v3: 0, v5: 0, concave: 2 }],
    ['disk', { v3: 4, v5: 0, concave: 0 }],
    ['triangle', { v3: 1, v5: 0, concave: 0 }],
    ['plate_with_hole', { v3: 0, v5: 4, concave: 0 }],
    ['rect_two_quarter_circles_sym', { v3: 0, v5: 2, concave: 0 }],
    ['rect_two_quarter_circles_asym_13', { v3: 0, v5: 2, concave: 0 }],
    ['rect_two_quarter_circles_asym_16', { v3: 0, v5: 2, concave: 0 }],
  ])('%s has the expected singularities', (name, expected) => {
    const r = fieldOf(name);
    expect(r.field!.converged, `${name}: ${r.field!.iterations} iterations`).toBe(true);
    expect(r.field!.maxNormDeviation).toBeLessThan(1e-12);
    expect(r.singularities!.boundaryResolved).toBe(true);
    expect(counts(r)).toEqual(expected);
  });

  it('places the disk singularities symmetrically, near 0.8 R', () => {
    const r = fieldOf('disk');
    const g = r.geometry;
    const cx = 0.5 * (g.bbox.min[0] + g.bbox.max[0]),
      cy = 0.5 * (g.bbox.min[1] + g.bbox.max[1]);
    const radius = 0.5 * (g.bbox.max[0] - g.bbox.min[0]);
    const polar = r.singularities!.singularities.map((s) => ({
      r: Math.hypot(s.x - cx, s.y - cy) / radius,
      a: Math.atan2(s.y - cy, s.x - cx),
    }));
    const mean = polar.reduce((s, p) => s + p.r, 0) / polar.length;
    for (const p of polar) expect(Math.abs(p.r - mean) / mean).toBeLessThan(0.05);
    expect(mean).toBeGreaterThan(0.7);
    expect(mean).toBeLessThan(0.9);
    const angles = polar.map((p) => p.a).sort((a, b) => a - b);
    for (let i = 0; i < 4; ++i) {
      const gap = ((angles[(i + 1) % 4]! - angles[i]! + 2 * Math.PI) % (2 * Math.PI)) * (180 / Math.PI);
      expect(Math.abs(gap - 90)).toBeLessThan(10);
    }
  });

  it('reports J falling after the first normalisation and a per-iteration callback', () => {
    const seen: number[] = [];
    const r = fieldOf('plate_with_hole', { field: { method: 'paper-tangent' }, onFieldIteration: (i) => void seen.push(i.energy) });
    expect(seen.length).toBe(r.field!.iterations);
    const h = Array.from(r.field!.energyHistory);
    for (let i = 1; i < h.length; ++i) expect(h[i]!).toBeLessThanOrEqual(h[i - 1]! * (1 + 1e-12));
    expect(r.field!.energyFinal).toBeGreaterThan(r.field!.energyLinear);
  });

  it('stops when the callback says so', () => {
    const r = fieldOf('disk', { field: { method: 'paper-tangent' }, onFieldIteration: (i) => i.iteration < 5 });
    expect(r.field!.cancelled).toBe(true);
    expect(r.field!.iterations).toBe(5);
  });
});
