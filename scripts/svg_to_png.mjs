// Renders SVG files to PNG with Debian's Chromium (playwright-core), for the
// pictures in docs/ and for looking at a layout: node scripts/svg_to_png.mjs a.svg [b.svg ...]
import { readFileSync } from 'node:fs';

import { launchChromium } from '../tests/e2e/chromium.mjs';

const files = process.argv.slice(2);
if (files.length === 0) {
  console.error('usage: node scripts/svg_to_png.mjs FILE.svg [...]  (writes FILE.png next to each)');
  process.exit(2);
}
const browser = await launchChromium();
const page = await browser.newPage();
for (const file of files) {
  const svg = readFileSync(file, 'utf8');
  const w = Number(/width="(\d+)/.exec(svg)?.[1] ?? 1000),
    h = Number(/height="(\d+)/.exec(svg)?.[1] ?? 800);
  await page.setViewportSize({ width: Math.min(w, 2000), height: Math.min(h, 2000) });
  await page.setContent(`<html><body style="margin:0;background:#fff">${svg}</body></html>`);
  const out = file.replace(/\.svg$/, '.png');
  await page.screenshot({ path: out });
  console.log(out);
}
await browser.close();
