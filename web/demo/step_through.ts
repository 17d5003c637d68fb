// Stepping through the normalisation (paper 2.4): the worker replays the field solve
// and returns snapshots of some iterations; the view shows one at a time (its field
// and singularities), the energy plot marks its iteration.
import type { MeshOptions } from '../lib/mesher.js';
import type { FieldSnapshot, FieldSnapshots, WorkerMesher } from '../lib/worker/worker_mesher.js';
import { showField, type Viewer } from '../viewer/index.js';
import type { DemoModel, DemoState } from './demo_state.js';
import { cloneGeometry } from './document.js';
import { $, elements, fmt } from './dom.js';

/** Milliseconds between snapshots while playing. */
const PLAY_INTERVAL_MS = 350;

export interface StepThroughHooks {
  mesher(): WorkerMesher | undefined;
  meshOptions(): MeshOptions;
  /** The shown field changed: legend and plots to redraw. */
  changed(): void;
}

export class StepThrough {
  private snapshots: FieldSnapshots | undefined;
  private index = 0;
  private controller: AbortController | undefined;
  private playTimer: number | undefined;
  private readonly model: DemoModel;
  private readonly demo: DemoState;
  private readonly viewer: Viewer;
  private readonly hooks: StepThroughHooks;

  constructor(model: DemoModel, demo: DemoState, viewer: Viewer, hooks: StepThroughHooks) {
    this.model = model;
    this.demo = demo;
    this.viewer = viewer;
    this.hooks = hooks;
    $('#step-start').addEventListener('click', () => void this.start());
    $('#step-prev').addEventListener('click', () => this.show(this.index - 1));
    $('#step-next').addEventListener('click', () => this.show(this.index + 1));
    $('#step-exit').addEventListener('click', () => this.exit());
    elements.stepSlider.addEventListener('input', () => this.show(Number(elements.stepSlider.value)));
    $('#step-play').addEventListener('click', () => this.togglePlay());
  }

  /** The snapshot shown, if the step-through is on. */
  current(): FieldSnapshot | undefined {
    return this.snapshots?.snapshots[this.index];
  }

  /** Replays the field solve of the current result and shows its first snapshot. */
  async start(): Promise<void> {
    const mesher = this.hooks.mesher();
    const result = this.model.result;
    if (!mesher || !result) return;
    this.exit();
    const my = new AbortController();
    this.controller = my;
    elements.stepLabel.textContent = 'replaying the normalisation…';
    try {
      const s = await mesher.fieldSnapshots(cloneGeometry(this.model.geometry), this.hooks.meshOptions(), {
        signal: my.signal,
        onProgress: (done, total) => (elements.stepLabel.textContent = `replaying the normalisation: ${done} / ${total}`),
      });
      if (this.controller !== my || this.model.result !== result) return;
      if (s.vertices !== result.triangulation.positions.length / 2) throw new Error('the replay met a different triangulation');
      this.snapshots = s;
      elements.stepSlider.max = String(s.snapshots.length - 1);
      this.setButtons(true);
      this.show(0);
    } catch (error) {
      if (this.controller !== my) return;
      if (error instanceof DOMException && error.name === 'AbortError') return;
      elements.stepLabel.textContent = `step-through failed: ${error instanceof Error ? error.message : String(error)}`;
    }
  }

  /** Leaves the step-through; with `redraw`, the view goes back to the result's field. */
  exit(redraw = true): void {
    this.controller?.abort();
    this.controller = undefined;
    this.stopPlaying();
    const had = this.snapshots !== undefined;
    this.snapshots = undefined;
    this.demo.stepThrough = undefined;
    this.setButtons(false);
    elements.stepLabel.textContent = 'J against iteration of the final solve.';
    const result = this.model.result;
    if (had && redraw && result) {
      showField(this.viewer, result, { field: result.field.field, singularities: result.singularities });
      this.hooks.changed();
    }
  }

  show(index: number): void {
    const result = this.model.result;
    if (!this.snapshots || !result) return;
    this.index = Math.max(0, Math.min(this.snapshots.snapshots.length - 1, index));
    elements.stepSlider.value = String(this.index);
    const s = this.snapshots.snapshots[this.index]!;
    showField(this.viewer, result, { field: s.field, singularities: s.singularities });
    this.demo.stepThrough = { snapshots: this.snapshots.snapshots.length, index: this.index, iteration: s.iteration };
    elements.stepLabel.textContent = `iteration ${s.iteration} of ${this.snapshots.totalIterations}: J = ${fmt(s.energy, 6)}, ${s.singularities.valence3}×val 3, ${s.singularities.valence5}×val 5`;
    this.hooks.changed();
  }

  private atEnd(): boolean {
    return !this.snapshots || this.index >= this.snapshots.snapshots.length - 1;
  }

  private togglePlay(): void {
    if (this.playTimer !== undefined) {
      this.stopPlaying();
      return;
    }
    if (this.snapshots && this.atEnd()) this.show(0);
    $<HTMLButtonElement>('#step-play').textContent = 'pause';
    this.playTimer = window.setInterval(() => {
      if (this.atEnd()) this.stopPlaying();
      else this.show(this.index + 1);
    }, PLAY_INTERVAL_MS);
  }

  private stopPlaying(): void {
    if (this.playTimer !== undefined) clearInterval(this.playTimer);
    this.playTimer = undefined;
    $<HTMLButtonElement>('#step-play').textContent = 'play';
  }

  private setButtons(active: boolean): void {
    for (const id of ['#step-prev', '#step-next', '#step-play', '#step-exit']) $<HTMLButtonElement>(id).disabled = !active;
    elements.stepSlider.disabled = !active;
  }
}
