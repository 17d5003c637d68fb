// A uniform grid over points for nearest-point queries within a small reach: the axis
// search looks up the reflection of every curve sample and corner feature, and a
// linear scan per query would be quadratic in the samples.

import type { Vec2 } from './types.js';

/** Cells per axis on either side of the origin's cell. */
const CELL_RANGE = 1 << 14;

/** Uniform grid of points for nearest-point queries (far points are clamped into edge cells). */
export class PointGrid {
  private readonly cells = new Map<number, number[]>();
  constructor(
    private readonly points: readonly Vec2[],
    private readonly origin: Vec2,
    private readonly cell: number,
  ) {
    points.forEach((p, i) => {
      const key = this.key(this.index(p[0], 0), this.index(p[1], 1));
      const list = this.cells.get(key);
      if (list) list.push(i);
      else this.cells.set(key, [i]);
    });
  }
  // Cell indices clamped to [-2^14, 2^14) so that a key stays below 2^30: a small
  // integer for V8, whose Map hashes it without allocating (keys above 2^31 are heap
  // numbers: the search spent more time collecting them than measuring distances).
  private index(x: number, axis: 0 | 1): number {
    const i = Math.floor((x - this.origin[axis]) / this.cell);
    return Number.isFinite(i) ? Math.max(-CELL_RANGE, Math.min(CELL_RANGE - 1, i)) : 0;
  }
  private key(ix: number, iy: number): number {
    return (ix + CELL_RANGE) * (2 * CELL_RANGE) + (iy + CELL_RANGE);
  }
  /**
   * The points within `reach` of p, scanning the cells around p's cell. Two grids with
   * the same origin and cell scan the same cells, so a point one grid finds another
   * finds too (the curve matching of the axis search relies on it).
   */
  private scan(p: Vec2, reach: number, out: number[]): void {
    const r = Math.min(64, Math.ceil(reach / this.cell));
    const reach2 = reach * reach;
    const ix = this.index(p[0], 0);
    const iy = this.index(p[1], 1);
    for (let dx = -r; dx <= r; dx++) {
      for (let dy = -r; dy <= r; dy++) {
        const list = this.cells.get(this.key(ix + dx, iy + dy));
        if (list === undefined) continue;
        for (const i of list) {
          const q = this.points[i]!;
          if ((q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2 <= reach2) out.push(i);
        }
      }
    }
  }
  /**
   * Index of the nearest point within `reach`, or -1; of equally near points the one
   * of smallest index (so the answer does not depend on the order cells are visited).
   * The cells are visited ring by ring outwards from p's cell, and the search stops
   * once the next ring cannot hold a nearer point: a query whose answer is a sample
   * next to it looks at 9 cells, not the (2 reach / cell + 1)^2 of the whole reach.
   */
  nearest(p: Vec2, reach: number): number {
    const r = Math.min(64, Math.ceil(reach / this.cell));
    const ix = this.index(p[0], 0);
    const iy = this.index(p[1], 1);
    let best = -1;
    // Squared distances: Math.hypot (which guards against overflow) was most of the
    // search's time, and the coordinates here are far from overflowing.
    let bestD2 = reach * reach;
    for (let ring = 0; ring <= r; ring++) {
      // A point of a cell in ring `ring` is at least `ring` - 1 cells from p.
      if (best >= 0 && ring >= 1 && bestD2 < ((ring - 1) * this.cell) ** 2) break;
      for (let dx = -ring; dx <= ring; dx++) {
        // Ring cells only: the whole row at the top and bottom, the two ends between.
        const step = dx === -ring || dx === ring ? 1 : 2 * ring;
        for (let dy = -ring; dy <= ring; dy += step || 1) {
          const list = this.cells.get(this.key(ix + dx, iy + dy));
          if (list === undefined) continue;
          for (const i of list) {
            const q = this.points[i]!;
            const d2 = (q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2;
            if (d2 < bestD2 || (d2 === bestD2 && (best < 0 || i < best))) {
              bestD2 = d2;
              best = i;
            }
          }
        }
      }
    }
    return best;
  }
  /** Indices of every point within `reach` of p (unordered). */
  within(p: Vec2, reach: number): number[] {
    const out: number[] = [];
    this.scan(p, reach, out);
    return out;
  }
}
