// The demo page: a geometry (preset, sketch or pasted), meshed in a Web Worker with
// every stage drawn as a layer of a three.js view. Runs are scheduled so the page
// stays responsive: a new request cancels a stale run, and while a vertex is dragged
// the mesh follows (a run in progress finishes first, unless it is slow).
// `window.crossquadDemo` exposes the state for the browser tests.
import { decodeShareState, encodeShareState, SHARE_PREFIX } from '../lib/share_state.js';
import { isInputError } from '../lib/errors.js';
import type { MeshOptions } from '../lib/mesher.js';
import { createWorkerMesher, type FieldSnapshots, type WorkerMesher } from '../lib/worker/worker_mesher.js';
import { COLOURS, domainColour, jacobianGradientCss, jacobianRgb, rgbCss } from '../viewer/index.js';
import { quadMinAngles, triangleMinAngles } from '../viewer/index.js';
import { createViewer, type LayerName } from '../viewer/index.js';
import {
  asGeometryJson,
  cloneGeometry,
  deleteLoop,
  emptyGeometry,
  fillHole,
  geometryFromText,
  loopRows,
  renameDomain,
  type GeometryJson,
} from './document.js';
import { createEditor } from './editor.js';
import { download, downloadDataUrl, quadExports, resultJsonText, resultSvg } from './export.js';
import { drawEnergyPlot, drawHistogram } from './plots.js';
import { availableLayers, clearResult, showField, showResult, type FieldView } from '../viewer/index.js';
import type { MeshResult } from '../lib/mesher.js';

const DEFAULT_EXAMPLE = 'plate_with_hole';

interface DemoState {
  state: 'loading' | 'ready' | 'error';
  /** The preset name, or "sketch" / "pasted" / a file name. */
  example: string;
  result?: MeshResult;
  error?: string;
  /** A run is in progress. */
  busy: boolean;
  runs: { started: number; finished: number; cancelled: number; failed: number };
  workersStarted: number;
  /** Milliseconds from page start to the first mesh. */
  firstMeshMs?: number;
  stepThrough?: { snapshots: number; index: number; iteration: number };
  /** Page coordinates of a geometry point (for tests that click or drag in the view). */
  clientOf?: (x: number, y: number) => { clientX: number; clientY: number };
  /** The geometry JSON being meshed. */
  geometry?: unknown;
  /** The last link made by "copy a link" (the address bar has it too). */
  shareUrl?: string;
  /** Why the link the page was opened with could not be read. */
  shareError?: string;
}

declare global {
  interface Window {
    crossquadDemo: DemoState;
  }
}

// ---- presets ----
const exampleModules = import.meta.glob<{ default: unknown }>('../../examples/*.json', { eager: true });
const presets = new Map<string, GeometryJson>();
for (const [path, module] of Object.entries(exampleModules)) presets.set(path.replace(/^.*\/(.*)\.json$/, '$1'), asGeometryJson(module.default));

const $ = <T extends HTMLElement>(selector: string): T => document.querySelector<T>(selector)!;
const select = $<HTMLSelectElement>('#example');
const status = $<HTMLParagraphElement>('#status');
const warningsView = $<HTMLDivElement>('#warnings');
const reportView = $<HTMLPreElement>('#report');
const figuresView = $<HTMLTableElement>('#figures');
const legend = $<HTMLDivElement>('#legend');
const hud = $<HTMLDivElement>('#hud');
const layersView = $<HTMLDivElement>('#layers');
const loopsView = $<HTMLDivElement>('#loops');
const energyCanvas = $<HTMLCanvasElement>('#energy-plot');
const angleCanvas = $<HTMLCanvasElement>('#hist-angle');
const jacobianCanvas = $<HTMLCanvasElement>('#hist-jacobian');
const stepSlider = $<HTMLInputElement>('#step-slider');
const stepLabel = $<HTMLDivElement>('#step-label');

const requested = new URLSearchParams(location.search).get('example');
const firstExample = requested && presets.has(requested) ? requested : presets.has(DEFAULT_EXAMPLE) ? DEFAULT_EXAMPLE : [...presets.keys()][0]!;
for (const name of [...presets.keys()].sort()) select.add(new Option(name.replace(/_/g, ' '), name, false, name === firstExample));

const pageStart = performance.now();
window.crossquadDemo = { state: 'loading', example: firstExample, busy: false, runs: { started: 0, finished: 0, cancelled: 0, failed: 0 }, workersStarted: 0 };
const demo = window.crossquadDemo;
demo.clientOf = (x, y) => viewer.clientFromWorld({ x, y });

// ---- the document being meshed ----
let geometry: GeometryJson = cloneGeometry(presets.get(firstExample)!);
let source = firstExample;
let result: MeshResult | undefined;
let snapshots: FieldSnapshots | undefined;
let stepIndex = 0;

const viewer = createViewer($<HTMLDivElement>('#view'));

function setStatus(state: DemoState['state'] | 'busy', text: string): void {
  status.textContent = text;
  if (state !== 'busy') {
    status.dataset.state = state;
    demo.state = state;
  }
}

function setBusy(busy: boolean): void {
  demo.busy = busy;
  status.dataset.busy = String(busy);
}

function message(text: string): void {
  hud.textContent = text;
}

// ---- options ----
const numberInput = (id: string): number | undefined => {
  const raw = $<HTMLInputElement>(id).value.trim();
  if (raw === '') return undefined;
  return Number(raw);
};

function meshOptions(): MeshOptions {
  const options: MeshOptions = { mode: $<HTMLSelectElement>('#mode').value as 'joint' | 'separate' };
  const backgroundSize = numberInput('#size');
  const size = numberInput('#quad-size');
  // Passed as typed (also when invalid): the library's InputError names the option.
  if (backgroundSize !== undefined) options.backgroundSize = backgroundSize;
  if (size !== undefined) options.size = size;
  const field: NonNullable<MeshOptions['field']> = { method: $<HTMLSelectElement>('#method').value as 'newton' };
  const maxIterations = numberInput('#max-iterations');
  const tolerance = numberInput('#tolerance');
  if (maxIterations !== undefined) field.maxIterations = Math.max(0, Math.round(maxIterations));
  if (tolerance !== undefined) field.tolerance = tolerance;
  options.field = field;
  return options;
}

// ---- layers ----
const LAYERS: { name: LayerName; label: string; on: boolean; swatch?: string }[] = [
  { name: 'triangles', label: 'background triangulation (by domain)', on: true, swatch: domainColour(0) },
  { name: 'triangleEdges', label: 'triangle edges', on: false, swatch: COLOURS.triangleEdge },
  { name: 'boundary', label: 'boundary and interfaces', on: true, swatch: COLOURS.boundary },
  { name: 'vectors', label: 'representation vectors u', on: false, swatch: COLOURS.vector },
  { name: 'crosses', label: 'crosses', on: false, swatch: COLOURS.cross },
  { name: 'singularities', label: 'singularities', on: true, swatch: COLOURS.valence3 },
  { name: 'separatrices', label: 'separatrices', on: true, swatch: COLOURS.separatrix },
  { name: 'mirrorAxes', label: 'mirror axes (the part solved, then reflected)', on: true, swatch: COLOURS.mirrorAxis },
  { name: 'blocks', label: 'blocks (one colour each)', on: false },
  { name: 'blockEdges', label: 'block edges', on: false, swatch: COLOURS.blockEdge },
  { name: 'quads', label: 'quad mesh (scaled Jacobian)', on: true },
  { name: 'quadEdges', label: 'quad edges', on: true, swatch: COLOURS.quadEdge },
  { name: 'sketch', label: 'editable outline', on: true, swatch: COLOURS.sketch },
];
const layerBoxes = new Map<LayerName, HTMLInputElement>();
for (const layer of LAYERS) {
  const label = document.createElement('label');
  label.className = 'inline';
  label.dataset.layer = layer.name;
  const box = document.createElement('input');
  box.type = 'checkbox';
  box.checked = layer.on;
  box.id = `layer-${layer.name}`;
  box.addEventListener('change', () => {
    viewer.setLayerVisible(layer.name, box.checked);
    updateLegend();
  });
  label.append(box, ` ${layer.label} `);
  if (layer.swatch) {
    const s = document.createElement('span');
    s.className = 'swatch';
    s.style.background = layer.swatch;
    label.append(s);
  }
  layersView.append(label);
  layerBoxes.set(layer.name, box);
  viewer.setLayerVisible(layer.name, layer.on);
}

function visibleLayers(): Set<LayerName> {
  const available = availableLayers(result);
  return new Set(LAYERS.filter((l) => layerBoxes.get(l.name)!.checked && available.has(l.name)).map((l) => l.name));
}

function updateLayerAvailability(): void {
  const available = availableLayers(result);
  for (const layer of LAYERS) {
    if (layer.name === 'sketch') continue;
    const label = layersView.querySelector<HTMLLabelElement>(`label[data-layer=${layer.name}]`)!;
    const has = available.has(layer.name);
    label.classList.toggle('unavailable', !has);
    label.title = has ? '' : 'this stage has not produced anything (yet) for this geometry';
  }
}

function updateLegend(): void {
  const parts: string[] = [];
  const visible = visibleLayers();
  if (result && visible.has('triangles'))
    result.geometry.domains.forEach((d, i) => parts.push(`<div><span class="swatch" style="background:${domainColour(i)}"></span> domain ${escapeHtml(d.id)}</div>`));
  const s = snapshotView()?.singularities ?? result?.singularities;
  if (s && visible.has('singularities')) {
    parts.push(`<div><span class="dot" style="background:${COLOURS.valence3}"></span> valence 3 singularity (${s.valence3})</div>`);
    parts.push(`<div><span class="dot" style="background:${COLOURS.valence5}"></span> valence 5 singularity (${s.valence5})</div>`);
    if (s.concaveCorners.length) parts.push(`<div><span class="dot" style="background:${COLOURS.concaveCorner}"></span> concave corner (${s.concaveCorners.length})</div>`);
  }
  if (result && visible.has('separatrices')) parts.push(`<div><span class="swatch" style="background:${COLOURS.separatrix}"></span> separatrix</div>`);
  const symmetry = result?.report.symmetry;
  if (symmetry && visible.has('mirrorAxes'))
    parts.push(`<div><span class="swatch" style="background:${COLOURS.mirrorAxis}"></span> mirror axis (${symmetry.copies === 4 ? 'quarter' : 'half'} solved)</div>`);
  if (result && visible.has('quads'))
    parts.push(
      `<div>scaled Jacobian</div><div class="bar" style="background:${jacobianGradientCss()}"></div><div class="ticks"><span>0</span><span>0.5</span><span>1</span></div>` +
        `<div><span class="swatch" style="background:${COLOURS.inverted}"></span> inverted (&lt; 0)</div>`,
    );
  legend.innerHTML = parts.join('');
  legend.style.display = parts.length ? '' : 'none';
}

function escapeHtml(s: string): string {
  return s.replace(/[&<>"']/g, (c) => `&#${c.charCodeAt(0)};`);
}

// ---- the editor and the loops panel ----
const editor = createEditor(viewer, {
  geometry: () => geometry,
  changed(live) {
    if (source !== 'sketch' && !source.endsWith('(edited)')) source = `${source} (edited)`;
    demo.example = source;
    renderLoops();
    if (live && !$<HTMLInputElement>('#live').checked) return;
    requestRun({ live });
  },
  domainAt(p) {
    if (!result) return undefined;
    const t = result.triangulation;
    const P = t.positions;
    for (let i = 0; i < t.triangles.length; i += 3) {
      const a = t.triangles[i]!, b = t.triangles[i + 1]!, c = t.triangles[i + 2]!;
      const s1 = (P[2 * b]! - P[2 * a]!) * (p.y - P[2 * a + 1]!) - (P[2 * b + 1]! - P[2 * a + 1]!) * (p.x - P[2 * a]!);
      const s2 = (P[2 * c]! - P[2 * b]!) * (p.y - P[2 * b + 1]!) - (P[2 * c + 1]! - P[2 * b + 1]!) * (p.x - P[2 * b]!);
      const s3 = (P[2 * a]! - P[2 * c]!) * (p.y - P[2 * c + 1]!) - (P[2 * a + 1]! - P[2 * c + 1]!) * (p.x - P[2 * c]!);
      if ((s1 >= 0 && s2 >= 0 && s3 >= 0) || (s1 <= 0 && s2 <= 0 && s3 <= 0)) {
        // The triangle's domain in the mesh is the result's; map back to the JSON's id.
        return result.geometry.domains[t.triangleDomain[i / 3]!]?.id;
      }
    }
    return undefined;
  },
  message,
  meshed: () => result !== undefined && !demo.busy,
});

function renderLoops(): void {
  loopsView.replaceChildren();
  for (const row of loopRows(geometry)) {
    const div = document.createElement('div');
    div.className = 'loop';
    const what = document.createElement('span');
    if (row.role === 'outer') {
      const name = document.createElement('input');
      name.type = 'text';
      name.value = row.domain;
      name.title = 'domain name (the loop is its outer boundary)';
      name.addEventListener('change', () => edit(() => renameDomain(geometry, row.domain, name.value)));
      what.append(name);
      if (row.partner) what.append(` in ${row.partner}`);
    } else {
      what.textContent = `hole of ${row.domain}${row.partner ? ` (filled by ${row.partner})` : ''}`;
    }
    what.title = `curves: ${row.curves.join(', ')}`;
    const fill = document.createElement('button');
    fill.textContent = row.role === 'hole' && !row.partner ? 'fill' : '';
    fill.disabled = !(row.role === 'hole' && !row.partner);
    fill.title = 'assign a new domain to this hole (its boundary becomes an interface)';
    if (!fill.disabled) fill.addEventListener('click', () => edit(() => fillHole(geometry, row.domain, row.loopIndex)));
    else fill.style.visibility = 'hidden';
    const del = document.createElement('button');
    del.textContent = '✕';
    del.title = row.role === 'outer' ? `delete domain ${row.domain}` : 'delete this hole';
    del.addEventListener('click', () => edit(() => deleteLoop(geometry, row.domain, row.loopIndex)));
    div.append(what, fill, del);
    loopsView.append(div);
  }
  if (!geometry.domains.length) loopsView.innerHTML = '<p class="hint">No loops yet: press "Draw loop" and click in the view.</p>';
}

function edit(change: () => void): void {
  try {
    change();
  } catch (error) {
    message(error instanceof Error ? error.message : String(error));
    return;
  }
  if (source !== 'sketch' && !source.endsWith('(edited)')) source = `${source} (edited)`;
  demo.example = source;
  renderLoops();
  editor.redraw();
  requestRun();
}

function setGeometry(g: GeometryJson, name: string, fit = true): void {
  geometry = g;
  source = name;
  demo.example = name;
  exitStepThrough();
  renderLoops();
  editor.redraw();
  if (fit) fitToGeometry();
  requestRun();
}

function fitToGeometry(): void {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  const outline = result?.triangulation.positions;
  if (outline?.length) {
    for (let i = 0; i < outline.length; i += 2) {
      minX = Math.min(minX, outline[i]!); maxX = Math.max(maxX, outline[i]!); minY = Math.min(minY, outline[i + 1]!); maxY = Math.max(maxY, outline[i + 1]!);
    }
  }
  for (const c of geometry.curves) {
    const pts = c.points ?? (c.center && c.radius ? [[c.center[0] - c.radius, c.center[1] - c.radius], [c.center[0] + c.radius, c.center[1] + c.radius]] : []);
    for (const p of pts) {
      minX = Math.min(minX, p[0]!); maxX = Math.max(maxX, p[0]!); minY = Math.min(minY, p[1]!); maxY = Math.max(maxY, p[1]!);
    }
  }
  if (Number.isFinite(minX)) viewer.fit({ minX, minY, maxX, maxY });
  else viewer.fit({ minX: -1, minY: -1, maxX: 1, maxY: 1 });
}

// ---- running the mesher ----
let mesher: WorkerMesher | undefined;
let controller: AbortController | undefined;
let runStarted = 0;
let lastRunMs = 300;
let pendingLive = false;
let fitAfterRun = true;

/** While dragging, a run in progress is left to finish unless it takes this much longer than the last one. */
const LIVE_PATIENCE = 3;

function requestRun(opts: { live?: boolean } = {}): void {
  if (!mesher) return;
  if (controller) {
    const age = performance.now() - runStarted;
    if (opts.live && age < Math.max(400, LIVE_PATIENCE * lastRunMs)) {
      pendingLive = true;
      return;
    }
    controller.abort();
    demo.runs.cancelled++;
  }
  startRun();
}

function startRun(): void {
  const m = mesher!;
  const my = new AbortController();
  controller = my;
  pendingLive = false;
  runStarted = performance.now();
  demo.runs.started++;
  setBusy(true);
  setStatus('busy', `meshing ${source}`);
  const input = cloneGeometry(geometry);
  demo.geometry = input;
  const options = meshOptions();
  if (!input.domains.length) {
    controller = undefined;
    setBusy(false);
    result = undefined;
    clearResult(viewer);
    setStatus('error', 'nothing to mesh: draw a loop (press "Draw loop", click points, close it)');
    demo.error = status.textContent ?? '';
    afterResult();
    return;
  }
  let iterations = 0;
  m.mesh(input, { ...options, onFieldIteration: () => void iterations++ }, { signal: my.signal }).then(
    (r) => {
      if (controller !== my) return;
      lastRunMs = performance.now() - runStarted;
      demo.runs.finished++;
      result = r as MeshResult;
      demo.result = result;
      demo.error = undefined;
      demo.firstMeshMs ??= Math.round(performance.now() - pageStart);
      exitStepThrough(false);
      showResult(viewer, result);
      if (fitAfterRun) {
        fitToGeometry();
        fitAfterRun = false;
      }
      const { triangulation: t, field: f, singularities: sg, layout: l, quad: q } = r.report;
      setStatus(
        'ready',
        `${source}: ` +
          (t ? `${t.triangles} triangles (min angle ${t.minAngleDeg.toFixed(1)}°)` : '') +
          (f ? `; field ${f.iterations} iterations` : '') +
          (sg ? `; ${sg.valence3}×val 3, ${sg.valence5}×val 5` : '') +
          (l ? `; ${l.blocks} blocks` : '') +
          (q ? `; ${q.quads} quads, ${q.inverted} inverted, min scaled Jacobian ${q.scaledJacobian.min.toFixed(3)}` : '') +
          ` (${Math.round(lastRunMs)} ms)`,
      );
      afterResult();
    },
    (error: unknown) => {
      if (controller !== my) return; // cancelled or superseded: a newer run is on its way
      if (error instanceof DOMException && error.name === 'AbortError') return;
      demo.runs.failed++;
      const text = error instanceof Error ? error.message : String(error);
      const kind = isInputError(error) ? 'input' : 'internal error';
      setStatus('error', `${kind === 'input' ? '' : 'internal error: '}${text}`);
      demo.error = text;
      afterResult();
    },
  ).finally(() => {
    if (controller !== my) return;
    controller = undefined;
    setBusy(false);
    demo.workersStarted = m.workersStarted;
    if (pendingLive) startRun();
    else editor.redraw(); // the outline is drawn only while it differs from the meshed boundary
  });
}

// ---- panels after a result ----
function afterResult(): void {
  updateLayerAvailability();
  updateLegend();
  updateFigures();
  updatePlots();
  updateExports();
  warningsView.textContent = result?.report.warnings.join('\n') ?? '';
}

function fmt(v: number | undefined, digits = 3): string {
  if (v === undefined || !Number.isFinite(v)) return '–';
  if (Number.isInteger(v)) return String(v);
  const a = Math.abs(v);
  return a !== 0 && (a < 1e-3 || a >= 1e5) ? v.toExponential(2) : Number(v.toPrecision(digits)).toString();
}

function updateFigures(): void {
  const rows: [string, string][] = [];
  const group = (name: string): void => void rows.push([`#${name}`, '']);
  if (result) {
    const r = result.report;
    group('input');
    rows.push(['domains / curves', `${r.input.domains} / ${r.input.curves}`], ['corners (concave)', `${r.input.corners} (${r.input.concaveCorners})`]);
    if (r.triangulation) {
    group('background triangulation');
    rows.push(
      ['h', fmt(r.options.backgroundSize)],
      ['vertices / triangles', `${r.triangulation.vertices} / ${r.triangulation.triangles}`],
      ['min angle (1st pct)', `${fmt(r.triangulation.minAngleDeg)}° (${fmt(r.triangulation.p1MinAngleDeg)}°)`],
      ['max angle', `${fmt(r.triangulation.maxAngleDeg)}°`],
      ['edge / h', `${fmt(r.triangulation.minEdgeOverH)} – ${fmt(r.triangulation.maxEdgeOverH)}`],
    );
    }
    if (r.symmetry) {
      group('mirror symmetry');
      rows.push(
        ['axes', String(r.symmetry.axes.length)],
        ['solved on', `${r.symmetry.copies === 4 ? 'a quarter' : 'a half'}: ${r.symmetry.fundamentalTriangles} triangles`],
      );
    }
    if (r.field) {
      group('cross field');
      rows.push(
        ['solver', r.field.solver],
        ['iterations / linear solves', `${r.field.iterations} / ${r.field.linearSolves}`],
        ['J linear → final', `${fmt(r.field.energyLinear)} → ${fmt(r.field.energyFinal)}`],
        ['max | |u| − 1 |', fmt(r.field.maxNormDeviation)],
        ['converged', r.field.converged ? 'yes' : 'no'],
      );
    }
    if (r.singularities) {
      group('singularities');
      rows.push(
        ['valence 3 / 5', `${r.singularities.valence3} / ${r.singularities.valence5}`],
        ['concave corners', String(r.singularities.concaveCorners)],
        ['boundary winding resolved', r.singularities.boundaryResolved ? 'yes' : 'no'],
      );
    }
    for (const stage of ['layout', 'quad'] as const) {
      const section = r[stage] as unknown as Record<string, unknown> | undefined;
      if (section && typeof section === 'object') {
        group(stage === 'layout' ? 'blocks' : 'quad mesh');
        for (const [k, v] of Object.entries(section)) {
          if (k === 'perDomain') continue;
          if (typeof v !== 'object') rows.push([k, typeof v === 'number' ? fmt(v) : String(v)]);
          else if (v && 'min' in v) {
            const m = v as { min: number; mean?: number };
            rows.push([`${k} min / mean`, `${fmt(m.min)} / ${fmt(m.mean)}`]);
          }
        }
      }
    }
    group('time (ms)');
    for (const [k, v] of Object.entries(r.timingsMs)) if (v !== undefined) rows.push([k, fmt(v, 4)]);
    if (demo.firstMeshMs !== undefined) rows.push(['page load → first mesh', String(demo.firstMeshMs)]);
  }
  figuresView.innerHTML = rows
    .map(([k, v]) => (k.startsWith('#') ? `<tr class="group"><td colspan="2">${escapeHtml(k.slice(1))}</td></tr>` : `<tr><td>${escapeHtml(k)}</td><td>${escapeHtml(v)}</td></tr>`))
    .join('');
  reportView.textContent = result ? JSON.stringify(result.report, null, 2) : '';
}

function updatePlots(): void {
  const snapshot = snapshots?.snapshots[stepIndex];
  drawEnergyPlot(
    energyCanvas,
    result?.field ? { history: result.field.energyHistory, linear: result.field.energyLinear, ...(snapshot ? { marker: snapshot.iteration } : {}) } : undefined,
  );
  drawHistogram(
    angleCanvas,
    result
      ? { values: triangleMinAngles(result.triangulation), min: 0, max: 60, bins: 30, label: 'triangle min angle (°)', colour: (x) => (x < 20 ? '#d62728' : '#6c9bd2') }
      : undefined,
  );
  const quads = (result?.quads?.quads.length ? result.quads : undefined);
  if (quads) {
    drawHistogram(jacobianCanvas, { values: Float64Array.from(quads.scaledJacobian), min: 0, max: 1, bins: 25, label: 'quad scaled Jacobian', colour: (x) => rgbCss(jacobianRgb(x)) });
    drawHistogram(angleCanvas, { values: quadMinAngles(quads), min: 0, max: 90, bins: 30, label: 'quad min angle (°)', colour: (x) => (x < 30 ? '#d62728' : '#6c9bd2') });
  } else drawHistogram(jacobianCanvas, undefined);
}

function updateExports(): void {
  const has = result !== undefined;
  for (const id of ['#export-svg', '#export-png', '#export-json']) $<HTMLButtonElement>(id).disabled = !has;
  const quads = result ? quadExports(result) : undefined;
  $<HTMLButtonElement>('#export-msh').disabled = !quads;
  $<HTMLButtonElement>('#export-vtk').disabled = !quads;
}

// ---- step-through ----
let snapshotController: AbortController | undefined;
let playTimer: number | undefined;

function snapshotView(): FieldView | undefined {
  const s = snapshots?.snapshots[stepIndex];
  return s ? { field: s.field, singularities: s.singularities } : undefined;
}

function setStepButtons(active: boolean): void {
  for (const id of ['#step-prev', '#step-next', '#step-play', '#step-exit']) $<HTMLButtonElement>(id).disabled = !active;
  stepSlider.disabled = !active;
}

function exitStepThrough(redraw = true): void {
  snapshotController?.abort();
  snapshotController = undefined;
  if (playTimer !== undefined) clearInterval(playTimer);
  playTimer = undefined;
  $<HTMLButtonElement>('#step-play').textContent = 'play';
  const had = snapshots !== undefined;
  snapshots = undefined;
  demo.stepThrough = undefined;
  setStepButtons(false);
  stepLabel.textContent = 'J against iteration of the final solve.';
  if (had && redraw && result) {
    showField(viewer, result, { field: result.field.field, singularities: result.singularities });
    updateLegend();
    updatePlots();
  }
}

function showStep(index: number): void {
  if (!snapshots || !result) return;
  stepIndex = Math.max(0, Math.min(snapshots.snapshots.length - 1, index));
  stepSlider.value = String(stepIndex);
  const s = snapshots.snapshots[stepIndex]!;
  showField(viewer, result, { field: s.field, singularities: s.singularities });
  demo.stepThrough = { snapshots: snapshots.snapshots.length, index: stepIndex, iteration: s.iteration };
  stepLabel.textContent = `iteration ${s.iteration} of ${snapshots.totalIterations}: J = ${fmt(s.energy, 6)}, ${s.singularities.valence3}×val 3, ${s.singularities.valence5}×val 5`;
  updateLegend();
  updatePlots();
}

async function startStepThrough(): Promise<void> {
  if (!mesher || !result) return;
  exitStepThrough();
  const my = new AbortController();
  snapshotController = my;
  const forResult = result;
  stepLabel.textContent = 'replaying the normalisation…';
  try {
    const s = await mesher.fieldSnapshots(cloneGeometry(geometry), meshOptions(), {
      signal: my.signal,
      onProgress: (done, total) => (stepLabel.textContent = `replaying the normalisation: ${done} / ${total}`),
    });
    if (snapshotController !== my || result !== forResult) return;
    if (s.vertices !== forResult.triangulation.positions.length / 2) throw new Error('the replay met a different triangulation');
    snapshots = s;
    stepSlider.max = String(s.snapshots.length - 1);
    setStepButtons(true);
    showStep(0);
  } catch (error) {
    if (snapshotController !== my) return;
    if (error instanceof DOMException && error.name === 'AbortError') return;
    stepLabel.textContent = `step-through failed: ${error instanceof Error ? error.message : String(error)}`;
  }
}

$('#step-start').addEventListener('click', () => void startStepThrough());
$('#step-prev').addEventListener('click', () => showStep(stepIndex - 1));
$('#step-next').addEventListener('click', () => showStep(stepIndex + 1));
$('#step-exit').addEventListener('click', () => exitStepThrough());
stepSlider.addEventListener('input', () => showStep(Number(stepSlider.value)));
$('#step-play').addEventListener('click', () => {
  const button = $<HTMLButtonElement>('#step-play');
  if (playTimer !== undefined) {
    clearInterval(playTimer);
    playTimer = undefined;
    button.textContent = 'play';
    return;
  }
  if (snapshots && stepIndex >= snapshots.snapshots.length - 1) showStep(0);
  button.textContent = 'pause';
  playTimer = window.setInterval(() => {
    if (!snapshots || stepIndex >= snapshots.snapshots.length - 1) {
      clearInterval(playTimer);
      playTimer = undefined;
      button.textContent = 'play';
      return;
    }
    showStep(stepIndex + 1);
  }, 350);
});

// ---- controls ----
select.addEventListener('change', () => {
  fitAfterRun = true;
  setGeometry(cloneGeometry(presets.get(select.value)!), select.value, false);
});
$('#reset').addEventListener('click', () => {
  fitAfterRun = true;
  setGeometry(cloneGeometry(presets.get(select.value)!), select.value, false);
});
$('#new-sketch').addEventListener('click', () => {
  result = undefined;
  demo.result = undefined;
  clearResult(viewer);
  setGeometry(emptyGeometry(), 'sketch', true);
  setTool('draw');
});
for (const id of ['#size', '#quad-size', '#mode', '#method', '#max-iterations', '#tolerance'])
  $(id).addEventListener('change', () => {
    exitStepThrough();
    requestRun();
  });
$<HTMLInputElement>('#show-handles').addEventListener('change', (e) => (editor.showHandles = (e.target as HTMLInputElement).checked));

function loadText(text: string, name: string): void {
  try {
    const g = geometryFromText(text, $<HTMLInputElement>('#flip-svg').checked, name);
    fitAfterRun = true;
    setGeometry(g, g.name || name, true);
  } catch (error) {
    setStatus('error', error instanceof Error ? error.message : String(error));
    demo.error = status.textContent ?? '';
  }
}
$('#load-paste').addEventListener('click', () => loadText($<HTMLTextAreaElement>('#paste').value, 'pasted'));
$<HTMLInputElement>('#file').addEventListener('change', async (e) => {
  const file = (e.target as HTMLInputElement).files?.[0];
  if (file) loadText(await file.text(), file.name.replace(/\.(json|svg)$/i, ''));
});

function setTool(tool: 'edit' | 'draw'): void {
  editor.setMode(tool);
  $('#tool-edit').classList.toggle('on', tool === 'edit');
  $('#tool-draw').classList.toggle('on', tool === 'draw');
  $<HTMLButtonElement>('#tool-close').disabled = tool !== 'draw';
  message(tool === 'draw' ? 'click to add points; click the first point, double-click or Enter to close' : 'drag a vertex to move it; drag the background to pan, wheel to zoom');
}
$('#tool-edit').addEventListener('click', () => setTool('edit'));
$('#tool-draw').addEventListener('click', () => setTool('draw'));
$('#tool-close').addEventListener('click', () => editor.finishDraft());
$('#tool-fit').addEventListener('click', () => fitToGeometry());
window.addEventListener('keydown', (e) => {
  const target = e.target as HTMLElement;
  if (target.matches('input, textarea, select')) return;
  if (editor.mode !== 'draw') return;
  if (e.key === 'Enter') editor.finishDraft();
  else if (e.key === 'Escape') editor.cancelDraft();
  else if (e.key === 'Backspace') {
    e.preventDefault();
    editor.undoPoint();
  }
});

// ---- exports ----
const baseName = (): string => (result?.geometry.name || source).replace(/[^\w.-]+/g, '_');
$('#export-svg').addEventListener('click', () => result && download(`${baseName()}.svg`, resultSvg(result, visibleLayers(), snapshotView()), 'image/svg+xml'));
$('#export-png').addEventListener('click', () => downloadDataUrl(`${baseName()}.png`, viewer.toPng()));
$('#export-json').addEventListener('click', () => result && download(`${baseName()}.json`, resultJsonText(result), 'application/json'));
$('#export-geometry').addEventListener('click', () => download(`${baseName()}_geometry.json`, JSON.stringify(geometry, null, 1), 'application/json'));
$('#export-msh').addEventListener('click', () => {
  const q = result && quadExports(result);
  if (q) download(`${baseName()}.msh`, q.msh());
});
$('#export-vtk').addEventListener('click', () => {
  const q = result && quadExports(result);
  if (q) download(`${baseName()}.vtk`, q.vtk());
});

// ---- shareable links: the geometry and the options in the address (#s=...) ----
/** The panel's fields a link carries, by option name. */
const SHARED_FIELDS = {
  backgroundSize: '#size',
  size: '#quad-size',
  mode: '#mode',
  method: '#method',
  maxIterations: '#max-iterations',
  tolerance: '#tolerance',
} as const;

function panelOptions(): Record<string, string> {
  const out: Record<string, string> = {};
  for (const [name, selector] of Object.entries(SHARED_FIELDS)) {
    const value = $<HTMLInputElement | HTMLSelectElement>(selector).value;
    if (value !== '') out[name] = value;
  }
  return out;
}

$('#share-link').addEventListener('click', () => {
  void encodeShareState({ geometry, options: panelOptions() }).then(async (text) => {
    const url = `${location.origin}${location.pathname}#${SHARE_PREFIX}${text}`;
    history.replaceState(null, '', url);
    demo.shareUrl = url;
    try {
      await navigator.clipboard.writeText(url);
      message(`link copied (${url.length} characters)`);
    } catch {
      message(`the link is in the address bar (${url.length} characters)`);
    }
  });
});

/** A link's configuration, if the page was opened with one: panel set, geometry taken. */
async function restoreSharedLink(): Promise<void> {
  const hash = location.hash.slice(1);
  if (!hash.startsWith(SHARE_PREFIX)) return;
  try {
    const state = await decodeShareState(hash.slice(SHARE_PREFIX.length));
    for (const [name, selector] of Object.entries(SHARED_FIELDS)) {
      const value = state.options[name];
      $<HTMLInputElement | HTMLSelectElement>(selector).value = value === undefined ? '' : String(value);
    }
    geometry = state.geometry as GeometryJson;
    source = 'shared link';
    demo.example = source;
  } catch (error) {
    demo.shareError = error instanceof Error ? error.message : String(error);
    message(demo.shareError);
  }
}

// ---- start ----
await restoreSharedLink();
renderLoops();
editor.redraw();
fitToGeometry();
afterResult();
try {
  mesher = await createWorkerMesher({
    // Vite bundles a worker it sees written like this (and emits it into the static build).
    createWorker: () => new Worker(new URL('../lib/worker/mesher.worker.ts', import.meta.url), { type: 'module' }),
  });
  demo.workersStarted = mesher.workersStarted;
  requestRun();
} catch (error) {
  setStatus('error', `could not start the WebAssembly core: ${error instanceof Error ? error.message : String(error)}`);
  demo.error = status.textContent ?? '';
}
