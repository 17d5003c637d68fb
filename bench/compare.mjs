#!/usr/bin/env node
// @ts-check
// `npm run compare` (issue 7): crossquad (the WebAssembly build, in Node, through
// dist/lib) against Gmsh on every example, at the same target size, both meshes
// measured by the same code (bench/quality.mjs; Gmsh's .msh read with crossquad's
// readMsh). Gmsh configurations:
//   blossom      Mesh.Algorithm=8 (Frontal-Delaunay for quads) + RecombineAll=1 + RecombinationAlgorithm=1
//   fullquad     the same with RecombinationAlgorithm=3 (blossom full-quad)
//   subdivision  blossom + SubdivisionAlgorithm=1, run at 2h (each quad split in 4)
// Wall time: median of --runs (default 5) runs of each tool in the same process run,
// crossquad's whole pipeline (triangulation included, module loaded once) against
// Gmsh's whole `gmsh -2` process.
// Writes bench/results/compare.json and bench/results/compare.md.
//
//   node bench/compare.mjs [--runs N] [--only name[,name]]
//
// Note: Gmsh 4.8.4 (Debian) crashes in Frontal-Delaunay for quads when it builds its
// cross field "using closest distance" (backgroundMesh::getAngle, null octree), on
// any input; every .geo therefore sets Mesh.CrossFieldClosestPoint = 0, with which
// it runs.
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { createMesher, parseGeometry, readMsh } from '../dist/lib/index.js';
import { mshElements, MSH_TYPES } from '../dist/lib/io/msh.js';
import { geometryToGeo } from './gmsh_geo.mjs';
import { measureMesh } from './quality.mjs';
import { argValue } from './cli_args.mjs';

const repo = fileURLToPath(new URL('..', import.meta.url));
const runs = Number(argValue('--runs') ?? 5);
const only = argValue('--only')?.split(',');

/** The paper's comparison case (section 4.1) is also run at a size giving about 9000 quads. */
const PAPER_CASE = { file: 'rect_two_quarter_circles_sym.json', size: 0.0265, label: 'rect_two_quarter_circles_sym @9k' };

export const GMSH_CONFIGS = [
  { name: 'blossom', sizeFactor: 1, options: { 'Mesh.Algorithm': 8, 'Mesh.RecombineAll': 1, 'Mesh.RecombinationAlgorithm': 1 } },
  { name: 'fullquad', sizeFactor: 1, options: { 'Mesh.Algorithm': 8, 'Mesh.RecombineAll': 1, 'Mesh.RecombinationAlgorithm': 3 } },
  {
    name: 'subdivision',
    sizeFactor: 2,
    options: { 'Mesh.Algorithm': 8, 'Mesh.RecombineAll': 1, 'Mesh.RecombinationAlgorithm': 1, 'Mesh.SubdivisionAlgorithm': 1 },
  },
];

export function ensureGmsh() {
  const probe = spawnSync('gmsh', ['-version'], { encoding: 'utf8' });
  if (!probe.error && probe.status === 0) return (probe.stderr || probe.stdout).trim();
  console.error('compare: gmsh not found; installing Debian gmsh and python3-gmsh');
  const sudo = process.getuid?.() === 0 ? [] : ['sudo'];
  spawnSync(sudo[0] ?? 'apt-get', [...sudo.slice(1), ...(sudo.length ? ['apt-get'] : []), 'install', '-y', 'gmsh', 'python3-gmsh'], {
    stdio: 'inherit',
  });
  const again = spawnSync('gmsh', ['-version'], { encoding: 'utf8' });
  if (again.error || again.status !== 0) throw new Error('gmsh is not installed and could not be installed');
  return (again.stderr || again.stdout).trim();
}

/** @param {number[]} xs */
export const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : 0.5 * (s[s.length / 2 - 1] + s[s.length / 2]);
};

/**
 * @param {import('../dist/lib/index.js').Mesher} mesher
 * @param {string} text
 * @param {number} size
 */
export function runCrossquad(mesher, text, size, repeat = runs) {
  const times = [];
  /** @type {any} */
  let result;
  for (let k = 0; k < repeat; ++k) {
    const t = performance.now();
    try {
      result = mesher.mesh(text, { size });
    } catch (e) {
      return { error: /** @type {Error} */ (e).message.split('\n')[0] };
    }
    times.push(performance.now() - t);
  }
  const q = result.quads;
  const m = measureMesh(q.positions, q.quads);
  return {
    ...m,
    wallMs: median(times),
    blocks: result.report.layout.blocks,
    singularities: result.report.singularities.valence3 + result.report.singularities.valence5,
    irregularMinimum: result.report.quad.irregularMinimum,
    result,
  };
}

/**
 * @param {any} geometry
 * @param {any} raw
 * @param {number} size
 * @param {typeof GMSH_CONFIGS[number]} config
 * @param {string} dir
 */
export function runGmsh(geometry, raw, size, config, dir, repeat = runs) {
  const h = size * config.sizeFactor;
  const geoFile = join(dir, `${geometry.name}_${config.name}.geo`);
  const mshFile = join(dir, `${geometry.name}_${config.name}.msh`);
  writeFileSync(geoFile, geometryToGeo(geometry, raw, { size: h, options: { 'Mesh.CrossFieldClosestPoint': 0, ...config.options } }));
  const times = [];
  for (let k = 0; k < repeat; ++k) {
    const t = performance.now();
    const r = spawnSync('gmsh', ['-2', geoFile, '-format', 'msh41', '-o', mshFile], { encoding: 'utf8', timeout: 600000 });
    times.push(performance.now() - t);
    if (r.status !== 0)
      return {
        error: `gmsh exit ${r.status ?? r.signal}: ${(r.stdout + r.stderr)
          .split('\n')
          .filter((l) => /Error/.test(l))
          .slice(0, 2)
          .join(' | ')}`,
      };
  }
  const msh = readMsh(readFileSync(mshFile, 'utf8'));
  const m = measureMesh(msh.positions, mshElements(msh, MSH_TYPES.QUAD4), mshElements(msh, MSH_TYPES.TRIANGLE3));
  return { ...m, wallMs: median(times), size: h, mshFile };
}

const f3 = (/** @type {number} */ x) => (Number.isFinite(x) ? x.toFixed(3) : '-');
const f1 = (/** @type {number} */ x) => (Number.isFinite(x) ? x.toFixed(1) : '-');

/** @param {any[]} rows */
function markdown(rows, gmshVersion) {
  const out = [
    `# crossquad vs Gmsh ${gmshVersion}`,
    '',
    `Same geometry, same target size h (Gmsh subdivision at 2h), both meshes measured by bench/quality.mjs (CONTRACT.md section 3). Wall time: median of ${runs} runs; crossquad = whole WebAssembly pipeline in Node (triangulation included), Gmsh = the \`gmsh -2\` process. "x" = Gmsh time / crossquad time. "irregular (minimum)": irregular interior vertices, and in brackets the Poincare-Hopf minimum of the geometry (report.quad.irregularMinimum).`,
    '',
    '| example | tool | quads | tri | irregular (minimum) | angle min | angle mean | angle p5 | SJ min | SJ mean | SJ p5 | ms | x |',
    '|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|',
  ];
  for (const row of rows) {
    for (const [tool, m] of Object.entries(row.tools)) {
      if (m.error) {
        out.push(`| ${row.label} | ${tool} | failed: ${m.error.replace(/\|/g, '/').slice(0, 90)} |||||||||||`);
        continue;
      }
      const ratio = tool === 'crossquad' || row.tools.crossquad.error ? '' : (m.wallMs / row.tools.crossquad.wallMs).toFixed(1);
      const minimum = row.tools.crossquad.irregularMinimum;
      out.push(
        `| ${row.label} | ${tool} | ${m.quads} | ${m.triangles} | ${m.irregularInterior}${minimum === undefined ? '' : ` (${minimum})`} | ${f1(m.minAngleDeg.min)} | ${f1(m.minAngleDeg.mean)} | ${f1(m.minAngleDeg.p5)} | ${f3(m.scaledJacobian.min)} | ${f3(m.scaledJacobian.mean)} | ${f3(m.scaledJacobian.p5)} | ${m.wallMs.toFixed(0)} | ${ratio} |`,
      );
    }
  }
  return out.join('\n') + '\n';
}

async function main() {
  const gmshVersion = ensureGmsh();
  const mesher = await createMesher();
  const dir = mkdtempSync(join(tmpdir(), 'crossquad-compare-'));
  const files = readdirSync(join(repo, 'examples'))
    .filter((f) => f.endsWith('.json'))
    .sort();
  const cases = files.map((file) => ({ file, size: undefined, label: file.replace(/\.json$/, '') }));
  cases.push(PAPER_CASE);
  const rows = [];
  for (const c of cases) {
    if (only && !only.some((o) => c.label.startsWith(o))) continue;
    const text = readFileSync(join(repo, 'examples', c.file), 'utf8');
    const raw = JSON.parse(text);
    const geometry = parseGeometry(raw);
    const size = c.size ?? geometry.diagonal / 50;
    /** @type {Record<string, any>} */
    const tools = {};
    const cq = runCrossquad(mesher, text, size);
    delete cq.result;
    tools.crossquad = cq;
    for (const config of GMSH_CONFIGS)
      tools[`gmsh ${config.name}`] = runGmsh({ ...geometry, name: c.label.replace(/\W+/g, '_') }, raw, size, config, dir);
    for (const m of Object.values(tools)) delete m.perQuad;
    rows.push({ label: c.label, file: c.file, size, tools });
    const s = (/** @type {any} */ m) =>
      m.error
        ? `failed (${m.error.slice(0, 60)})`
        : `${m.quads} q ${m.triangles} t, irr ${m.irregularInterior}, SJ ${f3(m.scaledJacobian.min)}/${f3(m.scaledJacobian.mean)}/${f3(m.scaledJacobian.p5)}, ${m.wallMs.toFixed(0)} ms`;
    console.log(`${c.label} (h ${size.toPrecision(4)})`);
    for (const [t, m] of Object.entries(tools)) console.log(`  ${t.padEnd(18)} ${s(m)}`);
  }
  mkdirSync(join(repo, 'bench/results'), { recursive: true });
  writeFileSync(
    join(repo, 'bench/results/compare.json'),
    JSON.stringify({ gmsh: gmshVersion, runs, date: new Date().toISOString(), rows }, null, 1) + '\n',
  );
  writeFileSync(join(repo, 'bench/results/compare.md'), markdown(rows, gmshVersion));
  console.log('wrote bench/results/compare.json and bench/results/compare.md');
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) await main();
