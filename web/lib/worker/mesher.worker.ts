// The module Web Worker behind createWorkerMesher(): loads the WebAssembly core once,
// then runs one request at a time. A run is cancelled by the page terminating this
// worker (a busy worker reads no messages), so nothing here checks for cancellation.
import { loadCrossquadModule } from '../core/load_module.js';
import { Mesher } from '../mesher.js';
import { snapshotIterations } from './snapshot_plan.js';
import {
  serializeError,
  transferablesOf,
  type FieldSnapshot,
  type FieldSnapshots,
  type FromWorker,
  type PostedMeshResult,
  type ToWorker,
  type WorkerMeshOptions,
} from './protocol.js';

const ctx = self as unknown as Worker;
let mesher: Promise<Mesher> | undefined;

function post(message: FromWorker, transfer: Transferable[] = []): void {
  ctx.postMessage(message, transfer);
}

async function fieldSnapshots(id: number, input: unknown, options: WorkerMeshOptions, maxSnapshots: number): Promise<FieldSnapshots> {
  const m = await mesher!;
  // The same stages with the same options as Mesher.mesh(), so the triangulation is the same.
  const run = m.start(input, options);
  try {
    const triangulation = run.triangulate();
    const full = run.solveField(options.field ?? {});
    const total = full.iterations;
    const energyHistory = full.energyHistory.slice();
    const finalField = full.field.slice();
    const picks = snapshotIterations(total, maxSnapshots);
    const snapshots: FieldSnapshot[] = [];
    for (const [done, k] of picks.entries()) {
      // Each snapshot is a solve stopped after k iterations (the callback does not carry the field).
      const field = k === total ? finalField : run.solveField({ ...(options.field ?? {}), maxIterations: k }).field.slice();
      if (k === total) run.solveField(options.field ?? {});
      snapshots.push({
        iteration: k,
        energy: energyHistory[Math.min(k, energyHistory.length - 1)] ?? Number.NaN,
        field,
        singularities: run.findSingularities(),
      });
      post({ type: 'snapshot-progress', id, done: done + 1, total: picks.length });
    }
    return { totalIterations: total, energyHistory, snapshots, vertices: triangulation.positions.length / 2 };
  } finally {
    run.dispose();
  }
}

ctx.onmessage = async (event: MessageEvent<ToWorker>) => {
  const message = event.data;
  if (message.type === 'init') {
    mesher = loadCrossquadModule(message.wasmUrl ? { wasmUrl: message.wasmUrl } : {}).then((module) => new Mesher(module));
    mesher.then(
      () => post({ type: 'ready' }),
      (error: unknown) => post({ type: 'init-error', error: serializeError(error) }),
    );
    return;
  }
  const { id } = message;
  try {
    if (!mesher) throw new Error('crossquad worker: request before init');
    if (message.type === 'mesh') {
      const m = await mesher;
      const result = m.mesh(
        message.input,
        {
          ...message.options,
          ...(message.reportIterations ? { onFieldIteration: (info) => post({ type: 'iteration', id, info }) } : {}),
        },
        { onProgress: (stage, done, total) => post({ type: 'progress', id, stage, done, total }) },
      );
      // The Geometry holds curve functions, which cannot be cloned (nor can the domain less
      // the boundary layers); the page parses the input again.
      const { geometry: _geometry, layersGeometry: _layersGeometry, ...posted } = result;
      const payload: PostedMeshResult = posted;
      post({ type: 'result', id, result: payload }, transferablesOf(payload));
    } else {
      const snapshots = await fieldSnapshots(id, message.input, message.options, message.maxSnapshots);
      post({ type: 'field-snapshots', id, snapshots }, transferablesOf(snapshots));
    }
  } catch (error) {
    post({ type: 'error', id, error: serializeError(error) });
  }
};
