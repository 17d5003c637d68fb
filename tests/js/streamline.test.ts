// The walkthrough's field lines (web/lib/analysis/streamline.ts): on the unit square
// the cross field is aligned with the sides, so a line from inside runs straight to
// the opposite side; on the disk it stops at a singularity or the circle, never
// outside the domain, and its work is bounded by its step count.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { beforeAll, describe, expect, it } from 'vitest';

import { createMesher, traceStreamline, TriangleLocator, type Mesher } from '../../web/lib/index.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const example = (name: string): unknown => JSON.parse(readFileSync(join(repo, `examples/${name}.json`), 'utf8'));

let mesher: Mesher;
beforeAll(async () => {
  mesher = await createMesher();
});

describe('field lines', () => {
  it('run straight across the unit square, along the arm nearest the asked direction', () => {
    const r = mesher.mesh(example('unit_square'));
    const locator = new TriangleLocator(r.triangulation);
    const line = traceStreamline(r.triangulation, r.field.field, locator, [0.3, 0.5], [1, 0.2], { step: 0.01 });
    const n = line.length / 2;
    expect(n).toBeGreaterThan(50);
    for (let i = 0; i < n; ++i) expect(Math.abs(line[2 * i + 1]! - 0.5)).toBeLessThan(1e-3);
    expect(line[2 * (n - 1)]!).toBeGreaterThan(0.98);
    const up = traceStreamline(r.triangulation, r.field.field, locator, [0.3, 0.5], [0.1, 1], { step: 0.01 });
    expect(up[up.length - 1]!).toBeGreaterThan(0.98); // the vertical arm, to the top side
    expect(traceStreamline(r.triangulation, r.field.field, locator, [2, 2], [1, 0], { step: 0.01 }).length).toBe(0);
  });

  it('stay inside the disk and stop within their step bound', () => {
    const r = mesher.mesh(example('disk'));
    const locator = new TriangleLocator(r.triangulation);
    for (const start of [
      [0.1, 0.2],
      [-0.5, 0.3],
      [0.6, -0.6],
    ] as [number, number][]) {
      const line = traceStreamline(r.triangulation, r.field.field, locator, start, [1, 0], { step: 0.02, maxSteps: 400 });
      expect(line.length / 2).toBeLessThanOrEqual(401);
      for (let i = 0; i < line.length; i += 2) expect(locator.locate(line[i]!, line[i + 1]!)).toBeDefined();
    }
  });
});
