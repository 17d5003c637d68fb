// Browser tests: the demo page and the Web Worker mesher, in Debian's Chromium driven
// by playwright-core, against the Vite dev server on localhost, and the static build
// (vite build) served by a plain static file server. Saves screenshots into
// build-e2e/ (and docs/demo.png with --screenshots), prints a closing
// "browser: N passed, N failed" line and exits non-zero on any failure.
// Usage: node tests/e2e/run.mjs [--screenshots] [--only=substring]
import { existsSync, mkdirSync, readFileSync, copyFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { build, createServer } from 'vite';

import { launchChromium } from './chromium.mjs';
import { serveStatic } from './static_server.mjs';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const outDir = `${repo}build-e2e`;
mkdirSync(outDir, { recursive: true });
const updateDocs = process.argv.includes('--screenshots');
const only = process.argv.find((a) => a.startsWith('--only='))?.slice(7);

const server = await createServer({
  configFile: `${repo}web/demo/vite.config.ts`,
  server: { host: '127.0.0.1', port: 0 },
  logLevel: 'error',
});
await server.listen();
const base = server.resolvedUrls.local[0];

const browser = await launchChromium();

const results = [];
async function test(name, body, viewport = { width: 1280, height: 800 }) {
  if (only && !name.includes(only)) return;
  const page = await browser.newPage({ viewport, acceptDownloads: true });
  const errors = [];
  page.on('pageerror', (e) => errors.push(e.message));
  page.on('console', (m) => {
    if (m.type() === 'error') errors.push(m.text());
  });
  const started = Date.now();
  try {
    await body(page, errors);
    results.push({ name, ok: true });
    console.log(`  ok   ${name} (${((Date.now() - started) / 1000).toFixed(1)} s)`);
  } catch (error) {
    results.push({ name, ok: false });
    await page.screenshot({ path: `${outDir}/failed-${results.length}.png` }).catch(() => {});
    console.log(
      `  FAIL ${name}: ${error instanceof Error ? error.message : error}${errors.length ? `\n       page errors: ${errors.join(' | ')}` : ''}`,
    );
  } finally {
    await page.close();
  }
}

function assert(condition, message) {
  if (!condition) throw new Error(message);
}

const READY_TIMEOUT = 90000;

/** Waits until the demo has finished a run (not busy) and returns its state. */
async function settled(page, predicate = 'true') {
  await page.waitForFunction(
    `window.crossquadDemo && window.crossquadDemo.state !== 'loading' && !window.crossquadDemo.busy && (${predicate})`,
    null,
    { timeout: READY_TIMEOUT },
  );
  return page.evaluate(() => {
    const d = window.crossquadDemo;
    return {
      state: d.state,
      example: d.example,
      error: d.error,
      report: d.result?.report,
      runs: { ...d.runs },
      workersStarted: d.workersStarted,
      firstMeshMs: d.firstMeshMs,
      domains: d.result?.geometry.domains.map((x) => ({ id: x.id, loops: x.loops.length })),
    };
  });
}

/** Counts canvas pixels by class: domain fill (#cfe2f3), near-black, white, and a given colour. */
async function pixelCounts(page, extra = []) {
  // Two frames so the batched render has happened.
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
  return page.evaluate((extra) => {
    const canvas = document.querySelector('#view canvas');
    const gl = canvas.getContext('webgl2');
    const w = gl.drawingBufferWidth,
      h = gl.drawingBufferHeight;
    const data = new Uint8Array(w * h * 4);
    gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, data);
    const near = (i, [r, g, b], tol = 14) =>
      Math.abs(data[i] - r) < tol && Math.abs(data[i + 1] - g) < tol && Math.abs(data[i + 2] - b) < tol;
    const out = { fill: 0, dark: 0, white: 0, teal: 0, total: w * h, extra: extra.map(() => 0) };
    for (let i = 0; i < data.length; i += 4) {
      if (data[i + 1] - data[i] > 40 && data[i + 2] - data[i] > 40 && data[i] < 150) out.teal++;
      if (near(i, [0xcf, 0xe2, 0xf3], 12)) out.fill++;
      else if (data[i] < 70 && data[i + 1] < 70 && data[i + 2] < 70) out.dark++;
      else if (data[i] > 250 && data[i + 1] > 250 && data[i + 2] > 250) out.white++;
      extra.forEach((c, k) => near(i, c, 40) && out.extra[k]++);
    }
    return out;
  }, extra);
}

async function toggleLayer(page, name, on) {
  await page.setChecked(`#layer-${name}`, on);
}

/** The background stage on its own: triangles, edges and the field, no quads on top. */
async function showBackgroundStage(page) {
  for (const [name, on] of Object.entries({
    quads: false,
    quadEdges: false,
    triangles: true,
    triangleEdges: true,
    crosses: true,
    singularities: true,
  }))
    await toggleLayer(page, name, on);
}

// ---------------------------------------------------------------------------
await test('demo page meshes the default example and draws it with three.js', async (page, errors) => {
  await page.goto(base);
  const demo = await settled(page);
  assert(demo.state === 'ready', `demo state ${demo.state}: ${demo.error}`);
  assert(demo.example === 'plate_with_hole', `default example is ${demo.example}`);
  assert(demo.report.triangulation.triangles > 1000, `only ${demo.report.triangulation.triangles} triangles`);
  assert(demo.report.triangulation.minAngleDeg >= 20, `min angle ${demo.report.triangulation.minAngleDeg}`);
  assert(demo.report.singularities && demo.report.singularities.valence5 >= 1, 'no singularities found for the plate with a hole');
  await page.screenshot({ path: `${outDir}/demo.png` });
  const quads = await page.evaluate(() => !!window.crossquadDemo.result.quads);
  if (quads) {
    // Good quads (scaled Jacobian near 1) are blue-green in the colour map.
    const q = await pixelCounts(page);
    assert(q.teal > 0.05 * q.total, `quad layer: only ${q.teal} blue-green (good Jacobian) pixels of ${q.total}`);
    assert(q.fill < 0.01 * q.total, `the quads do not cover the triangles: ${q.fill} fill pixels`);
  }
  await showBackgroundStage(page);
  const pixels = await pixelCounts(page);
  assert(pixels.fill > 0.08 * pixels.total, `domain fill covers only ${pixels.fill} of ${pixels.total} pixels`);
  assert(pixels.dark > 2000, `boundary lines and crosses: only ${pixels.dark} dark pixels`);
  assert(pixels.white > 0.05 * pixels.total, `hole and margin: only ${pixels.white} white pixels`);
  const legend = await page.textContent('#legend');
  assert(/valence 3/.test(legend) && /valence 5/.test(legend), `legend: "${legend}"`);
  const figures = await page.textContent('#figures');
  assert(/triangles/.test(figures) && /valence 3 \/ 5/.test(figures), 'report figures panel is missing figures');
  console.log(`       first mesh ${demo.firstMeshMs} ms after page start; ${demo.report.triangulation.triangles} triangles`);
  assert(errors.length === 0, `page errors: ${errors.join(' | ')}`);
});

await test('layers switch on and off (pixels change)', async (page) => {
  await page.goto(base);
  await settled(page, "window.crossquadDemo.state === 'ready'");
  await showBackgroundStage(page);
  const cross = [0x26, 0x32, 0x38];
  const all = await pixelCounts(page, [cross]);
  await toggleLayer(page, 'triangles', false);
  const noFill = await pixelCounts(page);
  assert(noFill.fill < 0.1 * all.fill, `fill pixels ${all.fill} -> ${noFill.fill} with the triangle layer off`);
  await toggleLayer(page, 'triangles', true);
  const back = await pixelCounts(page);
  assert(Math.abs(back.fill - all.fill) < 0.02 * all.fill, `fill pixels not restored: ${all.fill} vs ${back.fill}`);
  await toggleLayer(page, 'crosses', false);
  await toggleLayer(page, 'triangleEdges', false);
  const noCross = await pixelCounts(page, [cross]);
  assert(noCross.dark < 0.6 * all.dark, `dark pixels ${all.dark} -> ${noCross.dark} without crosses and edges`);
  await toggleLayer(page, 'singularities', false);
  const blue = [0x1f, 0x5f, 0xd6];
  const withSing = await (async () => {
    await toggleLayer(page, 'singularities', true);
    return pixelCounts(page, [blue]);
  })();
  await toggleLayer(page, 'singularities', false);
  const withoutSing = await pixelCounts(page, [blue]);
  assert(
    withSing.extra[0] > withoutSing.extra[0] + 50,
    `valence-5 blue pixels ${withSing.extra[0]} vs ${withoutSing.extra[0]} without the layer`,
  );
});

await test('a preset switch meshes the new geometry', async (page) => {
  await page.goto(base);
  const first = await settled(page, "window.crossquadDemo.state === 'ready'");
  await page.selectOption('#example', 'l_shape');
  const demo = await settled(
    page,
    "window.crossquadDemo.example === 'l_shape' && window.crossquadDemo.result && window.crossquadDemo.result.geometry.name === 'l_shape'",
  );
  assert(demo.state === 'ready', `state ${demo.state}: ${demo.error}`);
  assert(demo.report.input.concaveCorners === 1, `l_shape has ${demo.report.input.concaveCorners} concave corners`);
  assert(demo.report.triangulation.triangles !== first.report.triangulation.triangles, 'the triangulation did not change');
  await showBackgroundStage(page);
  const pixels = await pixelCounts(page);
  assert(pixels.fill > 0.05 * pixels.total, `l_shape fill: ${pixels.fill} pixels`);
});

// Issue 19 item 1: the walkthrough. Every section (data-section) draws into its own
// canvas, and its control changes what it shows; the controls have labels and work
// from the keyboard.
await test(
  'the walkthrough: every section draws and reacts to its control',
  async (page, errors) => {
    await page.goto(`${base}learn.html`);
    const ready = "window.crossquadLearn && window.crossquadLearn.state === 'ready' && !window.crossquadLearn.busy";
    await page.waitForFunction(`${ready} && (window.crossquadLearn.drawn['2.4'] ?? 0) > 0`, null, { timeout: READY_TIMEOUT });
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    /** Non-white pixels of a section's first canvas (WebGL or 2D). */
    const ink = (section) =>
      page.evaluate((section) => {
        const canvas = document.querySelector(`section[data-section="${section}"] canvas`);
        let data;
        const gl = canvas.getContext('webgl2');
        if (gl) {
          data = new Uint8Array(gl.drawingBufferWidth * gl.drawingBufferHeight * 4);
          gl.readPixels(0, 0, gl.drawingBufferWidth, gl.drawingBufferHeight, gl.RGBA, gl.UNSIGNED_BYTE, data);
        } else data = canvas.getContext('2d').getImageData(0, 0, canvas.width, canvas.height).data;
        let n = 0,
          sum = 0;
        for (let i = 0; i < data.length; i += 4) {
          const white = data[i] > 245 && data[i + 1] > 245 && data[i + 2] > 245;
          const clear = data[i + 3] === 0;
          if (!white && !clear) ++n;
          sum = (sum * 31 + data[i] * 7 + data[i + 1] * 3 + data[i + 2]) % 1000000007;
        }
        return { n, hash: sum, total: data.length / 4 };
      }, section);
    const sections = await page.evaluate(() => [...document.querySelectorAll('section[data-section]')].map((s) => s.dataset.section));
    assert(sections.join(' ') === '1.2 2.2 2.3 2.4 3.1 3.2 3.3 4 quality', `sections: ${sections.join(' ')}`);
    for (const s of sections) {
      const p = await ink(s);
      assert(p.n > 0.02 * p.total, `section ${s} draws ${p.n} of ${p.total} pixels`);
    }
    // Every control of a section has a label.
    const unlabelled = await page.evaluate(() =>
      [...document.querySelectorAll('input, select')]
        .filter((c) => !c.id || !document.querySelector(`label[for="${c.id}"]`))
        .map((c) => c.id || c.outerHTML),
    );
    assert(unlabelled.length === 0, `controls without a label: ${unlabelled.join(', ')}`);
    // 2.2 from the keyboard: the cross turns.
    const before22 = await ink('2.2');
    await page.focus('#theta');
    for (let i = 0; i < 10; ++i) await page.keyboard.press('ArrowRight');
    const after22 = await ink('2.2');
    assert(after22.hash !== before22.hash, 'the cross did not turn with the keyboard');
    // 2.4: another iteration shows another field.
    const before24 = await ink('2.4');
    await page.focus('#iteration');
    await page.keyboard.press('Home');
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const after24 = await ink('2.4');
    const iterationText = await page.textContent('#iteration-value');
    assert(after24.hash !== before24.hash && /^0 of/.test(iterationText), `iteration 0 not shown (${iterationText})`);
    // 3.1 and 3.2: clicks in the views.
    for (const [id, check] of [
      ['#view-singularities', 'window.crossquadLearn.clickedTriangle !== undefined'],
      ['#view-separatrices', 'window.crossquadLearn.tracedLines >= 4'],
    ]) {
      await page.locator(id).scrollIntoViewIfNeeded();
      const box = await page.locator(id).boundingBox();
      await page.mouse.click(box.x + box.width * 0.3, box.y + box.height * 0.7);
      await page.waitForFunction(check, null, { timeout: READY_TIMEOUT });
    }
    // 4: a larger quad size gives fewer quads, every section drawn again.
    const quadsBefore = await page.evaluate(() => window.crossquadLearn.result.report.quad.quads);
    await page.focus('#quad-scale');
    await page.keyboard.press('End');
    await page.waitForFunction(`${ready} && window.crossquadLearn.result.report.quad.quads < ${quadsBefore}`, null, {
      timeout: READY_TIMEOUT,
    });
    const quadsAfter = await page.evaluate(() => window.crossquadLearn.result.report.quad.quads);
    // 4: a curve's count fixed from the keyboard: kept, and the change spreads to other edges.
    await page.selectOption('#count-curve', 'hole');
    await page.focus('#count-segments');
    await page.keyboard.type('12');
    await page.keyboard.press('Enter');
    await page.waitForFunction(`${ready} && !window.crossquadLearn.countBusy && window.crossquadLearn.fixedCount?.segments === 12`, null, {
      timeout: READY_TIMEOUT,
    });
    const fixed = await page.evaluate(() => ({ ...window.crossquadLearn.fixedCount, changed: window.crossquadLearn.changedEdges }));
    assert(fixed.meshed === 12, `the hole asked for 12 segments has ${fixed.meshed}`);
    assert(fixed.changed > 1, `only ${fixed.changed} layout edges changed with the hole's count`);
    assert(errors.length === 0, `page errors: ${errors.join(' | ')}`);
    console.log(
      `       walkthrough: ${sections.length} sections drawn; quads ${quadsBefore} -> ${quadsAfter} at 2 x the quad size; the hole fixed at 12 segments changed ${fixed.changed} layout edges`,
    );
  },
  { width: 1200, height: 900 },
);

// Issue 19 item 2: a teacher's link. The geometry and the options go into the address;
// opening it restores both; a damaged link says so and the page still meshes.
await test('a shared link restores the geometry and the options; a damaged one is reported', async (page, errors) => {
  await page.goto(base);
  await settled(page, "window.crossquadDemo.state === 'ready'");
  await page.selectOption('#example', 'l_shape');
  await settled(page, "window.crossquadDemo.result && window.crossquadDemo.result.geometry.name === 'l_shape'");
  await page.fill('#quad-size', '0.15');
  await page.dispatchEvent('#quad-size', 'change');
  const before = await settled(page, 'window.crossquadDemo.result && window.crossquadDemo.result.options.size === 0.15');
  await page.click('#share-link');
  await page.waitForFunction('window.crossquadDemo.shareUrl !== undefined', null, { timeout: READY_TIMEOUT });
  const url = await page.evaluate(() => window.crossquadDemo.shareUrl);
  assert(url.includes('#s='), `link ${url}`);
  const other = await browser.newPage({ viewport: { width: 1280, height: 800 } });
  try {
    await other.goto(url);
    const after = await settled(other, "window.crossquadDemo.state === 'ready' && window.crossquadDemo.result !== undefined");
    assert(after.example === 'shared link', `example ${after.example}`);
    assert((await other.inputValue('#quad-size')) === '0.15', 'the quad size did not come back');
    assert(
      after.report.quad.quads === before.report.quad.quads &&
        after.report.triangulation.triangles === before.report.triangulation.triangles,
      `restored ${after.report.quad.quads} quads / ${after.report.triangulation.triangles} triangles, shared ${before.report.quad.quads} / ${before.report.triangulation.triangles}`,
    );
    // A query makes it a new document (a fragment change alone would not reload).
    await other.goto(`${base}?damaged#s=${url.split('#s=')[1].slice(0, 40)}`);
    const broken = await settled(other, "window.crossquadDemo.state === 'ready'");
    const shareError = await other.evaluate(() => window.crossquadDemo.shareError);
    assert(/^shared link: /.test(shareError ?? ''), `no message for a damaged link: ${shareError}`);
    assert(broken.report.quad.quads > 0, 'the page did not mesh after a damaged link');
  } finally {
    await other.close();
  }
  assert(errors.length === 0, `page errors: ${errors.join(' | ')}`);
  console.log(`       link of ${url.length} characters; ${before.report.quad.quads} quads restored`);
});

// Issue 20 item 6: a curve's segment count and grading from the demo's curve control.
await test("the curve control fixes a curve's segment count and grading", async (page, errors) => {
  await page.goto(base);
  await settled(page, "window.crossquadDemo.state === 'ready' && window.crossquadDemo.result !== undefined");
  await page.selectOption('#curve-pick', 'hole');
  await page.fill('#curve-segments', '12');
  await page.dispatchEvent('#curve-segments', 'change');
  const holeEdges = `(() => { const r = window.crossquadDemo.result; if (!r) return -1; const c = r.geometry.curves.findIndex((x) => x.id === 'hole'); return r.quads.curveEdgeCurve.filter((k) => k === c).length; })()`;
  await settled(page, `${holeEdges} === 12`);
  await page.selectOption('#curve-pick', 'bottom');
  await page.fill('#curve-grading', '1.1');
  await page.dispatchEvent('#curve-grading', 'change');
  const graded = await settled(page, "window.crossquadDemo.geometry.curves.find((c) => c.id === 'bottom').grading === 1.1");
  assert(graded.state === 'ready', `the graded run: ${graded.error}`);
  const kept = await page.evaluate(holeEdges);
  assert(kept === 12, `the hole lost its 12 segments (${kept}) when the bottom was graded`);
  assert(errors.length === 0, `page errors: ${errors.join(' | ')}`);
  console.log(`       curve control: the hole at 12 segments, the bottom graded 1.1, ${graded.report.quad.quads} quads`);
});

// Issue 20 item 6: a size field and a boundary layer from the demo's wall control.
await test('the wall control adds a size field near a curve and a boundary layer on its loop', async (page, errors) => {
  await page.goto(base);
  const plain = await settled(page, "window.crossquadDemo.state === 'ready' && window.crossquadDemo.result !== undefined");
  await page.selectOption('#curve-pick', 'hole');
  await page.check('#wall-fine');
  await page.dispatchEvent('#wall-fine', 'change');
  const fine = await settled(page, "window.crossquadDemo.state === 'ready' && window.crossquadDemo.geometry.sizeField !== undefined");
  assert(
    fine.report.quad.quads > plain.report.quad.quads,
    `a size field at the hole: ${fine.report.quad.quads} quads, ${plain.report.quad.quads} without`,
  );
  await page.check('#wall-layers');
  await page.dispatchEvent('#wall-layers', 'change');
  const layered = await settled(
    page,
    "window.crossquadDemo.state === 'ready' && window.crossquadDemo.result?.report.boundaryLayers !== undefined",
  );
  const bl = layered.report.boundaryLayers[0];
  assert(bl.curves.includes('hole') && bl.quads > 0, `boundary layer: ${JSON.stringify(bl)}`);
  assert(layered.report.quad.inverted === 0 && layered.report.quad.conforming, 'the layered mesh is not valid');
  const first = await page.evaluate(() => Number(document.querySelector('#wall-first-height').value));
  assert(Math.abs(bl.firstHeightAchieved.min / first - 1) < 0.02, `first height ${bl.firstHeightAchieved.min} for ${first}`);
  assert(errors.length === 0, `page errors: ${errors.join(' | ')}`);
  console.log(
    `       wall control: ${fine.report.quad.quads} quads with the size field, ${layered.report.quad.quads} with ${bl.layers} layers (${bl.quads} in the strip)`,
  );
});

await test('a sketch drawn by clicking meshes, and a loop drawn inside it becomes a hole', async (page) => {
  await page.goto(base);
  await settled(page, "window.crossquadDemo.state === 'ready'");
  await page.click('#new-sketch');
  await page.waitForFunction(() => window.crossquadDemo.state === 'error' && /nothing to mesh/.test(window.crossquadDemo.error));
  const at = (x, y) => page.evaluate(([x, y]) => window.crossquadDemo.clientOf(x, y), [x, y]);
  for (const [x, y] of [
    [-0.8, -0.7],
    [0.8, -0.7],
    [0.9, 0.6],
    [-0.6, 0.8],
  ]) {
    const p = await at(x, y);
    await page.mouse.click(p.clientX, p.clientY);
  }
  const p0 = await at(-0.8, -0.7);
  await page.mouse.click(p0.clientX, p0.clientY); // clicking the first point closes the loop
  let demo = await settled(page, "window.crossquadDemo.state === 'ready' && window.crossquadDemo.result.geometry.domains.length === 1");
  assert(demo.report.triangulation.triangles > 200, `sketch mesh has ${demo.report.triangulation.triangles} triangles`);
  await showBackgroundStage(page);
  const pixels = await pixelCounts(page);
  assert(pixels.fill > 0.05 * pixels.total, `sketch fill: ${pixels.fill} pixels`);
  // A quadrilateral inside: a hole of the first domain (Enter closes).
  for (const [x, y] of [
    [-0.25, -0.25],
    [0.25, -0.25],
    [0.25, 0.25],
    [-0.25, 0.25],
  ]) {
    const p = await at(x, y);
    await page.mouse.click(p.clientX, p.clientY);
  }
  await page.keyboard.press('Enter');
  demo = await settled(page, 'window.crossquadDemo.result.geometry.domains[0].loops.length === 2');
  assert(demo.state === 'ready', `with a hole: ${demo.state}: ${demo.error}`);
  // Fill the hole: a second domain with an interface.
  await page.click('#loops button:has-text("fill")');
  demo = await settled(page, 'window.crossquadDemo.result.geometry.domains.length === 2');
  assert(demo.state === 'ready', `filled hole: ${demo.state}: ${demo.error}`);
  assert(demo.report.triangulation.interfaceEdges > 0, 'no interface edges after filling the hole');
  await page.screenshot({ path: `${outDir}/demo-sketch.png` });
});

await test('dragging a vertex re-meshes (live, in the worker)', async (page) => {
  await page.goto(`${base}?example=unit_square`);
  const before = await settled(page, "window.crossquadDemo.state === 'ready'");
  const corner = await page.evaluate(() => {
    const g = window.crossquadDemo.geometry;
    return g.curves.find((c) => c.points)?.points[0];
  });
  assert(Array.isArray(corner), 'no draggable vertex in unit_square');
  const from = await page.evaluate(([x, y]) => window.crossquadDemo.clientOf(x, y), corner);
  await page.mouse.move(from.clientX, from.clientY);
  await page.mouse.down();
  for (let k = 1; k <= 10; ++k) {
    await page.mouse.move(from.clientX - 6 * k, from.clientY + 4 * k);
    await page.waitForTimeout(40);
  }
  await page.mouse.up();
  const after = await settled(page, `window.crossquadDemo.runs.finished > ${before.runs.finished}`);
  assert(after.state === 'ready', `after the drag: ${after.state}: ${after.error}`);
  const moved = await page.evaluate(() => window.crossquadDemo.geometry.curves.find((c) => c.points).points[0]);
  assert(Math.hypot(moved[0] - corner[0], moved[1] - corner[1]) > 1e-3, `vertex did not move: ${moved}`);
  const bbox = await page.evaluate(() => {
    const p = window.crossquadDemo.result.triangulation.positions;
    let minX = Infinity,
      maxY = -Infinity;
    for (let i = 0; i < p.length; i += 2) {
      minX = Math.min(minX, p[i]);
      maxY = Math.max(maxY, p[i + 1]);
    }
    return { minX, maxY };
  });
  assert(
    Math.abs(bbox.minX - Math.min(moved[0], 0)) < 1e-6 || bbox.minX < 0 || moved[0] > 0,
    `mesh does not follow the vertex: ${JSON.stringify(bbox)} vs ${moved}`,
  );
  assert(after.report.triangulation.triangles !== before.report.triangulation.triangles || bbox.minX !== 0, 'the mesh did not change');
  console.log(`       runs: ${JSON.stringify(after.runs)}`);
});

await test('a new request cancels a stale run (the worker is replaced)', async (page) => {
  await page.goto(base);
  const before = await settled(page, "window.crossquadDemo.state === 'ready'");
  await page.fill('#size', '0.004'); // a fine background: seconds of work
  await page.dispatchEvent('#size', 'change');
  await page.waitForFunction(() => window.crossquadDemo.busy);
  await page.waitForTimeout(200);
  await page.fill('#size', '');
  await page.selectOption('#example', 'disk'); // supersedes the slow run
  const demo = await settled(page, "window.crossquadDemo.result && window.crossquadDemo.result.geometry.name === 'disk'");
  assert(demo.state === 'ready', `state ${demo.state}: ${demo.error}`);
  assert(demo.runs.cancelled >= 1, `runs: ${JSON.stringify(demo.runs)}`);
  assert(demo.workersStarted > before.workersStarted, `workers started ${before.workersStarted} -> ${demo.workersStarted}`);
});

await test('bad input shows the error text and the page recovers', async (page) => {
  await page.goto(`${base}?example=disk`);
  await settled(page, "window.crossquadDemo.state === 'ready'");
  await page.fill('#size', '1e-9');
  await page.dispatchEvent('#size', 'change');
  await page.waitForFunction(() => window.crossquadDemo.state === 'error' && !window.crossquadDemo.busy);
  const text = await page.textContent('#status');
  assert(/backgroundSize/.test(text), `status says "${text}"`);
  await page.fill('#size', '');
  await page.dispatchEvent('#size', 'change');
  await settled(page, "window.crossquadDemo.state === 'ready'");
  // An open loop pasted as JSON: the geometry reader's message is shown.
  await page.fill(
    '#paste',
    JSON.stringify({
      curves: [
        {
          id: 'a',
          type: 'line',
          points: [
            [0, 0],
            [1, 0],
          ],
        },
        {
          id: 'b',
          type: 'line',
          points: [
            [1, 0],
            [1, 1],
          ],
        },
      ],
      domains: [{ id: 'd', loops: [['a', 'b']] }],
    }),
  );
  await page.click('#load-paste');
  await page.waitForFunction(() => window.crossquadDemo.state === 'error' && !window.crossquadDemo.busy);
  const open = await page.textContent('#status');
  assert(/loop|open|close/i.test(open) && /"d"|domain/.test(open), `open loop message: "${open}"`);
  // An SVG path loads as a shape.
  await page.fill('#paste', 'M 0 0 L 40 0 L 40 30 Q 20 50 0 30 Z');
  await page.click('#load-paste');
  const svg = await settled(page, "window.crossquadDemo.state === 'ready'");
  assert(svg.report.input.curves === 1, `svg path gave ${svg.report.input.curves} curves`);
});

await test('step-through shows the field after each normalisation iteration', async (page) => {
  await page.goto(base);
  await settled(page, "window.crossquadDemo.state === 'ready'");
  await showBackgroundStage(page);
  await page.click('#step-start');
  await page.waitForFunction(() => window.crossquadDemo.stepThrough !== undefined, null, { timeout: READY_TIMEOUT });
  const s0 = await page.evaluate(() => window.crossquadDemo.stepThrough);
  assert(s0.snapshots > 2 && s0.iteration === 0, `step-through: ${JSON.stringify(s0)}`);
  const crossesAt0 = await pixelCounts(page, [[0x26, 0x32, 0x38]]);
  await page.click('#step-next');
  const s1 = await page.evaluate(() => window.crossquadDemo.stepThrough);
  assert(s1.index === 1 && s1.iteration > 0, `after next: ${JSON.stringify(s1)}`);
  await page.fill('#step-slider', String(s0.snapshots - 1));
  await page.dispatchEvent('#step-slider', 'input');
  const last = await page.evaluate(() => window.crossquadDemo.stepThrough);
  assert(last.index === s0.snapshots - 1, `slider: ${JSON.stringify(last)}`);
  const label = await page.textContent('#step-label');
  assert(/iteration \d+ of \d+: J = /.test(label), `label "${label}"`);
  assert(crossesAt0.extra[0] > 0, 'no crosses drawn in step-through');
  await page.screenshot({ path: `${outDir}/demo-step.png` });
});

await test('export buttons download files that parse (.json, .svg, .png, geometry)', async (page) => {
  await page.goto(base);
  const demo = await settled(page, "window.crossquadDemo.state === 'ready'");
  const grab = async (selector) => {
    const [download] = await Promise.all([page.waitForEvent('download'), page.click(selector)]);
    const path = `${outDir}/${download.suggestedFilename()}`;
    await download.saveAs(path);
    return { name: download.suggestedFilename(), bytes: readFileSync(path) };
  };
  const json = await grab('#export-json');
  assert(json.name.endsWith('.json'), json.name);
  const parsed = JSON.parse(json.bytes.toString('utf8'));
  assert(parsed.triangulation.triangles.length === 3 * demo.report.triangulation.triangles, 'exported JSON triangle count differs');
  assert(parsed.report.triangulation.triangles === demo.report.triangulation.triangles, 'exported report differs');
  const svg = await grab('#export-svg');
  const svgText = svg.bytes.toString('utf8');
  assert(
    /^<svg[^>]*xmlns="http:\/\/www.w3.org\/2000\/svg"/.test(svgText) && svgText.trim().endsWith('</svg>'),
    'SVG export is not an SVG document',
  );
  assert(
    (svgText.match(/<circle/g) ?? []).length >= demo.report.singularities.valence3 + demo.report.singularities.valence5,
    'SVG lacks the singularities',
  );
  const png = await grab('#export-png');
  assert(
    png.bytes.subarray(0, 8).equals(Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a])) && png.bytes.length > 5000,
    'PNG export is not a PNG',
  );
  const geometry = await grab('#export-geometry');
  const g = JSON.parse(geometry.bytes.toString('utf8'));
  assert(g.curves.length === 5 && g.domains[0].id === 'plate', 'geometry export differs from plate_with_hole');
  const quadsPresent = await page.evaluate(() => !!window.crossquadDemo.result.quads);
  const mshDisabled = await page.isDisabled('#export-msh');
  assert(mshDisabled === !quadsPresent, `.msh button disabled=${mshDisabled} with quads=${quadsPresent}`);
  if (quadsPresent) {
    const msh = await grab('#export-msh');
    assert(msh.bytes.toString('utf8').startsWith('$MeshFormat'), '.msh export does not parse');
  }
});

await test('createWorkerMesher: results, typed errors, cancellation, snapshots', async (page) => {
  await page.goto(`${base}checks/worker.html`);
  await page.waitForFunction(() => window.workerResult !== undefined && window.workerMesherChecks !== undefined, null, { timeout: 120000 });
  const plain = await page.evaluate(() => window.workerResult);
  assert(plain.ok && plain.triangles > 1000, `plain worker: ${JSON.stringify(plain)}`);
  const c = await page.evaluate(() => window.workerMesherChecks);
  assert(c.ok, `checks failed: ${c.error}`);
  assert(c.mesh.triangles > 1000 && c.mesh.domains === 1 && c.mesh.fieldLength === 2 * c.mesh.vertices, `mesh: ${JSON.stringify(c.mesh)}`);
  assert(
    c.mesh.iterations >= 1 && c.mesh.iterations === c.mesh.reportedIterations,
    `onFieldIteration called ${c.mesh.iterations} times, report says ${c.mesh.reportedIterations}`,
  );
  assert(
    c.geometryError.isGeometryError && c.geometryError.kind && /loop|open/i.test(c.geometryError.message),
    `geometry error: ${JSON.stringify(c.geometryError)}`,
  );
  assert(c.inputError.isInputError && /backgroundSize/.test(c.inputError.message), `input error: ${JSON.stringify(c.inputError)}`);
  assert(c.cancel.slow === 'aborted' && c.cancel.queued === 'aborted', `cancel: ${JSON.stringify(c.cancel)}`);
  assert(c.cancel.workersStartedAfter === c.cancel.workersStartedBefore + 1, `workers: ${JSON.stringify(c.cancel)}`);
  assert(c.cancel.nextRunTriangles === c.mesh.triangles, 'the run after a cancel differs from the first');
  assert(
    c.snapshots.count >= 3 && c.snapshots.first === 0 && c.snapshots.last === c.snapshots.total && c.snapshots.energyDecreases,
    `snapshots: ${JSON.stringify(c.snapshots)}`,
  );
  console.log(
    `       worker mesh ${c.mesh.ms} ms (${c.mesh.framesWhileMeshing} frames meanwhile); cancel -> next result ${c.cancel.msToNextResult} ms`,
  );
});

// The static build, served by a plain static file server (no Vite).
await test('the static build (vite build) works from a plain static server', async (page, errors) => {
  const dist = `${outDir}/demo-dist`;
  await build({ configFile: `${repo}web/demo/vite.config.ts`, logLevel: 'error', build: { outDir: dist, emptyOutDir: true } });
  const files = (await import('node:fs')).readdirSync(`${dist}/assets`);
  assert(
    files.some((f) => f.endsWith('.wasm')),
    `no .wasm in the build: ${files.join(', ')}`,
  );
  assert(
    files.some((f) => /worker/.test(f)),
    `no worker bundle in the build: ${files.join(', ')}`,
  );
  const staticServer = await serveStatic(dist);
  try {
    await page.goto(`${staticServer.url}index.html`);
    const demo = await settled(page, "window.crossquadDemo.state === 'ready'");
    assert(demo.report.triangulation.triangles > 1000, 'static build did not mesh');
    await showBackgroundStage(page);
    const pixels = await pixelCounts(page);
    assert(pixels.fill > 0.08 * pixels.total, `static build draws ${pixels.fill} fill pixels`);
    // The walkthrough is in the same build and works from it too.
    await page.goto(`${staticServer.url}learn.html`);
    await page.waitForFunction(
      "window.crossquadLearn && window.crossquadLearn.state === 'ready' && (window.crossquadLearn.drawn['2.4'] ?? 0) > 0",
      null,
      { timeout: READY_TIMEOUT },
    );
    assert(errors.length === 0, `page errors: ${errors.join(' | ')}`);
    console.log(`       static build: first mesh ${demo.firstMeshMs} ms after page start; learn.html ready`);
  } finally {
    await staticServer.close();
  }
});

// Safety (issue 8): under a Content-Security-Policy that allows no eval ('unsafe-eval'
// absent; WebAssembly compiles under 'wasm-unsafe-eval') and no connection but to its
// own origin, the static build meshes, draws, and no request leaves the origin.
await test('the static build runs under a strict CSP: no eval, no request off its origin', async (page, errors) => {
  const dist = `${outDir}/demo-dist`;
  assert(existsSync(`${dist}/index.html`), 'the static build test must run first');
  const csp =
    "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; worker-src 'self' blob:; " +
    "connect-src 'self'; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; object-src 'none'; base-uri 'none'";
  const staticServer = await serveStatic(dist, 0, { 'content-security-policy': csp });
  const requests = [];
  page.on('request', (r) => requests.push(r.url()));
  await page.addInitScript(() => {
    window.__cspViolations = [];
    document.addEventListener('securitypolicyviolation', (e) => window.__cspViolations.push(`${e.violatedDirective} ${e.blockedURI}`));
  });
  try {
    await page.goto(`${staticServer.url}index.html`);
    // Polled with a function, not settled(): a string predicate is compiled in the
    // page, which this very CSP forbids.
    let demo;
    for (const started = Date.now(); Date.now() - started < READY_TIMEOUT; await page.waitForTimeout(200)) {
      demo = await page.evaluate(() => {
        const d = window.crossquadDemo;
        return d && d.state !== 'loading' && !d.busy ? { state: d.state, quads: d.result?.report?.quad?.quads ?? 0 } : undefined;
      });
      if (demo) break;
    }
    assert(demo && demo.quads > 100, `no quad mesh under the CSP (${JSON.stringify(demo)})`);
    const violations = await page.evaluate(() => window.__cspViolations);
    assert(violations.length === 0, `CSP violations: ${violations.join(' | ')}`);
    const origin = new URL(staticServer.url).origin;
    const foreign = requests.filter((u) => !u.startsWith(origin) && !u.startsWith('data:') && !u.startsWith('blob:'));
    assert(foreign.length === 0, `requests off the origin: ${foreign.join(', ')}`);
    assert(errors.length === 0, `page errors: ${errors.join(' | ')}`);
    console.log(`       ${requests.length} requests, all to ${origin}; no CSP violation`);
  } finally {
    await staticServer.close();
  }
});

// Issue 19 item 3: <crossquad-view> on a blank page of a course, one script tag of the
// static build; one element from a src URL, one with the geometry inline, one with a
// layer name that does not exist (a clear message, no exception on the page).
await test('<crossquad-view> on a blank page: one script tag, src or inline geometry, quads drawn', async (page, errors) => {
  const dist = `${outDir}/demo-dist`;
  assert(existsSync(`${dist}/crossquad-view.js`), 'the static build test must run first (and emit crossquad-view.js)');
  const { writeFileSync } = await import('node:fs');
  const square = readFileSync(`${repo}examples/unit_square.json`, 'utf8').replace(/'/g, '&#39;');
  writeFileSync(`${dist}/plate.json`, readFileSync(`${repo}examples/plate_with_hole.json`, 'utf8'));
  writeFileSync(
    `${dist}/embed-test.html`,
    `<!doctype html><html><head><link rel="icon" href="data:,"><script type="module" src="crossquad-view.js"></script></head><body>
<crossquad-view id="a" src="plate.json" layers="quads" style="width:480px;height:360px"></crossquad-view>
<crossquad-view id="b" geometry='${square}' layers="field,singularities" size="0.1" style="width:300px;height:300px"></crossquad-view>
<crossquad-view id="c" src="plate.json" layers="quads,nonsense" style="width:200px;height:200px"></crossquad-view>
</body></html>`,
  );
  const staticServer = await serveStatic(dist);
  try {
    await page.goto(`${staticServer.url}embed-test.html`);
    await page.waitForFunction(
      "['a', 'b', 'c'].every((id) => ['ready', 'error'].includes(document.getElementById(id).dataset.state))",
      null,
      { timeout: READY_TIMEOUT },
    );
    await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
    const info = await page.evaluate(() => {
      const stats = (id) => {
        const el = document.getElementById(id);
        const canvas = el.querySelector('canvas');
        const gl = canvas.getContext('webgl2');
        const w = gl.drawingBufferWidth,
          h = gl.drawingBufferHeight;
        const data = new Uint8Array(w * h * 4);
        gl.readPixels(0, 0, w, h, gl.RGBA, gl.UNSIGNED_BYTE, data);
        let teal = 0,
          white = 0;
        for (let i = 0; i < data.length; i += 4) {
          if (Math.abs(data[i] - 51) < 30 && Math.abs(data[i + 1] - 153) < 30 && Math.abs(data[i + 2] - 191) < 30) teal++;
          if (data[i] > 250 && data[i + 1] > 250 && data[i + 2] > 250) white++;
        }
        return { state: el.dataset.state, quads: el.result?.report.quad?.quads ?? 0, teal, white, total: w * h, text: el.textContent };
      };
      return { a: stats('a'), b: stats('b'), c: stats('c') };
    });
    assert(info.a.state === 'ready' && info.a.quads > 100, `element a: ${JSON.stringify(info.a)}`);
    assert(info.a.teal > 0.1 * info.a.total, `element a draws ${info.a.teal} quad-coloured pixels of ${info.a.total}`);
    assert(
      info.b.state === 'ready' && info.b.teal < 0.01 * info.b.total && info.b.white < 0.98 * info.b.total,
      `element b (field, no quads): ${JSON.stringify(info.b)}`,
    );
    assert(info.c.state === 'error' && /unknown layer "nonsense"/.test(info.c.text), `element c: ${JSON.stringify(info.c)}`);
    assert(errors.length === 0, `page errors: ${errors.join(' | ')}`);
    console.log(`       <crossquad-view>: ${info.a.quads} quads from src, ${info.b.quads} inline; a bad layer name reported`);
  } finally {
    await staticServer.close();
  }
});

// Issue 19 item 4: the viewer as a module of the package, used as a page author would:
// the packed tarball and three.js installed into an empty project, a page that
// imports 'crossquad' and 'crossquad/viewer' by name built by Vite, served statically.
await test('an app installs the tarball with three.js, builds with Vite and draws quads with crossquad/viewer', async (page, errors) => {
  const { execFileSync } = await import('node:child_process');
  const { mkdtempSync, writeFileSync } = await import('node:fs');
  const { tmpdir } = await import('node:os');
  const app = mkdtempSync(`${tmpdir()}/crossquad-viewer-app-`);
  const tarball = execFileSync('npm', ['pack', '--ignore-scripts', '--pack-destination', app], { cwd: repo, encoding: 'utf8' })
    .trim()
    .split('\n')
    .pop();
  const three = JSON.parse(readFileSync(`${repo}node_modules/three/package.json`, 'utf8')).version;
  writeFileSync(`${app}/package.json`, JSON.stringify({ name: 'viewer-app', version: '1.0.0', type: 'module', private: true }));
  execFileSync(
    'npm',
    ['install', '--prefer-offline', '--no-audit', '--no-fund', '--loglevel=error', `${app}/${tarball}`, `three@${three}`],
    { cwd: app, encoding: 'utf8', timeout: 600_000 },
  );
  writeFileSync(
    `${app}/index.html`,
    '<!doctype html><html><head><link rel="icon" href="data:,"></head><body style="margin:0"><div id="view" style="width:640px;height:480px"></div><script type="module" src="./main.js"></script></body></html>',
  );
  writeFileSync(
    `${app}/main.js`,
    `import { createMesher } from 'crossquad';
import { createViewer, showResult, fitResult, availableLayers, jacobianRgb } from 'crossquad/viewer';
const geometry = ${readFileSync(`${repo}examples/plate_with_hole.json`, 'utf8')};
const viewer = createViewer(document.getElementById('view'));
const result = (await createMesher()).mesh(geometry);
showResult(viewer, result);
for (const name of ['triangles', 'triangleEdges', 'crosses', 'vectors', 'singularities']) viewer.setLayerVisible(name, false);
fitResult(viewer, result);
viewer.render();
window.viewerApp = { quads: result.quads.quads.length / 4, layers: [...availableLayers(result)], good: jacobianRgb(1) };
`,
  );
  await build({
    root: app,
    base: './',
    logLevel: 'error',
    build: { outDir: `${app}/dist`, emptyOutDir: true, target: 'es2022', chunkSizeWarningLimit: 2000 },
  });
  const staticServer = await serveStatic(`${app}/dist`);
  try {
    await page.goto(`${staticServer.url}index.html`);
    await page.waitForFunction('window.viewerApp !== undefined', null, { timeout: READY_TIMEOUT });
    const info = await page.evaluate(() => window.viewerApp);
    assert(info.quads > 100, `the app meshed ${info.quads} quads`);
    assert(
      ['quads', 'quadEdges', 'blocks', 'separatrices'].every((l) => info.layers.includes(l)),
      `layers: ${info.layers.join(', ')}`,
    );
    // The quads are drawn: pixels of the good end of the scaled Jacobian map (the
    // plate's quads are nearly all above 0.9) cover much of the view.
    const good = info.good.map((c) => Math.round(255 * c));
    const pixels = await pixelCounts(page, [good]);
    assert(pixels.extra[0] > 0.1 * pixels.total, `quad fill pixels ${pixels.extra[0]} of ${pixels.total}`);
    assert(errors.length === 0, `page errors: ${errors.join(' | ')}`);
    console.log(`       viewer app: ${info.quads} quads, ${pixels.extra[0]} of ${pixels.total} pixels in quad colours`);
  } finally {
    await staticServer.close();
  }
});

if (updateDocs) {
  await test(
    'screenshots for the README (docs/demo*.png)',
    async (page) => {
      mkdirSync(`${repo}docs`, { recursive: true });
      await page.goto(base);
      await settled(page, "window.crossquadDemo.state === 'ready'");
      await page.waitForTimeout(300);
      await page.screenshot({ path: `${repo}docs/demo.png` });
      for (const name of ['demo-sketch.png', 'demo-step.png'])
        if (existsSync(`${outDir}/${name}`)) copyFileSync(`${outDir}/${name}`, `${repo}docs/${name}`);
    },
    { width: 1400, height: 860 },
  );
}

await browser.close();
await server.close();
const passed = results.filter((r) => r.ok).length;
const failed = results.length - passed;
console.log(`screenshots: ${outDir}/demo.png, demo-sketch.png, demo-step.png`);
console.log(`browser: ${passed} passed, ${failed} failed`);
process.exitCode = failed === 0 ? 0 : 1;
