// The demo's panels beside the view, redrawn after every result: the layer switches
// and the legend, the figures table and the raw report, the energy plot and the
// histograms, and which export buttons can be used.
import type { FieldSnapshot } from '../lib/worker/worker_mesher.js';
import {
  availableLayers,
  COLOURS,
  domainColour,
  jacobianGradientCss,
  jacobianRgb,
  quadMinAngles,
  rgbCss,
  triangleMinAngles,
  type FieldView,
  type LayerName,
  type Viewer,
} from '../viewer/index.js';
import type { DemoModel, DemoState } from './demo_state.js';
import { $, elements, escapeHtml, fmt } from './dom.js';
import { quadExports } from './export.js';
import { drawEnergyPlot, drawHistogram } from './plots.js';

/** The layers the page offers, in the order of the panel, and whether each starts on. */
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

export class Panels {
  private readonly layerBoxes = new Map<LayerName, HTMLInputElement>();
  private readonly model: DemoModel;
  private readonly demo: DemoState;
  /** The normalisation iteration shown by the step-through, if one is. */
  private readonly snapshot: () => FieldSnapshot | undefined;

  constructor(model: DemoModel, demo: DemoState, viewer: Viewer, snapshot: () => FieldSnapshot | undefined) {
    this.model = model;
    this.demo = demo;
    this.snapshot = snapshot;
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
        this.updateLegend();
      });
      label.append(box, ` ${layer.label} `);
      if (layer.swatch) {
        const s = document.createElement('span');
        s.className = 'swatch';
        s.style.background = layer.swatch;
        label.append(s);
      }
      elements.layers.append(label);
      this.layerBoxes.set(layer.name, box);
      viewer.setLayerVisible(layer.name, layer.on);
    }
  }

  /** The field the view shows: the step-through's iteration, or none (the result's). */
  snapshotView(): FieldView | undefined {
    const s = this.snapshot();
    return s ? { field: s.field, singularities: s.singularities } : undefined;
  }

  /** The layers switched on that the current result has. */
  visibleLayers(): Set<LayerName> {
    const available = availableLayers(this.model.result);
    return new Set(LAYERS.filter((l) => this.layerBoxes.get(l.name)!.checked && available.has(l.name)).map((l) => l.name));
  }

  /** Everything, after a new result (or none). */
  update(): void {
    this.updateLayerAvailability();
    this.updateLegend();
    this.updateFigures();
    this.updatePlots();
    this.updateExports();
    elements.warnings.textContent = this.model.result?.report.warnings.join('\n') ?? '';
  }

  private updateLayerAvailability(): void {
    const available = availableLayers(this.model.result);
    for (const layer of LAYERS) {
      if (layer.name === 'sketch') continue;
      const label = elements.layers.querySelector<HTMLLabelElement>(`label[data-layer=${layer.name}]`)!;
      const has = available.has(layer.name);
      label.classList.toggle('unavailable', !has);
      label.title = has ? '' : 'this stage has not produced anything (yet) for this geometry';
    }
  }

  updateLegend(): void {
    const result = this.model.result;
    const parts: string[] = [];
    const visible = this.visibleLayers();
    if (result && visible.has('triangles'))
      result.geometry.domains.forEach((d, i) =>
        parts.push(`<div><span class="swatch" style="background:${domainColour(i)}"></span> domain ${escapeHtml(d.id)}</div>`),
      );
    const s = this.snapshotView()?.singularities ?? result?.singularities;
    if (s && visible.has('singularities')) {
      parts.push(`<div><span class="dot" style="background:${COLOURS.valence3}"></span> valence 3 singularity (${s.valence3})</div>`);
      parts.push(`<div><span class="dot" style="background:${COLOURS.valence5}"></span> valence 5 singularity (${s.valence5})</div>`);
      if (s.concaveCorners.length)
        parts.push(
          `<div><span class="dot" style="background:${COLOURS.concaveCorner}"></span> concave corner (${s.concaveCorners.length})</div>`,
        );
    }
    if (result && visible.has('separatrices'))
      parts.push(`<div><span class="swatch" style="background:${COLOURS.separatrix}"></span> separatrix</div>`);
    const symmetry = result?.report.symmetry;
    if (symmetry && visible.has('mirrorAxes'))
      parts.push(
        `<div><span class="swatch" style="background:${COLOURS.mirrorAxis}"></span> mirror axis (${symmetry.copies === 4 ? 'quarter' : 'half'} solved)</div>`,
      );
    if (result && visible.has('quads'))
      parts.push(
        `<div>scaled Jacobian</div><div class="bar" style="background:${jacobianGradientCss()}"></div><div class="ticks"><span>0</span><span>0.5</span><span>1</span></div>` +
          `<div><span class="swatch" style="background:${COLOURS.inverted}"></span> inverted (&lt; 0)</div>`,
      );
    elements.legend.innerHTML = parts.join('');
    elements.legend.style.display = parts.length ? '' : 'none';
  }

  private updateFigures(): void {
    const result = this.model.result;
    const rows: [string, string][] = [];
    const group = (name: string): void => void rows.push([`#${name}`, '']);
    if (result) {
      const r = result.report;
      group('input');
      rows.push(
        ['domains / curves', `${r.input.domains} / ${r.input.curves}`],
        ['corners (concave)', `${r.input.corners} (${r.input.concaveCorners})`],
      );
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
      if (this.demo.firstMeshMs !== undefined) rows.push(['page load → first mesh', String(this.demo.firstMeshMs)]);
    }
    elements.figures.innerHTML = rows
      .map(([k, v]) =>
        k.startsWith('#')
          ? `<tr class="group"><td colspan="2">${escapeHtml(k.slice(1))}</td></tr>`
          : `<tr><td>${escapeHtml(k)}</td><td>${escapeHtml(v)}</td></tr>`,
      )
      .join('');
    elements.report.textContent = result ? JSON.stringify(result.report, null, 2) : '';
  }

  updatePlots(): void {
    const result = this.model.result;
    const snapshot = this.snapshot();
    drawEnergyPlot(
      elements.energyPlot,
      result?.field
        ? { history: result.field.energyHistory, linear: result.field.energyLinear, ...(snapshot ? { marker: snapshot.iteration } : {}) }
        : undefined,
    );
    drawHistogram(
      elements.angleHistogram,
      result
        ? {
            values: triangleMinAngles(result.triangulation),
            min: 0,
            max: 60,
            bins: 30,
            label: 'triangle min angle (°)',
            colour: (x) => (x < 20 ? '#d62728' : '#6c9bd2'),
          }
        : undefined,
    );
    const quads = result?.quads?.quads.length ? result.quads : undefined;
    if (quads) {
      drawHistogram(elements.jacobianHistogram, {
        values: Float64Array.from(quads.scaledJacobian),
        min: 0,
        max: 1,
        bins: 25,
        label: 'quad scaled Jacobian',
        colour: (x) => rgbCss(jacobianRgb(x)),
      });
      drawHistogram(elements.angleHistogram, {
        values: quadMinAngles(quads),
        min: 0,
        max: 90,
        bins: 30,
        label: 'quad min angle (°)',
        colour: (x) => (x < 30 ? '#d62728' : '#6c9bd2'),
      });
    } else drawHistogram(elements.jacobianHistogram, undefined);
  }

  private updateExports(): void {
    const result = this.model.result;
    for (const id of ['#export-svg', '#export-png', '#export-json']) $<HTMLButtonElement>(id).disabled = result === undefined;
    const quads = result ? quadExports(result) : undefined;
    $<HTMLButtonElement>('#export-msh').disabled = !quads;
    $<HTMLButtonElement>('#export-vtk').disabled = !quads;
  }
}
