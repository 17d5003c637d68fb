// createWorkerMesher(): the Mesher API, run in a module Web Worker so the page stays
// responsive. Requests run one at a time, in order. An AbortSignal cancels a request:
// a queued one is dropped, the running one is stopped by terminating the worker (a
// busy worker reads no messages) and a fresh worker is started for the next request.
// Errors come back as the same classes the in-page Mesher throws (GeometryError,
// InputError, InternalError) with the same messages.
import type { FieldIterationInfo } from '../core/session.js';
import { InputError, InternalError } from '../errors.js';
import { parseGeometry } from '../geometry/parse_geometry.js';
import type { MeshOptions, MeshResult } from '../mesher.js';
import {
  deserializeError,
  type FieldSnapshots,
  type FromWorker,
  type SerializedError,
  type ToWorker,
  type WorkerMeshOptions,
} from './protocol.js';

export type { FieldSnapshot, FieldSnapshots } from './protocol.js';

export interface WorkerMesherOptions {
  /** Where the .wasm is served, if not next to crossquad.mjs (resolved against the page URL). */
  wasmUrl?: string | URL;
  /** Makes the worker; default: the module worker next to this file. Use it when a bundler needs its own `new Worker(...)` line. */
  createWorker?: () => Worker;
}

export interface WorkerRunOptions {
  /** Aborting it rejects the promise with `signal.reason` (an "AbortError" DOMException by default). */
  signal?: AbortSignal;
  /** After each stage of mesh(): the stage finished and how many of the 5 are done. */
  onProgress?: (stage: string, done: number, total: number) => void;
}

export interface FieldSnapshotOptions {
  signal?: AbortSignal;
  /** At most this many snapshots (iteration 0, the last one and a spread in between). Default 40. */
  maxSnapshots?: number;
  onProgress?: (done: number, total: number) => void;
}

type Request =
  | { type: 'mesh'; input: unknown; options: WorkerMeshOptions; reportIterations: boolean }
  | { type: 'field-snapshots'; input: unknown; options: WorkerMeshOptions; maxSnapshots: number };

interface Job {
  id: number;
  request: Request;
  signal: AbortSignal | undefined;
  onAbort: () => void;
  onMessage: (message: FromWorker) => void;
  reject: (error: unknown) => void;
}

const defaultCreateWorker = (): Worker => new Worker(new URL('./mesher.worker.js', import.meta.url), { type: 'module' });

function abortReason(signal: AbortSignal): unknown {
  return signal.reason ?? new DOMException('crossquad run aborted', 'AbortError');
}

function isParsedGeometry(value: unknown): boolean {
  return typeof value === 'object' && value !== null && 'diagonal' in value && 'vertices' in value && 'bbox' in value;
}

/** Splits the callback off the options: functions cannot be posted. */
function postableOptions(options: MeshOptions): WorkerMeshOptions {
  const { onFieldIteration: _callback, ...rest } = options;
  return rest;
}

export class WorkerMesher {
  private readonly createWorker: () => Worker;
  private readonly wasmUrl: string | undefined;
  private worker: Worker | undefined;
  private ready: Promise<void> = Promise.resolve();
  private readonly queue: Job[] = [];
  private running: Job | undefined;
  private nextId = 1;
  private disposed = false;
  /** Workers started so far (1 + one per cancelled run or crash); for tests and diagnostics. */
  workersStarted = 0;

  constructor(options: WorkerMesherOptions = {}) {
    this.createWorker = options.createWorker ?? defaultCreateWorker;
    this.wasmUrl = options.wasmUrl === undefined ? undefined : new URL(String(options.wasmUrl), globalThis.location?.href).href;
    this.spawn();
  }

  /** Resolves when the current worker has loaded the WebAssembly core. */
  whenReady(): Promise<void> {
    return this.ready;
  }

  /** Mesher.mesh() in the worker. `input` is geometry JSON (text or object), not a parsed Geometry. */
  async mesh(input: unknown, options: MeshOptions = {}, run: WorkerRunOptions = {}): Promise<MeshResult> {
    if (isParsedGeometry(input)) throw new InputError('a worker mesher takes geometry JSON (text or object), not a parsed Geometry');
    const onIteration = options.onFieldIteration;
    const posted = await this.enqueue<Omit<MeshResult, 'geometry'>>(
      { type: 'mesh', input, options: postableOptions(options), reportIterations: onIteration !== undefined },
      run.signal,
      (message) => {
        // Called after the fact, asynchronously: its return value cannot stop the run (use the signal).
        if (message.type === 'iteration') onIteration?.(message.info as FieldIterationInfo);
        else if (message.type === 'progress') run.onProgress?.(message.stage, message.done, message.total);
      },
    );
    // The worker cannot post the Geometry (it holds curve functions): parse the same input here.
    return { geometry: parseGeometry(input, options), ...posted };
  }

  /**
   * The field after 0, 1, 2, ... normalisation iterations, for the step-through mode
   * (the stages as in mesh(), with the same options, so the snapshots live on the
   * same triangulation as mesh()'s result).
   */
  fieldSnapshots(input: unknown, options: MeshOptions = {}, run: FieldSnapshotOptions = {}): Promise<FieldSnapshots> {
    return this.enqueue<FieldSnapshots>(
      { type: 'field-snapshots', input, options: postableOptions(options), maxSnapshots: run.maxSnapshots ?? 40 },
      run.signal,
      (message) => {
        if (message.type === 'snapshot-progress') run.onProgress?.(message.done, message.total);
      },
    );
  }

  /** Stops the worker; pending and later requests reject. */
  dispose(): void {
    this.disposed = true;
    this.worker?.terminate();
    this.worker = undefined;
    const jobs = [...(this.running ? [this.running] : []), ...this.queue.splice(0)];
    this.running = undefined;
    for (const job of jobs) this.finish(job, () => job.reject(new InternalError('crossquad worker mesher disposed')));
  }

  private spawn(): void {
    this.worker?.terminate();
    const worker = this.createWorker();
    this.worker = worker;
    this.workersStarted++;
    this.ready = new Promise<void>((resolve, reject) => {
      const onInit = (event: MessageEvent<FromWorker>): void => {
        if (event.data.type === 'ready') resolve();
        else if (event.data.type === 'init-error') reject(deserializeError(event.data.error));
        else return;
        worker.removeEventListener('message', onInit);
      };
      worker.addEventListener('message', onInit);
      worker.addEventListener(
        'error',
        (event) => reject(new InternalError(`crossquad worker failed to start: ${event.message || 'script error'}`)),
        {
          once: true,
        },
      );
    });
    this.ready.catch(() => undefined); // reported to the job that waits for it
    worker.addEventListener('message', (event: MessageEvent<FromWorker>) => this.route(worker, event.data));
    worker.addEventListener('error', (event) => {
      // An uncaught error in the worker (e.g. out of memory): fail the running job, start afresh.
      event.preventDefault();
      if (worker !== this.worker) return;
      const job = this.running;
      this.restart();
      if (job) this.finish(job, () => job.reject(new InternalError(`crossquad worker crashed: ${event.message || 'unknown error'}`)));
    });
    const init: ToWorker = { type: 'init', ...(this.wasmUrl ? { wasmUrl: this.wasmUrl } : {}) };
    worker.postMessage(init);
  }

  private restart(): void {
    this.running = undefined;
    if (this.disposed) return;
    this.spawn();
    queueMicrotask(() => this.pump());
  }

  private enqueue<T>(request: Request, signal: AbortSignal | undefined, onEvent: (message: FromWorker) => void): Promise<T> {
    if (this.disposed) return Promise.reject(new InternalError('crossquad worker mesher disposed'));
    if (signal?.aborted) return Promise.reject(abortReason(signal));
    return new Promise<T>((resolve, reject) => {
      const job: Job = {
        id: this.nextId++,
        request,
        signal,
        reject,
        onAbort: () => this.abort(job),
        onMessage: (message) => {
          if (message.type === 'result') this.finish(job, () => resolve(message.result as T));
          else if (message.type === 'field-snapshots') this.finish(job, () => resolve(message.snapshots as T));
          else if (message.type === 'error') this.failed(job, message.error);
          else onEvent(message);
        },
      };
      signal?.addEventListener('abort', job.onAbort, { once: true });
      this.queue.push(job);
      this.pump();
    });
  }

  private failed(job: Job, error: SerializedError): void {
    if (error.name !== 'RuntimeError') {
      this.finish(job, () => job.reject(deserializeError(error)));
      return;
    }
    // A WebAssembly trap may leave the module's memory inconsistent: use a new worker.
    job.signal?.removeEventListener('abort', job.onAbort);
    this.restart();
    job.reject(deserializeError(error));
  }

  private finish(job: Job, settle: () => void): void {
    job.signal?.removeEventListener('abort', job.onAbort);
    if (this.running === job) this.running = undefined;
    settle();
    this.pump();
  }

  private abort(job: Job): void {
    const reason = job.signal ? abortReason(job.signal) : new DOMException('crossquad run aborted', 'AbortError');
    if (this.running === job) {
      this.restart();
    } else {
      const at = this.queue.indexOf(job);
      if (at < 0) return;
      this.queue.splice(at, 1);
    }
    job.signal?.removeEventListener('abort', job.onAbort);
    job.reject(reason);
  }

  private route(worker: Worker, message: FromWorker): void {
    if (worker !== this.worker || !this.running) return;
    if ('id' in message && message.id === this.running.id) this.running.onMessage(message);
  }

  private pump(): void {
    if (this.running || this.disposed) return;
    const job = this.queue.shift();
    if (!job) return;
    this.running = job;
    const worker = this.worker!;
    this.ready.then(
      () => {
        if (this.running !== job || this.worker !== worker) return;
        const message: ToWorker = { ...job.request, id: job.id };
        worker.postMessage(message);
      },
      (error: unknown) => {
        if (this.running !== job) return;
        // The next request gets a fresh worker rather than this one's failed start.
        job.signal?.removeEventListener('abort', job.onAbort);
        this.restart();
        job.reject(error);
      },
    );
  }
}

/** Starts the worker and resolves once it has loaded the WebAssembly core. */
export async function createWorkerMesher(options: WorkerMesherOptions = {}): Promise<WorkerMesher> {
  const mesher = new WorkerMesher(options);
  try {
    await mesher.whenReady();
  } catch (error) {
    mesher.dispose();
    throw error;
  }
  return mesher;
}
