// A uniform grid hash (CSR arrays) of segments or discs, for neighbourhood queries.

export class SegmentGrid {
  readonly x0: number;
  readonly y0: number;
  readonly cell: number;
  readonly nx: number;
  readonly ny: number;
  readonly start: Int32Array;
  readonly items: Int32Array;

  /**
   * Register item i in every cell overlapping the box [minX[i], maxX[i]] x [minY[i], maxY[i]].
   * cell is a lower bound on the cell size (it grows to keep the cell count bounded).
   */
  constructor(
    count: number,
    box: (i: number, out: Float64Array) => void,
    cell: number,
    bounds: readonly [number, number, number, number],
    maxCells = 1 << 22,
  ) {
    const [bx0, by0, bx1, by1] = bounds;
    const w = Math.max(bx1 - bx0, 1e-300);
    const hgt = Math.max(by1 - by0, 1e-300);
    let c = cell;
    if ((w / c) * (hgt / c) > maxCells) c = Math.sqrt((w * hgt) / maxCells);
    this.cell = c;
    this.x0 = bx0;
    this.y0 = by0;
    this.nx = Math.max(1, Math.ceil(w / c));
    this.ny = Math.max(1, Math.ceil(hgt / c));
    const ncell = this.nx * this.ny;
    const counts = new Int32Array(ncell + 1);
    const bb = new Float64Array(4);
    const lo = new Int32Array(4 * count);
    for (let i = 0; i < count; i++) {
      box(i, bb);
      const ix0 = this.clampX(bb[0]!);
      const iy0 = this.clampY(bb[1]!);
      const ix1 = this.clampX(bb[2]!);
      const iy1 = this.clampY(bb[3]!);
      lo[4 * i] = ix0;
      lo[4 * i + 1] = iy0;
      lo[4 * i + 2] = ix1;
      lo[4 * i + 3] = iy1;
      for (let iy = iy0; iy <= iy1; iy++) for (let ix = ix0; ix <= ix1; ix++) counts[iy * this.nx + ix + 1]!++;
    }
    for (let k = 0; k < ncell; k++) counts[k + 1]! += counts[k]!;
    this.start = counts;
    const items = new Int32Array(counts[ncell]!);
    const fill = counts.slice(0, ncell);
    for (let i = 0; i < count; i++) {
      const ix0 = lo[4 * i]!;
      const iy0 = lo[4 * i + 1]!;
      const ix1 = lo[4 * i + 2]!;
      const iy1 = lo[4 * i + 3]!;
      for (let iy = iy0; iy <= iy1; iy++) for (let ix = ix0; ix <= ix1; ix++) items[fill[iy * this.nx + ix]!++] = i;
    }
    this.items = items;
  }

  clampX(x: number): number {
    const i = Math.floor((x - this.x0) / this.cell);
    return i < 0 ? 0 : i >= this.nx ? this.nx - 1 : i;
  }

  clampY(y: number): number {
    const i = Math.floor((y - this.y0) / this.cell);
    return i < 0 ? 0 : i >= this.ny ? this.ny - 1 : i;
  }
}

/** Bounds of a set of points, grown by margin. */
export function pointBounds(xy: Float64Array, n: number, margin: number): [number, number, number, number] {
  let x0 = Infinity;
  let y0 = Infinity;
  let x1 = -Infinity;
  let y1 = -Infinity;
  for (let i = 0; i < n; i++) {
    const x = xy[2 * i]!;
    const y = xy[2 * i + 1]!;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
  }
  return [x0 - margin, y0 - margin, x1 + margin, y1 + margin];
}

/** Squared distance from (px, py) to the segment (ax, ay)-(bx, by). */
export function segmentDistance2(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const l2 = dx * dx + dy * dy;
  let t = l2 > 0 ? ((px - ax) * dx + (py - ay) * dy) / l2 : 0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  const qx = ax + t * dx - px;
  const qy = ay + t * dy - py;
  return qx * qx + qy * qy;
}
