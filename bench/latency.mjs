#!/usr/bin/env node
// @ts-check
// `npm run bench:latency` (issue 18): how long a user waits for a mesh, cold and warm,
// per example, beside Gmsh run as a process. A script, not a test: it prints times and
// ratios measured in one run, never a pass or fail.
//
// Per example, at its default size:
//   cold process  `node bin/crossquad.mjs mesh EXAMPLE --out T.msh`: the whole process
//                 as a user runs it (Node start, module load, every stage, the .msh
//                 written), median of --runs;
//   first call    in a fresh Node process: the import of the library, createMesher()
//                 (the WebAssembly compile and instantiate) and the first mesh();
//   warm          in that process, the median of --warm (default 10) more mesh() calls,
//                 and the best of them ("best": V8 has finished optimising; the median
//                 of a few calls still waits for background compilation on 2 cores);
//   gmsh          `gmsh -2 EXAMPLE.geo` as a process (blossom recombination and one
//                 subdivision at twice the size, so about as many quads; median of
//                 --runs), the Debian Gmsh on PATH, and the binary that the GMSH
//                 environment variable names, when it does.
// Ratios: gmsh / cold process and gmsh / warm (above 1: crossquad is faster).
//
//   node bench/latency.mjs [--runs N] [--warm N] [--only name[,name]] [--json FILE]
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, readdirSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { argValue } from './cli_args.mjs';

const repo = fileURLToPath(new URL('..', import.meta.url));
const args = process.argv.slice(2);

/** The child: times its own import, load and calls (milliseconds from its start). */
async function child(file, warm) {
  const t0 = performance.now();
  const lib = await import('../dist/lib/index.js');
  const imported = performance.now();
  const mesher = await lib.createMesher();
  const loaded = performance.now();
  const text = readFileSync(file, 'utf8');
  let t = performance.now();
  const first = mesher.mesh(text);
  const firstMs = performance.now() - t;
  const warmMs = [];
  for (let k = 0; k < warm; ++k) {
    t = performance.now();
    mesher.mesh(text);
    warmMs.push(performance.now() - t);
  }
  process.stdout.write(
    JSON.stringify({
      importMs: imported - t0,
      loadMs: loaded - imported,
      firstMs,
      warmMs,
      quads: first.report.quad.quads,
      firstStages: first.report.timingsMs,
    }),
  );
}

/** Wall time of a whole process, milliseconds (throws when it fails). */
function processMs(command, commandArgs) {
  const t = performance.now();
  const r = spawnSync(command, commandArgs, { encoding: 'utf8', timeout: 600_000 });
  const ms = performance.now() - t;
  if (r.error || r.status !== 0)
    throw new Error(`${command} ${commandArgs.join(' ')}: ${r.error?.message ?? `exit ${r.status}`} ${r.stderr?.slice(0, 200) ?? ''}`);
  return ms;
}

function gmshVersion(binary) {
  const r = spawnSync(binary, ['-version'], { encoding: 'utf8' });
  return r.error || r.status !== 0 ? undefined : (r.stderr || r.stdout).trim();
}

async function main() {
  const runs = Number(argValue('--runs') ?? 5);
  const warm = Number(argValue('--warm') ?? 10);
  const only = argValue('--only')?.split(',');
  const jsonOut = argValue('--json') ?? join(repo, 'bench', 'results', 'latency.json');
  // Imported here, not at the top: the child measures its own first import of dist/.
  const { median } = await import('./compare.mjs');
  const { geometryToGeo } = await import('./gmsh_geo.mjs');
  const { parseGeometry, resolveMeshOptions } = await import('../dist/lib/index.js');
  const gmshes = [['gmsh', gmshVersion('gmsh')]];
  if (process.env.GMSH) gmshes.push([process.env.GMSH, gmshVersion(process.env.GMSH)]);
  const available = gmshes.filter(([, v]) => v !== undefined);
  const dir = mkdtempSync(join(tmpdir(), 'crossquad-latency-'));
  const examples = readdirSync(join(repo, 'examples'))
    .filter((f) => f.endsWith('.json'))
    .filter((f) => !only || only.some((o) => f.startsWith(o)))
    .sort();
  const rows = [];
  for (const name of examples) {
    const file = join(repo, 'examples', name);
    const raw = JSON.parse(readFileSync(file, 'utf8'));
    const geometry = parseGeometry(raw);
    const size = resolveMeshOptions(geometry, {}).size;
    const out = join(dir, name.replace(/\.json$/, '.msh'));
    const cold = [];
    for (let k = 0; k < runs; ++k) cold.push(processMs(process.execPath, [join(repo, 'bin', 'crossquad.mjs'), 'mesh', file, '--out', out]));
    const c = spawnSync(process.execPath, [fileURLToPath(import.meta.url), '--child', file, '--warm', String(warm)], {
      encoding: 'utf8',
      timeout: 600_000,
    });
    if (c.status !== 0) throw new Error(`child for ${name}: ${c.stderr}`);
    const inProcess = JSON.parse(c.stdout);
    const row = {
      example: name,
      quads: inProcess.quads,
      coldProcessMs: median(cold),
      importMs: inProcess.importMs,
      loadMs: inProcess.loadMs,
      firstCallMs: inProcess.firstMs,
      warmMs: median(inProcess.warmMs),
      warmBestMs: Math.min(...inProcess.warmMs),
      firstStages: inProcess.firstStages,
      gmsh: /** @type {Record<string, number>} */ ({}),
    };
    for (const [binary, version] of available) {
      const geo = join(dir, `${raw.name ?? name}.geo`);
      const options = {
        'Mesh.CrossFieldClosestPoint': 0,
        'Mesh.Algorithm': 8,
        'Mesh.RecombineAll': 1,
        'Mesh.RecombinationAlgorithm': 1,
        'Mesh.SubdivisionAlgorithm': 1,
      };
      writeFileSync(geo, geometryToGeo(geometry, raw, { size: 2 * size, options }));
      const times = [];
      try {
        for (let k = 0; k < runs; ++k) times.push(processMs(binary, ['-2', geo, '-format', 'msh41', '-o', join(dir, 'gmsh.msh')]));
        row.gmsh[version] = median(times);
      } catch (e) {
        row.gmsh[version] = NaN;
        console.error(`latency: ${binary} failed on ${name}: ${e instanceof Error ? e.message.slice(0, 120) : e}`);
      }
    }
    rows.push(row);
    const g = Object.entries(row.gmsh)
      .map(
        ([v, ms]) =>
          `${v.split(/\s/)[0]} ${ms.toFixed(0)} ms (x${(ms / row.coldProcessMs).toFixed(2)} cold, x${(ms / row.warmMs).toFixed(1)} warm)`,
      )
      .join('; ');
    console.log(
      `${name.padEnd(40)} ${String(row.quads).padStart(6)} quads  cold process ${row.coldProcessMs.toFixed(0)} ms, ` +
        `first call ${row.firstCallMs.toFixed(0)} ms (import ${row.importMs.toFixed(0)}, load ${row.loadMs.toFixed(0)}), ` +
        `warm ${row.warmMs.toFixed(0)} ms, best ${row.warmBestMs.toFixed(0)} (first / warm x${(row.firstCallMs / row.warmMs).toFixed(2)}); ` +
        `gmsh ${g || 'not installed'}`,
    );
  }
  writeFileSync(
    jsonOut,
    JSON.stringify(
      { measured: new Date().toISOString(), node: process.version, runs, warm, gmsh: available.map(([, v]) => v), rows },
      null,
      1,
    ) + '\n',
  );
  console.log(`wrote ${jsonOut}`);
}

if (args[0] === '--child') await child(args[1], Number(argValue('--warm') ?? 5));
else await main();
