// The background edge length wanted at a point: h away from narrow gaps between the
// loops of a domain, finer in them, graded linearly in between.
//
// Why: the layout keeps two separatrices apart only if about a triangle lies between
// them, so a gap (an aerofoil's slot, a hole next to the outer boundary) needs
// triangles no larger than about 1.5 times its width (loop_gap.ts). A uniform
// background at that size puts the whole domain at the gap's resolution: the
// three-element aerofoil's 6 x 4 box took 25,800 vertices for slots of width 0.022, and
// its field, which grows faster than linearly in the vertex count, 0.55 s of its 1 s.
// Here only the neighbourhood of a gap is fine; the P1 Laplacian (cotangent weights)
// and the tracer work on graded meshes, and the layout measures its tolerances in the
// local edge length (src/layout/local_size_field.hpp).
import type { LoopGap } from '../analysis/loop_gap.js';
import type { Normalisation } from './normalise.js';

/** Edge length in a gap of width w: GAP_RESOLUTION * w (the uniform rule it replaces). */
export const GAP_RESOLUTION = 1.5;
/**
 * Growth of the wanted edge length with the distance from a gap (length per length).
 * 0.3 is the sampling's own grading along curves (sample_curves.ts); the refinement's
 * 30-degree bound holds on any such grading.
 */
export const GAP_GRADING = 0.3;

export class BackgroundSizeField {
  /** Normalised site positions and sizes, binned in a grid of cells `cell` wide. */
  private readonly xs: Float64Array;
  private readonly ys: Float64Array;
  private readonly sizes: Float64Array;
  private readonly cell: number;
  private readonly cells = new Map<number, number[]>();
  /** The smallest size anywhere (h when there are no sites). */
  readonly minSize: number;

  /**
   * h: the size away from gaps (normalised); floor: no smaller size than this
   * (normalised); sites in the input's coordinates.
   */
  constructor(
    readonly h: number,
    sites: readonly LoopGap[],
    norm: Normalisation,
    floor: number,
  ) {
    // Thin the sites: one per cell of half the smallest size, the finest kept (a slot
    // sampled at 64 points per piece on both sides gives hundreds of nearly equal sites).
    let min = h;
    for (const s of sites) min = Math.min(min, Math.max(floor, GAP_RESOLUTION * s.width * norm.scale));
    this.minSize = min;
    const thin = new Map<string, { x: number; y: number; size: number }>();
    const q = 0.5 * min;
    for (const s of sites) {
      const size = Math.max(floor, GAP_RESOLUTION * s.width * norm.scale);
      if (size >= h) continue;
      const x = (s.at[0] - norm.cx) * norm.scale;
      const y = (s.at[1] - norm.cy) * norm.scale;
      const k = `${Math.floor(x / q)},${Math.floor(y / q)}`;
      const old = thin.get(k);
      if (old === undefined || size < old.size) thin.set(k, { x, y, size });
    }
    const kept = [...thin.values()];
    this.xs = Float64Array.from(kept, (s) => s.x);
    this.ys = Float64Array.from(kept, (s) => s.y);
    this.sizes = Float64Array.from(kept, (s) => s.size);
    // A site's reach: where its graded size meets h. Cells that wide: a query looks at
    // the 3 x 3 cells round it.
    this.cell = Math.max((h - min) / GAP_GRADING, h);
    for (let i = 0; i < kept.length; i++) {
      const k = this.key(Math.floor(this.xs[i]! / this.cell), Math.floor(this.ys[i]! / this.cell));
      const list = this.cells.get(k);
      if (list) list.push(i);
      else this.cells.set(k, [i]);
    }
  }

  /** Whether some point is finer than h. */
  get graded(): boolean {
    return this.xs.length > 0;
  }

  /** The wanted edge length at the normalised point (x, y). */
  at(x: number, y: number): number {
    let best = this.h;
    if (this.xs.length === 0) return best;
    const ix = Math.floor(x / this.cell);
    const iy = Math.floor(y / this.cell);
    for (let a = ix - 1; a <= ix + 1; a++)
      for (let b = iy - 1; b <= iy + 1; b++) {
        const list = this.cells.get(this.key(a, b));
        if (!list) continue;
        for (const i of list) {
          const s = this.sizes[i]! + GAP_GRADING * Math.hypot(x - this.xs[i]!, y - this.ys[i]!);
          if (s < best) best = s;
        }
      }
    return best;
  }

  private key(a: number, b: number): number {
    // Cells are at least h >= 1e-6 wide in the unit-diagonal frame: |a|, |b| < 2^20.
    return (a + 1048576) * 2097152 + (b + 1048576);
  }
}
