// Browser tests: the demo page and a Web Worker, in Debian's Chromium driven by
// playwright-core, against the Vite dev server on localhost. Prints a screenshot path
// and a closing "N passed, N failed" line; exits non-zero on any failure.
import { existsSync, mkdirSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { chromium } from 'playwright-core';
import { createServer } from 'vite';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const outDir = `${repo}build-e2e`;
mkdirSync(outDir, { recursive: true });

// Debian's binary directly avoids the wrapper's extra flags (TOOLCHAIN.md P10).
const executablePath = ['/usr/lib/chromium/chromium', '/usr/bin/chromium'].find((p) => existsSync(p));
if (!executablePath) throw new Error('Chromium not found: run scripts/setup.sh (apt-get install chromium)');

const server = await createServer({
  configFile: `${repo}web/demo/vite.config.ts`,
  server: { host: '127.0.0.1', port: 0 },
  logLevel: 'error',
});
await server.listen();
const base = server.resolvedUrls.local[0];

const browser = await chromium.launch({
  executablePath,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-background-networking',
    '--disable-component-update', '--disable-sync', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'],
});

const results = [];
async function test(name, body) {
  const page = await browser.newPage({ viewport: { width: 1100, height: 700 } });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  try {
    await body(page, errors);
    results.push({ name, ok: true });
    console.log(`  ok   ${name}`);
  } catch (error) {
    results.push({ name, ok: false });
    console.log(`  FAIL ${name}: ${error instanceof Error ? error.message : error}${errors.length ? `\n       page errors: ${errors.join(' | ')}` : ''}`);
  } finally {
    await page.close();
  }
}

function assert(condition, message) {
  if (!condition) throw new Error(message);
}

await test('demo page meshes the default example and draws it with three.js', async (page, errors) => {
  await page.goto(base);
  await page.waitForFunction(() => window.crossquadDemo && window.crossquadDemo.state !== 'loading', null, { timeout: 60000 });
  const demo = await page.evaluate(() => ({
    state: window.crossquadDemo.state,
    example: window.crossquadDemo.example,
    error: window.crossquadDemo.error,
    report: window.crossquadDemo.result?.report,
  }));
  assert(demo.state === 'ready', `demo state ${demo.state}: ${demo.error}`);
  assert(demo.example === 'plate_with_hole', `default example is ${demo.example}`);
  assert(demo.report.triangulation.triangles > 1000, `only ${demo.report.triangulation.triangles} triangles`);
  assert(demo.report.triangulation.minAngleDeg >= 20, `min angle ${demo.report.triangulation.minAngleDeg}`);
  await page.screenshot({ path: `${outDir}/demo.png` });
  // Count pixels of the domain fill colour (#cfe2f3) and of near-black boundary in the canvas.
  const pixels = await page.evaluate(() => {
    const canvas = document.querySelector('#view canvas');
    const gl = canvas.getContext('webgl2');
    const w = gl.drawingBufferWidth, h = gl.drawingBufferHeight;
    const data = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, data);
    let fill = 0, dark = 0, white = 0;
    for (let i = 0; i < data.length; i += 4) {
      const [r, g, b] = [data[i], data[i + 1], data[i + 2]];
      if (Math.abs(r - 0xcf) < 12 && Math.abs(g - 0xe2) < 12 && Math.abs(b - 0xf3) < 12) fill++;
      else if (r < 60 && g < 60 && b < 60) dark++;
      else if (r > 250 && g > 250 && b > 250) white++;
    }
    return { fill, dark, white, total: w * h };
  });
  assert(pixels.fill > 0.1 * pixels.total, `domain fill covers only ${pixels.fill} of ${pixels.total} pixels`);
  assert(pixels.dark > 500, `boundary lines: only ${pixels.dark} dark pixels`);
  assert(pixels.white > 0.05 * pixels.total, `hole and margin: only ${pixels.white} white pixels`);
  assert(errors.length === 0, `page errors: ${errors.join(' | ')}`);
});

await test('demo page shows a clear error for a bad size and recovers', async (page) => {
  await page.goto(`${base}?example=disk`);
  await page.waitForFunction(() => window.crossquadDemo && window.crossquadDemo.state === 'ready', null, { timeout: 60000 });
  await page.fill('#size', '1e-9');
  await page.dispatchEvent('#size', 'change');
  await page.waitForFunction(() => window.crossquadDemo.state === 'error');
  const text = await page.textContent('#status');
  assert(/backgroundSize/.test(text), `status says "${text}"`);
  await page.fill('#size', '');
  await page.dispatchEvent('#size', 'change');
  await page.waitForFunction(() => window.crossquadDemo.state === 'ready');
});

await test('the WebAssembly core runs the pipeline in a module Web Worker', async (page) => {
  await page.goto(`${base}checks/worker.html`);
  await page.waitForFunction(() => window.workerResult !== undefined, null, { timeout: 60000 });
  const r = await page.evaluate(() => window.workerResult);
  assert(r.ok, `worker failed: ${r.error}`);
  assert(r.triangles > 1000, `worker triangulation has ${r.triangles} triangles`);
});

await browser.close();
await server.close();
const passed = results.filter((r) => r.ok).length;
const failed = results.length - passed;
console.log(`screenshot: ${outDir}/demo.png`);
console.log(`browser: ${passed} passed, ${failed} failed`);
process.exitCode = failed === 0 ? 0 : 1;
