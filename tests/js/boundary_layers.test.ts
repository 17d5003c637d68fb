// Issue 20 item 3: boundary layers ("boundaryLayers": [{curves, firstHeight, growth,
// layers}]). The NACA 0012 at 5 degrees of the corpus, in its box, with a layer of
// first height 1e-3, growth 1.2 and 10 layers on the aerofoil: the heights are measured
// on the mesh itself (walking the rays from the wall), not taken from the report.
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { beforeAll, describe, expect, it } from 'vitest';

import { createMesher, GeometryError, type Mesher, type MeshResult } from '../../web/lib/index.js';
import { readMsh } from '../../web/lib/io/msh.js';
import { readPlot3d, type Plot3dBlocks } from '../../web/lib/io/plot3d.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const nacaPath = join(repo, 'bench/corpus/cfd/naca0012_a5.json');
const layer = { curves: ['aerofoil_upper', 'aerofoil_lower'], firstHeight: 1e-3, growth: 1.2, layers: 10 };
const naca = (layers: unknown = [layer]): Record<string, unknown> => ({
  ...JSON.parse(readFileSync(nacaPath, 'utf8')),
  boundaryLayers: layers,
  sizeField: { type: 'distance', curves: ['aerofoil_upper', 'aerofoil_lower'], sizeMin: 0.015, sizeMax: 0.15, distMin: 0.03, distMax: 1 },
});

let mesher: Mesher;
let result: MeshResult;
beforeAll(async () => {
  mesher = await createMesher();
  result = mesher.mesh(naca());
});

/** Along each ray from a wall vertex: the layer heights, walking the straightest edges inward. */
function rayHeights(r: MeshResult, walls: readonly string[], steps: number): { wall: number; heights: number[] }[] {
  const { positions: P, quads, curveEdges, curveEdgeCurve } = r.quads;
  const wallCurves = new Set(walls.map((id) => r.geometry.curves.findIndex((c) => c.id === id)));
  const onWall = new Set<number>();
  for (let e = 0; e < curveEdgeCurve.length; e++)
    if (wallCurves.has(curveEdgeCurve[e]!)) onWall.add(curveEdges[2 * e]!).add(curveEdges[2 * e + 1]!);
  const adjacent = new Map<number, Set<number>>();
  for (let q = 0; q < quads.length; q += 4)
    for (let k = 0; k < 4; k++) {
      const a = quads[q + k]!;
      const b = quads[q + ((k + 1) % 4)]!;
      (adjacent.get(a) ?? adjacent.set(a, new Set()).get(a)!).add(b);
      (adjacent.get(b) ?? adjacent.set(b, new Set()).get(b)!).add(a);
    }
  const at = (v: number): [number, number] => [P[2 * v]!, P[2 * v + 1]!];
  const out: { wall: number; heights: number[] }[] = [];
  for (const w of onWall) {
    for (const first of adjacent.get(w)!) {
      if (onWall.has(first)) continue;
      const chain = [w, first];
      while (chain.length <= steps) {
        const [x0, y0] = at(chain[chain.length - 2]!);
        const [x1, y1] = at(chain[chain.length - 1]!);
        let best = -1;
        let bestCos = -2;
        for (const n of adjacent.get(chain[chain.length - 1]!)!) {
          const [x2, y2] = at(n);
          const c = ((x1 - x0) * (x2 - x1) + (y1 - y0) * (y2 - y1)) / (Math.hypot(x1 - x0, y1 - y0) * Math.hypot(x2 - x1, y2 - y1));
          if (c > bestCos) [best, bestCos] = [n, c];
        }
        chain.push(best);
      }
      const heights = chain.slice(1).map((v, k) => Math.hypot(at(v)[0] - at(chain[k]!)[0], at(v)[1] - at(chain[k]!)[1]));
      out.push({ wall: w, heights });
    }
  }
  return out;
}

describe('boundary layers on a NACA 0012 at 5 degrees', () => {
  it('is all-quad, conforming, without an inverted quad', () => {
    const q = result.report.quad;
    expect(q.triangles).toBe(0);
    expect(q.inverted).toBe(0);
    expect(q.conforming).toBe(true);
    expect(result.quads.quads.length).toBe(4 * q.quads);
    expect(Math.min(...result.quads.scaledJacobian)).toBeGreaterThan(0.3);
  });

  it('has the first height within 10 % at every wall vertex and growth at most 1.25 along every ray', () => {
    const rays = rayHeights(result, layer.curves, layer.layers);
    // A ray per wall vertex (the trailing edge's fan has several from its corner).
    expect(rays.length).toBeGreaterThan(80);
    for (const { heights } of rays) {
      expect(Math.abs(heights[0]! / layer.firstHeight - 1)).toBeLessThan(0.1);
      for (let k = 1; k < layer.layers; k++) expect(heights[k]! / heights[k - 1]!).toBeLessThan(1.25);
    }
    const bl = result.report.boundaryLayers![0]!;
    expect(bl.firstHeightAchieved.min).toBeGreaterThan(0.9e-3);
    expect(bl.firstHeightAchieved.max).toBeLessThan(1.1e-3);
    expect(bl.growthMax).toBeLessThan(1.25);
    expect(bl.orthogonalityMaxDeg).toBeLessThan(5);
    expect(bl.fans).toBe(1); // the sharp trailing edge
    // Round the closed loop, one strip edge per ray: 10 quads each, less the fan's four
    // collapsed first-layer quads, plus the two that pair them.
    expect(bl.quads).toBe(layer.layers * bl.rays - 2);
  });

  it('tags the wall edges with the aerofoil curves and leaves the offset inside the domain', () => {
    const ids = new Set(result.geometry.curves.map((c) => c.id));
    expect(ids.has('aerofoil_upper') && ids.has('aerofoil_lower')).toBe(true);
    for (const c of result.quads.curveEdgeCurve) expect(c).toBeGreaterThanOrEqual(0);
    expect(result.layersGeometry!.curves.some((c) => c.id.includes('~layer'))).toBe(true);
    const used = new Set(result.quads.curveEdgeCurve);
    expect(used.size).toBe(result.geometry.curves.length);
  });
});

describe('boundary layers at corners and on circles', () => {
  const corpus = (name: string): Record<string, unknown> => JSON.parse(readFileSync(join(repo, 'bench/corpus/cfd', name), 'utf8'));
  // A square body (four corners turning away by 90 degrees: fans), a cavity whose walls
  // are its whole boundary (four corners turning towards the domain: corner blocks), a
  // full circle (one closed curve).
  const cases = [
    { name: 'square_cylinder_channel.json', curves: ['square_1', 'square_2', 'square_3', 'square_4'], fans: 4, blocks: 0 },
    { name: 'lid_driven_cavity.json', curves: ['bottom', 'right', 'lid', 'left'], fans: 0, blocks: 4 },
    { name: 'cylinder_freestream.json', curves: ['cylinder'], fans: 0, blocks: 0 },
  ];
  for (const c of cases)
    it(`${c.name}: valid, first height exact off the corners, at most 1 / cos(45) at them`, () => {
      const l = { curves: c.curves, firstHeight: 2e-3, growth: 1.15, layers: 8 };
      const r = mesher.mesh({ ...corpus(c.name), boundaryLayers: [l] });
      expect(r.report.quad.inverted).toBe(0);
      expect(r.report.quad.conforming).toBe(true);
      const bl = r.report.boundaryLayers![0]!;
      expect(bl.fans).toBe(c.fans);
      expect(bl.cornerBlocks).toBe(c.blocks);
      expect(Math.abs(bl.firstHeightAchieved.min / l.firstHeight - 1)).toBeLessThan(0.01);
      expect(Math.abs(bl.firstHeightAchieved.max / l.firstHeight - 1)).toBeLessThan(0.01);
      for (const { heights } of rayHeights(r, c.curves, 1)) {
        expect(heights[0]! / l.firstHeight).toBeGreaterThan(0.99);
        expect(heights[0]! / l.firstHeight).toBeLessThan(1.01 * Math.SQRT2);
      }
    });
});

// Where two straight walls meet at a domain angle below 120 degrees the strips end at
// the sides of an n x n corner block: the cavity's four right angles give a mesh of
// perfect squares and no irregular vertex (with mitres: 0.71 at each corner's bisector
// and a valence-3 vertex at each offset corner); a 60-degree corner (a parallelogram
// block) keeps the first height on both walls.
describe('corner blocks', () => {
  const corpus = (name: string): Record<string, unknown> => JSON.parse(readFileSync(join(repo, 'bench/corpus/cfd', name), 'utf8'));
  it('the lid-driven cavity, layers on its three walls: two corner blocks, every quad a rectangle, no irregular vertex', () => {
    const l = { curves: ['bottom', 'right', 'left'], firstHeight: 5e-3, growth: 1.2, layers: 6 };
    const r = mesher.mesh({ ...corpus('lid_driven_cavity.json'), boundaryLayers: [l] });
    const bl = r.report.boundaryLayers![0]!;
    expect(bl.cornerBlocks).toBe(2);
    expect(r.report.quad.scaledJacobian.min).toBeGreaterThan(0.9999);
    expect(r.report.quad.irregularInterior).toBe(0);
    expect(r.report.quad.conforming).toBe(true);
    expect(bl.firstHeightAchieved.min).toBeCloseTo(l.firstHeight, 9);
    expect(bl.firstHeightAchieved.max).toBeCloseTo(l.firstHeight, 9);
    // Each block is a 6 x 6 grid of the layer's (Plot3D) grids, its wall nodes on the walls.
    expect(r.layerGrids!.filter((g) => g.M === l.layers && g.N === l.layers).length).toBe(2);
  });
  it('a parallelogram (65 and 115 degree corners): four parallelogram blocks, the first height kept on both walls', () => {
    const a = (65 * Math.PI) / 180;
    const pts = [
      [0, 0],
      [2, 0],
      [2 + Math.cos(a), Math.sin(a)],
      [Math.cos(a), Math.sin(a)],
    ];
    const ids = ['bottom', 'right', 'top', 'left'];
    const geometry = {
      name: 'parallelogram',
      curves: ids.map((id, i) => ({ id, type: 'line', points: [pts[i], pts[(i + 1) % 4]] })),
      domains: [{ id: 'd', loops: [ids] }],
      boundaryLayers: [{ curves: ids, firstHeight: 4e-3, growth: 1.2, layers: 5 }],
    };
    const r = mesher.mesh(geometry);
    const bl = r.report.boundaryLayers![0]!;
    expect(bl.cornerBlocks).toBe(4);
    expect(r.report.quad.inverted).toBe(0);
    expect(r.report.quad.conforming).toBe(true);
    expect(bl.firstHeightAchieved.min / 4e-3).toBeGreaterThan(0.999);
    expect(bl.firstHeightAchieved.max / 4e-3).toBeLessThan(1.001);
    // The blocks' quads have the corners' angles (with mitres: half of them, sin 32.5 = 0.54).
    expect(r.report.quad.scaledJacobian.min).toBeGreaterThan(0.9 * Math.sin(a));
  });
});

// A fan's chords keep one segment each; round the U's two inner corners (270 degrees)
// the interval assignment cannot balance those against the blocks of the slot's floor,
// so those corners are meshed with mitres instead (a warning says so).
describe('fans that the interval assignment cannot balance', () => {
  it("the U-shape with layers on all its walls: its inner corners' fans give way to mitres", () => {
    const u = JSON.parse(readFileSync(join(repo, 'examples/u_shape.json'), 'utf8')) as { curves: { id: string }[] };
    const l = { curves: u.curves.map((c) => c.id), firstHeight: 5e-3, growth: 1.2, layers: 5 };
    const r = mesher.mesh({ ...u, boundaryLayers: [l] });
    expect(r.report.quad.inverted).toBe(0);
    expect(r.report.quad.conforming).toBe(true);
    const bl = r.report.boundaryLayers![0]!;
    expect(bl.fans).toBe(0);
    expect(bl.cornerBlocks).toBe(6); // its six right angles (two at the bottom, four on the prongs)
    expect(r.report.warnings.some((w) => /2 fanned corner\(s\) meshed with mitres instead/.test(w))).toBe(true);
    expect(bl.firstHeightAchieved.min / l.firstHeight).toBeGreaterThan(0.99);
    expect(r.report.quad.scaledJacobian.min).toBeGreaterThan(0.7);
  });
});

describe('boundary layers that end at other curves', () => {
  const corpus = (name: string): Record<string, unknown> => JSON.parse(readFileSync(join(repo, 'bench/corpus/cfd', name), 'utf8'));
  it('a channel with a bump: the walls end at the inlet and the outlet, whose edges run along the end rays', () => {
    const l = { curves: ['lower_wall', 'top'], firstHeight: 2e-3, growth: 1.15, layers: 10 };
    const r = mesher.mesh({ ...corpus('channel_bump_gaussian.json'), boundaryLayers: [l] });
    expect(r.report.quad.inverted).toBe(0);
    expect(r.report.quad.conforming).toBe(true);
    const bl = r.report.boundaryLayers![0]!;
    expect(Math.abs(bl.firstHeightAchieved.min / l.firstHeight - 1)).toBeLessThan(0.01);
    expect(Math.abs(bl.firstHeightAchieved.max / l.firstHeight - 1)).toBeLessThan(0.01);
    // The inlet and outlet keep their mesh edges: the layers' along each of their ends, the rest between.
    const P = r.quads.positions;
    for (const id of ['inlet', 'outlet']) {
      const c = r.geometry.curves.findIndex((x) => x.id === id);
      const lengths: number[] = [];
      for (let e = 0; e < r.quads.curveEdgeCurve.length; e++) {
        if (r.quads.curveEdgeCurve[e] !== c) continue;
        const a = r.quads.curveEdges[2 * e]!;
        const b = r.quads.curveEdges[2 * e + 1]!;
        lengths.push(Math.hypot(P[2 * a]! - P[2 * b]!, P[2 * a + 1]! - P[2 * b + 1]!));
      }
      const total = lengths.reduce((x, y) => x + y, 0);
      expect(Math.abs(total - r.geometry.curves[c]!.length)).toBeLessThan(1e-9 * r.geometry.diagonal);
      // Two ends of ten layers each, the first 2e-3 long.
      expect(lengths.filter((x) => Math.abs(x / l.firstHeight - 1) < 0.01).length).toBe(2);
    }
  });
  it('refuses a layer that would end at an arc or at a curve meeting the wall obliquely, naming it', () => {
    const g = corpus('channel_bump_gaussian.json') as { curves: { id: string; points?: number[][] }[] };
    // The inlet leaning over the lower wall (about 40 degrees): its top end, shared with the top, moved downstream.
    const moved = (p: number[]): number[] => (p[0] === -1.5 && p[1] === 1 ? [-0.3, 1] : p);
    const leaning = { ...g, curves: g.curves.map((c) => (c.points ? { ...c, points: c.points.map(moved) } : c)) };
    expect(() =>
      mesher.mesh({ ...leaning, boundaryLayers: [{ curves: ['lower_wall'], firstHeight: 1e-3, growth: 1.2, layers: 5 }] }),
    ).toThrow(/ends at curve "inlet", which meets the wall at \(-1\.5, 0\) at 39\.8\d* degrees/);
  });
});

describe('boundary layers: bad input', () => {
  it('refuses a layer that would end at a curve of the same smooth wall (part of an aerofoil), naming it', () => {
    expect(() => mesher.mesh(naca([{ ...layer, curves: ['aerofoil_upper'] }]))).toThrow(/ends at curve "aerofoil_lower"/);
  });
  it('refuses layers too thick for the domain, naming the thickness', () => {
    expect(() => mesher.mesh(naca([{ ...layer, firstHeight: 0.2, layers: 12 }]))).toThrow(GeometryError);
  });
  it('refuses bad fields with their names', () => {
    expect(() => mesher.mesh(naca([{ ...layer, growth: 0.5 }]))).toThrow(/"growth" must be from 1 to 3/);
    expect(() => mesher.mesh(naca([{ ...layer, layers: 2.5 }]))).toThrow(/"layers" must be a whole number/);
    expect(() => mesher.mesh(naca([{ ...layer, firstHeight: -1 }]))).toThrow(/"firstHeight" must be positive/);
    expect(() => mesher.mesh(naca([{ ...layer, curves: ['nope'] }]))).toThrow(/curve "nope" is not defined/);
  });
});

describe('boundary layers on the command line', () => {
  const cli = join(repo, 'bin/crossquad.mjs');
  it('--boundary-layers writes a .msh with the wall curves as physical groups, and a .p3d with the strips among its grids', () => {
    const dir = mkdtempSync(join(tmpdir(), 'cq-bl-'));
    const msh = join(dir, 'naca.msh');
    execFileSync('node', [cli, 'mesh', nacaPath, '--boundary-layers', JSON.stringify([layer]), '--out', msh], { stdio: 'pipe' });
    const mesh = readMsh(readFileSync(msh, 'utf8'));
    const names = mesh.physicalNames.map((p) => p.name);
    expect(names).toContain('aerofoil_upper');
    expect(names).toContain('aerofoil_lower');
    expect(names.some((n) => n.includes('~layer'))).toBe(false);
    const p3dPath = join(dir, 'x.p3d');
    const p3d = spawnSync(
      'node',
      [cli, 'mesh', nacaPath, '--boundary-layers', JSON.stringify([layer]), '--out', p3dPath, '--report', '-'],
      {
        encoding: 'utf8',
      },
    );
    expect(p3d.status, p3d.stderr).toBe(0);
    const report = JSON.parse(p3d.stdout);
    const grids = readPlot3d(readFileSync(p3dPath, 'utf8'));
    const blocks = JSON.parse(readFileSync(`${p3dPath}.json`, 'utf8')) as Plot3dBlocks;
    expect(blocks.blocks.length).toBe(grids.length);
    // The outer mesh's blocks and, past them, the strips' grids (their block: the layer's).
    expect(grids.length).toBeGreaterThan(report.layout.blocks);
    const cells = grids.reduce((n, g) => n + (g.ni - 1) * (g.nj - 1), 0);
    expect(cells).toBe(report.quad.quads);
  });
});
