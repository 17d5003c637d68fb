// Browser checks of the Web Worker paths, read by tests/e2e/run.mjs:
// 1. the WebAssembly core runs the pipeline inside a plain module worker;
// 2. createWorkerMesher(): results, per-iteration callbacks, typed errors, a cancelled
//    running request (the worker is replaced), a dropped queued request, snapshots.
import { GeometryError } from '../../lib/geometry/types.js';
import { InputError } from '../../lib/errors.js';
import { createWorkerMesher } from '../../lib/worker/worker_mesher.js';
import plate from '../../../examples/plate_with_hole.json';

const w = window as unknown as { workerResult: unknown; workerMesherChecks: unknown };
const status = document.querySelector('#status')!;

const worker = new Worker(new URL('./worker_check.worker.ts', import.meta.url), { type: 'module' });
worker.onmessage = (e: MessageEvent<{ ok: boolean; triangles?: number; error?: string }>) => {
  status.textContent = JSON.stringify(e.data);
  w.workerResult = e.data;
};
worker.onerror = (e) => (w.workerResult = { ok: false, error: e.message });
worker.postMessage('run');

const isAbort = (e: unknown): boolean => e instanceof DOMException && e.name === 'AbortError';

async function checks(): Promise<Record<string, unknown>> {
  const out: Record<string, unknown> = {};
  const mesher = await createWorkerMesher({
    createWorker: () => new Worker(new URL('../../lib/worker/mesher.worker.ts', import.meta.url), { type: 'module' }),
  });
  // A page that stays responsive: count animation frames while the worker meshes.
  let frames = 0;
  let counting = true;
  const tick = (): void => {
    frames++;
    if (counting) requestAnimationFrame(tick);
  };
  requestAnimationFrame(tick);
  let iterations = 0;
  const started = performance.now();
  const r = await mesher.mesh(plate, { onFieldIteration: () => void iterations++ });
  counting = false;
  out['mesh'] = {
    triangles: r.report.triangulation?.triangles,
    domains: r.geometry.domains.length,
    fieldLength: r.field.field.length,
    vertices: r.triangulation.positions.length / 2,
    iterations,
    reportedIterations: r.report.field?.iterations,
    ms: Math.round(performance.now() - started),
    framesWhileMeshing: frames,
  };

  try {
    await mesher.mesh({
      curves: [
        {
          id: 'a',
          type: 'line',
          points: [
            [0, 0],
            [1, 0],
          ],
        },
      ],
      domains: [{ id: 'd', loops: [['a']] }],
    });
    out['geometryError'] = 'no error';
  } catch (e) {
    out['geometryError'] = {
      isGeometryError: e instanceof GeometryError,
      name: (e as Error).name,
      kind: (e as GeometryError).kind,
      message: (e as Error).message,
    };
  }
  try {
    await mesher.mesh(plate, { backgroundSize: -1 });
    out['inputError'] = 'no error';
  } catch (e) {
    out['inputError'] = { isInputError: e instanceof InputError, name: (e as Error).name, message: (e as Error).message };
  }

  // Cancel a running request: a fine background takes seconds; abort it after 150 ms.
  const before = mesher.workersStarted;
  const slow = new AbortController();
  const t0 = performance.now();
  const slowRun = mesher.mesh(plate, { backgroundSize: 0.004 }, { signal: slow.signal }).then(
    () => 'finished',
    (e: unknown) => (isAbort(e) ? 'aborted' : `failed: ${(e as Error).message}`),
  );
  // And a queued request behind it, cancelled before it starts.
  const queued = new AbortController();
  const queuedRun = mesher.mesh(plate, {}, { signal: queued.signal }).then(
    () => 'finished',
    (e: unknown) => (isAbort(e) ? 'aborted' : `failed: ${(e as Error).message}`),
  );
  await new Promise((resolve) => setTimeout(resolve, 150));
  queued.abort();
  slow.abort();
  const after = await mesher.mesh(plate);
  out['cancel'] = {
    slow: await slowRun,
    queued: await queuedRun,
    workersStartedBefore: before,
    workersStartedAfter: mesher.workersStarted,
    nextRunTriangles: after.report.triangulation?.triangles,
    msToNextResult: Math.round(performance.now() - t0),
  };

  const snaps = await mesher.fieldSnapshots(plate, { field: { method: 'paper-tangent' } }, { maxSnapshots: 12 });
  out['snapshots'] = {
    count: snaps.snapshots.length,
    first: snaps.snapshots[0]?.iteration,
    last: snaps.snapshots[snaps.snapshots.length - 1]?.iteration,
    total: snaps.totalIterations,
    fieldLength: snaps.snapshots[0]?.field.length,
    vertices: snaps.vertices,
    energyDecreases: snaps.snapshots.every((s, i, all) => i === 0 || s.energy <= all[i - 1]!.energy + 1e-9),
  };
  mesher.dispose();
  return out;
}

checks().then(
  (result) => {
    w.workerMesherChecks = { ok: true, ...result };
    status.textContent = JSON.stringify(w.workerMesherChecks);
  },
  (error: unknown) =>
    (w.workerMesherChecks = { ok: false, error: error instanceof Error ? `${error.name}: ${error.message}` : String(error) }),
);
