// The error thrown when the background triangulation cannot be built.
import { InputError } from '../errors.js';

export type TriangulationErrorKind =
  | 'options' // bad size / maxTurn / ...
  | 'empty' // no domain, no curve in any loop
  | 'degenerate' // a curve shorter than the merge tolerance, coincident samples
  | 'intersection' // curves that cross or overlap
  | 'too-large' // the requested size would give too many triangles
  | 'internal'; // the CDT library failed or a constraint went missing

/** The triangulator cannot handle this geometry / these options; the message says why. */
export class TriangulationError extends InputError {
  readonly kind: TriangulationErrorKind;
  constructor(kind: TriangulationErrorKind, message: string) {
    super(message);
    this.name = 'TriangulationError';
    this.kind = kind;
  }
}
