#!/usr/bin/env node
// The corpus with a size field, transitions on and off (issue 20 item 4): every shape
// of bench/corpus meshed twice with a distance field from one curve (the first of its
// first hole, else of its outer loop): sizeMin diagonal / 150 within diagonal / 100,
// rising to diagonal / 25 at diagonal / 4; once with "transitions": true, once without.
// Prints one JSON line per shape and a summary: shapes that took transitions, and how
// their minimum and 5th percentile of the scaled Jacobian, quads and irregular vertices
// changed. A script, not a test: it decides nothing.
//
//   node bench/corpus/size_field_transitions.mjs [--family NAME[,NAME]] [--json FILE]
import { readFileSync, writeFileSync } from 'node:fs';
import { argValue } from '../cli_args.mjs';
import { corpusFiles } from './run.mjs';
import { createMesher, parseGeometry } from '../../dist/lib/index.js';

const families = argValue('--family')?.split(',');
const jsonOut = argValue('--json');
const mesher = await createMesher();
const rows = [];
for (const f of corpusFiles(families)) {
  const raw = JSON.parse(readFileSync(f.path, 'utf8'));
  let diagonal;
  try {
    diagonal = parseGeometry(raw).diagonal;
  } catch {
    continue; // the corpus's expected clear errors
  }
  const loops = raw.domains[0].loops;
  const d = diagonal;
  const field = { type: 'distance', curves: [loops[loops.length > 1 ? 1 : 0][0]], sizeMin: d / 150, sizeMax: d / 25, distMin: d / 100, distMax: d / 4 };
  const row = { shape: `${f.family}/${f.name}` };
  for (const transitions of [true, false]) {
    try {
      const q = mesher.mesh({ ...raw, sizeField: { ...field, transitions } }).report.quad;
      row[transitions ? 'on' : 'off'] = {
        valid: q.inverted === 0 && q.conforming,
        quads: q.quads,
        irregular: q.irregularInterior,
        min: q.scaledJacobian.min,
        p5: q.scaledJacobian.p5,
        transitions: q.patterns.transition?.faces ?? 0,
      };
    } catch (error) {
      row[transitions ? 'on' : 'off'] = { error: `${error?.constructor?.name}: ${String(error?.message).slice(0, 160)}` };
    }
  }
  rows.push(row);
  console.log(JSON.stringify(row));
}
const took = rows.filter((r) => r.on.transitions > 0);
const count = (p) => took.filter(p).length;
const summary = {
  shapes: rows.length,
  errorsOn: rows.filter((r) => r.on.error).length,
  errorsOff: rows.filter((r) => r.off.error).length,
  invalidOn: rows.filter((r) => r.on.valid === false).length,
  tookTransitions: took.length,
  transitionBlocks: took.reduce((s, r) => s + r.on.transitions, 0),
  minLower: count((r) => r.on.min < r.off.min - 1e-9),
  minHigher: count((r) => r.on.min > r.off.min + 1e-9),
  p5Lower: count((r) => r.on.p5 < r.off.p5 - 1e-9),
  p5Higher: count((r) => r.on.p5 > r.off.p5 + 1e-9),
  fewerQuads: count((r) => r.on.quads < r.off.quads),
};
console.log(JSON.stringify(summary));
if (jsonOut) writeFileSync(jsonOut, JSON.stringify({ measured: new Date().toISOString(), summary, rows }, null, 1) + '\n');
