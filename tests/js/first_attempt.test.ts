// Issue 17: valid shapes mesh at the first attempt (no retry on another background
// size). The three-element aerofoil with its far-field box moved (which failed at
// every background size before the block patterns), rotated and scaled; and every
// glyph and CFD shape of the real-world corpus (bench/corpus) that the committed
// corpus run (bench/results/corpus.json) found valid stays valid. Work is bounded by
// the mesher's own counts (retries: 0), never by the clock.
import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { beforeAll, describe, expect, it } from 'vitest';

import { createMesher, type Mesher, type MeshResult } from '../../web/lib/index.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
type Json = { curves: { id: string; points?: number[][] }[]; name?: string };
const aerofoil = (): Json => JSON.parse(readFileSync(join(repo, 'examples/aerofoil_3element.json'), 'utf8')) as Json;

/** The aerofoil with `f` applied to its points (only the far-field box's with `boxOnly`); its curves are lines and splines. */
function transformed(f: (p: number[]) => number[], boxOnly: boolean): Json {
  const j = aerofoil();
  for (const c of j.curves) {
    if (boxOnly && !c.id.startsWith('farfield')) continue;
    c.points = c.points!.map(f);
  }
  return j;
}

const rotate = (deg: number) => {
  const a = (deg * Math.PI) / 180,
    c = Math.cos(a),
    s = Math.sin(a);
  return ([x, y]: number[]) => [c * x! - s * y!, s * x! + c * y!];
};

function expectValid(r: MeshResult): void {
  expect(r.report.retries).toEqual([]);
  expect(r.report.quad!.inverted).toBe(0);
  expect(r.report.quad!.conforming).toBe(true);
  expect(r.report.quad!.scaledJacobian.min).toBeGreaterThan(0);
}

let mesher: Mesher;
beforeAll(async () => {
  mesher = await createMesher();
});

describe('the three-element aerofoil, transformed, meshes at the first attempt', () => {
  const variants: [string, Json][] = [
    ['far-field box moved by 0.5 in x', transformed(([x, y]) => [x! + 0.5, y!], true)],
    ['far-field box moved by 0.3 in y', transformed(([x, y]) => [x!, y! + 0.3], true)],
    ['rotated by 7 degrees', transformed(rotate(7), false)],
    ['scaled by 10', transformed(([x, y]) => [10 * x!, 10 * y!], false)],
  ];
  for (const [name, geometry] of variants)
    it(name, () => {
      const r = mesher.mesh(geometry, { retries: 0 });
      expectValid(r);
    });
});

// Icon rust, the last corpus shape not meshed at the first attempt until session 17: a
// concave corner's line looped back to the corner along its other line, and the face
// cut open along that loop folded at every pattern (layout_graph_cleanup.cpp, sliverEdge).
it('icons/rust.json meshes at the first attempt', () => {
  const r = mesher.mesh(JSON.parse(readFileSync(join(repo, 'bench/corpus/icons/rust.json'), 'utf8')), { retries: 0 });
  expectValid(r);
});

describe('real-world corpus: glyphs and CFD shapes stay valid', () => {
  const record = JSON.parse(readFileSync(join(repo, 'bench/results/corpus.json'), 'utf8')) as {
    shapes: { file: string; family: string; status: string; firstAttempt: boolean }[];
  };
  const byFile = new Map(record.shapes.map((s) => [s.file, s]));
  for (const family of ['glyphs', 'cfd']) {
    const files = readdirSync(join(repo, 'bench/corpus', family))
      .filter((f) => f.endsWith('.json'))
      .sort();
    it(`${family}: every shape recorded valid at the first attempt still is (${files.length} shapes)`, () => {
      let checked = 0;
      const failures: string[] = [];
      for (const f of files) {
        const rec = byFile.get(`${family}/${f}`);
        if (!rec || rec.status !== 'valid' || !rec.firstAttempt) continue;
        ++checked;
        try {
          const r = mesher.mesh(JSON.parse(readFileSync(join(repo, 'bench/corpus', family, f), 'utf8')), { retries: 0 });
          if (r.report.quad!.inverted !== 0 || !r.report.quad!.conforming) failures.push(`${f}: invalid mesh`);
        } catch (e) {
          failures.push(`${f}: ${String((e as Error).message).slice(0, 160)}`);
        }
      }
      expect(failures).toEqual([]);
      expect(checked).toBeGreaterThan(files.length * 0.9);
    });
  }
});
