#!/usr/bin/env node
// @ts-check
// The pictures of issue 7, regenerated from the project's own SVG output: for each
// paper case the layout (boundary, separatrices, singularities, blocks) and the quad
// mesh coloured by scaled Jacobian, Gmsh's mesh of the comparison case in the same
// colours, and the quality histograms of crossquad and Gmsh in one plot (Fig. 9 of
// the paper), drawn here as SVG. Every SVG is rendered to PNG (scripts/svg_to_png.mjs).
//
// And close-ups of boundary layers (docs/cavity_corner_block.*: the corner block where
// two walls of the lid-driven cavity meet; docs/naca0012_boundary_layer_{le,te}.*: the
// leading edge and the trailing edge's fan of examples/engineering/naca0012_boundary_layer.json).
//
//   node bench/pictures.mjs          writes docs/*.svg and docs/*.png
import { spawnSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { createMesher, parseGeometry, quadMeshSvg, readMsh } from '../dist/lib/index.js';
import { mshElements, MSH_TYPES } from '../dist/lib/io/msh.js';
import { ensureGmsh, GMSH_CONFIGS, runGmsh } from './compare.mjs';
import { measureMesh } from './quality.mjs';

const repo = fileURLToPath(new URL('..', import.meta.url));
const docs = join(repo, 'docs');
mkdirSync(docs, { recursive: true });

const PAPER_CASES = [
  'unit_square',
  'disk',
  'l_shape',
  'rect_two_quarter_circles_sym',
  'rect_two_quarter_circles_asym_13',
  'rect_two_quarter_circles_asym_16',
  'plate_with_hole',
  'aerofoil_3element',
  'two_domains_shared_curve',
  'symmetric_holes',
];
const COMPARISON = { name: 'rect_two_quarter_circles_sym', size: 0.0265 };

/**
 * Histograms of several series of values in [lo, 1] in one plot (bars side by side).
 * @param {{ label: string, colour: string, values: number[] }[]} series
 * @param {string} title
 */
export function histogramSvg(series, title, lo = 0.6, bins = 20) {
  const W = 800,
    H = 420,
    left = 60,
    right = 20,
    top = 40,
    bottom = 50;
  const counts = series.map((s) => {
    const c = new Array(bins).fill(0);
    for (const v of s.values) c[Math.max(0, Math.min(bins - 1, Math.floor(((v - lo) / (1 - lo)) * bins)))]++;
    return c.map((n) => n / s.values.length);
  });
  const ymax = Math.max(...counts.flat()) * 1.1;
  const plotW = W - left - right,
    plotH = H - top - bottom;
  const bw = plotW / bins;
  const out = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${W}" height="${H}" font-family="sans-serif" font-size="12">`,
    `<rect width="${W}" height="${H}" fill="#fff"/>`,
  ];
  out.push(`<text x="${W / 2}" y="22" text-anchor="middle" font-size="15">${title}</text>`);
  for (let b = 0; b < bins; ++b)
    counts.forEach((c, s) => {
      const h = (c[b] / ymax) * plotH;
      const x = left + b * bw + (s * bw * 0.9) / series.length + bw * 0.05;
      out.push(
        `<rect x="${x.toFixed(1)}" y="${(top + plotH - h).toFixed(1)}" width="${((bw * 0.9) / series.length).toFixed(1)}" height="${h.toFixed(1)}" fill="${series[s].colour}"/>`,
      );
    });
  out.push(
    `<line x1="${left}" y1="${top + plotH}" x2="${left + plotW}" y2="${top + plotH}" stroke="#000"/>`,
    `<line x1="${left}" y1="${top}" x2="${left}" y2="${top + plotH}" stroke="#000"/>`,
  );
  for (let t = 0; t <= 4; ++t) {
    const v = lo + ((1 - lo) * t) / 4;
    out.push(`<text x="${left + (plotW * t) / 4}" y="${top + plotH + 18}" text-anchor="middle">${v.toFixed(2)}</text>`);
  }
  for (let t = 0; t <= 4; ++t) {
    const v = (ymax * t) / 4;
    out.push(`<text x="${left - 6}" y="${top + plotH - (plotH * t) / 4 + 4}" text-anchor="end">${(100 * v).toFixed(0)}%</text>`);
  }
  out.push(`<text x="${left + plotW / 2}" y="${H - 12}" text-anchor="middle">scaled Jacobian (values below ${lo} in the first bin)</text>`);
  series.forEach((s, k) => {
    out.push(
      `<rect x="${left + 20}" y="${top + 10 + 20 * k}" width="14" height="14" fill="${s.colour}"/>`,
      `<text x="${left + 40}" y="${top + 22 + 20 * k}">${s.label}</text>`,
    );
  });
  out.push('</svg>');
  return out.join('\n') + '\n';
}

const mesher = await createMesher();
const written = [];
for (const name of PAPER_CASES) {
  const text = readFileSync(join(repo, 'examples', `${name}.json`), 'utf8');
  try {
    const r = mesher.mesh(text, {});
    writeFileSync(join(docs, `${name}_layout.svg`), r.layoutSvg);
    writeFileSync(join(docs, `${name}_quads.svg`), quadMeshSvg(r.quads));
    written.push(`${name}_layout.svg`, `${name}_quads.svg`);
  } catch (e) {
    console.log(`${name}: not meshed (${/** @type {Error} */ (e).message.split('\n')[0]})`);
  }
}

// The comparison case at about 9000 quads: both meshes and the histograms.
ensureGmsh();
const text = readFileSync(join(repo, 'examples', `${COMPARISON.name}.json`), 'utf8');
const raw = JSON.parse(text);
const geometry = parseGeometry(raw);
const ours = mesher.mesh(text, { size: COMPARISON.size });
writeFileSync(join(docs, `comparison_crossquad.svg`), quadMeshSvg(ours.quads));
const dir = mkdtempSync(join(tmpdir(), 'crossquad-pictures-'));
const gmsh = runGmsh(geometry, raw, COMPARISON.size, GMSH_CONFIGS[0], dir, 1);
if (gmsh.error) throw new Error(gmsh.error);
const msh = readMsh(readFileSync(gmsh.mshFile, 'utf8'));
const gq = mshElements(msh, MSH_TYPES.QUAD4);
// Gmsh writes its quads clockwise on this surface: reorient for the picture.
const gQuads = new Uint32Array(gq.length);
for (let k = 0; k < gq.length / 4; ++k) {
  const v = [gq[4 * k], gq[4 * k + 1], gq[4 * k + 2], gq[4 * k + 3]];
  let a = 0;
  for (let j = 0; j < 4; ++j)
    a += msh.positions[2 * v[j]] * msh.positions[2 * v[(j + 1) % 4] + 1] - msh.positions[2 * v[(j + 1) % 4]] * msh.positions[2 * v[j] + 1];
  gQuads.set(a < 0 ? [v[0], v[3], v[2], v[1]] : v, 4 * k);
}
const gm = measureMesh(msh.positions, gQuads);
const lines = mshElements(msh, MSH_TYPES.LINE2);
writeFileSync(
  join(docs, `comparison_gmsh.svg`),
  quadMeshSvg({ positions: msh.positions, quads: gQuads, scaledJacobian: Float64Array.from(gm.perQuad.scaledJacobian), curveEdges: lines }),
);
const om = measureMesh(ours.quads.positions, ours.quads.quads);
const f = (/** @type {any} */ m) =>
  `SJ min ${m.scaledJacobian.min.toFixed(3)}, mean ${m.scaledJacobian.mean.toFixed(3)}, p5 ${m.scaledJacobian.p5.toFixed(3)}`;
writeFileSync(
  join(docs, 'comparison_histogram.svg'),
  histogramSvg(
    [
      {
        label: `crossquad: ${om.quads} quads, ${om.irregularInterior} irregular, ${f(om)}`,
        colour: '#2b7bba',
        values: om.perQuad.scaledJacobian,
      },
      {
        label: `Gmsh blossom: ${gm.quads} quads, ${gm.irregularInterior} irregular, ${f(gm)}`,
        colour: '#e0803a',
        values: gm.perQuad.scaledJacobian,
      },
    ],
    'Scaled Jacobian, rectangle with two quarter circles (paper section 4.1)',
  ),
);
written.push('comparison_crossquad.svg', 'comparison_gmsh.svg', 'comparison_histogram.svg');

/**
 * The quads of `q` with a vertex in the window [xlo, ylo, xhi, yhi] (`whole`: with all
 * four in it, so that no large outer quad reaches far out of the close-up), and the
 * curve edges among them, as a mesh of its own (for a close-up).
 * @param {{positions: Float64Array, quads: Uint32Array, scaledJacobian: Float64Array, curveEdges: Uint32Array}} q
 * @param {number[]} w
 * @param {boolean} [whole]
 */
function closeUp(q, w, whole = false) {
  const inside = (/** @type {number} */ v) =>
    q.positions[2 * v] >= w[0] && q.positions[2 * v] <= w[2] && q.positions[2 * v + 1] >= w[1] && q.positions[2 * v + 1] <= w[3];
  /** @type {Map<number, number>} */
  const index = new Map();
  const positions = [];
  const quads = [];
  const sj = [];
  const at = (/** @type {number} */ v) => {
    if (!index.has(v)) {
      index.set(v, positions.length / 2);
      positions.push(q.positions[2 * v], q.positions[2 * v + 1]);
    }
    return /** @type {number} */ (index.get(v));
  };
  for (let k = 0; k < q.quads.length / 4; ++k) {
    const v = Array.from(q.quads.subarray(4 * k, 4 * k + 4));
    if (whole ? !v.every(inside) : !v.some(inside)) continue;
    quads.push(...v.map(at));
    sj.push(q.scaledJacobian[k]);
  }
  const edges = [];
  for (let e = 0; e < q.curveEdges.length / 2; ++e) {
    const a = q.curveEdges[2 * e],
      b = q.curveEdges[2 * e + 1];
    if (index.has(a) && index.has(b)) edges.push(at(a), at(b));
  }
  return {
    positions: Float64Array.from(positions),
    quads: Uint32Array.from(quads),
    scaledJacobian: Float64Array.from(sj),
    curveEdges: Uint32Array.from(edges),
  };
}

const cavity = JSON.parse(readFileSync(join(repo, 'bench/corpus/cfd/lid_driven_cavity.json'), 'utf8'));
const layered = mesher.mesh({
  ...cavity,
  boundaryLayers: [{ curves: ['bottom', 'right', 'left'], firstHeight: 5e-3, growth: 1.2, layers: 6 }],
});
writeFileSync(join(docs, 'cavity_corner_block.svg'), quadMeshSvg(closeUp(layered.quads, [0, 0, 0.15, 0.15]), 600));
written.push('cavity_corner_block.svg');
// The NACA 0012 example with its boundary layer: the leading edge and the fan at the
// trailing edge (the chord from (0, 0) to about (0.997, -0.065), at 5 degrees).
const naca = mesher.mesh(JSON.parse(readFileSync(join(repo, 'examples/engineering/naca0012_boundary_layer.json'), 'utf8')));
for (const [name, window, whole] of /** @type {[string, [number, number, number, number], boolean][]} */ ([
  ['naca0012_boundary_layer_le', [-0.03, -0.045, 0.06, 0.045], true],
  ['naca0012_boundary_layer_te', [0.967, -0.095, 1.027, -0.035], false],
])) {
  writeFileSync(join(docs, `${name}.svg`), quadMeshSvg(closeUp(naca.quads, window, whole), 600));
  written.push(`${name}.svg`);
}
const png = spawnSync(process.execPath, [join(repo, 'scripts/svg_to_png.mjs'), ...written.map((w) => join(docs, w))], { stdio: 'inherit' });
if (png.status !== 0) console.log('pictures: PNG rendering failed (Chromium missing?); the SVG files are written');
console.log(`wrote ${written.length} SVG files (and PNGs) in docs/`);
