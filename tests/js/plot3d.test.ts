// Issue 20 item 5: `--out FILE.p3d` writes every structured grid of the mesh as a block
// of a multi-block Plot3D file, and FILE.p3d.json each block's layout block, domain
// and neighbours across its sides. Read back: as many blocks as the layout has (four-
// sided blocks only) or more (a pattern block's sub-grids), every grid point a vertex
// of the quad mesh, and the neighbours symmetric.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { describe, expect, it } from 'vitest';

import { readPlot3d, type Plot3dBlocks } from '../../web/lib/io/plot3d.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'crossquad-p3d-'));

function meshTo(example: string): { report: any; grids: ReturnType<typeof readPlot3d>; blocks: Plot3dBlocks; vertices: Set<string> } {
  const p3d = join(dir, `${example}.p3d`),
    json = join(dir, `${example}.json`);
  const r = spawnSync(
    process.execPath,
    [join(repo, 'bin/crossquad.mjs'), 'mesh', `examples/${example}.json`, '--out', p3d, '--out', json, '--report', '-'],
    {
      cwd: repo,
      encoding: 'utf8',
    },
  );
  expect(r.status, r.stderr).toBe(0);
  const result = JSON.parse(readFileSync(json, 'utf8'));
  const v: number[] = result.quads.vertices;
  const vertices = new Set<string>();
  for (let i = 0; i < v.length; i += 2) vertices.add(`${v[i]},${v[i + 1]}`);
  return {
    report: JSON.parse(r.stdout),
    grids: readPlot3d(readFileSync(p3d, 'utf8')),
    blocks: JSON.parse(readFileSync(`${p3d}.json`, 'utf8')),
    vertices,
  };
}

function expectSymmetric(blocks: Plot3dBlocks): number {
  let links = 0;
  blocks.blocks.forEach((b, g) =>
    b.neighbours.forEach((list, s) => {
      for (const n of list) {
        ++links;
        const back = blocks.blocks[n.grid]!.neighbours[n.side]!.find((m) => m.grid === g && m.side === s);
        expect(back, `grid ${g} side ${s} -> grid ${n.grid} side ${n.side}`).toBeDefined();
        expect([back!.from, back!.to]).toEqual([Math.min(n.otherFrom, n.otherTo), Math.max(n.otherFrom, n.otherTo)]);
        expect([Math.min(back!.otherFrom, back!.otherTo), Math.max(back!.otherFrom, back!.otherTo)]).toEqual([n.from, n.to]);
        expect(back!.orientation).toBe(n.orientation);
      }
    }),
  );
  return links;
}

describe('--out FILE.p3d', () => {
  it('the plate with a hole: one block per layout block, grid points on the mesh, neighbours symmetric', () => {
    const { report, grids, blocks, vertices } = meshTo('plate_with_hole');
    expect(report.options.symmetry, 'meshed whole: a mirror half has no grids of the whole').toBe(false);
    expect(grids.length).toBe(report.layout.blocks);
    expect(blocks.blocks.length).toBe(grids.length);
    let points = 0;
    grids.forEach((g, k) => {
      expect([g.ni - 1, g.nj - 1]).toEqual(blocks.blocks[k]!.size);
      for (let i = 0; i < g.x.length; ++i) expect(vertices.has(`${g.x[i]},${g.y[i]}`), `grid ${k} point ${i}`).toBe(true);
      points += g.x.length;
    });
    expect(points).toBeGreaterThan(report.quad.vertices);
    // 12 blocks round a hole: every block has neighbours, the links come in pairs.
    expect(blocks.blocks.every((b) => b.neighbours.some((l) => l.length > 0))).toBe(true);
    expect(expectSymmetric(blocks) % 2).toBe(0);
  });

  it('the aerofoil: its midpoint-pattern blocks give one grid per sub-patch; still all on the mesh and symmetric', () => {
    const { report, grids, blocks, vertices } = meshTo('aerofoil_3element');
    const patterned = Object.entries(report.quad.patterns as Record<string, { faces: number }>).filter(([k]) => k !== 'grid');
    expect(patterned.length).toBeGreaterThan(0);
    expect(grids.length).toBeGreaterThan(report.layout.blocks);
    for (const g of grids) for (let i = 0; i < g.x.length; ++i) expect(vertices.has(`${g.x[i]},${g.y[i]}`)).toBe(true);
    expectSymmetric(blocks);
  });
});
