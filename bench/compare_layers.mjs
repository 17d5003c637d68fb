#!/usr/bin/env node
// @ts-check
// Part of `npm run compare` (issue 20 item 7): the engineering controls against Gmsh.
// The three-element aerofoil of examples/ with a distance size field from its six
// element curves and a boundary layer on them, crossquad ("sizeField" and
// "boundaryLayers") against Gmsh 4.8.4 with the same Distance + Threshold field and its
// BoundaryLayer field (Quads = 1, fans at the three trailing edges), Frontal-Delaunay
// without recombination: Gmsh 4.8.4 segfaults when it recombines a mesh with a
// BoundaryLayer field and a background field (algorithms 1, 5, 6 and 8 tried; each
// works without one of the three), so its layers are quads and the rest triangles.
// Two size fields: sizeMin 0.01 and 0.006 (about the layers' thickness, 0.0052).
// Both meshes are measured by the same code:
// bench/quality.mjs for the quads, and here the layers: from every wall vertex (of the
// mesh edges on the six curves) the straightest path of mesh edges inward, its first
// edge the first height and the ratios of neighbouring edges the growth.
// Writes bench/results/compare_layers.{json,md}.
//
//   node bench/compare_layers.mjs [--runs N]
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { createMesher, parseGeometry, readMsh } from '../dist/lib/index.js';
import { mshElements, MSH_TYPES } from '../dist/lib/io/msh.js';
import { ensureGmsh } from './compare.mjs';
import { geometryToGeo } from './gmsh_geo.mjs';
import { measureMesh } from './quality.mjs';
import { argValue } from './cli_args.mjs';

const repo = fileURLToPath(new URL('..', import.meta.url));
const runs = Number(argValue('--runs') ?? 3);

const WALLS = ['slat_upper', 'slat_lower', 'main_upper', 'main_lower', 'flap_upper', 'flap_lower'];
const SIZE_MINS = [0.01, 0.006];
const sizeField = (/** @type {number} */ sizeMin) => ({
  type: 'distance',
  curves: WALLS,
  sizeMin,
  sizeMax: 0.12,
  distMin: 0.01,
  distMax: 1.0,
});
const LAYER = { curves: WALLS, firstHeight: 2e-4, growth: 1.2, layers: 10 };
const thickness = (LAYER.firstHeight * (LAYER.growth ** LAYER.layers - 1)) / (LAYER.growth - 1);

const median = (/** @type {number[]} */ xs) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)];

/**
 * First heights and growth along the straightest edge paths inward from the wall.
 * @param {Float64Array} P positions
 * @param {ArrayLike<number>[]} cells quads and triangles, as vertex lists
 * @param {Set<number>} wall vertices on the walls
 * @param {number} layers
 */
function layerFigures(P, cells, wall, layers) {
  /** @type {Map<number, Set<number>>} */
  const adjacent = new Map();
  for (const c of cells)
    for (let k = 0; k < c.length; k++) {
      const a = c[k],
        b = c[(k + 1) % c.length];
      (adjacent.get(a) ?? adjacent.set(a, new Set()).get(a))?.add(b);
      (adjacent.get(b) ?? adjacent.set(b, new Set()).get(b))?.add(a);
    }
  const at = (/** @type {number} */ v) => [P[2 * v], P[2 * v + 1]];
  let hMin = Infinity,
    hMax = 0,
    growthMax = 0,
    rays = 0;
  for (const w of wall) {
    // The inward edge most nearly normal to the wall: the one whose direction is farthest from the wall edges'.
    const neighbours = [...(adjacent.get(w) ?? [])];
    const along = neighbours.filter((n) => wall.has(n));
    const inward = neighbours.filter((n) => !wall.has(n));
    if (along.length !== 2 || inward.length === 0) continue; // a corner of the wall
    const [ax, ay] = at(along[0]),
      [bx, by] = at(along[1]);
    const tx = bx - ax,
      ty = by - ay,
      tl = Math.hypot(tx, ty);
    let first = inward[0],
      best = Infinity;
    for (const n of inward) {
      const [x, y] = at(n),
        [wx, wy] = at(w);
      const c = Math.abs(((x - wx) * tx + (y - wy) * ty) / (Math.hypot(x - wx, y - wy) * tl));
      if (c < best) [first, best] = [n, c];
    }
    const chain = [w, first];
    while (chain.length <= layers) {
      const [x0, y0] = at(chain[chain.length - 2]),
        [x1, y1] = at(chain[chain.length - 1]);
      let next = -1,
        bestCos = -2;
      for (const n of adjacent.get(chain[chain.length - 1]) ?? []) {
        const [x2, y2] = at(n);
        const c = ((x1 - x0) * (x2 - x1) + (y1 - y0) * (y2 - y1)) / (Math.hypot(x1 - x0, y1 - y0) * Math.hypot(x2 - x1, y2 - y1));
        if (c > bestCos) [next, bestCos] = [n, c];
      }
      if (next < 0) break;
      chain.push(next);
    }
    const heights = chain.slice(1).map((v, k) => Math.hypot(at(v)[0] - at(chain[k])[0], at(v)[1] - at(chain[k])[1]));
    hMin = Math.min(hMin, heights[0]);
    hMax = Math.max(hMax, heights[0]);
    for (let k = 1; k < heights.length; k++) growthMax = Math.max(growthMax, heights[k] / heights[k - 1]);
    rays++;
  }
  return { firstHeightMin: hMin, firstHeightMax: hMax, growthMax, rays };
}

/** @param {ArrayLike<number>} flat @param {number} n */
const cellsOf = (flat, n) => Array.from({ length: flat.length / n }, (_, i) => Array.from(flat).slice(n * i, n * i + n));

function runCrossquad(mesher, raw, sizeMin) {
  const input = { ...raw, sizeField: sizeField(sizeMin), boundaryLayers: [LAYER] };
  {
    mesher.mesh(input); // warm-up
    const times = [];
    let result;
    for (let k = 0; k < runs; k++) {
      const t = performance.now();
      result = mesher.mesh(input);
      times.push(performance.now() - t);
    }
    const q = result.quads;
    const wallCurves = new Set(WALLS.map((id) => result.geometry.curves.findIndex((c) => c.id === id)));
    const wall = new Set();
    for (let e = 0; e < q.curveEdgeCurve.length; e++)
      if (wallCurves.has(q.curveEdgeCurve[e])) wall.add(q.curveEdges[2 * e]).add(q.curveEdges[2 * e + 1]);
    return {
      ...measureMesh(q.positions, q.quads),
      ...layerFigures(q.positions, cellsOf(q.quads, 4), wall, LAYER.layers),
      wallMs: median(times),
      report: result.report.boundaryLayers[0],
    };
  }
}

function runGmsh(geometry, raw, dir, sizeMin) {
  const SIZE_FIELD = sizeField(sizeMin);
  const wallIndex = WALLS.map((id) => geometry.curves.findIndex((c) => c.id === id));
  const trailingEdges = WALLS.filter((id) => id.endsWith('_upper')).map(
    (id) => geometry.curves.find((c) => c.id === id).pieces[0].evaluate(0).point,
  );
  const extra = (/** @type {number[][]} */ curveIds, /** @type {(p: readonly number[]) => number} */ point) => {
    const ids = wallIndex.flatMap((i) => curveIds[i]).join(', ');
    return [
      `Physical Curve("wall") = {${ids}};`,
      'Field[1] = Distance;',
      `Field[1].CurvesList = {${ids}};`,
      'Field[1].NumPointsPerCurve = 400;',
      'Field[2] = Threshold;',
      'Field[2].InField = 1;',
      `Field[2].SizeMin = ${SIZE_FIELD.sizeMin};`,
      `Field[2].SizeMax = ${SIZE_FIELD.sizeMax};`,
      `Field[2].DistMin = ${SIZE_FIELD.distMin};`,
      `Field[2].DistMax = ${SIZE_FIELD.distMax};`,
      'Background Field = 2;',
      'Field[3] = BoundaryLayer;',
      `Field[3].CurvesList = {${ids}};`,
      `Field[3].Size = ${LAYER.firstHeight};`,
      `Field[3].Ratio = ${LAYER.growth};`,
      `Field[3].Thickness = ${thickness};`,
      'Field[3].Quads = 1;',
      `Field[3].FanPointsList = {${trailingEdges.map((p) => point(p)).join(', ')}};`,
      'BoundaryLayer Field = 3;',
      'Mesh.MeshSizeExtendFromBoundary = 0;',
    ];
  };
  const geoFile = join(dir, 'aerofoil_layers.geo');
  const mshFile = join(dir, 'aerofoil_layers.msh');
  const options = { 'Mesh.CrossFieldClosestPoint': 0, 'Mesh.Algorithm': 8, 'Mesh.RecombineAll': 0 };
  writeFileSync(geoFile, geometryToGeo(geometry, raw, { size: SIZE_FIELD.sizeMax, options, extra }));
  const times = [];
  for (let k = 0; k < runs; k++) {
    const t = performance.now();
    const r = spawnSync('gmsh', ['-2', geoFile, '-format', 'msh41', '-o', mshFile], { encoding: 'utf8', timeout: 600000 });
    times.push(performance.now() - t);
    if (r.status !== 0) return { error: `gmsh exit ${r.status ?? r.signal}` };
  }
  const msh = readMsh(readFileSync(mshFile, 'utf8'));
  const quads = mshElements(msh, MSH_TYPES.QUAD4);
  const triangles = mshElements(msh, MSH_TYPES.TRIANGLE3);
  const wall = new Set(mshElements(msh, MSH_TYPES.LINE2));
  return {
    ...measureMesh(msh.positions, quads, triangles),
    ...layerFigures(msh.positions, [...cellsOf(quads, 4), ...cellsOf(triangles, 3)], wall, LAYER.layers),
    wallMs: median(times),
  };
}

const gmshVersion = ensureGmsh();
const raw = JSON.parse(readFileSync(join(repo, 'examples/aerofoil_3element.json'), 'utf8'));
const geometry = parseGeometry(raw);
const dir = mkdtempSync(join(tmpdir(), 'cq-layers-'));
const mesher = await createMesher();
/** @type {Record<string, any>} */
const rows = {};
for (const sizeMin of SIZE_MINS) {
  rows[`crossquad, sizeMin ${sizeMin}`] = runCrossquad(mesher, raw, sizeMin);
  rows[`gmsh ${gmshVersion}, sizeMin ${sizeMin}`] = runGmsh(geometry, raw, dir, sizeMin);
}
const f = (/** @type {number} */ x, d = 3) => (Number.isFinite(x) ? x.toFixed(d) : '-');
const e = (/** @type {number} */ x) => (Number.isFinite(x) ? x.toExponential(3) : '-');
const md = [
  `# Boundary layer and size field: crossquad vs Gmsh ${gmshVersion}`,
  '',
  `The three-element aerofoil (examples/aerofoil_3element.json) with a distance size field from its six element curves (sizeMin as in the table, sizeMax 0.12, distMin 0.01, distMax 1) and a boundary layer on them (first height ${LAYER.firstHeight}, growth ${LAYER.growth}, ${LAYER.layers} layers, thickness ${f(thickness, 5)}). crossquad: "sizeField" and "boundaryLayers"; Gmsh: Distance + Threshold as background field, BoundaryLayer field (Quads = 1, fans at the three trailing edges), Frontal-Delaunay without recombination (Gmsh ${gmshVersion} segfaults recombining with a BoundaryLayer and a background field: its layers are quads, the rest triangles). Both measured by the same code (bench/quality.mjs over the quads; layers: from every wall vertex not at a corner, the straightest path of edges inward). Wall time: median of ${runs} runs, crossquad warm in one Node process, Gmsh the \`gmsh -2\` process.`,
  '',
  '| tool | quads | triangles | irregular | SJ min | SJ mean | SJ p5 | first height min / max | growth max | rays | ms |',
  '| --- | ---: | ---: | ---: | ---: | ---: | ---: | --- | ---: | ---: | ---: |',
  ...Object.entries(rows).map(([name, r]) =>
    'error' in r
      ? `| ${name} | ${r.error} |`
      : `| ${name} | ${r.quads} | ${r.triangles} | ${r.irregularInterior} | ${f(r.scaledJacobian.min)} | ${f(r.scaledJacobian.mean)} | ${f(r.scaledJacobian.p5)} | ${e(r.firstHeightMin)} / ${e(r.firstHeightMax)} | ${f(r.growthMax)} | ${r.rays} | ${Math.round(r.wallMs)} |`,
  ),
  '',
];
const strip = (/** @type {any} */ r) => ('perQuad' in r ? { ...r, perQuad: undefined } : r);
writeFileSync(
  join(repo, 'bench/results/compare_layers.json'),
  JSON.stringify(
    {
      gmsh: gmshVersion,
      runs,
      date: new Date().toISOString(),
      sizeMins: SIZE_MINS,
      layer: LAYER,
      rows: Object.fromEntries(Object.entries(rows).map(([k, v]) => [k, strip(v)])),
    },
    null,
    1,
  ) + '\n',
);
writeFileSync(join(repo, 'bench/results/compare_layers.md'), md.join('\n'));
console.log(md.join('\n'));
