// What the demo page holds: the document being meshed (DemoModel), and the state the
// browser tests read (window.crossquadDemo, DemoState).
import type { MeshResult } from '../lib/mesher.js';
import type { GeometryJson } from './document.js';

export interface DemoState {
  state: 'loading' | 'ready' | 'error';
  /** The preset name, or "sketch" / "pasted" / a file name. */
  example: string;
  result?: MeshResult;
  error?: string;
  /** A run is in progress. */
  busy: boolean;
  runs: { started: number; finished: number; cancelled: number; failed: number };
  workersStarted: number;
  /** Milliseconds from page start (main.ts running) to the first mesh. */
  firstMeshMs?: number;
  /**
   * Milliseconds from the navigation's start (performance.timeOrigin) to the first
   * frame drawn with a mesh: what `npm run bench:page` measures.
   */
  firstDrawnMs?: number;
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

/** Creates window.crossquadDemo for a page that starts on `example`. */
export function createDemoState(example: string): DemoState {
  window.crossquadDemo = {
    state: 'loading',
    example,
    busy: false,
    runs: { started: 0, finished: 0, cancelled: 0, failed: 0 },
    workersStarted: 0,
  };
  return window.crossquadDemo;
}

/** The geometry being edited and meshed, where it came from, and its last mesh. */
export class DemoModel {
  geometry: GeometryJson;
  /** The preset name, "sketch", "pasted", a file name, "shared link"; "(edited)" once changed. */
  source: string;
  result: MeshResult | undefined;
  private readonly demo: DemoState;

  constructor(demo: DemoState, geometry: GeometryJson, source: string) {
    this.demo = demo;
    this.geometry = geometry;
    this.source = source;
  }

  /** A new geometry from `source` (a preset, a file, a link). */
  replace(geometry: GeometryJson, source: string): void {
    this.geometry = geometry;
    this.source = source;
    this.demo.example = source;
  }

  /** The geometry was changed by hand. */
  markEdited(): void {
    if (this.source !== 'sketch' && !this.source.endsWith('(edited)')) this.source = `${this.source} (edited)`;
    this.demo.example = this.source;
  }

  setResult(result: MeshResult | undefined): void {
    this.result = result;
    this.demo.result = result;
  }
}
