#!/usr/bin/env node
// The fuzz runner (issue 8): random valid domains from every family, each meshed in a
// child process with a time bound, classified, tabled per family; every failing input
// written as geometry JSON for replay. Plain ESM over dist/ (run `npm run build` first).
//
//   node bench/fuzz/run.mjs [--count N] [--seed S] [--jobs J] [--timeout SEC]
//                           [--family a,b] [--case I] [--out DIR] [--json FILE|-]
//                           [--coarse] [--retries N] [--quiet]
//   node bench/fuzz/run.mjs --replay FILE.json...      (failure files, regressions)
//
// --retries N: how many other background sizes the mesher may try when a run fails
// (MeshOptions.retries; default the mesher's own). The table's "retried" column counts
// the cases that meshed only after a retry; --retries 0 measures the first attempt.
//
// Outcomes: valid (quads present and checked), valid-so-far (every stage that exists
// passed the independent checks, no quad stage yet), input-error (typed, with message),
// internal-error (InternalError with message), crash (process died, wasm trap, or an
// untyped exception), hang (no answer within the time bound), invalid (a result was
// returned but fails the checks, silently), flagged (fails the checks but the result
// itself reports a defect or warning). Exit status 1 when any crash, hang or invalid.
import { fork } from 'node:child_process';
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { availableParallelism } from 'node:os';
import { basename, dirname, join, relative } from 'node:path';
import { fileURLToPath } from 'node:url';

import { FAMILIES, makeCase } from './families.mjs';

const here = dirname(fileURLToPath(import.meta.url));
const repo = join(here, '..', '..');
export const OUTCOMES = ['valid', 'valid-so-far', 'input-error', 'internal-error', 'crash', 'hang', 'invalid', 'flagged'];
const FAILING = new Set(['input-error', 'internal-error', 'crash', 'hang', 'invalid', 'flagged']);

function parseArgs(argv) {
  const a = {
    count: 90,
    seed: 1,
    jobs: Math.max(1, availableParallelism()),
    timeout: 60,
    family: [],
    cases: [],
    out: join(here, 'failures'),
    json: undefined,
    coarse: false,
    quiet: false,
    replay: [],
    retries: undefined,
  };
  for (let i = 0; i < argv.length; i++) {
    const k = argv[i];
    const v = () => {
      const x = argv[++i];
      if (x === undefined) throw new Error(`${k} needs a value`);
      return x;
    };
    if (k === '--count') a.count = Number(v());
    else if (k === '--seed') a.seed = Number(v());
    else if (k === '--jobs') a.jobs = Number(v());
    else if (k === '--timeout') a.timeout = Number(v());
    else if (k === '--family') a.family = v().split(',');
    else if (k === '--case') a.cases.push(Number(v()));
    else if (k === '--out') a.out = v();
    else if (k === '--json') a.json = v();
    else if (k === '--coarse') a.coarse = true;
    else if (k === '--retries') a.retries = Number(v());
    else if (k === '--quiet') a.quiet = true;
    else if (k === '--replay') {
      while (argv[i + 1] !== undefined && !argv[i + 1].startsWith('--')) a.replay.push(argv[++i]);
    } else if (k === '--help' || k === '-h') {
      process.stdout.write(
        readFileSync(fileURLToPath(import.meta.url), 'utf8')
          .split('\n')
          .slice(1, 20)
          .join('\n') + '\n',
      );
      process.exit(0);
    } else throw new Error(`unknown argument ${k}`);
  }
  for (const f of a.family) if (!FAMILIES.includes(f)) throw new Error(`unknown family ${f}; families: ${FAMILIES.join(', ')}`);
  if (!(Number.isInteger(a.count) && a.count >= 0)) throw new Error('--count must be a non-negative integer');
  if (!(Number.isInteger(a.seed) && a.seed >= 0)) throw new Error('--seed must be a non-negative integer');
  if (a.retries !== undefined && !(Number.isInteger(a.retries) && a.retries >= 0))
    throw new Error('--retries must be a non-negative integer');
  return a;
}

/** Coarse sizes for quick samples (npm test): fewer triangles, same shapes. */
function coarseOptions(c) {
  if (c.options.size !== undefined) return c.options;
  const xs = [],
    ys = [];
  for (const cv of c.geometry.curves)
    for (const p of cv.points ??
      (cv.center
        ? [
            [cv.center[0] - cv.radius, cv.center[1] - cv.radius],
            [cv.center[0] + cv.radius, cv.center[1] + cv.radius],
          ]
        : [])) {
      xs.push(p[0]);
      ys.push(p[1]);
    }
  if (xs.length === 0) return c.options;
  const diag = Math.hypot(Math.max(...xs) - Math.min(...xs), Math.max(...ys) - Math.min(...ys));
  return { size: diag / 25, backgroundSize: diag / 50 };
}

/** Spawn a worker process; resolves when it has loaded the library. */
function spawnWorker() {
  return new Promise((resolve, reject) => {
    const child = fork(join(here, 'worker.mjs'), [], {
      execArgv: ['--max-old-space-size=4096'],
      stdio: ['ignore', 'ignore', 'pipe', 'ipc'],
    });
    child.stderrTail = '';
    child.stderr.on('data', (d) => (child.stderrTail = (child.stderrTail + d.toString()).slice(-2000)));
    const onExit = (code) =>
      reject(
        new Error(
          `a fuzz worker exited (${code}) before it was ready: ${child.stderrTail.trim().slice(-500)} (is dist/ built? npm run build)`,
        ),
      );
    child.once('exit', onExit);
    child.once('message', (m) => {
      if (m.type !== 'ready') return;
      child.off('exit', onExit);
      resolve(child);
    });
  });
}

/** Run one case on `child` with a time bound; { result, alive } (a dead or killed child is not reused). */
function runOn(child, job, timeoutMs) {
  return new Promise((resolve) => {
    const started = performance.now();
    let settled = false;
    const finish = (result, alive) => {
      if (settled) return;
      settled = true;
      clearTimeout(timer);
      child.off('exit', onExit);
      child.off('message', onMessage);
      resolve({ result, alive });
    };
    const timer = setTimeout(() => {
      child.kill('SIGKILL');
      finish({ outcome: 'hang', message: `no answer after ${timeoutMs / 1000} s (killed)`, ms: performance.now() - started }, false);
    }, timeoutMs);
    const onExit = (code, signal) => {
      const tail = child.stderrTail.trim().split('\n').slice(-3).join(' | ');
      finish(
        {
          outcome: 'crash',
          message: `worker died (exit ${code}, signal ${signal})${tail ? `: ${tail}` : ''}`,
          ms: performance.now() - started,
        },
        false,
      );
    };
    const onMessage = (m) => {
      if (m.type === 'result' && m.id === job.id) finish(m, m.outcome !== 'crash');
    };
    child.on('exit', onExit);
    child.on('message', onMessage);
    child.send({ type: 'case', id: job.id, geometry: job.geometry, options: job.options });
  });
}

/** Run every job on `jobs` worker processes; onResult(job, result) as each finishes. */
async function runAll(jobs, parallel, timeoutMs, onResult) {
  let next = 0;
  const lanes = Array.from({ length: Math.max(1, Math.min(parallel, jobs.length)) }, async () => {
    let child = null;
    try {
      while (next < jobs.length) {
        const job = jobs[next++];
        if (!job.geometry) {
          onResult(job, { outcome: 'crash', message: 'the generator made no valid domain (harness bug)', ms: 0 });
          continue;
        }
        if (!child) child = await spawnWorker();
        const { result, alive } = await runOn(child, job, timeoutMs);
        if (!alive) {
          child.kill('SIGKILL');
          child = null;
        }
        onResult(job, result);
      }
    } finally {
      if (child) child.kill('SIGKILL');
    }
  });
  await Promise.all(lanes);
}

function pad(s, n, right = false) {
  s = String(s);
  return right ? s.padEnd(n) : s.padStart(n);
}

function quantile(xs, q) {
  if (xs.length === 0) return 0;
  const s = [...xs].sort((a, b) => a - b);
  return s[Math.min(s.length - 1, Math.floor(q * s.length))];
}

/** The per-family table as text. */
export function formatTable(rows, key, title) {
  const groups = new Map();
  for (const r of rows) {
    const g = groups.get(r[key]) ?? [];
    g.push(r);
    groups.set(r[key], g);
  }
  const cols = ['cases', ...OUTCOMES, 'retried', 'warned', 'p50 ms', 'max ms'];
  const w = Math.max(title.length, ...[...groups.keys()].map((k) => k.length), 5) + 1;
  const lines = [pad(title, w, true) + cols.map((c) => pad(c, c.length < 6 ? 7 : c.length + 1)).join('')];
  const add = (name, g) => {
    const count = (o) => g.filter((r) => r.outcome === o).length;
    const ms = g.map((r) => r.ms);
    const cells = [
      g.length,
      ...OUTCOMES.map(count),
      g.filter((r) => r.retried > 0).length,
      g.filter((r) => r.warnings > 0).length,
      Math.round(quantile(ms, 0.5)),
      Math.round(Math.max(0, ...ms)),
    ];
    lines.push(pad(name, w, true) + cells.map((v, i) => pad(v, cols[i].length < 6 ? 7 : cols[i].length + 1)).join(''));
  };
  for (const [k, g] of [...groups].sort()) add(k, g);
  add('total', rows);
  return lines.join('\n');
}

function stageSummary(rows) {
  const out = [];
  for (const s of ['triangulation', 'field', 'singularities', 'layout', 'quads']) {
    const present = rows.filter((r) => r.stages && r.stages[s] && r.stages[s] !== 'absent');
    const ok = present.filter((r) => r.stages[s] === 'ok').length;
    const meshed = rows.filter((r) => r.stages).length;
    out.push(
      present.length === 0 ? `${s}: absent (not checked)` : `${s}: checked in ${present.length}/${meshed} meshed cases, passed ${ok}`,
    );
  }
  return out.join('\n  ');
}

function writeFailure(dir, c, r) {
  mkdirSync(dir, { recursive: true });
  const file = join(dir, `${c.id}.json`);
  const fuzz = {
    family: c.family,
    base: c.base,
    variant: c.variant,
    seed: c.seed,
    index: c.index,
    options: c.options,
    outcome: r.outcome,
    message: r.message,
  };
  writeFileSync(file, JSON.stringify({ ...c.geometry, fuzz }, null, 1) + '\n');
  return file;
}

export async function main(argv) {
  const args = parseArgs(argv);
  const started = performance.now();
  let cases;
  if (args.replay.length > 0) {
    cases = args.replay.map((file) => {
      const json = JSON.parse(readFileSync(file, 'utf8'));
      const fuzz = json.fuzz ?? {};
      return {
        id: basename(file, '.json'),
        file,
        family: fuzz.family ?? 'replay',
        base: fuzz.base ?? 'replay',
        variant: fuzz.variant ?? 'replay',
        seed: fuzz.seed,
        index: fuzz.index,
        geometry: json,
        options: fuzz.options ?? {},
      };
    });
  } else {
    const indices = args.cases.length > 0 ? args.cases : Array.from({ length: args.count }, (_, i) => i);
    cases = indices.map((i) => makeCase(args.seed, i, args.family));
    if (args.coarse) for (const c of cases) if (c.geometry) c.options = coarseOptions(c);
  }
  if (args.retries !== undefined) for (const c of cases) c.options = { ...c.options, retries: args.retries };
  const rows = [];
  await runAll(cases, args.jobs, args.timeout * 1000, (c, r) => {
    const row = {
      id: c.id,
      family: c.family,
      variant: c.variant,
      outcome: r.outcome,
      message: r.message ?? '',
      ms: r.ms ?? 0,
      warnings: r.warnings ?? 0,
      retried: r.retried ?? 0,
      stages: r.stages,
      stats: r.stats,
      options: c.options,
    };
    if (FAILING.has(r.outcome) && !c.file) row.file = relative(repo, writeFailure(args.out, c, r));
    if (c.file) row.file = c.file;
    rows.push(row);
    if (!args.quiet && (rows.length % 25 === 0 || rows.length === cases.length))
      process.stderr.write(`fuzz: ${rows.length}/${cases.length} cases\n`);
  });
  rows.sort((a, b) => (a.family === b.family ? (a.id < b.id ? -1 : 1) : a.family < b.family ? -1 : 1));
  const seconds = (performance.now() - started) / 1000;
  const text = [
    args.replay.length
      ? `crossquad fuzz: replay of ${cases.length} files, ${seconds.toFixed(1)} s`
      : `crossquad fuzz: ${cases.length} cases, seed ${args.seed}${args.coarse ? ', coarse sizes' : ''}, ${args.jobs} jobs, ${args.timeout} s per case, ${seconds.toFixed(1)} s`,
    `stages checked (independently of the mesher's report):\n  ${stageSummary(rows)}`,
    rows.some((r) => r.stages && r.stages.quads === 'ok')
      ? ''
      : '"valid-so-far" = every stage that exists passed its checks; the quad stage is not in the result yet, so no case is "valid" in the final sense.',
    '',
    formatTable(rows, 'family', 'family'),
    '',
    formatTable(rows, 'variant', 'variant'),
  ].join('\n');
  const failing = rows.filter((r) => FAILING.has(r.outcome));
  const failText = failing.map((r) => `  ${r.outcome.padEnd(14)} ${r.file ?? r.id}: ${r.message.slice(0, 300)}`).join('\n');
  const totals = Object.fromEntries(OUTCOMES.map((o) => [o, rows.filter((r) => r.outcome === o).length]));
  if (args.json !== undefined) {
    const json =
      JSON.stringify({ seed: args.seed, count: cases.length, coarse: args.coarse, seconds, totals, cases: rows }, null, 1) + '\n';
    if (args.json === '-') process.stdout.write(json);
    else writeFileSync(args.json, json);
  }
  if (args.json !== '-') {
    process.stdout.write(text + '\n');
    if (failing.length) process.stdout.write(`\nfailing cases (replay: node bench/fuzz/run.mjs --replay FILE):\n${failText}\n`);
  } else if (!args.quiet) process.stderr.write(text + '\n');
  return totals.crash + totals.hang + totals.invalid > 0 ? 1 : 0;
}

if (process.argv[1] && fileURLToPath(import.meta.url) === process.argv[1]) {
  main(process.argv.slice(2)).then(
    (code) => (process.exitCode = code),
    (e) => {
      process.stderr.write(`fuzz: ${e.message}\n`);
      process.exitCode = 2;
    },
  );
}
