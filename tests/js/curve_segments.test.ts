// Issue 20 item 1: "segments": N on a curve is kept exactly by the interval assignment,
// and "grading" spaces a curve's points geometrically (below).
//
// "segments": N on a curve is kept exactly by the interval assignment
// (counted in the quad mesh and in the .msh the CLI writes, read back by our reader and
// by Gmsh when it is installed), or the run says why it cannot: an odd total round a
// domain is refused when read, naming the curves; counts the blocks cannot keep are an
// InputError naming the curves.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { beforeAll, describe, expect, it } from 'vitest';

import { createMesher, GeometryError, InputError, type Mesher, type MeshResult } from '../../web/lib/index.js';
import { MSH_TYPES, readMsh, type MshMesh } from '../../web/lib/io/msh.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'crossquad-segments-'));

type CurveJson = { id: string; segments?: number; grading?: unknown; [key: string]: unknown };
type GeometryJson = { curves: CurveJson[]; domains: unknown[]; [key: string]: unknown };
const example = (name: string): GeometryJson => JSON.parse(readFileSync(join(repo, 'examples', `${name}.json`), 'utf8'));

/** Mesh edges on each curve id, from the result's curve edges. */
function segmentsPerCurve(result: MeshResult): Map<string, number> {
  const out = new Map<string, number>();
  for (const c of result.quads.curveEdgeCurve) {
    const id = result.geometry.curves[c]!.id;
    out.set(id, (out.get(id) ?? 0) + 1);
  }
  return out;
}

/** Line elements per physical curve name of a .msh. */
function mshSegmentsPerCurve(msh: MshMesh): Map<string, number> {
  const names = new Map(msh.physicalNames.filter((p) => p.dim === 1).map((p) => [p.tag, p.name] as const));
  const out = new Map<string, number>();
  for (const block of msh.blocks) {
    if (block.type !== MSH_TYPES.LINE2) continue;
    for (const tag of msh.entityPhysicals.get(`1:${block.entity}`) ?? []) {
      const name = names.get(tag);
      if (name !== undefined) out.set(name, (out.get(name) ?? 0) + block.nodes.length / 2);
    }
  }
  return out;
}

let mesher: Mesher;
beforeAll(async () => {
  mesher = await createMesher();
});

describe('"segments" on a curve', () => {
  it('the unit square with 7 segments on its bottom: 7 there and on the top, in the mesh and in the .msh', () => {
    const g = example('unit_square');
    g.curves[0]!.segments = 7;
    const file = join(dir, 'square7.json');
    writeFileSync(file, JSON.stringify(g));
    const r = mesher.mesh(g);
    expect(r.report.quad.inverted).toBe(0);
    expect(segmentsPerCurve(r).get(g.curves[0]!.id)).toBe(7);
    expect(segmentsPerCurve(r).get(g.curves[2]!.id)).toBe(7);
    const msh = join(dir, 'square7.msh');
    const cli = spawnSync(process.execPath, [join(repo, 'bin/crossquad.mjs'), 'mesh', file, '--out', msh], { encoding: 'utf8' });
    expect(cli.status, cli.stderr).toBe(0);
    const perCurve = mshSegmentsPerCurve(readMsh(readFileSync(msh, 'utf8')));
    expect(perCurve.get(g.curves[0]!.id), JSON.stringify([...perCurve])).toBe(7);
    const gmsh = spawnSync('gmsh', ['-version'], { encoding: 'utf8' });
    if (gmsh.error || gmsh.status !== 0) return; // the reader above has counted them
    const back = join(dir, 'square7_gmsh.msh');
    const g2 = spawnSync('gmsh', [msh, '-0', '-format', 'msh41', '-o', back], { encoding: 'utf8' });
    expect(g2.status, g2.stdout + g2.stderr).toBe(0);
    expect(mshSegmentsPerCurve(readMsh(readFileSync(back, 'utf8'))).get(g.curves[0]!.id)).toBe(7);
  });

  it('the plate with a hole: 12 on the circle, 5 on the bottom, the rest free; meshed whole', () => {
    const g = example('plate_with_hole');
    const hole = g.curves.find((c) => c['type'] === 'arc')!;
    hole.segments = 12;
    g.curves[0]!.segments = 5;
    const r = mesher.mesh(g);
    const counts = segmentsPerCurve(r);
    expect(counts.get(hole.id)).toBe(12);
    expect(counts.get(g.curves[0]!.id)).toBe(5);
    expect(r.report.quad.inverted).toBe(0);
    expect(r.report.quad.conforming).toBe(true);
    expect(r.report.options.symmetry, 'a fixed count is not shared out between mirror halves').toBe(false);
    expect(r.report.retries).toEqual([]);
  });

  it('an interface curve keeps its count for both domains', () => {
    const g = example('two_domains_shared_curve');
    const counts = new Map<string, number>();
    for (const d of g.domains as { loops: string[][] }[])
      for (const loop of d.loops) for (const id of loop) counts.set(id, (counts.get(id) ?? 0) + 1);
    const shared = [...counts].find(([, n]) => n === 2)![0];
    g.curves.find((c) => c.id === shared)!.segments = 9;
    const r = mesher.mesh(g);
    expect(r.report.quad.conforming).toBe(true);
    expect(segmentsPerCurve(r).get(shared)).toBe(9);
  });

  it('opposite sides asked for 7 and 6: both kept (a corner-cut pattern takes the difference)', () => {
    const g = example('unit_square');
    g.curves[0]!.segments = 7;
    g.curves[2]!.segments = 6;
    const r = mesher.mesh(g);
    expect(r.report.quad.inverted).toBe(0);
    expect(segmentsPerCurve(r).get(g.curves[0]!.id)).toBe(7);
    expect(segmentsPerCurve(r).get(g.curves[2]!.id)).toBe(6);
    expect(r.report.quad.patterns['corner-cut']?.faces ?? 0).toBeGreaterThan(0);
  });

  it('counts round a domain that add up to an odd number are refused when read, naming the curves', () => {
    const g = example('unit_square');
    g.curves.forEach((c, i) => (c.segments = [7, 3, 6, 3][i]));
    const error = (() => {
      try {
        mesher.mesh(g);
      } catch (e) {
        return e;
      }
      return undefined;
    })();
    expect(error).toBeInstanceOf(GeometryError);
    expect((error as GeometryError).kind).toBe('odd-segments');
    expect((error as Error).message).toMatch(/add up to 19 \("bottom" 7, "right" 3, "top" 6, "left" 3\)/);
  });

  it('counts the blocks cannot keep are an input error naming the curves', () => {
    // A square of one block asked for 1 segment on three sides and 3 on the top: the
    // side of 1 cannot be split for a corner cut, nor take a ring.
    const g = example('unit_square');
    g.curves.forEach((c, i) => (c.segments = [1, 1, 3, 1][i]));
    expect(() => mesher.mesh(g, { retries: 0 })).toThrow(InputError);
    expect(() => mesher.mesh(g, { retries: 0 })).toThrow(/keep the segment counts asked for .*curve "top" \(3\)/);
  });

  it('refuses a count that is not a whole number from 1', () => {
    for (const bad of [0, 2.5, -3, '7']) {
      const g = example('unit_square');
      (g.curves[0] as Record<string, unknown>).segments = bad;
      expect(() => mesher.mesh(g), String(bad)).toThrow(/curve "bottom": "segments" must be/);
    }
  });
});

/** The lengths of the mesh edges on curve `id`, in order along a horizontal curve (by x). */
function lengthsAlong(result: MeshResult, id: string): number[] {
  const c = result.geometry.curves.findIndex((curve) => curve.id === id);
  const { curveEdges, curveEdgeCurve, positions } = result.quads;
  const segments: [number, number][] = [];
  for (let i = 0; i < curveEdgeCurve.length; ++i) {
    if (curveEdgeCurve[i] !== c) continue;
    const a = curveEdges[2 * i]!,
      b = curveEdges[2 * i + 1]!;
    segments.push([
      Math.min(positions[2 * a]!, positions[2 * b]!),
      Math.hypot(positions[2 * a]! - positions[2 * b]!, positions[2 * a + 1]! - positions[2 * b + 1]!),
    ]);
  }
  return segments.sort((p, q) => p[0] - q[0]).map((p) => p[1]);
}

describe('"grading" on a curve', () => {
  it("1.2 on a line: successive segment lengths in ratio 1.2 within 1%, from the curve's start", () => {
    const g = example('unit_square');
    g.curves[0]!.grading = 1.2; // "bottom" runs from (0, 0) to (1, 0)
    const r = mesher.mesh(g);
    expect(r.report.quad.inverted).toBe(0);
    const lengths = lengthsAlong(r, 'bottom');
    expect(lengths.length).toBeGreaterThan(10);
    for (let i = 1; i < lengths.length; ++i) expect(Math.abs(lengths[i]! / lengths[i - 1]! / 1.2 - 1), `segment ${i}`).toBeLessThan(0.01);
  });

  it('runs from the start the curve has in the input: the same line reversed is fine at x = 1', () => {
    const g = example('unit_square');
    const bottom = g.curves[0]! as unknown as { points: number[][]; grading?: unknown };
    bottom.points.reverse();
    bottom.grading = 1.2;
    const lengths = lengthsAlong(mesher.mesh(g), 'bottom');
    for (let i = 1; i < lengths.length; ++i) expect(Math.abs(lengths[i - 1]! / lengths[i]! / 1.2 - 1)).toBeLessThan(0.01);
  });

  it('{"bump": 1.15} with 20 segments: fine at both ends, 1.15 towards the middle and back', () => {
    const g = example('unit_square');
    g.curves[0]!.grading = { bump: 1.15 };
    g.curves[0]!.segments = 20;
    const lengths = lengthsAlong(mesher.mesh(g), 'bottom');
    expect(lengths.length).toBe(20);
    for (let i = 1; i < 10; ++i) expect(Math.abs(lengths[i]! / lengths[i - 1]! / 1.15 - 1)).toBeLessThan(0.01);
    expect(Math.abs(lengths[10]! / lengths[9]! - 1)).toBeLessThan(0.01);
    for (let i = 11; i < 20; ++i) expect(Math.abs(lengths[i - 1]! / lengths[i]! / 1.15 - 1)).toBeLessThan(0.01);
  });

  it('refuses a grading that is not a ratio from 0.01 to 100 or {"bump": ratio}', () => {
    for (const bad of [0, -1.2, 1000, '1.2', { bump: 'x' }, { ratio: 1.2 }]) {
      const g = example('unit_square');
      g.curves[0]!.grading = bad;
      expect(() => mesher.mesh(g), JSON.stringify(bad)).toThrow(/curve "bottom": "grading"/);
    }
  });
});
