#!/usr/bin/env node
// @ts-check
// `npm run bench:page` (issue 18, item 1): how long a visitor of the static demo waits
// for the first mesh on screen. A script, not a test: it prints times measured in one
// run, never a pass or fail.
//
// The demo is built as the static site it is published as (vite build), served by a
// plain static server, and opened in Debian's headless Chromium:
//   cold   a new browser context per load (empty HTTP cache), from the navigation's
//          start to the frame after the one that drew the default example's mesh
//          (window.crossquadDemo.firstDrawnMs), median of --runs;
//   again  the same page loaded once more in that context (files from the HTTP cache,
//          and whatever code cache Chromium keeps), median of --runs.
// Beside them, from the same loads: the first mesh as the page's own figure (from
// main.ts starting to the result, firstMeshMs) and the mesher's own total.
//
//   node bench/page_load.mjs [--runs N] [--json FILE]
import { mkdtempSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { build } from 'vite';

import { launchChromium } from '../tests/e2e/chromium.mjs';
import { serveStatic } from '../tests/e2e/static_server.mjs';
import { median } from './compare.mjs';
import { argValue } from './cli_args.mjs';

const repo = fileURLToPath(new URL('..', import.meta.url));
const runs = Number(argValue('--runs') ?? 5);
const jsonOut = argValue('--json') ?? join(repo, 'bench/results/page_load.json');

const dist = mkdtempSync(join(tmpdir(), 'crossquad-page-'));
await build({ configFile: join(repo, 'web/demo/vite.config.ts'), logLevel: 'error', build: { outDir: dist, emptyOutDir: true } });
const server = await serveStatic(dist);
const browser = await launchChromium();

/** One load of the page: its figures once the first mesh is on screen. */
async function load(/** @type {import('playwright-core').Page} */ page) {
  await page.goto(`${server.url}index.html`);
  await page.waitForFunction('window.crossquadDemo?.firstDrawnMs !== undefined', null, { timeout: 120_000, polling: 50 });
  return page.evaluate(() => {
    const d = /** @type {any} */ (window).crossquadDemo;
    return {
      drawnMs: d.firstDrawnMs,
      meshMs: d.firstMeshMs,
      pipelineMs: d.result.report.timingsMs.total,
      example: d.example,
      quads: d.result.report.quad.quads,
    };
  });
}

const cold = [];
const again = [];
try {
  for (let k = 0; k < runs; ++k) {
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 } });
    const page = await context.newPage();
    cold.push(await load(page));
    again.push(await load(page));
    await context.close();
  }
} finally {
  await browser.close();
  await server.close();
}
const summary = (/** @type {{drawnMs: number, meshMs: number, pipelineMs: number}[]} */ rows) => ({
  drawnMs: median(rows.map((r) => r.drawnMs)),
  meshMs: median(rows.map((r) => r.meshMs)),
  pipelineMs: median(rows.map((r) => r.pipelineMs)),
  drawnMinMs: Math.min(...rows.map((r) => r.drawnMs)),
  drawnMaxMs: Math.max(...rows.map((r) => r.drawnMs)),
});
const result = {
  measured: new Date().toISOString(),
  runs,
  example: cold[0]?.example,
  quads: cold[0]?.quads,
  cold: summary(cold),
  again: summary(again),
};
for (const [name, s] of [
  ['cold', result.cold],
  ['again', result.again],
]) {
  console.log(
    `${String(name).padEnd(6)} ${result.example} (${result.quads} quads): first mesh on screen ${s.drawnMs} ms after navigation ` +
      `(${s.drawnMinMs} to ${s.drawnMaxMs}); the page's first mesh ${s.meshMs} ms after main.ts started, the pipeline ${s.pipelineMs.toFixed(0)} ms`,
  );
}
writeFileSync(jsonOut, JSON.stringify(result, null, 1) + '\n');
console.log(`wrote ${jsonOut}`);
