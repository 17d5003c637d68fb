// The demo page (minimal until the demo issue lands): pick an example, run the
// pipeline in the page, draw the background triangulation with three.js and show
// the report. `window.crossquadDemo` exposes the state for the browser test.
import { createMesher, type MeshResult } from '../lib/index.js';
import { createViewer } from '../viewer/viewer.js';

const examples = import.meta.glob<{ default: unknown }>('../../examples/*.json', { eager: true });
const DEFAULT_EXAMPLE = 'plate_with_hole';

interface DemoState {
  state: 'loading' | 'ready' | 'error';
  example: string;
  result?: MeshResult;
  error?: string;
}

declare global {
  interface Window {
    crossquadDemo: DemoState;
  }
}

const byName = new Map<string, unknown>();
for (const [path, module] of Object.entries(examples)) byName.set(path.replace(/^.*\/(.*)\.json$/, '$1'), module.default);

const select = document.querySelector<HTMLSelectElement>('#example')!;
const sizeInput = document.querySelector<HTMLInputElement>('#size')!;
const status = document.querySelector<HTMLParagraphElement>('#status')!;
const reportView = document.querySelector<HTMLPreElement>('#report')!;
const viewer = createViewer(document.querySelector<HTMLDivElement>('#view')!);

const requested = new URLSearchParams(location.search).get('example');
const first = requested && byName.has(requested) ? requested : byName.has(DEFAULT_EXAMPLE) ? DEFAULT_EXAMPLE : [...byName.keys()][0]!;
for (const name of [...byName.keys()].sort()) select.add(new Option(name, name, false, name === first));

window.crossquadDemo = { state: 'loading', example: first };

function setStatus(state: DemoState['state'], text: string): void {
  status.textContent = text;
  status.dataset.state = state;
  status.className = state === 'error' ? 'error' : '';
}

const mesher = await createMesher();

function run(): void {
  const name = select.value;
  const size = Number(sizeInput.value);
  try {
    const result = mesher.mesh(byName.get(name), Number.isFinite(size) && size > 0 ? { backgroundSize: size } : {});
    viewer.showTriangulation(result.triangulation);
    reportView.textContent = JSON.stringify(result.report, null, 2);
    const t = result.report.triangulation;
    setStatus('ready', `${name}: ${t.triangles} triangles, min angle ${t.minAngleDeg.toFixed(1)}°`);
    window.crossquadDemo = { state: 'ready', example: name, result };
  } catch (error) {
    const message = error instanceof Error ? error.message : String(error);
    setStatus('error', message);
    window.crossquadDemo = { state: 'error', example: name, error: message };
  }
}

select.addEventListener('change', run);
sizeInput.addEventListener('change', run);
run();
