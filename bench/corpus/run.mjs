#!/usr/bin/env node
// The real-world corpus runner: meshes every bench/corpus/<family>/<name>.json in this
// one process, one shape after the other, with the library of dist/ (npm run build
// first), classifies each run and tables the results per family.
//
//   node bench/corpus/run.mjs [--family NAME[,NAME]] [--filter SUBSTR] [--retries N]
//                             [--jobs 1] [--out PREFIX] [--quiet]
//   npm run corpus -- --family glyphs
//
// Status of a shape:
//   valid           a mesh came back with report.quad.inverted === 0 and conforming
//   invalid         a mesh came back but with inverted quads or not conforming
//   clear-error     GeometryError / InputError (bad input, with a message naming it)
//   internal-error  InternalError or anything else thrown
// Per shape: first-attempt success (report.retries empty), irregular interior vertices,
// the Poincare-Hopf minimum of irregular interior vertices (report.quad.irregularMinimum
// when the report has it, else computed here from the input's corners), scaled Jacobian
// min, quads, time. Writes PREFIX.json and PREFIX.md (default bench/results/corpus).
// The work per shape is bounded by the mesher's own retry budget (a count of background
// triangles), never by a clock.
import { execFileSync } from 'node:child_process';
import { createHash } from 'node:crypto';
import { mkdirSync, readFileSync, readdirSync, statSync, writeFileSync } from 'node:fs';
import { dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const repo = join(here, '..', '..');
export const FAMILIES = ['glyphs', 'icons', 'coastlines', 'cfd'];
const STATUSES = ['valid', 'invalid', 'clear-error', 'internal-error'];
const SJ_LOW = 0.3;

function parseArgs(argv) {
  const a = { family: [], filter: undefined, retries: undefined, jobs: 1, out: join(repo, 'bench', 'results', 'corpus'), quiet: false };
  for (let i = 0; i < argv.length; i++) {
    const k = argv[i];
    const v = () => {
      const x = argv[++i];
      if (x === undefined) throw new Error(`${k} needs a value`);
      return x;
    };
    if (k === '--family') a.family.push(...v().split(','));
    else if (k === '--filter') a.filter = v();
    else if (k === '--retries') a.retries = Number(v());
    else if (k === '--jobs') a.jobs = Number(v());
    else if (k === '--out') a.out = v().replace(/\.(json|md)$/, '');
    else if (k === '--quiet') a.quiet = true;
    else if (k === '--help' || k === '-h') {
      process.stdout.write(readFileSync(fileURLToPath(import.meta.url), 'utf8').split('\n').slice(1, 21).map((l) => l.replace(/^\/\/ ?/, '')).join('\n') + '\n');
      process.exit(0);
    } else throw new Error(`unknown argument ${k} (see --help)`);
  }
  for (const f of a.family) if (!FAMILIES.includes(f)) throw new Error(`unknown family ${f}; families: ${FAMILIES.join(', ')}`);
  if (a.retries !== undefined && !(Number.isInteger(a.retries) && a.retries >= 0)) throw new Error('--retries must be a non-negative integer');
  if (a.jobs !== 1) throw new Error('--jobs: only 1 is supported (one process, one shape at a time)');
  return a;
}

/** The corpus files: [{ family, name, path }] in family order, then by name. */
export function corpusFiles(families = FAMILIES, filter) {
  const out = [];
  for (const family of families) {
    const dir = join(here, family);
    let names;
    try {
      if (!statSync(dir).isDirectory()) continue;
      names = readdirSync(dir).filter((f) => f.endsWith('.json')).sort();
    } catch {
      continue;
    }
    for (const f of names) {
      const rel = `${family}/${f}`;
      if (filter && !rel.includes(filter)) continue;
      out.push({ family, name: f.replace(/\.json$/, ''), path: join(dir, f) });
    }
  }
  return out;
}

/** The Poincare-Hopf minimum of a geometry JSON the mesher did not mesh (the library's count). */
function irregularMinimumOf(lib, geometryJson) {
  const g = lib.parseGeometry(geometryJson);
  return lib.irregularMinimum(g, lib.findGeometricCorners(g));
}

function errorStatus(lib, e) {
  const message = e instanceof Error ? e.message : String(e);
  const errorClass = e instanceof Error ? `${e.name}${e.kind ? `[${e.kind}]` : ''}` : `thrown ${typeof e}`;
  if (lib.isInputError(e)) return { status: 'clear-error', errorClass, message: `${errorClass}: ${message}` };
  return { status: 'internal-error', errorClass, message: `${errorClass}: ${message}` };
}

/** What was measured: the commit, whether the mesher's sources had uncommitted changes, the .wasm's hash. */
function buildInfo() {
  const git = (...a) => {
    try {
      return execFileSync('git', a, { cwd: repo, encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }).trim();
    } catch {
      return undefined;
    }
  };
  const dirty = git('status', '--porcelain', '--', 'src', 'bindings', 'web/lib', 'CMakeLists.txt');
  let wasm;
  try {
    const buf = readFileSync(join(repo, 'build-wasm', 'crossquad.wasm'));
    wasm = { sha256: createHash('sha256').update(buf).digest('hex').slice(0, 16), modified: statSync(join(repo, 'build-wasm', 'crossquad.wasm')).mtime.toISOString() };
  } catch {
    wasm = undefined;
  }
  return { commit: git('rev-parse', '--short', 'HEAD'), uncommittedMesherFiles: dirty === undefined ? undefined : dirty.split('\n').filter(Boolean).length, wasm };
}

function runShape(lib, mesher, file, options) {
  const text = readFileSync(file.path, 'utf8');
  const geometry = JSON.parse(text);
  const rec = {
    file: relative(here, file.path),
    family: file.family,
    name: file.name,
    status: undefined,
    message: '',
    expect: geometry.expect,
    errorClass: undefined,
    firstAttempt: false,
    retries: undefined,
    quads: undefined,
    irregular: undefined,
    irregularMinimum: undefined,
    sjMin: undefined,
    belowFloor: undefined,
    floorWorst: undefined,
    refined: undefined,
    ms: 0,
  };
  let result;
  const started = performance.now();
  try {
    result = mesher.mesh(geometry, options);
  } catch (e) {
    rec.ms = Math.round(performance.now() - started);
    Object.assign(rec, errorStatus(lib, e));
    const partial = e?.partialReport;
    if (partial?.retries) rec.retries = partial.retries.length;
  }
  if (result) {
    rec.ms = Math.round(performance.now() - started);
    const r = result.report;
    const q = r.quad ?? {};
    rec.retries = r.retries?.length ?? 0;
    rec.firstAttempt = rec.retries === 0;
    // Meshed again on a finer background for the quality floor ('finer' or 'first': which was kept).
    rec.refined = r.qualityRefinement?.kept;
    rec.quads = q.quads;
    rec.irregular = q.irregularInterior;
    rec.sjMin = q.scaledJacobian?.min;
    // The quality floor (issue 17 item 7): 0.3, or 0.9 sin(angle) at a corner sharper than 17 degrees.
    const floor = lib.checkQualityFloor(result.quads, result.corners);
    rec.belowFloor = floor.below;
    if (floor.worst) rec.floorWorst = { sj: floor.worst.scaledJacobian, floor: floor.worst.floor, at: floor.worst.at };
    if (typeof q.irregularMinimum === 'number') rec.irregularMinimum = q.irregularMinimum;
    const faults = [];
    if (!(q.quads > 0)) faults.push('no quads');
    if (q.inverted !== 0) faults.push(`${q.inverted} inverted quad(s)`);
    if (q.conforming !== true) faults.push('not conforming');
    if (q.triangles) faults.push(`${q.triangles} triangle(s)`);
    rec.status = faults.length === 0 ? 'valid' : 'invalid';
    const warnings = r.warnings ?? [];
    rec.message = [faults.join(', '), ...warnings.map((w) => (typeof w === 'string' ? w : JSON.stringify(w)))].filter(Boolean).join('; ');
  }
  if (rec.irregularMinimum === undefined) {
    try {
      rec.irregularMinimum = irregularMinimumOf(lib, geometry);
    } catch {
      rec.irregularMinimum = undefined; // the input does not parse: nothing to count
    }
  }
  rec.message = rec.message.slice(0, 200);
  return rec;
}

const pct = (a, b) => (b > 0 ? `${Math.round((100 * a) / b)} %` : '-');
const f2 = (v) => (v === undefined || v === null || !Number.isFinite(v) ? '-' : v.toFixed(2));
const f3 = (v) => (v === undefined || v === null || !Number.isFinite(v) ? '-' : v.toFixed(3));

/** Per family and overall: the table rows. */
export function summarise(records) {
  const groups = [...new Set(records.map((r) => r.family))].map((f) => [f, records.filter((r) => r.family === f)]);
  if (groups.length > 1) groups.push(['all', records]);
  return groups.map(([family, rs]) => {
    const valid = rs.filter((r) => r.status === 'valid');
    const excess = valid.filter((r) => Number.isFinite(r.irregular) && Number.isFinite(r.irregularMinimum)).map((r) => r.irregular - r.irregularMinimum);
    const sj = valid.map((r) => r.sjMin).filter(Number.isFinite);
    return {
      family,
      count: rs.length,
      valid: valid.length,
      invalid: rs.filter((r) => r.status === 'invalid').length,
      clearError: rs.filter((r) => r.status === 'clear-error').length,
      expectedErrors: rs.filter((r) => r.expect).length,
      internalError: rs.filter((r) => r.status === 'internal-error').length,
      firstAttempt: valid.filter((r) => r.firstAttempt).length,
      meanExcess: excess.length ? excess.reduce((s, x) => s + x, 0) / excess.length : undefined,
      maxExcess: excess.length ? Math.max(...excess) : undefined,
      sjMin: sj.length ? Math.min(...sj) : undefined,
      below03: sj.filter((x) => x < SJ_LOW).length,
      belowFloor: valid.filter((r) => r.belowFloor > 0).length,
      refined: valid.filter((r) => r.refined !== undefined).length,
      seconds: rs.reduce((s, r) => s + r.ms, 0) / 1000,
    };
  });
}

export function tableMarkdown(rows) {
  const head = '| family | shapes | valid | invalid | clear error | internal error | first attempt (of valid) | irregular beyond minimum, mean / max | SJ min | SJ < 0.3 | below the floor | refined for the floor | time (s) |';
  const sep = '| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |';
  const lines = rows.map((r) =>
    `| ${r.family} | ${r.count} | ${r.valid} | ${r.invalid} | ${r.clearError}${r.expectedErrors ? ` (${r.expectedErrors} expected)` : ''} | ${r.internalError} | ${r.firstAttempt} (${pct(r.firstAttempt, r.valid)}) | ${f2(r.meanExcess)} / ${r.maxExcess ?? '-'} | ${f3(r.sjMin)} | ${r.below03} | ${r.belowFloor ?? '-'} | ${r.refined ?? '-'} | ${r.seconds.toFixed(1)} |`,
  );
  return [head, sep, ...lines].join('\n');
}

/**
 * The worst shapes first: internal errors (the costliest first), invalid meshes,
 * unexpected clear errors, then valid meshes by SJ min; expected errors last.
 */
export function worst(records, n = 10) {
  const rank = (r) => (r.status === 'internal-error' ? 0 : r.status === 'invalid' ? 1 : r.status === 'clear-error' && !r.expect ? 2 : r.status === 'valid' ? 3 : 4);
  const within = (a, b) => (rank(a) === 3 ? (a.sjMin ?? 0) - (b.sjMin ?? 0) : b.ms - a.ms);
  return [...records].sort((a, b) => rank(a) - rank(b) || within(a, b) || a.file.localeCompare(b.file)).slice(0, n);
}

function markdown(records, rows, meta) {
  const out = [];
  out.push('# Real-world corpus: results');
  out.push('');
  out.push(`Measured by \`npm run corpus${meta.argv.length ? ` -- ${meta.argv.join(' ')}` : ''}\` (bench/corpus/run.mjs) on ${meta.date}, ${meta.node}, ${records.length} shapes, options ${JSON.stringify(meta.options)}.`);
  const b = meta.build ?? {};
  out.push(`Build: commit ${b.commit ?? '?'}${b.uncommittedMesherFiles ? ` with ${b.uncommittedMesherFiles} uncommitted file(s) under src/, bindings/, web/lib/` : ''}; crossquad.wasm sha256 ${b.wasm?.sha256 ?? '?'}... (${b.wasm?.modified ?? '?'}).`);
  out.push('Statuses: valid (mesh, no inverted quad, conforming), invalid (a mesh with inverted quads or not conforming), clear error (GeometryError / InputError), internal error (anything else).');
  out.push('"first attempt": valid at the first background size (report.retries empty). "irregular beyond minimum": irregular interior vertices minus the Poincare-Hopf minimum, over the valid shapes. "SJ < 0.3": valid meshes whose minimum scaled Jacobian is below 0.3; "below the floor": valid meshes with a quad below the quality floor (0.3, or 0.9 sin(angle) for a quad at an input corner sharper than 17 degrees: checkQualityFloor). "refined for the floor": valid meshes whose first mesh had a quad below the floor and were meshed again on a background half as fine (report.qualityRefinement; the better of the two kept); not counted as retries.');
  out.push('');
  out.push(tableMarkdown(rows));
  out.push('');
  out.push('## The 10 worst shapes');
  out.push('');
  out.push('| shape | status | SJ min | irregular (minimum) | ms | message |');
  out.push('| --- | --- | ---: | ---: | ---: | --- |');
  for (const r of worst(records)) out.push(`| ${r.file} | ${r.status}${r.expect ? ' (expected)' : ''} | ${f3(r.sjMin)} | ${r.irregular ?? '-'} (${r.irregularMinimum ?? '-'}) | ${r.ms} | ${(r.message || '').replace(/\|/g, '\\|').replace(/\n/g, ' ')} |`);
  out.push('');
  out.push('## Every valid mesh below the quality floor');
  out.push('');
  out.push('| shape | SJ min | quads below | furthest below: SJ / floor at |');
  out.push('| --- | ---: | ---: | --- |');
  for (const r of records.filter((x) => x.status === 'valid' && x.belowFloor > 0).sort((a, b) => (a.sjMin ?? 0) - (b.sjMin ?? 0))) {
    const w = r.floorWorst;
    out.push(`| ${r.file} | ${f3(r.sjMin)} | ${r.belowFloor} | ${w ? `${f3(w.sj)} / ${f3(w.floor)} at (${w.at.map((c) => c.toFixed(3)).join(', ')})` : '-'} |`);
  }
  out.push('');
  out.push('## Every shape that did not mesh valid at the first attempt');
  out.push('');
  out.push('| shape | status | retries | message |');
  out.push('| --- | --- | ---: | --- |');
  for (const r of records.filter((x) => !(x.status === 'valid' && x.firstAttempt))) out.push(`| ${r.file} | ${r.status}${r.expect ? ' (expected)' : ''} | ${r.retries ?? '-'} | ${(r.message || '').replace(/\|/g, '\\|').replace(/\n/g, ' ')} |`);
  out.push('');
  return out.join('\n');
}

async function main() {
  const argv = process.argv.slice(2);
  const args = parseArgs(argv);
  const files = corpusFiles(args.family.length ? args.family : FAMILIES, args.filter);
  if (files.length === 0) throw new Error('no corpus file matches (bench/corpus/<family>/*.json; node bench/corpus/build_corpus.mjs makes them)');
  let lib;
  try {
    lib = await import(new URL('../../dist/lib/index.js', import.meta.url).href);
  } catch (e) {
    throw new Error(`cannot load dist/lib/index.js (npm run build first): ${e.message}`);
  }
  const mesher = await lib.createMesher();
  const options = {};
  if (args.retries !== undefined) options.retries = args.retries;
  const meta = { date: new Date().toISOString().slice(0, 10), node: process.version, argv, options, build: buildInfo() };
  const records = [];
  const write = () => {
    mkdirSync(dirname(args.out), { recursive: true });
    writeFileSync(`${args.out}.json`, JSON.stringify({ meta, summary: summarise(records), shapes: records }, null, 1) + '\n');
  };
  for (const [i, file] of files.entries()) {
    const rec = runShape(lib, mesher, file, options);
    records.push(rec);
    if (!args.quiet) {
      const extra = rec.status === 'valid' ? `quads ${rec.quads}, irregular ${rec.irregular} (min ${rec.irregularMinimum}), SJ ${f3(rec.sjMin)}${rec.firstAttempt ? '' : `, after ${rec.retries} retr${rec.retries === 1 ? 'y' : 'ies'}`}` : rec.message.slice(0, 140);
      process.stderr.write(`[${i + 1}/${files.length}] ${rec.file}: ${rec.status} ${rec.ms} ms; ${extra}\n`);
    }
    if ((i + 1) % 10 === 0) write();
  }
  write();
  const rows = summarise(records);
  writeFileSync(`${args.out}.md`, markdown(records, rows, meta));
  process.stdout.write(tableMarkdown(rows) + '\n\nworst shapes:\n');
  for (const r of worst(records)) process.stdout.write(`  ${r.file}: ${r.status}${r.expect ? ' (expected)' : ''}, SJ ${f3(r.sjMin)}; ${r.message.slice(0, 160)}\n`);
  process.stdout.write(`\nwrote ${relative(process.cwd(), args.out)}.json and .md\n`);
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  main().catch((e) => {
    process.stderr.write(`corpus: ${e.message}\n`);
    process.exit(2);
  });
}
