// A streamline of the cross field from any point, in TypeScript, for the walkthrough's
// "click a point to trace a line" (paper section 3.2: separatrices are such lines from
// the singularities). The core's tracer (src/topology/trace_separatrix) works triangle
// by triangle from given starts; this one is a plain midpoint (RK2) integration with a
// fixed step, enough to show what a field line is, not used by the mesher.
import type { Triangulation } from '../triangulation/types.js';

/** Finds the triangle that contains a point (a uniform grid of triangle boxes). */
export class TriangleLocator {
  private readonly cells = new Map<number, number[]>();
  private readonly cell: number;
  private readonly minX: number;
  private readonly minY: number;
  private readonly columns: number;

  constructor(private readonly t: Triangulation) {
    const p = t.positions;
    let minX = Infinity,
      minY = Infinity,
      maxX = -Infinity,
      maxY = -Infinity;
    for (let i = 0; i < p.length; i += 2) {
      minX = Math.min(minX, p[i]!);
      maxX = Math.max(maxX, p[i]!);
      minY = Math.min(minY, p[i + 1]!);
      maxY = Math.max(maxY, p[i + 1]!);
    }
    const triangles = t.triangles.length / 3;
    // About two triangles per cell.
    this.cell = Math.max(1e-300, Math.sqrt(((maxX - minX) * (maxY - minY)) / Math.max(1, triangles / 2)));
    this.minX = minX;
    this.minY = minY;
    this.columns = Math.max(1, Math.ceil((maxX - minX) / this.cell) + 1);
    for (let k = 0; k < triangles; ++k) {
      let x0 = Infinity,
        y0 = Infinity,
        x1 = -Infinity,
        y1 = -Infinity;
      for (let j = 0; j < 3; ++j) {
        const v = t.triangles[3 * k + j]!;
        x0 = Math.min(x0, p[2 * v]!);
        x1 = Math.max(x1, p[2 * v]!);
        y0 = Math.min(y0, p[2 * v + 1]!);
        y1 = Math.max(y1, p[2 * v + 1]!);
      }
      for (let i = this.column(x0); i <= this.column(x1); ++i)
        for (let j = this.row(y0); j <= this.row(y1); ++j) {
          const key = j * this.columns + i;
          const list = this.cells.get(key);
          if (list) list.push(k);
          else this.cells.set(key, [k]);
        }
    }
  }

  private column(x: number): number {
    return Math.floor((x - this.minX) / this.cell);
  }
  private row(y: number): number {
    return Math.floor((y - this.minY) / this.cell);
  }

  /** The triangle containing (x, y) and the point's barycentric weights; undefined outside. */
  locate(x: number, y: number): { triangle: number; weights: [number, number, number] } | undefined {
    const list = this.cells.get(this.row(y) * this.columns + this.column(x));
    if (!list) return undefined;
    const p = this.t.positions,
      tri = this.t.triangles;
    for (const k of list) {
      const a = tri[3 * k]!,
        b = tri[3 * k + 1]!,
        c = tri[3 * k + 2]!;
      const ax = p[2 * a]!,
        ay = p[2 * a + 1]!,
        bx = p[2 * b]!,
        by = p[2 * b + 1]!,
        cx = p[2 * c]!,
        cy = p[2 * c + 1]!;
      const d = (by - cy) * (ax - cx) + (cx - bx) * (ay - cy);
      if (d === 0) continue;
      const wa = ((by - cy) * (x - cx) + (cx - bx) * (y - cy)) / d;
      const wb = ((cy - ay) * (x - cx) + (ax - cx) * (y - cy)) / d;
      const wc = 1 - wa - wb;
      const eps = -1e-12;
      if (wa >= eps && wb >= eps && wc >= eps) return { triangle: k, weights: [wa, wb, wc] };
    }
    return undefined;
  }
}

/** u at (x, y): the P1 interpolation of `field` (n vectors interleaved) in the triangle holding it; undefined outside. */
export function fieldAt(
  t: Triangulation,
  field: Float64Array,
  locator: TriangleLocator,
  x: number,
  y: number,
): [number, number] | undefined {
  const hit = locator.locate(x, y);
  if (!hit) return undefined;
  let ux = 0,
    uy = 0;
  for (let j = 0; j < 3; ++j) {
    const v = t.triangles[3 * hit.triangle + j]!;
    ux += hit.weights[j]! * field[2 * v]!;
    uy += hit.weights[j]! * field[2 * v + 1]!;
  }
  return [ux, uy];
}

export interface StreamlineOptions {
  /** Step length (world units). */
  step: number;
  /** At most this many steps (a bound on the work: a line may circle for ever). */
  maxSteps?: number;
  /** Stops where |u| falls below this (a singularity: no direction there). Default 0.05. */
  minNorm?: number;
}

/**
 * The field line of the cross field u = (cos 4t, sin 4t) (n vectors interleaved in
 * `field`, P1 on the triangulation) from `start`, leaving along the arm of the cross
 * nearest `direction`, until it leaves the domain, reaches a singularity or runs out
 * of steps. Points interleaved x, y; the first is `start`. Empty when start is outside.
 */
export function traceStreamline(
  t: Triangulation,
  field: Float64Array,
  locator: TriangleLocator,
  start: readonly [number, number],
  direction: readonly [number, number],
  options: StreamlineOptions,
): Float64Array {
  const minNorm = options.minNorm ?? 0.05;
  const maxSteps = options.maxSteps ?? 5000;
  /** The arm of the cross at (x, y) nearest (dx, dy); undefined outside or at a zero. */
  const arm = (x: number, y: number, dx: number, dy: number): [number, number] | undefined => {
    const u = fieldAt(t, field, locator, x, y);
    if (!u) return undefined;
    const [ux, uy] = u;
    if (Math.hypot(ux, uy) < minNorm) return undefined;
    const base = Math.atan2(uy, ux) / 4;
    let best: [number, number] = [1, 0],
      bestDot = -Infinity;
    for (let k = 0; k < 4; ++k) {
      const a = base + (k * Math.PI) / 2;
      const c: [number, number] = [Math.cos(a), Math.sin(a)];
      const dot = c[0] * dx + c[1] * dy;
      if (dot > bestDot) {
        bestDot = dot;
        best = c;
      }
    }
    return best;
  };
  const out: number[] = [start[0], start[1]];
  let x = start[0],
    y = start[1];
  let d = arm(x, y, direction[0], direction[1]);
  if (!d) return locator.locate(x, y) ? Float64Array.from(out) : new Float64Array(0);
  const h = options.step;
  for (let s = 0; s < maxSteps; ++s) {
    const d1 = arm(x, y, d[0], d[1]);
    if (!d1) break;
    const d2 = arm(x + 0.5 * h * d1[0], y + 0.5 * h * d1[1], d1[0], d1[1]);
    if (!d2) break;
    const nx = x + h * d2[0],
      ny = y + h * d2[1];
    if (!locator.locate(nx, ny)) break;
    x = nx;
    y = ny;
    d = d2;
    out.push(x, y);
  }
  return Float64Array.from(out);
}
