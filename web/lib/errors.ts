// The error classes a caller can tell apart: bad input (the geometry, the options or
// the triangulation handed in) versus a failure inside crossquad.
import { GeometryError } from './geometry/types.js';
import type { Report } from './report.js';

/** The results of the stages that ran before a failure (any may be absent). */
export interface PartialResults {
  triangulation?: unknown;
  field?: unknown;
  singularities?: unknown;
  layout?: unknown;
  /** The layout drawn as SVG, when the partition ran (a failed quad stage shows its defects here). */
  layoutSvg?: string;
}

export { GeometryError };

/** The input is wrong; the message says what and where. CLI exit status 2. */
export class InputError extends Error {
  /** The report of the stages that ran before the failure, when there were any. */
  partialReport?: Report;
  partialResults?: PartialResults;
  constructor(message: string) {
    super(message);
    this.name = 'InputError';
  }
}

/** crossquad itself failed (numerical trouble, a bug). CLI exit status 1. */
export class InternalError extends Error {
  /** The report of the stages that ran before the failure, when there were any. */
  partialReport?: Report;
  partialResults?: PartialResults;
  /** The stage that failed ('triangulate', 'field', ..., 'quads'), when known. */
  stage?: string;
  /** False when the run must not be retried (a WebAssembly trap: the module's state is unknown). */
  retriable?: boolean;
  constructor(message: string) {
    super(message);
    this.name = 'InternalError';
  }
}

/** True for every error that means "fix your input". */
export function isInputError(error: unknown): boolean {
  return error instanceof InputError || error instanceof GeometryError;
}
