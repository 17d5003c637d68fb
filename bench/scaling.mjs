#!/usr/bin/env node
// @ts-check
// Scaling of the quad stage (issue 7): at a FIXED background triangulation, field
// and partition (one PipelineRun: triangulate, field, singularities, layout run
// once), the quad stage alone is rerun for target sizes giving about 1e3 .. 1e6
// quads; time and quad count per size, and the fitted growth exponent
// (time ~ quads^a, least squares in log-log). Then the whole pipeline for background
// triangulations of about 1e4 .. 1e6 triangles (--full).
// Writes bench/results/scaling.json (with --no-symmetry: scaling_whole.json, the
// mirror-symmetric example meshed whole instead of on its half).
//
//   node bench/scaling.mjs [--example rect_two_quarter_circles_sym] [--max 1e6] [--full] [--no-symmetry]
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { createMesher, parseGeometry } from '../dist/lib/index.js';
import { argValue } from './cli_args.mjs';

const repo = fileURLToPath(new URL('..', import.meta.url));
const args = process.argv.slice(2);
const example = argValue('--example') ?? 'rect_two_quarter_circles_sym';
const maxQuads = Number(argValue('--max') ?? 1e6);
const full = args.includes('--full');
const symmetry = !args.includes('--no-symmetry');
const outFile = symmetry ? 'bench/results/scaling.json' : 'bench/results/scaling_whole.json';

/** @param {number[][]} pts [x, y] */
export function fitExponent(pts) {
  const xs = pts.map((p) => Math.log(p[0])),
    ys = pts.map((p) => Math.log(p[1]));
  const n = xs.length,
    mx = xs.reduce((a, b) => a + b, 0) / n,
    my = ys.reduce((a, b) => a + b, 0) / n;
  let sxy = 0,
    sxx = 0;
  for (let k = 0; k < n; ++k) {
    sxy += (xs[k] - mx) * (ys[k] - my);
    sxx += (xs[k] - mx) ** 2;
  }
  return sxy / sxx;
}

const text = readFileSync(join(repo, 'examples', `${example}.json`), 'utf8');
const geometry = parseGeometry(JSON.parse(text));
const mesher = await createMesher();

// Area of the domains from the default-size quad mesh, to aim at the quad counts.
const probe = mesher.mesh(text, { symmetry });
let area = 0;
{
  const p = probe.quads.positions,
    v = probe.quads.quads;
  for (let k = 0; k < v.length / 4; ++k)
    for (let j = 0; j < 4; ++j) {
      const a = v[4 * k + j],
        b = v[4 * k + ((j + 1) % 4)];
      area += 0.5 * (p[2 * a] * p[2 * b + 1] - p[2 * b] * p[2 * a + 1]);
    }
}

const quadStage = [];
const run = mesher.start(text, { symmetry });
try {
  const t0 = performance.now();
  run.triangulate();
  run.solveField({});
  run.findSingularities();
  run.partition();
  const setupMs = performance.now() - t0;
  console.log(
    `${example}: background ${run.triangulation?.triangles.length / 3} triangles, ${run.layout?.blocks.length} blocks; triangulation + field + layout once: ${setupMs.toFixed(0)} ms`,
  );
  for (let target = 1e3; target <= maxQuads * 1.01; target *= Math.sqrt(10)) {
    const size = Math.sqrt(area / target);
    // @ts-ignore: the size of the quad stage only; everything before is kept
    run.options = { ...run.options, size };
    const times = [];
    let quads = 0;
    const repeat = target < 2e5 ? 3 : 1;
    for (let k = 0; k < repeat; ++k) {
      const t = performance.now();
      const q = run.meshBlocks();
      times.push(performance.now() - t);
      quads = q.quads.length / 4;
    }
    const ms = Math.min(...times);
    quadStage.push({
      size,
      quads,
      ms,
      blocks: run.layout?.blocks.length,
      sjMin: run.quads?.quality.scaledJacobian.min,
      sjMean: run.quads?.quality.scaledJacobian.mean,
    });
    console.log(`  size ${size.toPrecision(4)}: ${quads} quads in ${ms.toFixed(1)} ms (${((1e3 * ms) / quads).toFixed(2)} us/quad)`);
  }
} finally {
  run.dispose();
}
const quadExponent = fitExponent(quadStage.filter((r) => r.quads >= 1e4).map((r) => [r.quads, r.ms]));
console.log(`quad stage at a fixed partition: time ~ quads^${quadExponent.toFixed(2)} (fit over >= 1e4 quads)`);

const pipeline = [];
if (full) {
  for (const triangles of [1e4, 1e5, 1e6]) {
    const backgroundSize = Math.sqrt((2.3 * area) / triangles);
    const t = performance.now();
    try {
      const r = mesher.mesh(text, { backgroundSize, size: Math.max(backgroundSize, geometry.diagonal / 50), symmetry });
      const ms = performance.now() - t;
      pipeline.push({
        backgroundSize,
        triangles: r.triangulation.triangles.length / 3,
        quads: r.report.quad.quads,
        ms,
        timingsMs: r.report.timingsMs,
      });
      console.log(`  whole pipeline, background ${r.triangulation.triangles.length / 3} triangles: ${ms.toFixed(0)} ms`);
    } catch (e) {
      pipeline.push({ backgroundSize, error: /** @type {Error} */ (e).message });
      console.log(`  whole pipeline, background size ${backgroundSize}: failed: ${/** @type {Error} */ (e).message.split('\n')[0]}`);
    }
  }
}
const pipelineExponent =
  pipeline.filter((r) => !('error' in r)).length >= 2
    ? fitExponent(pipeline.filter((r) => !('error' in r)).map((r) => [r.triangles, r.ms]))
    : undefined;
if (pipelineExponent !== undefined) console.log(`whole pipeline: time ~ triangles^${pipelineExponent.toFixed(2)}`);
mkdirSync(join(repo, 'bench/results'), { recursive: true });
writeFileSync(
  join(repo, outFile),
  JSON.stringify({ example, symmetry, date: new Date().toISOString(), quadStage, quadExponent, pipeline, pipelineExponent }, null, 1) +
    '\n',
);
console.log(`wrote ${outFile}`);
