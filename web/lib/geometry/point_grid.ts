// A uniform grid over points for nearest-point queries within a small reach: the axis
// search looks up the reflection of every curve sample and corner feature, and a
// linear scan per query would be quadratic in the samples.

import type { Vec2 } from './types.js';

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
  private index(x: number, axis: 0 | 1): number {
    const i = Math.floor((x - this.origin[axis]) / this.cell);
    return Number.isFinite(i) ? Math.max(-(1 << 20), Math.min(1 << 20, i)) : 0;
  }
  private key(ix: number, iy: number): number {
    return (ix + (1 << 20)) * (1 << 22) + (iy + (1 << 20));
  }
  /**
   * The points within `reach` of p, scanning the cells around p's cell: with
   * `nearestOnly` the index of the nearest (-1 if none), else all of them. Two grids
   * with the same origin and cell scan the same cells, so a point one grid finds
   * another finds too (the curve matching of the axis search relies on it). One loop
   * for both queries, without a callback: this is the innermost loop of the search.
   */
  private scan(p: Vec2, reach: number, nearestOnly: boolean, out: number[]): number {
    const r = Math.min(64, Math.ceil(reach / this.cell));
    const ix = this.index(p[0], 0);
    const iy = this.index(p[1], 1);
    let best = -1;
    let bestD = reach;
    for (let dx = -r; dx <= r; dx++) {
      for (let dy = -r; dy <= r; dy++) {
        const list = this.cells.get(this.key(ix + dx, iy + dy));
        if (list === undefined) continue;
        for (const i of list) {
          const q = this.points[i]!;
          const d = Math.hypot(q[0] - p[0], q[1] - p[1]);
          if (d > reach) continue;
          if (!nearestOnly) out.push(i);
          else if (d <= bestD) {
            bestD = d;
            best = i;
          }
        }
      }
    }
    return best;
  }
  /** Index of the nearest point within `reach`, or -1. */
  nearest(p: Vec2, reach: number): number {
    return this.scan(p, reach, true, []);
  }
  /** Indices of every point within `reach` of p (unordered). */
  within(p: Vec2, reach: number): number[] {
    const out: number[] = [];
    this.scan(p, reach, false, out);
    return out;
  }
}
