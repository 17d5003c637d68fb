// <crossquad-view>: a mesh on a page with one tag, for course pages and articles.
//
//   <script type="module" src="crossquad-view.js"></script>   (the demo's static build)
//   <crossquad-view src="plate.json" layers="field,singularities,quads"></crossquad-view>
//   <crossquad-view geometry='{"curves": [...], "domains": [...]}' size="0.05"></crossquad-view>
//
// Attributes: `geometry` (geometry JSON text, CONTRACT.md section 1) or `src` (its URL);
// `layers`, a comma list of what to show (layerNamesOf below: default "quads"); `size`,
// the quad size. The element meshes on the main thread with one WebAssembly core shared
// by every element of the page, draws with the package's viewer, sets `data-state`
// ("loading", "ready" or "error") and fires `crossquad-meshed` (detail: the report) or
// `crossquad-error` (detail: the message). Drag pans, the wheel zooms.
import { createMesher, type MeshResult, type Mesher } from '../lib/mesher.js';
import { fitResult, showResult } from './scene.js';
import { createViewer, LAYER_ORDER, type LayerName, type Viewer } from './viewer.js';

/** What a word of the `layers` attribute shows. */
const LAYER_WORDS: Record<string, readonly LayerName[]> = {
  triangulation: ['triangles', 'triangleEdges'],
  triangles: ['triangles', 'triangleEdges'],
  field: ['crosses'],
  crosses: ['crosses'],
  vectors: ['vectors'],
  singularities: ['singularities'],
  separatrices: ['separatrices'],
  blocks: ['blocks', 'blockEdges'],
  quads: ['quads', 'quadEdges'],
  symmetry: ['mirrorAxes'],
};

/**
 * The viewer layers for a `layers` attribute (the boundary always): its words are
 * those of LAYER_WORDS or layer names of LAYER_ORDER. Throws on an unknown word.
 */
export function layerNamesOf(attribute: string | null): Set<LayerName> {
  const out = new Set<LayerName>(['boundary']);
  const words = (attribute ?? 'quads')
    .split(',')
    .map((w) => w.trim())
    .filter(Boolean);
  for (const word of words) {
    const names = LAYER_WORDS[word] ?? ((LAYER_ORDER as readonly string[]).includes(word) ? [word as LayerName] : undefined);
    if (!names)
      throw new Error(`crossquad-view: unknown layer "${word}" (one of ${[...Object.keys(LAYER_WORDS), ...LAYER_ORDER].join(', ')})`);
    for (const n of names) out.add(n);
  }
  return out;
}

let sharedMesher: Promise<Mesher> | undefined;

export class CrossquadViewElement extends HTMLElement {
  static readonly observedAttributes = ['geometry', 'src', 'layers', 'size'];
  /** The last result drawn. */
  result: MeshResult | undefined;
  private viewer: Viewer | undefined;
  private message: HTMLDivElement | undefined;
  private scheduled = false;
  private generation = 0;

  connectedCallback(): void {
    if (this.viewer) return;
    if (!this.style.display) this.style.display = 'block';
    if (!this.style.position) this.style.position = 'relative';
    if (!this.style.height && this.clientHeight === 0) this.style.height = '320px';
    const area = document.createElement('div');
    area.style.cssText = 'position:absolute;inset:0';
    this.message = document.createElement('div');
    this.message.style.cssText = 'position:absolute;left:6px;bottom:4px;font:12px system-ui,sans-serif;color:#b00020';
    this.append(area, this.message);
    this.viewer = createViewer(area);
    this.schedule();
  }

  disconnectedCallback(): void {
    this.viewer?.dispose();
    this.viewer = undefined;
    this.replaceChildren();
  }

  attributeChangedCallback(): void {
    this.schedule();
  }

  /** Attribute changes in one task make one run. */
  private schedule(): void {
    if (this.scheduled || !this.viewer) return;
    this.scheduled = true;
    queueMicrotask(() => {
      this.scheduled = false;
      void this.run();
    });
  }

  private async run(): Promise<void> {
    const generation = ++this.generation;
    this.dataset.state = 'loading';
    try {
      const layers = layerNamesOf(this.getAttribute('layers'));
      const geometry = await this.geometry();
      sharedMesher ??= createMesher();
      const mesher = await sharedMesher;
      if (generation !== this.generation || !this.viewer) return; // a newer run took over
      const size = this.getAttribute('size');
      const result = mesher.mesh(geometry, size ? { size: Number(size) } : {});
      this.result = result;
      showResult(this.viewer, result);
      for (const name of LAYER_ORDER) this.viewer.setLayerVisible(name, layers.has(name));
      fitResult(this.viewer, result);
      this.message!.textContent = '';
      this.dataset.state = 'ready';
      this.dispatchEvent(new CustomEvent('crossquad-meshed', { detail: result.report }));
    } catch (error) {
      if (generation !== this.generation) return;
      const text = error instanceof Error ? error.message : String(error);
      this.message!.textContent = text;
      this.dataset.state = 'error';
      this.dispatchEvent(new CustomEvent('crossquad-error', { detail: text }));
    }
  }

  private async geometry(): Promise<unknown> {
    const inline = this.getAttribute('geometry');
    if (inline) return JSON.parse(inline) as unknown;
    const src = this.getAttribute('src');
    if (!src) throw new Error('crossquad-view: give a "geometry" (JSON text) or a "src" (its URL) attribute');
    const response = await fetch(new URL(src, document.baseURI));
    if (!response.ok) throw new Error(`crossquad-view: ${src}: HTTP ${response.status}`);
    return (await response.json()) as unknown;
  }
}

/** Registers the element (once) under `name`. */
export function defineCrossquadView(name = 'crossquad-view'): void {
  if (!customElements.get(name)) customElements.define(name, CrossquadViewElement);
}
