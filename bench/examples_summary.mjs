// Meshes every example (default options, one process) and prints, beside the
// crossquad figures on record in bench/results/compare.json, the counts that a
// change to the partition or the quad stage must not worsen: blocks, irregular
// vertices, quads, scaled Jacobian, patterns used, first-attempt success.
// Usage: node bench/examples_summary.mjs [--json FILE]
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { createMesher } from '../dist/lib/index.js';

const root = path.dirname(path.dirname(fileURLToPath(import.meta.url)));
const record = JSON.parse(fs.readFileSync(path.join(root, 'bench/results/compare.json'), 'utf8'));
const before = new Map(record.rows.map((r) => [r.file, r.tools.crossquad]));
const mesher = await createMesher();
const rows = [];
const fmt = (x) => (x === undefined ? '-' : x.toFixed(3));
console.log('example | blocks (was) | irregular (was) | quads (was) | SJ min/mean/p5 (was) | patterns | first attempt');
for (const file of fs
  .readdirSync(path.join(root, 'examples'))
  .filter((f) => f.endsWith('.json'))
  .sort()) {
  const json = JSON.parse(fs.readFileSync(path.join(root, 'examples', file), 'utf8'));
  const was = before.get(file) ?? {};
  try {
    const r = mesher.mesh(json);
    const q = r.report.quad;
    const row = {
      file,
      blocks: r.report.layout.blocks,
      irregular: q.irregularInterior,
      quads: q.quads,
      sj: q.scaledJacobian,
      patterns: q.patterns,
      firstAttempt: r.report.retries.length === 0,
    };
    rows.push(row);
    const pats = Object.entries(q.patterns)
      .map(([k, v]) => `${k} ${v.faces}`)
      .join(', ');
    console.log(
      `${file} | ${row.blocks} (${was.blocks ?? '-'}) | ${row.irregular} (${was.irregularInterior ?? '-'}) | ${row.quads} (${was.quads ?? '-'}) | ` +
        `${fmt(q.scaledJacobian.min)}/${fmt(q.scaledJacobian.mean)}/${fmt(q.scaledJacobian.p5)} (${fmt(was.scaledJacobian?.min)}/${fmt(was.scaledJacobian?.mean)}/${fmt(was.scaledJacobian?.p5)}) | ${pats} | ${row.firstAttempt}`,
    );
  } catch (e) {
    rows.push({ file, error: String(e.message ?? e) });
    console.log(`${file} | ERROR ${String(e.message ?? e).slice(0, 200)}`);
  }
}
const out = process.argv.indexOf('--json');
if (out > 0) fs.writeFileSync(process.argv[out + 1], JSON.stringify(rows, null, 1));
