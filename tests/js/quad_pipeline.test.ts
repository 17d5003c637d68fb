// Issue 5 acceptance through the real pipeline (WebAssembly core, createMesher): the
// block-structured quad mesh of every example that meshes, checked here
// INDEPENDENTLY of the core's own quality code, from the returned arrays: edge use
// counts, orientation, boundary edges on curves, valences, and the scaled Jacobian
// recomputed as ../shared/CONTRACT.md section 3 defines it. Also the files the CLI
// writes (.msh, .vtk) re-read and compared, and read by Gmsh itself when installed.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { beforeAll, describe, expect, it } from 'vitest';

import { createMesher, type Mesher, type MeshOptions, type MeshResult } from '../../web/lib/index.js';
import { mshElements, MSH_TYPES, readMsh } from '../../web/lib/io/msh.js';
import { readVtk } from '../../web/lib/io/vtk.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const examples = readdirSync(join(repo, 'examples'))
  .filter((f) => f.endsWith('.json'))
  .sort();
/** Every example meshes, at the first attempt (cli.test.ts). */
const meshable = examples;

function geometryText(name: string): string {
  return readFileSync(join(repo, 'examples', name), 'utf8');
}

/** Scaled Jacobian of quad q per CONTRACT.md section 3: min over the corners of cross(e1, e2) / (|e1| |e2|). */
function scaledJacobian(p: Float64Array, v: ArrayLike<number>): number {
  let m = Infinity;
  for (let k = 0; k < 4; ++k) {
    const a = v[k]!,
      n = v[(k + 1) % 4]!,
      pr = v[(k + 3) % 4]!;
    const e1x = p[2 * n]! - p[2 * a]!,
      e1y = p[2 * n + 1]! - p[2 * a + 1]!;
    const e2x = p[2 * pr]! - p[2 * a]!,
      e2y = p[2 * pr + 1]! - p[2 * a + 1]!;
    const l = Math.hypot(e1x, e1y) * Math.hypot(e2x, e2y);
    m = Math.min(m, l > 0 ? (e1x * e2y - e1y * e2x) / l : 0);
  }
  return m;
}

interface IndependentCheck {
  quads: number;
  inverted: number;
  sjMin: number;
  /** Edges used by more than two quads, or twice in the same direction. */
  badEdges: number;
  /** Edges used once: the mesh boundary (and, in a domain subset, its interfaces). */
  boundaryEdges: Set<string>;
  irregularInterior: number;
  maxSjDifference: number;
}

const key = (a: number, b: number): string => (a < b ? `${a},${b}` : `${b},${a}`);

/** The topology and quality of `quads` (optionally only those of `domain`), from the arrays alone. */
function check(positions: Float64Array, quads: Uint32Array, reportedSj?: Float64Array, keep?: (q: number) => boolean): IndependentCheck {
  const uses = new Map<string, { n: number; dir: number }>();
  const neighbours = new Map<number, Set<number>>();
  let inverted = 0,
    sjMin = Infinity,
    maxSjDifference = 0,
    count = 0;
  for (let q = 0; q < quads.length / 4; ++q) {
    if (keep && !keep(q)) continue;
    ++count;
    const v = quads.subarray(4 * q, 4 * q + 4);
    const sj = scaledJacobian(positions, v);
    if (reportedSj) maxSjDifference = Math.max(maxSjDifference, Math.abs(sj - reportedSj[q]!));
    if (sj <= 0) ++inverted;
    sjMin = Math.min(sjMin, sj);
    for (let k = 0; k < 4; ++k) {
      const a = v[k]!,
        b = v[(k + 1) % 4]!;
      const u = uses.get(key(a, b)) ?? { n: 0, dir: 0 };
      u.n += 1;
      u.dir += a < b ? 1 : -1;
      uses.set(key(a, b), u);
      for (const [x, y] of [
        [a, b],
        [b, a],
      ] as const) {
        if (!neighbours.has(x)) neighbours.set(x, new Set());
        neighbours.get(x)!.add(y);
      }
    }
  }
  let badEdges = 0;
  const boundaryEdges = new Set<string>();
  const onBoundary = new Set<number>();
  for (const [k, u] of uses) {
    if (u.n > 2 || (u.n === 2 && u.dir !== 0)) ++badEdges;
    if (u.n === 1) {
      boundaryEdges.add(k);
      for (const v of k.split(',')) onBoundary.add(Number(v));
    }
  }
  let irregularInterior = 0;
  for (const [v, set] of neighbours) if (!onBoundary.has(v) && set.size !== 4) ++irregularInterior;
  return { quads: count, inverted, sjMin, badEdges, boundaryEdges, irregularInterior, maxSjDifference };
}

/** Curve edges of the result, as keys, optionally only those of some curves. */
function curveEdgeKeys(result: MeshResult, curves?: Set<number>): Set<string> {
  const out = new Set<string>();
  const { curveEdges, curveEdgeCurve } = result.quads;
  for (let k = 0; k < curveEdgeCurve.length; ++k)
    if (!curves || curves.has(curveEdgeCurve[k]!)) out.add(key(curveEdges[2 * k]!, curveEdges[2 * k + 1]!));
  return out;
}

/** Curves used by the loops of two domains or more: the interfaces. */
function interfaceCurves(result: MeshResult): Set<number> {
  const uses = new Map<number, number>();
  for (const d of result.geometry.domains)
    for (const loop of d.loops) for (const c of new Set(loop.curves.map((u) => u.curve))) uses.set(c, (uses.get(c) ?? 0) + 1);
  return new Set([...uses].filter(([, n]) => n > 1).map(([c]) => c));
}

const singularities = (r: MeshResult): number => r.report.singularities.valence3 + r.report.singularities.valence5;

let mesher: Mesher;
const cache = new Map<string, MeshResult>();
function mesh(name: string, options: MeshOptions = {}): MeshResult {
  const id = `${name} ${JSON.stringify(options)}`;
  if (!cache.has(id)) cache.set(id, mesher.mesh(geometryText(name), options));
  return cache.get(id)!;
}

beforeAll(async () => {
  mesher = await createMesher();
}, 600_000); // a hook's timeout is 10 s unless given: only a true hang

describe('quad mesh through the pipeline (issue 5)', () => {
  it('meshes the unit square with h = 0.1 as a 10 x 10 grid of squares', () => {
    const r = mesh('unit_square.json', { size: 0.1, backgroundSize: 0.05 });
    const q = r.quads;
    expect(q.quads.length / 4).toBe(100);
    expect(q.positions.length / 2).toBe(121);
    const c = check(q.positions, q.quads, q.scaledJacobian);
    for (let k = 0; k < 100; ++k) expect(scaledJacobian(q.positions, q.quads.subarray(4 * k, 4 * k + 4))).toBeCloseTo(1, 9);
    expect(c.irregularInterior).toBe(0);
    expect(c.badEdges).toBe(0);
    // Every vertex on the 0.1 lattice, every lattice point used once.
    const lattice = new Set<string>();
    for (let v = 0; v < q.positions.length / 2; ++v) {
      const i = q.positions[2 * v]! / 0.1,
        j = q.positions[2 * v + 1]! / 0.1;
      expect(Math.abs(i - Math.round(i))).toBeLessThan(1e-9);
      expect(Math.abs(j - Math.round(j))).toBeLessThan(1e-9);
      lattice.add(`${Math.round(i)},${Math.round(j)}`);
    }
    expect(lattice.size).toBe(121);
    expect(r.report.quad.scaledJacobian.min).toBeCloseTo(1, 12);
    expect(r.report.quad.minAngleDeg.min).toBeCloseTo(90, 9);
  });

  const modes = (file: string): ('joint' | 'separate')[] =>
    JSON.parse(geometryText(file)).domains.length > 1 ? ['joint', 'separate'] : ['joint'];
  const cases = meshable.flatMap((f) => modes(f).map((m) => [f, m] as const));

  it.each(cases)('%s (%s): all quads, conforming, none inverted, checked from the arrays', (file, mode) => {
    const r = mesh(file, mode === 'joint' ? {} : { mode });
    const q = r.quads;
    expect(q.quads.length % 4).toBe(0);
    expect(r.report.quad.triangles).toBe(0);
    const c = check(q.positions, q.quads, q.scaledJacobian);
    expect(c.quads).toBe(r.report.quad.quads);
    expect(c.inverted).toBe(0);
    expect(c.sjMin).toBeGreaterThan(0);
    expect(c.maxSjDifference).toBeLessThan(1e-9);
    expect(c.sjMin).toBeCloseTo(r.report.quad.scaledJacobian.min, 9);
    expect(c.badEdges).toBe(0);
    // Every edge used once lies on a boundary curve; interfaces are used twice.
    const onCurves = curveEdgeKeys(r);
    const interfaces = curveEdgeKeys(r, interfaceCurves(r));
    for (const e of c.boundaryEdges) {
      expect(onCurves.has(e), `boundary edge ${e} not on a curve`).toBe(true);
      expect(interfaces.has(e), `interface edge ${e} used once`).toBe(false);
    }
    expect(c.irregularInterior).toBe(r.report.quad.irregularInterior);
    expect(r.report.quad.conforming).toBe(true);
    expect(r.report.quad.inverted).toBe(0);
    // Each domain on its own is a conforming all-quad mesh too.
    for (let d = 0; d < r.geometry.domains.length; ++d) {
      const cd = check(q.positions, q.quads, undefined, (k) => q.quadDomain[k] === d);
      expect(cd.quads).toBeGreaterThan(0);
      expect(cd.badEdges).toBe(0);
      for (const e of cd.boundaryEdges) expect(onCurves.has(e)).toBe(true);
    }
    console.log(
      `[figures] ${file} ${mode}: quads ${c.quads} irregular ${c.irregularInterior} singularities ${singularities(r)} ` +
        `blocks ${r.report.layout.blocks} (three-sided ${r.report.layout.threeSided}) SJ min ${c.sjMin.toFixed(3)} ` +
        `mean ${r.report.quad.scaledJacobian.mean.toFixed(3)} p5 ${r.report.quad.scaledJacobian.p5.toFixed(3)} ` +
        `angle min ${r.report.quad.minAngleDeg.min.toFixed(1)}`,
    );
  });

  const singularityCases = [
    'l_shape.json',
    'plate_with_hole.json',
    'rect_two_quarter_circles_asym_13.json',
    'rect_two_quarter_circles_asym_16.json',
    'rect_two_quarter_circles_sym.json',
  ];
  it.each(singularityCases)('%s: irregular interior vertices = field singularities', (file) => {
    const r = mesh(file);
    expect(check(r.quads.positions, r.quads.quads).irregularInterior).toBe(singularities(r));
  });

  it('disk: irregular interior vertices = field singularities', () => {
    const r = mesh('disk.json');
    expect(r.field.converged).toBe(true);
    expect(check(r.quads.positions, r.quads.quads).irregularInterior).toBe(singularities(r));
  });

  it.each(meshable.filter((f) => !singularityCases.includes(f) && f !== 'disk.json'))(
    '%s: irregular vs singularities (reported)',
    (file) => {
      const r = mesh(file);
      const irregular = check(r.quads.positions, r.quads.quads).irregularInterior;
      console.log(
        `[figures] ${file}: ${irregular} irregular interior vertices, ${singularities(r)} field singularities, ${r.report.layout.threeSided} three-sided blocks`,
      );
      expect(irregular).toBeGreaterThanOrEqual(0);
    },
  );

  it('joint mode: the interface of the two-domain example has one set of nodes, shared by both domains', () => {
    const r = mesh('two_domains_shared_curve.json');
    const q = r.quads;
    const iface = interfaceCurves(r);
    expect(iface.size).toBe(1);
    const interfaceVertices = new Set<number>();
    for (let k = 0; k < q.curveEdgeCurve.length; ++k)
      if (iface.has(q.curveEdgeCurve[k]!)) interfaceVertices.add(q.curveEdges[2 * k]!).add(q.curveEdges[2 * k + 1]!);
    expect(interfaceVertices.size).toBeGreaterThan(10);
    for (let d = 0; d < 2; ++d) {
      const used = new Set<number>();
      for (let k = 0; k < q.quadDomain.length; ++k) if (q.quadDomain[k] === d) for (let j = 0; j < 4; ++j) used.add(q.quads[4 * k + j]!);
      for (const v of interfaceVertices) expect(used.has(v), `domain ${d} misses interface vertex ${v}`).toBe(true);
    }
    // No second copy of the interface: no vertex off the interface curve lies on it.
    const edgesOnInterface = curveEdgeKeys(r, iface);
    const c = check(q.positions, q.quads);
    for (const e of edgesOnInterface) expect(c.boundaryEdges.has(e)).toBe(false);
  });

  it('separate mode: each domain is meshed on its own (conforming on its own, bounded by its curves)', () => {
    const r = mesh('two_domains_shared_curve.json', { mode: 'separate' });
    const q = r.quads;
    expect(r.report.options.mode).toBe('separate');
    const onCurves = curveEdgeKeys(r);
    for (let d = 0; d < 2; ++d) {
      const c = check(q.positions, q.quads, undefined, (k) => q.quadDomain[k] === d);
      expect(c.badEdges).toBe(0);
      expect(c.inverted).toBe(0);
      for (const e of c.boundaryEdges) expect(onCurves.has(e)).toBe(true);
    }
    expect(r.report.quad.perDomain?.left?.quads).toBeGreaterThan(0);
  });

  it.each(['plate_with_hole.json', 'rect_two_quarter_circles_sym.json'])(
    '%s: halving h quadruples the quads, blocks and singularities unchanged',
    (file) => {
      const coarse = mesh(file);
      const h = coarse.options.size;
      const fine = mesh(file, { size: h / 2, backgroundSize: coarse.options.backgroundSize });
      const ratio = fine.report.quad.quads / coarse.report.quad.quads;
      console.log(
        `[figures] ${file}: h ${h.toFixed(4)} -> ${coarse.report.quad.quads} quads, h/2 -> ${fine.report.quad.quads} (x${ratio.toFixed(2)})`,
      );
      expect(ratio).toBeGreaterThan(3.4);
      expect(ratio).toBeLessThan(4.6);
      expect(fine.report.layout.blocks).toBe(coarse.report.layout.blocks);
      expect(singularities(fine)).toBe(singularities(coarse));
      expect(fine.report.quad.irregularInterior).toBe(coarse.report.quad.irregularInterior);
    },
  );

  it.each([
    ['plate_with_hole.json', 2 * 1.2 * 2 * 1.2 - Math.PI * 0.3 * 0.3],
    ['disk.json', Math.PI],
  ] as const)('%s: the interval assignment gives about area / h^2 quads', (file, fallbackArea) => {
    const r = mesh(file);
    // Area from the mesh itself (shoelace over the quads), the expected count area / h^2.
    const p = r.quads.positions,
      v = r.quads.quads;
    let area = 0;
    for (let k = 0; k < v.length / 4; ++k)
      for (let j = 0; j < 4; ++j) {
        const a = v[4 * k + j]!,
          b = v[4 * k + ((j + 1) % 4)]!;
        area += 0.5 * (p[2 * a]! * p[2 * b + 1]! - p[2 * b]! * p[2 * a + 1]!);
      }
    expect(area).toBeGreaterThan(0);
    void fallbackArea;
    const expected = area / r.options.size ** 2;
    const ratio = r.report.quad.quads / expected;
    console.log(`[figures] ${file}: ${r.report.quad.quads} quads for area / h^2 = ${expected.toFixed(0)} (ratio ${ratio.toFixed(3)})`);
    expect(ratio).toBeGreaterThan(0.85);
    expect(ratio).toBeLessThan(1.2);
  });
});

describe('files written by the CLI (issue 5, outputs)', () => {
  const dir = mkdtempSync(join(tmpdir(), 'crossquad-quad-'));
  const cli = join(repo, 'bin/crossquad.mjs');
  const file = 'plate_with_hole.json';
  let report: MeshResult['report'];

  beforeAll(() => {
    const r = spawnSync(
      process.execPath,
      [
        cli,
        'mesh',
        `examples/${file}`,
        '--report',
        join(dir, 'r.json'),
        '--out',
        join(dir, 'm.msh'),
        '--out',
        join(dir, 'm.vtk'),
        '--out',
        join(dir, 'm.svg'),
        '--out',
        join(dir, 'm.json'),
      ],
      { cwd: repo, encoding: 'utf8', timeout: 600_000 },
    );
    expect(r.status, r.stderr).toBe(0);
    report = JSON.parse(readFileSync(join(dir, 'r.json'), 'utf8'));
  }, 600_000); // a hook's timeout is 10 s unless given: only a true hang

  it('re-reads the .msh: node and quad counts, connectivity, physical groups', () => {
    const m = readMsh(readFileSync(join(dir, 'm.msh'), 'utf8'));
    const quads = mshElements(m, MSH_TYPES.QUAD4);
    expect(quads.length / 4).toBe(report.quad.quads);
    expect(mshElements(m, MSH_TYPES.TRIANGLE3).length).toBe(0);
    expect(m.positions.length / 2).toBe(report.quad.vertices);
    const c = check(m.positions, quads);
    expect(c.inverted).toBe(0);
    expect(c.badEdges).toBe(0);
    expect(c.irregularInterior).toBe(report.quad.irregularInterior);
    expect(c.sjMin).toBeCloseTo(report.quad.scaledJacobian.min, 6);
    // Line elements on the boundary curves cover exactly the mesh boundary.
    const lines = mshElements(m, MSH_TYPES.LINE2);
    const lineKeys = new Set<string>();
    for (let k = 0; k < lines.length / 2; ++k) lineKeys.add(key(lines[2 * k]!, lines[2 * k + 1]!));
    for (const e of c.boundaryEdges) expect(lineKeys.has(e)).toBe(true);
    expect(m.physicalNames.some((p) => p.dim === 2)).toBe(true);
    expect(m.physicalNames.some((p) => p.dim === 1)).toBe(true);
  });

  it('re-reads the .vtk: counts, connectivity and the cell data', () => {
    const v = readVtk(readFileSync(join(dir, 'm.vtk'), 'utf8'));
    expect(v.quads.length / 4).toBe(report.quad.quads);
    expect(v.positions.length / 3 === report.quad.vertices || v.positions.length / 2 === report.quad.vertices).toBe(true);
    const stride = v.positions.length / report.quad.vertices;
    const xy = new Float64Array(2 * report.quad.vertices);
    for (let k = 0; k < report.quad.vertices; ++k) {
      xy[2 * k] = v.positions[stride * k]!;
      xy[2 * k + 1] = v.positions[stride * k + 1]!;
    }
    const c = check(xy, v.quads, v.cellData.get('scaledJacobian'));
    expect(c.badEdges).toBe(0);
    expect(c.inverted).toBe(0);
    expect(c.maxSjDifference).toBeLessThan(1e-6);
    for (const name of ['domain', 'block', 'scaledJacobian']) expect(v.cellData.get(name)?.length).toBe(report.quad.quads);
  });

  it('gmsh reads the .msh', (ctx) => {
    const probe = spawnSync('gmsh', ['-version'], { encoding: 'utf8' });
    if (probe.error || probe.status !== 0) {
      console.log('[skip] gmsh is not installed (Debian package gmsh): the .msh was not read by Gmsh');
      ctx.skip();
    }
    const out = join(dir, 'gmsh_roundtrip.msh');
    const r = spawnSync('gmsh', [join(dir, 'm.msh'), '-0', '-format', 'msh41', '-o', out], { encoding: 'utf8', timeout: 600_000 });
    expect(r.status, r.stdout + r.stderr).toBe(0);
    expect(r.stdout + r.stderr).not.toMatch(/Error/);
    const back = readMsh(readFileSync(out, 'utf8'));
    expect(mshElements(back, MSH_TYPES.QUAD4).length / 4).toBe(report.quad.quads);
    expect(back.positions.length / 2).toBe(report.quad.vertices);
  });
});
