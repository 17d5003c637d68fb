// The messages between createWorkerMesher() (page) and mesher.worker.ts (worker).
// Everything here must survive structured cloning: no functions, no class
// instances. Errors travel as {name, message, kind} and are rebuilt as the same
// Error subclasses on the page.
import { InputError, InternalError } from '../errors.js';
import { GeometryError, type GeometryErrorKind } from '../geometry/types.js';
import type { MeshOptions, MeshResult } from '../mesher.js';
import type { CoreSingularities, FieldIterationInfo } from '../core/session.js';
import type { Report } from '../report.js';

/** MeshOptions without the callback (a function cannot be posted to a worker). */
export type WorkerMeshOptions = Omit<MeshOptions, 'onFieldIteration'>;

/** A MeshResult as posted by the worker: the parsed Geometry holds curve functions, so the page rebuilds it. */
export type PostedMeshResult = Omit<MeshResult, 'geometry' | 'layersGeometry'>;

/** The field after a given number of normalisation iterations (the step-through mode). */
export interface FieldSnapshot {
  /** Normalisation iterations done: 0 is the linear field after its first normalisation. */
  iteration: number;
  /** J at this iteration. */
  energy: number;
  /** n unit representation vectors, interleaved. */
  field: Float64Array;
  /** The singularities of this field. */
  singularities: CoreSingularities;
}

export interface FieldSnapshots {
  /** Iterations the full solve needs; snapshots are taken at some of 0..totalIterations. */
  totalIterations: number;
  /** J after every iteration of the full solve (CoreField.energyHistory). */
  energyHistory: Float64Array;
  snapshots: FieldSnapshot[];
  /** Vertices of the triangulation the snapshots live on (to check it matches the page's result). */
  vertices: number;
}

export interface SerializedError {
  name: string;
  message: string;
  kind?: string;
  stack?: string;
  /** InputError / InternalError: the report of the stages that ran before the failure. */
  partialReport?: unknown;
}

export type ToWorker =
  | { type: 'init'; wasmUrl?: string }
  | { type: 'mesh'; id: number; input: unknown; options: WorkerMeshOptions; reportIterations: boolean }
  | { type: 'field-snapshots'; id: number; input: unknown; options: WorkerMeshOptions; maxSnapshots: number };

export type FromWorker =
  | { type: 'ready' }
  | { type: 'init-error'; error: SerializedError }
  | { type: 'iteration'; id: number; info: FieldIterationInfo }
  | { type: 'progress'; id: number; stage: string; done: number; total: number }
  | { type: 'snapshot-progress'; id: number; done: number; total: number }
  | { type: 'result'; id: number; result: PostedMeshResult }
  | { type: 'field-snapshots'; id: number; snapshots: FieldSnapshots }
  | { type: 'error'; id: number; error: SerializedError };

export function serializeError(error: unknown): SerializedError {
  if (error instanceof Error) {
    const out: SerializedError = { name: error.name, message: error.message };
    if (error instanceof GeometryError) out.kind = error.kind;
    const partial = (error as { partialReport?: unknown }).partialReport;
    if (partial !== undefined) out.partialReport = partial;
    if (error.stack) out.stack = error.stack;
    return out;
  }
  return { name: 'Error', message: String(error) };
}

/** The same classes the in-page Mesher throws, so `instanceof` and isInputError() work unchanged. */
export function deserializeError(e: SerializedError): Error {
  let error: Error;
  switch (e.name) {
    case 'GeometryError':
      error = new GeometryError((e.kind ?? 'syntax') as GeometryErrorKind, e.message);
      break;
    case 'InputError':
    case 'InternalError': {
      const typed = e.name === 'InputError' ? new InputError(e.message) : new InternalError(e.message);
      if (e.partialReport !== undefined) typed.partialReport = e.partialReport as Report;
      error = typed;
      break;
    }
    default:
      error = new Error(e.message);
      if (e.name) error.name = e.name;
  }
  if (e.stack) error.stack = `${error.name}: ${error.message}\n    (in the crossquad worker)\n${e.stack.split('\n').slice(1).join('\n')}`;
  return error;
}

/** The typed arrays of a result, to transfer instead of copying. */
export function transferablesOf(value: unknown, out: Transferable[] = [], seen = new Set<ArrayBuffer>()): Transferable[] {
  if (ArrayBuffer.isView(value)) {
    const buffer = value.buffer;
    // Only whole, non-shared buffers can be transferred (views into wasm memory are never posted: they are copies).
    if (buffer instanceof ArrayBuffer && !seen.has(buffer) && value.byteOffset === 0 && value.byteLength === buffer.byteLength) {
      seen.add(buffer);
      out.push(buffer);
    }
  } else if (Array.isArray(value)) {
    for (const item of value) transferablesOf(item, out, seen);
  } else if (typeof value === 'object' && value !== null) {
    for (const item of Object.values(value)) transferablesOf(item, out, seen);
  }
  return out;
}
