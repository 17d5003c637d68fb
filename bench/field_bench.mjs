// Cross field benchmark (issue 3, item 7): the disk, the plate with a hole and the
// aerofoil at a ladder of background sizes up to about a million triangles, native
// (build-native/crossquad_bench) and WebAssembly in Node (build-wasm/crossquad.mjs) on
// the SAME triangulation file in the same run, for the fast solver (newton) and the
// paper's iteration (paper-tangent, up to --paper-max-triangles).
//
//   node bench/field_bench.mjs [--examples disk,plate_with_hole,aerofoil_3element]
//        [--refine 1,2,4,8,11] [--paper-max-triangles 40000] [--max-triangles N] [--no-wasm]
//        [--native build-native/crossquad_bench] [--out bench/results/field.json]
//        [--mesh-dir DIR] [--timeout-seconds 3600] [--repeats 3 (fields under 5 s: the median of 3)]
//
// --refine lists divisors of the default background size (bbox diagonal / 100):
// triangles grow like their square, 11 gives about 1e6 on the disk. The meshes are
// made with the logic of scripts/dump_mesh.mjs (needs dist/: scripts/build.sh) into a
// temporary folder (kept between runs, never committed). Prints a Markdown table per
// example and method and writes the figures to bench/results/field.json.
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = resolve(dirname(fileURLToPath(import.meta.url)), '..');

function parseArgs(argv) {
  const o = {
    examples: ['disk', 'plate_with_hole', 'aerofoil_3element'],
    refine: [1, 2, 4, 8, 11],
    paperMaxTriangles: 40000,
    maxTriangles: Infinity,
    wasm: true,
    native: join(root, 'build-native', 'crossquad_bench'),
    out: join(root, 'bench', 'results', 'field.json'),
    meshDir: join(tmpdir(), 'crossquad-field-bench'),
    timeoutSeconds: 3600,
    repeats: 3,
    repeatBelowSeconds: 5,
  };
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    const next = () => {
      if (i + 1 >= argv.length) throw new Error(`${a} needs a value`);
      return argv[++i];
    };
    if (a === '--examples') o.examples = next().split(',');
    else if (a === '--refine') o.refine = next().split(',').map(Number);
    else if (a === '--paper-max-triangles') o.paperMaxTriangles = Number(next());
    else if (a === '--max-triangles') o.maxTriangles = Number(next());
    else if (a === '--no-wasm') o.wasm = false;
    else if (a === '--native') o.native = resolve(next());
    else if (a === '--out') o.out = resolve(next());
    else if (a === '--mesh-dir') o.meshDir = resolve(next());
    else if (a === '--timeout-seconds') o.timeoutSeconds = Number(next());
    else if (a === '--repeats') o.repeats = Number(next());
    else throw new Error(`unknown option ${a}`);
  }
  return o;
}

/** scripts/dump_mesh.mjs, at backgroundSize = default / refine. */
async function makeMesh(example, refine, dir) {
  const file = join(dir, `${example}_r${refine}.cqmesh`);
  if (existsSync(file)) return file;
  const dist = (p) => import(pathToFileURL(join(root, 'dist', 'lib', p)).href);
  const { parseGeometry } = await dist('geometry/parse_geometry.js');
  const { writeCoreMeshFile } = await dist('io/core_mesh_file.js');
  const { coreMeshInput, resolveMeshOptions } = await dist('mesher.js');
  const { triangulate } = await dist('triangulation/triangulate.js');
  const geometry = parseGeometry(readFileSync(join(root, 'examples', `${example}.json`), 'utf8'));
  const resolved = resolveMeshOptions(geometry, {});
  const t = triangulate(geometry, { size: resolved.backgroundSize / refine });
  writeFileSync(file, writeCoreMeshFile(coreMeshInput(geometry, t)));
  return file;
}

/** The crossquad-mesh 1 text (src/io/mesh_input_file.hpp) as a CoreMeshInput. */
function readCoreMesh(file) {
  const tok = readFileSync(file, 'utf8')
    .split(/\s+/)
    .filter((s) => s.length > 0);
  let k = 0;
  if (tok[k++] !== 'crossquad-mesh' || tok[k++] !== '1') throw new Error(`${file}: not a crossquad-mesh 1 file`);
  const domainCount = Number(tok[k++]);
  const curveCount = Number(tok[k++]);
  const section = (name, Type) => {
    if (tok[k++] !== name) throw new Error(`${file}: expected section ${name}`);
    const n = Number(tok[k++]);
    const a = new Type(n);
    for (let i = 0; i < n; ++i) a[i] = Number(tok[k++]);
    return a;
  };
  const m = { domainCount, curveCount };
  m.positions = section('positions', Float64Array);
  m.triangles = section('triangles', Uint32Array);
  m.triangleDomain = section('triangleDomain', Int32Array);
  m.constrainedEdges = section('constrainedEdges', Uint32Array);
  m.constrainedEdgeCurve = section('constrainedEdgeCurve', Int32Array);
  m.tangentVertex = section('tangentVertex', Uint32Array);
  m.tangentCurve = section('tangentCurve', Int32Array);
  m.tangentDirection = section('tangentDirection', Float64Array);
  m.cornerVertices = section('cornerVertices', Uint32Array);
  return m;
}

function runNative(o, file, method) {
  const out = execFileSync(o.native, [file, '--method', method], {
    encoding: 'utf8',
    timeout: o.timeoutSeconds * 1000,
    maxBuffer: 1 << 24,
  });
  const r = JSON.parse(out.trim().split('\n').pop());
  if (r.error) throw new Error(`native: ${r.error}`);
  return r;
}

function runWasm(module, mesh, method) {
  const session = new module.CoreSession();
  try {
    const loaded = session.load(mesh);
    if (!loaded.ok) throw new Error(`wasm load: ${loaded.error}`);
    const t0 = performance.now();
    const r = session.solveField({ method }, undefined);
    const seconds = (performance.now() - t0) / 1000;
    if (!r.ok) throw new Error(`wasm solveField: ${r.error}`);
    return {
      secondsLinear: r.secondsLinear,
      secondsNormalisation: r.secondsNormalisation,
      secondsField: seconds,
      linearSolves: r.linearSolves,
      iterations: r.iterations,
      converged: r.converged,
      energyFinal: r.energyFinal,
    };
  } finally {
    session.delete();
  }
}

/** The run of median field time (secondsLinear + secondsNormalisation) among `runs`. */
function medianRun(runs) {
  const time = (r) => r.secondsLinear + r.secondsNormalisation;
  return [...runs].sort((a, b) => time(a) - time(b))[Math.floor(runs.length / 2)];
}

/** Least-squares slope of log(time) against log(n). */
function growthExponent(points) {
  const p = points.filter(([n, t]) => n > 0 && t > 0).map(([n, t]) => [Math.log(n), Math.log(t)]);
  if (p.length < 2) return null;
  const mx = p.reduce((s, [x]) => s + x, 0) / p.length;
  const my = p.reduce((s, [, y]) => s + y, 0) / p.length;
  let sxy = 0;
  let sxx = 0;
  for (const [x, y] of p) {
    sxy += (x - mx) * (y - my);
    sxx += (x - mx) ** 2;
  }
  return sxy / sxx;
}

const f3 = (x) => (x === undefined || x === null || Number.isNaN(x) ? '-' : x < 0.01 ? x.toExponential(1) : x.toFixed(3));
const f1 = (x) => (x === undefined || x === null || Number.isNaN(x) ? '-' : x.toFixed(1));

async function main() {
  const o = parseArgs(process.argv.slice(2));
  if (!existsSync(o.native)) throw new Error(`${o.native} missing: cmake --build build-native --target crossquad_bench`);
  mkdirSync(o.meshDir, { recursive: true });
  let module = null;
  if (o.wasm) {
    const { default: create } = await import(pathToFileURL(join(root, 'build-wasm', 'crossquad.mjs')).href);
    module = await create();
  }
  // The first solves of a fresh module run before the engine has optimised its code
  // (V8 tiers WebAssembly up while it runs): one untimed solve per example first, so
  // the smallest mesh does not time the compiler.
  const warmedUp = new Set();
  const rows = [];
  for (const example of o.examples)
    for (const refine of o.refine) {
      // Triangles grow like refine^2: a mesh that would be far above --max-triangles is
      // not even triangulated (the aerofoil at /11 would be 6 million triangles).
      const previous = rows.filter((r) => r.example === example).at(-1);
      if (previous && previous.triangles * (refine / previous.refine) ** 2 > 2 * o.maxTriangles) {
        console.error(
          `${example} /${refine}: about ${Math.round(previous.triangles * (refine / previous.refine) ** 2)} triangles, above --max-triangles ${o.maxTriangles}: skipped`,
        );
        break;
      }
      const file = await makeMesh(example, refine, o.meshDir);
      const mesh = o.wasm ? readCoreMesh(file) : null;
      for (const method of ['newton', 'paper-tangent']) {
        const triangles = mesh ? mesh.triangles.length / 3 : null;
        if (method === 'paper-tangent' && triangles !== null && triangles > o.paperMaxTriangles) continue;
        if (triangles !== null && triangles > o.maxTriangles) {
          console.error(`${example} /${refine}: ${triangles} triangles, above --max-triangles ${o.maxTriangles}: skipped`);
          break;
        }
        let native = runNative(o, file, method);
        if (method === 'paper-tangent' && native.triangles > o.paperMaxTriangles) continue;
        // A field of a few seconds is timed against the machine's noise (one
        // run of the smallest disk took 0.07 s in one build and 0.10 s in the other):
        // the short ones are run `repeats` times and the run of median time kept, on
        // both sides.
        const repeats = native.secondsField < o.repeatBelowSeconds ? o.repeats : 1;
        if (repeats > 1) native = medianRun([native, ...Array.from({ length: repeats - 1 }, () => runNative(o, file, method))]);
        if (module && !warmedUp.has(example)) {
          runWasm(module, mesh, 'newton');
          warmedUp.add(example);
        }
        let wasm = null;
        if (module) {
          try {
            wasm = medianRun(Array.from({ length: repeats }, () => runWasm(module, mesh, method)));
          } catch (e) {
            // Out of memory (the module's 2 GB) or another failure: recorded, and a
            // fresh module for the next rows (this one may be unusable).
            wasm = { error: /** @type {Error} */ (e).message };
            const { default: create } = await import(pathToFileURL(join(root, 'build-wasm', 'crossquad.mjs')).href);
            module = await create();
            warmedUp.clear();
          }
        }
        const row = { example, refine, method, vertices: native.vertices, triangles: native.triangles, native, wasm };
        rows.push(row);
        console.error(
          `${example} /${refine} ${method}: n=${native.vertices} native ${f3(native.secondsField)} s` +
            ` (${native.linearSolves} solves, converged ${native.converged})` +
            (wasm?.error
              ? `, wasm failed: ${wasm.error}`
              : wasm
                ? `, wasm ${f3(wasm.secondsField)} s (${wasm.linearSolves} solves, converged ${wasm.converged})`
                : ''),
        );
      }
    }

  const exponents = {};
  const lines = [];
  lines.push(
    '| example | method | vertices | triangles | native linear s | native normalisation s | solves | iterations | converged | wasm linear s | wasm normalisation s | wasm/native linear | wasm/native field | field / linear (native) | field / linear (wasm) |',
  );
  lines.push('|---|---|---:|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|');
  for (const r of rows) {
    const n = r.native;
    const w = r.wasm && !r.wasm.error ? r.wasm : null;
    const nField = n.secondsLinear + n.secondsNormalisation;
    const wField = w ? w.secondsLinear + w.secondsNormalisation : NaN;
    r.ratioWasmNativeLinear = w ? w.secondsLinear / n.secondsLinear : null;
    r.ratioWasmNativeField = w ? wField / nField : null;
    r.ratioFieldLinearNative = nField / n.secondsLinear;
    r.ratioFieldLinearWasm = w ? wField / w.secondsLinear : null;
    lines.push(
      `| ${r.example} | ${r.method} | ${r.vertices} | ${r.triangles} | ${f3(n.secondsLinear)} | ${f3(n.secondsNormalisation)} |` +
        ` ${n.linearSolves}${w && w.linearSolves !== n.linearSolves ? ` (wasm ${w.linearSolves})` : ''} | ${n.iterations} |` +
        ` ${n.converged}${w && w.converged !== n.converged ? ` (wasm ${w.converged})` : ''} |` +
        ` ${w ? f3(w.secondsLinear) : '-'} | ${w ? f3(w.secondsNormalisation) : '-'} |` +
        ` ${f3(r.ratioWasmNativeLinear)} | ${f3(r.ratioWasmNativeField)} | ${f1(r.ratioFieldLinearNative)} | ${f1(r.ratioFieldLinearWasm)} |`,
    );
  }
  for (const example of o.examples)
    for (const method of ['newton', 'paper-tangent']) {
      const rs = rows.filter((r) => r.example === example && r.method === method);
      if (rs.length < 2) continue;
      exponents[`${example}/${method}`] = {
        nativeLinear: growthExponent(rs.map((r) => [r.vertices, r.native.secondsLinear])),
        nativeField: growthExponent(rs.map((r) => [r.vertices, r.native.secondsLinear + r.native.secondsNormalisation])),
        wasmField: o.wasm
          ? growthExponent(
              rs.filter((r) => r.wasm && !r.wasm.error).map((r) => [r.vertices, r.wasm.secondsLinear + r.wasm.secondsNormalisation]),
            )
          : null,
        largestTriangles: Math.max(...rs.map((r) => r.triangles)),
      };
    }
  lines.push('');
  lines.push('Growth exponent p of time ~ n^p (least squares over the ladder):');
  lines.push('');
  lines.push('| example / method | linear (native) | field (native) | field (wasm) | up to triangles |');
  lines.push('|---|---:|---:|---:|---:|');
  for (const [k, e] of Object.entries(exponents))
    lines.push(`| ${k} | ${f3(e.nativeLinear)} | ${f3(e.nativeField)} | ${f3(e.wasmField)} | ${e.largestTriangles} |`);
  lines.push('');
  lines.push(`paper-tangent run up to ${o.paperMaxTriangles} triangles (--paper-max-triangles).`);
  console.log(lines.join('\n'));

  mkdirSync(dirname(o.out), { recursive: true });
  writeFileSync(
    o.out,
    JSON.stringify(
      { date: new Date().toISOString(), node: process.version, options: { ...o, native: o.native }, rows, exponents },
      null,
      1,
    ) + '\n',
  );
  console.error(`wrote ${o.out}`);
}

main().catch((e) => {
  console.error(e.stack ?? String(e));
  process.exit(1);
});
