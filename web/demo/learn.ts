// The walkthrough (learn.html): one section per step of the paper, each with its own
// view drawn by the package's viewer from one run of the engine in a Web Worker. The
// shape and the background size are shared; each section has its own control.
import 'katex/dist/katex.min.css';
import katex from 'katex';

import { poincareHopfTerm } from '../lib/analysis/irregular_minimum.js';
import { fieldAt, TriangleLocator, traceStreamline } from '../lib/analysis/streamline.js';
import type { MeshOptions, MeshResult } from '../lib/mesher.js';
import { createWorkerMesher, type FieldSnapshots, type WorkerMesher } from '../lib/worker/worker_mesher.js';
import { decodeShareState, SHARE_PREFIX } from '../lib/share_state.js';
import {
  COLOURS,
  createViewer,
  fitResult,
  jacobianRgb,
  LAYER_ORDER,
  layoutDrawing,
  markers,
  rgbCss,
  showField,
  showResult,
  thickLines,
  vertexScalarFill,
  type LayerName,
  type Viewer,
} from '../viewer/index.js';
import { drawEnergyPlot, drawHistogram } from './plots.js';

const $ = <T extends HTMLElement>(selector: string): T => document.querySelector<T>(selector)!;

/** State the browser test reads: the run, each section's last update. */
interface LearnState {
  state: 'loading' | 'ready' | 'error';
  busy: boolean;
  error?: string;
  result?: MeshResult;
  /** Per section (its data-section): how many times it was drawn. */
  drawn: Record<string, number>;
  /** The last triangle clicked in section 3.1 and its winding number. */
  clickedTriangle?: { triangle: number; winding: number };
  tracedLines: number;
  /** Section 4: the curve given a fixed count, and the layout edges whose count changed with the last run. */
  fixedCount?: { curve: string; segments: number; meshed: number };
  changedEdges: number;
  /** Section 4's own runs (with and without the count) are in progress. */
  countBusy: boolean;
}
declare global {
  interface Window {
    crossquadLearn: LearnState;
  }
}
const learn: LearnState = (window.crossquadLearn = {
  state: 'loading',
  busy: false,
  drawn: {},
  tracedLines: 0,
  changedEdges: 0,
  countBusy: false,
});
const drawn = (section: string): void => void (learn.drawn[section] = (learn.drawn[section] ?? 0) + 1);

// ---- equations and the table of contents ----
for (const el of document.querySelectorAll<HTMLElement>('[data-tex]'))
  katex.render(el.dataset.tex!, el, { displayMode: true, throwOnError: false });
$('#toc').innerHTML = [...document.querySelectorAll<HTMLElement>('section[data-section]')]
  .map((s) => `<a href="#${s.id}">${s.dataset.section}</a>`)
  .join('');

// ---- shapes ----
const examples = import.meta.glob<{ default: unknown }>('../../examples/*.json', { eager: true });
const shapes = new Map<string, unknown>();
for (const [path, module] of Object.entries(examples)) shapes.set(path.replace(/^.*\/(.*)\.json$/, '$1'), module.default);
const select = $<HTMLSelectElement>('#example');
for (const name of [...shapes.keys()].sort()) select.add(new Option(name.replace(/_/g, ' '), name, false, name === 'plate_with_hole'));
let geometry: unknown = shapes.get('plate_with_hole') ?? shapes.values().next().value;

// ---- views: one per section ----
function view(id: string, layers: readonly LayerName[]): Viewer {
  const v = createViewer($<HTMLDivElement>(id));
  for (const name of LAYER_ORDER) v.setLayerVisible(name, layers.includes(name));
  return v;
}
const views = {
  triangulation: view('#view-triangulation', ['triangles', 'triangleEdges', 'boundary']),
  laplace: view('#view-laplace', ['triangles', 'boundary', 'singularities']),
  normalisation: view('#view-normalisation', ['boundary', 'crosses', 'singularities']),
  singularities: view('#view-singularities', ['triangleEdges', 'boundary', 'crosses', 'singularities', 'sketch']),
  separatrices: view('#view-separatrices', ['boundary', 'crosses', 'separatrices', 'singularities', 'sketch']),
  blocks: view('#view-blocks', ['blocks', 'blockEdges', 'boundary', 'singularities', 'sketch']),
  quads: view('#view-quads', ['quads', 'quadEdges', 'blockEdges', 'boundary', 'sketch']),
  quality: view('#view-quality', ['quads', 'quadEdges', 'boundary', 'sketch']),
};

// ---- the engine ----
const status = $<HTMLSpanElement>('#status');
let mesher: WorkerMesher | undefined;
let result: MeshResult | undefined;
let baseBackground: number | undefined;
let baseQuad: number | undefined;
let generation = 0;

function options(): MeshOptions {
  const o: MeshOptions = {};
  const h = Number($<HTMLInputElement>('#h-scale').value);
  const q = Number($<HTMLInputElement>('#quad-scale').value);
  if (baseBackground !== undefined && h !== 1) o.backgroundSize = baseBackground * h;
  if (baseQuad !== undefined && q !== 1) o.size = baseQuad * q;
  return o;
}

async function run(): Promise<void> {
  if (!mesher) return;
  const my = ++generation;
  learn.busy = true;
  status.textContent = 'meshing…';
  try {
    const r = await mesher.mesh(geometry, options());
    if (my !== generation) return;
    result = r;
    learn.result = r;
    if ($<HTMLInputElement>('#h-scale').value === '1') baseBackground = r.options.backgroundSize;
    if ($<HTMLInputElement>('#quad-scale').value === '1') baseQuad = r.options.size;
    drawAll(r);
    void countRun();
    status.textContent = `${r.report.triangulation.triangles} triangles, ${r.report.quad?.quads ?? 0} quads`;
    learn.state = 'ready';
    learn.error = undefined;
    await normalisation(r, my);
  } catch (error) {
    if (my !== generation) return;
    learn.state = 'error';
    learn.error = error instanceof Error ? error.message : String(error);
    status.textContent = learn.error;
  } finally {
    if (my === generation) learn.busy = false;
  }
}

function drawAll(r: MeshResult): void {
  for (const v of Object.values(views)) {
    showResult(v, r);
    fitResult(v, r);
  }
  triangulationSection(r);
  laplaceSection(r);
  singularitiesSection(r);
  separatricesSection(r);
  blocksSection(r);
  quadsSection(r);
  qualitySection(r);
  representationSection();
}

// ---- 1.2 ----
function triangulationSection(r: MeshResult): void {
  const t = r.report.triangulation;
  $('#out-triangulation').textContent =
    `h = ${r.options.backgroundSize.toPrecision(3)}: ${t.vertices} vertices, ${t.triangles} triangles, smallest angle ${t.minAngleDeg.toFixed(1)}°`;
  drawn('1.2');
}

// ---- 2.2: a cross and its vector, on a 2D canvas ----
function representationSection(): void {
  const canvas = $<HTMLCanvasElement>('#view-representation');
  const theta = (Number($<HTMLInputElement>('#theta').value) * Math.PI) / 180;
  $('#theta-value').textContent =
    `${$<HTMLInputElement>('#theta').value}° (4θ = ${(4 * Number($<HTMLInputElement>('#theta').value)) % 360}°)`;
  const ratio = window.devicePixelRatio || 1;
  canvas.width = 460 * ratio;
  canvas.height = 340 * ratio;
  const g = canvas.getContext('2d')!;
  g.setTransform(ratio, 0, 0, ratio, 0, 0);
  g.clearRect(0, 0, 460, 340);
  g.font = '13px system-ui, sans-serif';
  const arrow = (cx: number, cy: number, a: number, r: number, colour: string, width: number): void => {
    g.strokeStyle = colour;
    g.lineWidth = width;
    g.beginPath();
    g.moveTo(cx, cy);
    g.lineTo(cx + r * Math.cos(a), cy - r * Math.sin(a));
    g.stroke();
  };
  // The cross: four arms.
  g.fillStyle = '#222';
  g.fillText('the cross: θ + kπ/2', 30, 30);
  for (let k = 0; k < 4; ++k) arrow(115, 180, theta + (k * Math.PI) / 2, 80, k === 0 ? COLOURS.separatrix : COLOURS.cross, 3);
  // The vector on the unit circle.
  g.fillText('u = (cos 4θ, sin 4θ)', 270, 30);
  g.strokeStyle = '#bbb';
  g.lineWidth = 1;
  g.beginPath();
  g.arc(345, 180, 80, 0, 2 * Math.PI);
  g.stroke();
  arrow(345, 180, 4 * theta, 80, COLOURS.vector, 3);
  drawn('2.2');
}
$('#theta').addEventListener('input', representationSection);

// ---- 2.3: |u| of the linear solve ----
function laplaceSection(r: MeshResult): void {
  const lin = r.field.linearField;
  const n = lin.length / 2;
  const norm = new Float64Array(n);
  let min = Infinity;
  for (let i = 0; i < n; ++i) min = Math.min(min, (norm[i] = Math.hypot(lin[2 * i]!, lin[2 * i + 1]!)));
  views.laplace.setLayer(
    'triangles',
    vertexScalarFill(r.triangulation, norm, (s) => [0.15 + 0.85 * s, 0.2 + 0.8 * s, 0.35 + 0.65 * s]),
  );
  $('#out-laplace').textContent =
    `|u| from ${min.toFixed(3)} to 1 (J = ${r.field.energyLinear.toPrecision(4)}); ${r.singularities.singularities.length} singularities after the normalisation`;
  drawn('2.3');
}

// ---- 2.4: the normalisation, step by step ----
let snapshots: FieldSnapshots | undefined;
async function normalisation(r: MeshResult, my: number): Promise<void> {
  const method = $<HTMLSelectElement>('#method').value as 'newton' | 'paper-lagrange' | 'paper-tangent';
  snapshots = await mesher!.fieldSnapshots(geometry, { ...options(), field: { method } }, { maxSnapshots: 30 });
  if (my !== generation) return;
  const slider = $<HTMLInputElement>('#iteration');
  slider.max = String(snapshots.snapshots.length - 1);
  slider.value = slider.max;
  showSnapshot(r);
}
function showSnapshot(r: MeshResult): void {
  if (!snapshots || snapshots.vertices !== r.triangulation.positions.length / 2) return;
  const k = Number($<HTMLInputElement>('#iteration').value);
  const s = snapshots.snapshots[k]!;
  showField(views.normalisation, r, { field: s.field, singularities: s.singularities });
  $('#iteration-value').textContent = `${s.iteration} of ${snapshots.totalIterations}`;
  $('#out-normalisation').textContent =
    `iteration ${s.iteration}: J = ${s.energy.toPrecision(6)}, ${s.singularities.singularities.length} singularities`;
  drawEnergyPlot($<HTMLCanvasElement>('#plot-energy'), {
    history: snapshots.energyHistory,
    linear: r.field.energyLinear,
    marker: s.iteration,
  });
  drawn('2.4');
}
$('#iteration').addEventListener('input', () => result && showSnapshot(result));
$('#method').addEventListener('change', () => result && void normalisation(result, generation));

// ---- 3.1: singularities, a triangle's winding, Poincare-Hopf ----
let locator: TriangleLocator | undefined;
function singularitiesSection(r: MeshResult): void {
  locator = new TriangleLocator(r.triangulation);
  const s = r.singularities.singularities;
  const v3 = s.filter((x) => x.valence === 3).length,
    v5 = s.filter((x) => x.valence === 5).length;
  let rhs = 0;
  r.geometry.domains.forEach((_, d) => (rhs += poincareHopfTerm(r.geometry, r.corners, d)));
  $('#out-singularities').textContent =
    `valence 3: ${v3}, valence 5: ${v5}: ${v3} − ${v5} = ${v3 - v5};  4χ − Σ(2 − n_c) = ${rhs}` +
    (learn.clickedTriangle
      ? `\ntriangle ${learn.clickedTriangle.triangle}: u turns by ${learn.clickedTriangle.winding} × 2π`
      : '\nclick a triangle');
  drawn('3.1');
}
views.singularities.setHooks({
  click(p) {
    if (!result || !locator) return;
    const hit = locator.locate(p.x, p.y);
    if (!hit) return;
    const tri = result.triangulation.triangles,
      f = result.field.field;
    let turn = 0;
    for (let j = 0; j < 3; ++j) {
      const a = tri[3 * hit.triangle + j]!,
        b = tri[3 * hit.triangle + ((j + 1) % 3)]!;
      let d = Math.atan2(f[2 * b + 1]!, f[2 * b]!) - Math.atan2(f[2 * a + 1]!, f[2 * a]!);
      while (d > Math.PI) d -= 2 * Math.PI;
      while (d < -Math.PI) d += 2 * Math.PI;
      turn += d;
    }
    const winding = Math.round(turn / (2 * Math.PI));
    learn.clickedTriangle = { triangle: hit.triangle, winding };
    const at = [0, 1, 2].map((j) => tri[3 * hit.triangle + j]!);
    const xy = at.flatMap((v) => [result!.triangulation.positions[2 * v]!, result!.triangulation.positions[2 * v + 1]!]);
    views.singularities.setLayer('sketch', markers(xy, winding === 0 ? '#999999' : winding > 0 ? COLOURS.valence3 : COLOURS.valence5, 9));
    singularitiesSection(result);
    $('#out-singularities').textContent +=
      winding === 0 ? ': regular' : winding === 1 ? ': valence 3' : winding === -1 ? ': valence 5' : '';
  },
});

// ---- 3.2: field lines through a clicked point ----
function separatricesSection(r: MeshResult): void {
  const n = r.layout.separatrices.length;
  $('#out-separatrices').textContent = `${n} separatrices; ${learn.tracedLines} field lines traced by clicking`;
  drawn('3.2');
}
views.separatrices.setHooks({
  click(p) {
    if (!result || !locator) return;
    const f = result.field.field;
    const u = fieldAt(result.triangulation, f, locator, p.x, p.y);
    if (!u) return;
    const base = Math.atan2(u[1], u[0]) / 4;
    const lines: Float64Array[] = [];
    for (let k = 0; k < 4; ++k) {
      const a = base + (k * Math.PI) / 2;
      lines.push(
        traceStreamline(result.triangulation, f, locator, [p.x, p.y], [Math.cos(a), Math.sin(a)], {
          step: result.options.backgroundSize / 3,
          maxSteps: 4000,
        }),
      );
    }
    const segments: number[] = [];
    for (const l of lines) for (let i = 0; i + 3 < l.length; i += 2) segments.push(l[i]!, l[i + 1]!, l[i + 2]!, l[i + 3]!);
    views.separatrices.setLayer('sketch', thickLines(Float64Array.from(segments), COLOURS.sketch, 2));
    learn.tracedLines += 4;
    separatricesSection(result);
  },
});

// ---- 3.3: blocks, three-sided ones marked ----
function blocksSection(r: MeshResult): void {
  const drawing = layoutDrawing(r.layout);
  const centres: number[] = [];
  r.layout.blocks.forEach((b, i) => {
    if (!b.threeSided || !drawing) return;
    const poly = drawing.blockPolygons[i]!;
    let x = 0,
      y = 0;
    for (let k = 0; k < poly.length; k += 2) {
      x += poly[k]!;
      y += poly[k + 1]!;
    }
    centres.push((2 * x) / poly.length, (2 * y) / poly.length);
  });
  views.blocks.setLayer('sketch', centres.length ? markers(centres, '#222222', 10) : undefined);
  $('#out-blocks').textContent = `${r.layout.blocks.length} blocks, ${centres.length} with three corners`;
  drawn('3.3');
}

// ---- 4: quads, and a curve's count fixed ----
type CurveJson = { id: string; segments?: number };
const curvesOf = (g: unknown): CurveJson[] => ((g as { curves?: CurveJson[] }).curves ?? []).filter((c) => typeof c?.id === 'string');
const countCurve = $<HTMLSelectElement>('#count-curve');
const countSegments = $<HTMLInputElement>('#count-segments');
/** The curves of the shape in the picker (after a shape change). */
function listCurves(): void {
  countCurve.replaceChildren(...curvesOf(geometry).map((c) => new Option(c.id, c.id)));
  countSegments.value = '';
}
/** The count typed for the picked curve, if a valid one is. */
function typedCount(): number | undefined {
  const n = Number(countSegments.value);
  return countSegments.value.trim() !== '' && Number.isInteger(n) && n >= 1 ? n : undefined;
}

function quadsSection(r: MeshResult): void {
  const seg = r.quads.edgeSegments;
  let lo = Infinity,
    hi = 0;
  for (const s of seg) if (s > 0) ((lo = Math.min(lo, s)), (hi = Math.max(hi, s)));
  $('#quad-scale-value').textContent = $<HTMLInputElement>('#quad-scale').value;
  $('#out-quads').textContent =
    `quad size ${r.options.size.toPrecision(3)}: ${r.report.quad?.quads ?? 0} quads; segments per layout edge ${lo} to ${hi}`;
  drawn('4');
}

/**
 * A count typed for a curve: the shape meshed whole (a fixed count is not shared out
 * between mirror halves) with and without it, on the same background, so the two
 * layouts are the same and the counts compare edge by edge: the edges that changed
 * are drawn thick. Only this section's view changes.
 */
let countGeneration = 0;
const baselines = new Map<string, MeshResult>();
async function countRun(): Promise<void> {
  const my = ++countGeneration;
  const n = typedCount();
  if (!mesher || !result || n === undefined) {
    learn.fixedCount = undefined;
    learn.changedEdges = 0;
    if (result) {
      showResult(views.quads, result);
      views.quads.setLayer('sketch', undefined);
      quadsSection(result);
    }
    return;
  }
  const curve = countCurve.value;
  learn.countBusy = true;
  try {
    const o: MeshOptions = { ...options(), symmetry: false, backgroundSize: result.options.backgroundSize, size: result.options.size };
    const key = JSON.stringify([select.value, o]);
    let baseline = baselines.get(key);
    if (!baseline) {
      baseline = await mesher.mesh(geometry, o);
      baselines.set(key, baseline);
    }
    const counted = structuredClone(geometry) as { curves: CurveJson[] };
    for (const c of counted.curves) if (c.id === curve) c.segments = n;
    const r = await mesher.mesh(counted, o);
    if (my !== countGeneration) return;
    showResult(views.quads, r);
    quadsSection(r);
    const seg = r.quads.edgeSegments,
      before = baseline.quads.edgeSegments;
    const offsets = r.layout.edgePointOffsets,
      points = r.layout.edgePoints;
    const lines: number[] = [];
    let changed = 0;
    if (before.length === seg.length)
      for (let e = 0; e < seg.length; ++e) {
        if (seg[e] === before[e]) continue;
        ++changed;
        for (let k = offsets[e]!; k + 1 < offsets[e + 1]!; ++k)
          lines.push(points[2 * k]!, points[2 * k + 1]!, points[2 * k + 2]!, points[2 * k + 3]!);
      }
    views.quads.setLayer('sketch', lines.length ? thickLines(Float64Array.from(lines), COLOURS.separatrix, 4) : undefined);
    const index = r.geometry.curves.findIndex((c) => c.id === curve);
    const meshed = r.quads.curveEdgeCurve.reduce((sum, c) => sum + (c === index ? 1 : 0), 0);
    learn.fixedCount = { curve, segments: n, meshed };
    learn.changedEdges = changed;
    $('#out-quads').textContent +=
      `; curve "${curve}" asked for ${n} segments has ${meshed}; ${changed} layout edges changed with it (thick), against the same mesh without the count`;
  } catch (error) {
    if (my !== countGeneration) return;
    learn.fixedCount = undefined;
    $('#out-quads').textContent = `curve "${curve}" with ${n} segments: ${error instanceof Error ? error.message : String(error)}`;
  } finally {
    if (my === countGeneration) learn.countBusy = false;
  }
}
countCurve.addEventListener('change', () => void countRun());
countSegments.addEventListener('change', () => void countRun());

// ---- quality ----
function qualitySection(r: MeshResult): void {
  const sj = r.quads.scaledJacobian;
  const order = [...sj.keys()].sort((a, b) => sj[a]! - sj[b]!).slice(0, 5);
  const centres: number[] = [];
  for (const q of order) {
    let x = 0,
      y = 0;
    for (let j = 0; j < 4; ++j) {
      const v = r.quads.quads[4 * q + j]!;
      x += r.quads.positions[2 * v]! / 4;
      y += r.quads.positions[2 * v + 1]! / 4;
    }
    centres.push(x, y);
  }
  views.quality.setLayer('sketch', markers(centres, 'rgba(0,0,0,0)', 18, '#d62728'));
  const stats = r.report.quad?.scaledJacobian;
  $('#out-quality').textContent = stats ? `scaled Jacobian min ${stats.min.toFixed(3)}, mean ${stats.mean.toFixed(3)}` : '';
  drawHistogram($<HTMLCanvasElement>('#plot-quality'), {
    values: Float64Array.from(sj),
    min: 0,
    max: 1,
    bins: 25,
    label: 'quad scaled Jacobian',
    colour: (x) => rgbCss(jacobianRgb(x)),
  });
  drawn('quality');
}

// ---- shared controls ----
select.addEventListener('change', () => {
  geometry = shapes.get(select.value);
  listCurves();
  baseBackground = baseQuad = undefined;
  $<HTMLInputElement>('#h-scale').value = '1';
  $<HTMLInputElement>('#quad-scale').value = '1';
  void run();
});
$('#h-scale').addEventListener('change', () => {
  $('#h-value').textContent = $<HTMLInputElement>('#h-scale').value;
  void run();
});
$('#quad-scale').addEventListener('change', () => void run());

// ---- start: a shared link (#s=, the demo's) gives the shape ----
representationSection();
if (location.hash.startsWith(`#${SHARE_PREFIX}`)) {
  try {
    geometry = (await decodeShareState(location.hash.slice(1 + SHARE_PREFIX.length))).geometry;
  } catch (error) {
    status.textContent = error instanceof Error ? error.message : String(error);
  }
}
listCurves();
try {
  mesher = await createWorkerMesher({
    createWorker: () => new Worker(new URL('../lib/worker/mesher.worker.ts', import.meta.url), { type: 'module' }),
  });
  await run();
} catch (error) {
  learn.state = 'error';
  learn.error = `could not start the WebAssembly core: ${error instanceof Error ? error.message : String(error)}`;
  status.textContent = learn.error;
}
