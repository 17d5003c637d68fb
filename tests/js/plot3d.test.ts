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

import { beforeAll, describe, expect, it } from 'vitest';

import { createMesher, type Mesher } from '../../web/lib/index.js';
import { meshGrids, plot3dNeighbours, readPlot3d, type Plot3dBlocks } from '../../web/lib/io/plot3d.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'crossquad-p3d-'));

function meshTo(
  example: string,
  extra: string[] = [],
): { report: any; grids: ReturnType<typeof readPlot3d>; blocks: Plot3dBlocks; vertices: Set<string> } {
  const name = `${example}${extra.length ? '-extra' : ''}`;
  const p3d = join(dir, `${name}.p3d`),
    json = join(dir, `${name}.json`);
  const r = spawnSync(
    process.execPath,
    [join(repo, 'bin/crossquad.mjs'), 'mesh', `examples/${example}.json`, ...extra, '--out', p3d, '--out', json, '--report', '-'],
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
        // The link back: the same pair of sides over the same stretch (a side may meet
        // another in two stretches: a closed strip's seam inside a block's side).
        const lo = Math.min(n.otherFrom, n.otherTo),
          hi = Math.max(n.otherFrom, n.otherTo);
        const back = blocks.blocks[n.grid]!.neighbours[n.side]!.find((m) => m.grid === g && m.side === s && m.from === lo && m.to === hi);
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

  it("a size field's transitions: a grid on each side of the template row, each template quad a 1 x 1 grid", () => {
    const field = { type: 'distance', curves: ['hole'], sizeMin: 0.015, sizeMax: 0.12, distMin: 0.05, distMax: 0.6, transitions: true };
    const { report, grids, blocks, vertices } = meshTo('plate_with_hole', ['--size-field', JSON.stringify(field)]);
    expect(report.quad.patterns.transition.faces).toBeGreaterThanOrEqual(2);
    let cells = 0,
      single = 0;
    for (const g of grids) {
      for (let i = 0; i < g.x.length; ++i) expect(vertices.has(`${g.x[i]},${g.y[i]}`)).toBe(true);
      cells += (g.ni - 1) * (g.nj - 1);
      single += g.ni === 2 && g.nj === 2 ? 1 : 0;
    }
    expect(cells).toBe(report.quad.quads);
    expect(single).toBeGreaterThan(4 * 4);
    expectSymmetric(blocks);
  });
});

// The boundary layers' strips are grids too: each offset run (i along the wall, j out
// from it), each fan's whole layers, each quad of a fan's first layer.
describe('Plot3D of a mesh with boundary layers', () => {
  let mesher: Mesher;
  beforeAll(async () => {
    mesher = await createMesher();
  });
  const corpus = (file: string, layers: unknown): unknown => ({
    ...JSON.parse(readFileSync(join(repo, 'bench/corpus/cfd', file), 'utf8')),
    boundaryLayers: layers,
  });

  // Every quad of the mesh is the cell of exactly one grid, and every cell is counter-clockwise.
  function expectGridsTileTheMesh(r: ReturnType<Mesher['mesh']>): void {
    const grids = meshGrids(r);
    const P = r.quads.positions;
    const key = (v: readonly number[]): string => [...v].sort((a, b) => a - b).join(',');
    const cells = new Map<string, number>();
    for (const g of grids)
      for (let j = 0; j < g.N; ++j)
        for (let i = 0; i < g.M; ++i) {
          const at = (a: number, b: number): number => g.nodes[b * (g.M + 1) + a]!;
          const c = [at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)];
          let area = 0;
          for (let k = 0; k < 4; ++k) {
            const a = c[k]!,
              b = c[(k + 1) % 4]!;
            area += P[2 * a]! * P[2 * b + 1]! - P[2 * b]! * P[2 * a + 1]!;
          }
          expect(area, `grid of block ${g.block} cell (${i}, ${j})`).toBeGreaterThan(0);
          cells.set(key(c), (cells.get(key(c)) ?? 0) + 1);
        }
    const Q = r.quads.quads;
    let strip = 0;
    for (let q = 0; q < Q.length / 4; ++q) {
      const k = key(Array.from(Q.subarray(4 * q, 4 * q + 4)));
      expect(cells.get(k), `quad ${q} (block ${r.quads.quadBlock[q]})`).toBe(1);
      cells.delete(k);
      if (r.quads.quadBlock[q]! >= r.quads.blockGrids.length) ++strip;
    }
    expect(cells.size, 'grid cells that are no quad of the mesh').toBe(0);
    expect(strip).toBeGreaterThan(0);
    const links = expectSymmetric(plot3dNeighbours(grids));
    expect(links % 2).toBe(0);
  }

  it('the NACA 0012 (a fan at its trailing edge): the strips tile their quads, neighbours symmetric', () => {
    const layer = { curves: ['aerofoil_upper', 'aerofoil_lower'], firstHeight: 2e-3, growth: 1.2, layers: 6 };
    const r = mesher.mesh(corpus('naca0012_a5.json', [layer]));
    expect(r.report.boundaryLayers![0]!.fans).toBeGreaterThan(0);
    expect(r.layerGrids!.length).toBeGreaterThan(2);
    // A fan's first layer: 1 x 1 grids; its whole layers one grid of layers - 1 rows.
    expect(r.layerGrids!.some((g) => g.M === 1 && g.N === 1)).toBe(true);
    expect(r.layerGrids!.some((g) => g.N === layer.layers - 1)).toBe(true);
    expectGridsTileTheMesh(r);
  });

  it('the lid-driven cavity (corner blocks where its walls meet): blocks, strips and the outer grids tile the mesh', () => {
    const r = mesher.mesh(
      corpus('lid_driven_cavity.json', [{ curves: ['bottom', 'right', 'left'], firstHeight: 5e-3, growth: 1.2, layers: 6 }]),
    );
    expect(r.report.boundaryLayers![0]!.cornerBlocks).toBe(2);
    expectGridsTileTheMesh(r);
  });

  it('a cylinder in a channel (a closed wall): one grid round it, its seam a neighbour of itself', () => {
    const r = mesher.mesh(corpus('cylinder_channel_centred.json', [{ curves: ['cylinder'], firstHeight: 5e-3, growth: 1.15, layers: 5 }]));
    expect(r.layerGrids!.length).toBe(1);
    const g = r.layerGrids![0]!;
    expect(g.N).toBe(5);
    expect(g.nodes[0]).toBe(g.nodes[g.M]); // the run closes on its first ray
    expectGridsTileTheMesh(r);
    const self = plot3dNeighbours(meshGrids(r)).blocks.at(-1)!;
    expect(self.neighbours[3]!.some((n) => n.side === 1 && n.grid === self.grid)).toBe(true);
  });
});
