// The demo page: a geometry (preset, sketch or pasted), meshed in a Web Worker with
// every stage drawn as a layer of a three.js view. This file wires the parts:
//   demo_state.ts     the document being meshed and window.crossquadDemo (for the browser tests)
//   run_scheduler.ts  when to mesh (a new request cancels a stale run; live drags wait a little)
//   panels.ts         layers, legend, figures, plots and export buttons after a result
//   step_through.ts   the normalisation replayed iteration by iteration
//   loops_panel.ts    the loops of the geometry, to rename, fill or delete
//   share_link.ts     the geometry and options in the address
//   curve_control.ts  an exact segment count and a grading for a picked curve
//   editor.ts, document.ts, export.ts, plots.ts
import { isInputError } from '../lib/errors.js';
import type { MeshOptions, MeshResult } from '../lib/mesher.js';
import { createWorkerMesher, type WorkerMesher } from '../lib/worker/worker_mesher.js';
import { clearResult, createViewer, showResult } from '../viewer/index.js';
import { createDemoState, DemoModel, type DemoState } from './demo_state.js';
import { asGeometryJson, cloneGeometry, emptyGeometry, geometryFromText, type GeometryJson } from './document.js';
import { $, elements, numberInput } from './dom.js';
import { bindCurveControl, showCurves } from './curve_control.js';
import { bindWallControl, showWalls } from './wall_control.js';
import { createEditor } from './editor.js';
import { download, downloadDataUrl, quadExports, resultJsonText, resultSvg } from './export.js';
import { renderLoops } from './loops_panel.js';
import { Panels } from './panels.js';
import { RunScheduler } from './run_scheduler.js';
import { makeShareLink, readShareLink } from './share_link.js';
import { StepThrough } from './step_through.js';

const DEFAULT_EXAMPLE = 'plate_with_hole';

// ---- presets ----
const exampleModules = import.meta.glob<{ default: unknown }>('../../examples/*.json', { eager: true });
const presets = new Map<string, GeometryJson>();
for (const [path, module] of Object.entries(exampleModules))
  presets.set(path.replace(/^.*\/(.*)\.json$/, '$1'), asGeometryJson(module.default));

const requested = new URLSearchParams(location.search).get('example');
const firstExample =
  requested && presets.has(requested) ? requested : presets.has(DEFAULT_EXAMPLE) ? DEFAULT_EXAMPLE : [...presets.keys()][0]!;
for (const name of [...presets.keys()].sort()) elements.select.add(new Option(name.replace(/_/g, ' '), name, false, name === firstExample));

const pageStart = performance.now();
const demo = createDemoState(firstExample);
const viewer = createViewer(elements.view);
demo.clientOf = (x, y) => viewer.clientFromWorld({ x, y });
const model = new DemoModel(demo, cloneGeometry(presets.get(firstExample)!), firstExample);
let mesher: WorkerMesher | undefined;
let fitAfterRun = true;

function setStatus(state: DemoState['state'] | 'busy', text: string): void {
  elements.status.textContent = text;
  if (state !== 'busy') {
    elements.status.dataset.state = state;
    demo.state = state;
  }
}

function setBusy(busy: boolean): void {
  demo.busy = busy;
  elements.status.dataset.busy = String(busy);
}

function message(text: string): void {
  elements.hud.textContent = text;
}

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

const panels = new Panels(model, demo, viewer, () => steps.current());
const steps = new StepThrough(model, demo, viewer, {
  mesher: () => mesher,
  meshOptions,
  changed: () => {
    panels.updateLegend();
    panels.updatePlots();
  },
});

// ---- the editor and the loops panel ----
const editor = createEditor(viewer, {
  geometry: () => model.geometry,
  changed(live) {
    model.markEdited();
    showLoops();
    if (live && !$<HTMLInputElement>('#live').checked) return;
    requestRun({ live });
  },
  domainAt(p) {
    const result = model.result;
    if (!result) return undefined;
    const t = result.triangulation;
    const P = t.positions;
    for (let i = 0; i < t.triangles.length; i += 3) {
      const a = t.triangles[i]!,
        b = t.triangles[i + 1]!,
        c = t.triangles[i + 2]!;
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
  meshed: () => model.result !== undefined && !demo.busy,
});

function showLoops(): void {
  renderLoops(model.geometry, edit);
  showCurves(model.geometry);
  showWalls(model.geometry);
}

/** A change from the loops panel: applied, then meshed again. */
function edit(change: () => void): void {
  try {
    change();
  } catch (error) {
    message(error instanceof Error ? error.message : String(error));
    return;
  }
  model.markEdited();
  showLoops();
  editor.redraw();
  requestRun();
}

function setGeometry(g: GeometryJson, name: string, fit = true): void {
  model.replace(g, name);
  steps.exit();
  showLoops();
  editor.redraw();
  if (fit) fitToGeometry();
  requestRun();
}

function fitToGeometry(): void {
  let minX = Infinity,
    minY = Infinity,
    maxX = -Infinity,
    maxY = -Infinity;
  const outline = model.result?.triangulation.positions;
  if (outline?.length) {
    for (let i = 0; i < outline.length; i += 2) {
      minX = Math.min(minX, outline[i]!);
      maxX = Math.max(maxX, outline[i]!);
      minY = Math.min(minY, outline[i + 1]!);
      maxY = Math.max(maxY, outline[i + 1]!);
    }
  }
  for (const c of model.geometry.curves) {
    const pts =
      c.points ??
      (c.center && c.radius
        ? [
            [c.center[0] - c.radius, c.center[1] - c.radius],
            [c.center[0] + c.radius, c.center[1] + c.radius],
          ]
        : []);
    for (const p of pts) {
      minX = Math.min(minX, p[0]!);
      maxX = Math.max(maxX, p[0]!);
      minY = Math.min(minY, p[1]!);
      maxY = Math.max(maxY, p[1]!);
    }
  }
  if (Number.isFinite(minX)) viewer.fit({ minX, minY, maxX, maxY });
  else viewer.fit({ minX: -1, minY: -1, maxX: 1, maxY: 1 });
}

bindCurveControl(() => model.geometry, edit);
bindWallControl(() => model.geometry, edit);

// ---- running the mesher ----
const scheduler = new RunScheduler({
  run: meshOnce,
  cancelled: () => void demo.runs.cancelled++,
  settled(another) {
    setBusy(false);
    if (mesher) demo.workersStarted = mesher.workersStarted;
    if (!another) editor.redraw(); // the outline is drawn only while it differs from the meshed boundary
  },
});

function requestRun(opts: { live?: boolean } = {}): void {
  if (mesher) scheduler.request(opts);
}

/** One run on the page's geometry and options; its results are dropped once `signal` aborts. */
async function meshOnce(signal: AbortSignal): Promise<void> {
  const m = mesher!;
  demo.runs.started++;
  setBusy(true);
  setStatus('busy', `meshing ${model.source}`);
  const input = cloneGeometry(model.geometry);
  demo.geometry = input;
  const options = meshOptions();
  if (!input.domains.length) {
    model.setResult(undefined);
    clearResult(viewer);
    setStatus('error', 'nothing to mesh: draw a loop (press "Draw loop", click points, close it)');
    demo.error = elements.status.textContent ?? '';
    panels.update();
    return;
  }
  const started = performance.now();
  try {
    const r = (await m.mesh(input, options, { signal })) as MeshResult;
    if (signal.aborted) return; // superseded: a newer run is on its way
    scheduler.completed(signal);
    demo.runs.finished++;
    model.setResult(r);
    demo.error = undefined;
    demo.firstMeshMs ??= Math.round(performance.now() - pageStart);
    steps.exit(false);
    showResult(viewer, r);
    // The frame after the one that draws it: the mesh is on screen.
    if (demo.firstDrawnMs === undefined)
      requestAnimationFrame(() => requestAnimationFrame(() => (demo.firstDrawnMs ??= Math.round(performance.now()))));
    if (fitAfterRun) {
      fitToGeometry();
      fitAfterRun = false;
    }
    const { triangulation: t, field: f, singularities: sg, layout: l, quad: q } = r.report;
    setStatus(
      'ready',
      `${model.source}: ` +
        (t ? `${t.triangles} triangles (min angle ${t.minAngleDeg.toFixed(1)}°)` : '') +
        (f ? `; field ${f.iterations} iterations` : '') +
        (sg ? `; ${sg.valence3}×val 3, ${sg.valence5}×val 5` : '') +
        (l ? `; ${l.blocks} blocks` : '') +
        (q ? `; ${q.quads} quads, ${q.inverted} inverted, min scaled Jacobian ${q.scaledJacobian.min.toFixed(3)}` : '') +
        ` (${Math.round(performance.now() - started)} ms)`,
    );
    panels.update();
  } catch (error) {
    if (signal.aborted) return; // cancelled or superseded
    if (error instanceof DOMException && error.name === 'AbortError') return;
    demo.runs.failed++;
    const text = error instanceof Error ? error.message : String(error);
    setStatus('error', `${isInputError(error) ? '' : 'internal error: '}${text}`);
    demo.error = text;
    panels.update();
  }
}

// ---- controls ----
const loadPreset = (): void => {
  fitAfterRun = true;
  setGeometry(cloneGeometry(presets.get(elements.select.value)!), elements.select.value, false);
};
elements.select.addEventListener('change', loadPreset);
$('#reset').addEventListener('click', loadPreset);
$('#new-sketch').addEventListener('click', () => {
  model.setResult(undefined);
  clearResult(viewer);
  setGeometry(emptyGeometry(), 'sketch', true);
  setTool('draw');
});
for (const id of ['#size', '#quad-size', '#mode', '#method', '#max-iterations', '#tolerance'])
  $(id).addEventListener('change', () => {
    steps.exit();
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
    demo.error = elements.status.textContent ?? '';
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
  message(
    tool === 'draw'
      ? 'click to add points; click the first point, double-click or Enter to close'
      : 'drag a vertex to move it; drag the background to pan, wheel to zoom',
  );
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
const baseName = (): string => (model.result?.geometry.name || model.source).replace(/[^\w.-]+/g, '_');
$('#export-svg').addEventListener(
  'click',
  () =>
    model.result && download(`${baseName()}.svg`, resultSvg(model.result, panels.visibleLayers(), panels.snapshotView()), 'image/svg+xml'),
);
$('#export-png').addEventListener('click', () => downloadDataUrl(`${baseName()}.png`, viewer.toPng()));
$('#export-json').addEventListener(
  'click',
  () => model.result && download(`${baseName()}.json`, resultJsonText(model.result), 'application/json'),
);
$('#export-geometry').addEventListener('click', () =>
  download(`${baseName()}_geometry.json`, JSON.stringify(model.geometry, null, 1), 'application/json'),
);
$('#export-msh').addEventListener('click', () => {
  const q = model.result && quadExports(model.result);
  if (q) download(`${baseName()}.msh`, q.msh());
});
$('#export-vtk').addEventListener('click', () => {
  const q = model.result && quadExports(model.result);
  if (q) download(`${baseName()}.vtk`, q.vtk());
});

// ---- shareable links ----
$('#share-link').addEventListener('click', () => {
  void makeShareLink(model.geometry).then(async (url) => {
    demo.shareUrl = url;
    try {
      await navigator.clipboard.writeText(url);
      message(`link copied (${url.length} characters)`);
    } catch {
      message(`the link is in the address bar (${url.length} characters)`);
    }
  });
});

// ---- start ----
try {
  const shared = await readShareLink();
  if (shared !== undefined) model.replace(shared as GeometryJson, 'shared link');
} catch (error) {
  demo.shareError = error instanceof Error ? error.message : String(error);
  message(demo.shareError);
}
showLoops();
editor.redraw();
fitToGeometry();
panels.update();
try {
  mesher = await createWorkerMesher({
    // Vite bundles a worker it sees written like this (and emits it into the static build).
    createWorker: () => new Worker(new URL('../lib/worker/mesher.worker.ts', import.meta.url), { type: 'module' }),
  });
  demo.workersStarted = mesher.workersStarted;
  requestRun();
} catch (error) {
  setStatus('error', `could not start the WebAssembly core: ${error instanceof Error ? error.message : String(error)}`);
  demo.error = elements.status.textContent ?? '';
}
