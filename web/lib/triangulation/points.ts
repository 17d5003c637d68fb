// A growable store of the triangulation's points, in normalised coordinates.
//
// Every point is snapped to a grid of 2^-32 of the diagonal (2.3e-10, below the 1e-9
// merge tolerance): a scaled or shifted copy of the input then gives bit-identical
// normalised points (up to rare rounding ties), so the refinement, which reacts to the
// last bits of circumcentres, makes the same mesh.

/** Snap grid: 2^32 steps per unit of the normalised diagonal. */
export const SNAP = 4294967296;

export function snap(v: number): number {
  return Math.round(v * SNAP) / SNAP;
}

export class PointStore {
  xy: Float64Array;
  /** 1 for a boundary / interface sample, 0 for an interior point. */
  boundary: Uint8Array;
  /** The exact point in input coordinates (boundary samples: on the curve), NaN when not known. */
  exact: Float64Array;
  n = 0;

  constructor(capacity = 1024) {
    this.xy = new Float64Array(2 * capacity);
    this.boundary = new Uint8Array(capacity);
    this.exact = new Float64Array(2 * capacity);
  }

  /** (x, y) normalised; (ex, ey) the exact input-coordinate point when known. */
  add(x: number, y: number, isBoundary: boolean, ex = NaN, ey = NaN): number {
    if (this.n === this.boundary.length) this.grow(Math.max(1024, this.n * 2));
    const i = this.n++;
    this.exact[2 * i] = ex;
    this.exact[2 * i + 1] = ey;
    this.xy[2 * i] = Math.round(x * SNAP) / SNAP;
    this.xy[2 * i + 1] = Math.round(y * SNAP) / SNAP;
    this.boundary[i] = isBoundary ? 1 : 0;
    return i;
  }

  reserve(extra: number): void {
    if (this.n + extra > this.boundary.length) this.grow(this.n + extra);
  }

  private grow(capacity: number): void {
    const xy = new Float64Array(2 * capacity);
    xy.set(this.xy.subarray(0, 2 * this.n));
    const b = new Uint8Array(capacity);
    b.set(this.boundary.subarray(0, this.n));
    const ex = new Float64Array(2 * capacity);
    ex.set(this.exact.subarray(0, 2 * this.n));
    this.xy = xy;
    this.boundary = b;
    this.exact = ex;
  }
}
