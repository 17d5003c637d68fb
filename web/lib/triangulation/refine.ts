// Step 7 of TRIANGULATION.md: one round of batched Ruppert refinement. This file finds the
// work (chords to split, circumcentres to insert); triangulate.ts applies it and rebuilds.
import type { CDT } from './constrained_delaunay.js';
import type { ChordSet } from './chords.js';
import { SegmentGrid, pointBounds } from './segment_grid.js';
import type { BackgroundSizeField } from './background_size.js';

export interface RefineContext {
  /** normalised target size */
  h: number;
  /** per domain: longest edge allowed (1.9 h_domain) */
  lengthCap: Float64Array;
  /** circumradius / shortest edge bound = 1 / (2 sin minAngle) */
  ratioBound: number;
  cornerCount: number;
  nDomains: number;
  /** per (corner, domain): interior angle sum < 60 degrees */
  sharp: Uint8Array;
  /** edges shorter than this are never split further (1e-7 of the diagonal) */
  minLength: number;
  /** Finer than h near narrow gaps: the longest edge allowed there is 1.9 times its size. */
  sizeField?: BackgroundSizeField;
}

export interface RefinementWork {
  chordSplits: number[];
  /** interleaved x, y of the accepted circumcentres */
  newPoints: number[];
}

const OBTUSE_COS = -1e-9;
/** The longest edge allowed, in units of the size asked (as lengthCap is 1.9 h_domain). */
export const LENGTH_CAP = 1.9;

/** Per (corner, domain): 1 when the domain's interior angle at the corner is below 60 degrees. */
export function cornerSharpness(cdt: CDT, triDomain: Int32Array, cornerCount: number, nDomains: number): Uint8Array {
  const sum = new Float64Array(cornerCount * nDomains);
  const { triangles, coords } = cdt;
  const nt = triangles.length / 3;
  for (let t = 0; t < nt; t++) {
    const d = triDomain[t]!;
    if (d < 0) continue;
    for (let k = 0; k < 3; k++) {
      const v = triangles[3 * t + k]!;
      if (v >= cornerCount) continue;
      const p = triangles[3 * t + ((k + 1) % 3)]!;
      const q = triangles[3 * t + ((k + 2) % 3)]!;
      const ux = coords[2 * p]! - coords[2 * v]!;
      const uy = coords[2 * p + 1]! - coords[2 * v + 1]!;
      const wx = coords[2 * q]! - coords[2 * v]!;
      const wy = coords[2 * q + 1]! - coords[2 * v + 1]!;
      sum[v * nDomains + d]! += Math.abs(Math.atan2(ux * wy - uy * wx, ux * wx + uy * wy));
    }
  }
  const sharp = new Uint8Array(cornerCount * nDomains);
  for (let i = 0; i < sharp.length; i++) sharp[i] = sum[i]! > 0 && sum[i]! < Math.PI / 3 - 1e-9 ? 1 : 0;
  return sharp;
}

export function isSharpAnywhere(ctx: RefineContext, v: number): boolean {
  if (v >= ctx.cornerCount) return false;
  for (let d = 0; d < ctx.nDomains; d++) if (ctx.sharp[v * ctx.nDomains + d]) return true;
  return false;
}

function orient(xy: Float64Array, a: number, b: number, px: number, py: number): number {
  const ax = xy[2 * a]!;
  const ay = xy[2 * a + 1]!;
  return (xy[2 * b]! - ax) * (py - ay) - (xy[2 * b + 1]! - ay) * (px - ax);
}

/** Walk from triangle t towards (cx, cy) without crossing a constraint. */
function walk(cdt: CDT, t: number, cx: number, cy: number, maxSteps: number): { tri: number; chord: number } {
  const { triangles, halfedges, edgeChord, coords } = cdt;
  let px = 0;
  let py = 0;
  for (let k = 0; k < 3; k++) {
    const v = triangles[3 * t + k]!;
    px += coords[2 * v]! / 3;
    py += coords[2 * v + 1]! / 3;
  }
  let cur = t;
  let entry = -1;
  for (let step = 0; step < maxSteps; step++) {
    let found = -1;
    let fallback = -1;
    for (let k = 0; k < 3; k++) {
      const e = 3 * cur + k;
      if (e === entry) continue;
      const a = triangles[e]!;
      const b = triangles[3 * cur + ((k + 1) % 3)]!;
      const o = triangles[3 * cur + ((k + 2) % 3)]!;
      const so = orient(coords, a, b, coords[2 * o]!, coords[2 * o + 1]!);
      const sc = orient(coords, a, b, cx, cy);
      if (so > 0 ? sc < 0 : sc > 0) {
        const ax = coords[2 * a]! - px;
        const ay = coords[2 * a + 1]! - py;
        const bx = coords[2 * b]! - px;
        const by = coords[2 * b + 1]! - py;
        const dx = cx - px;
        const dy = cy - py;
        const s1 = dx * ay - dy * ax;
        const s2 = dx * by - dy * bx;
        if ((s1 <= 0 && s2 >= 0) || (s1 >= 0 && s2 <= 0)) {
          found = e;
          break;
        }
        if (fallback < 0) fallback = e;
      }
    }
    if (found < 0) found = fallback;
    if (found < 0) return { tri: cur, chord: -1 };
    if (edgeChord[found]! >= 0) return { tri: -1, chord: edgeChord[found]! };
    const tw = halfedges[found]!;
    if (tw < 0) return { tri: -1, chord: -1 };
    cur = (tw / 3) | 0;
    entry = tw;
  }
  return { tri: -1, chord: -1 };
}

/** Points accepted this round, hashed for the 0.5 R proximity skip. */
class AcceptedPoints {
  private readonly cells = new Map<number, number[]>();
  readonly xs: number[] = [];
  readonly ys: number[] = [];
  constructor(private readonly cell: number) {}
  private key(ix: number, iy: number): number {
    return (ix + 33554432) * 67108864 + (iy + 33554432);
  }
  add(x: number, y: number): void {
    const i = this.xs.length;
    this.xs.push(x);
    this.ys.push(y);
    const k = this.key(Math.floor(x / this.cell), Math.floor(y / this.cell));
    const l = this.cells.get(k);
    if (l) l.push(i);
    else this.cells.set(k, [i]);
  }
  near(x: number, y: number, r: number): boolean {
    const r2 = r * r;
    const span = Math.ceil(r / this.cell);
    if (span > 3) {
      for (let i = 0; i < this.xs.length; i++) {
        const dx = this.xs[i]! - x;
        const dy = this.ys[i]! - y;
        if (dx * dx + dy * dy < r2) return true;
      }
      return false;
    }
    const ix = Math.floor(x / this.cell);
    const iy = Math.floor(y / this.cell);
    for (let a = ix - span; a <= ix + span; a++) {
      for (let b = iy - span; b <= iy + span; b++) {
        const l = this.cells.get(this.key(a, b));
        if (!l) continue;
        for (const i of l) {
          const dx = this.xs[i]! - x;
          const dy = this.ys[i]! - y;
          if (dx * dx + dy * dy < r2) return true;
        }
      }
    }
    return false;
  }
}

export function findRefinementWork(
  cdt: CDT,
  triDomain: Int32Array,
  chords: ChordSet,
  isBoundary: Uint8Array,
  ctx: RefineContext,
): RefinementWork {
  const { triangles, coords, edgeChord } = cdt;
  const nt = triangles.length / 3;
  const nd = ctx.nDomains;
  const splitSet = new Set<number>();
  const chordSplits: number[] = [];
  const accepted = new AcceptedPoints(ctx.h);
  const minLen2 = ctx.minLength * ctx.minLength;
  const splitChord = (c: number): void => {
    if (splitSet.has(c)) return;
    const a = chords.a[c]!;
    const b = chords.b[c]!;
    const dx = coords[2 * b]! - coords[2 * a]!;
    const dy = coords[2 * b + 1]! - coords[2 * a + 1]!;
    if (dx * dx + dy * dy < 4 * minLen2) return;
    splitSet.add(c);
    chordSplits.push(c);
    accepted.add(0.5 * (coords[2 * a]! + coords[2 * b]!), 0.5 * (coords[2 * a + 1]! + coords[2 * b + 1]!));
  };
  const sharpIn = (v: number, d: number): boolean => v < ctx.cornerCount && ctx.sharp[v * nd + d] === 1;

  // (a) constrained edges with an obtuse opposite angle.
  for (let t = 0; t < nt; t++) {
    const d = triDomain[t]!;
    if (d < 0) continue;
    for (let k = 0; k < 3; k++) {
      const c = edgeChord[3 * t + k]!;
      if (c < 0) continue;
      const a = triangles[3 * t + k]!;
      const b = triangles[3 * t + ((k + 1) % 3)]!;
      const o = triangles[3 * t + ((k + 2) % 3)]!;
      const ux = coords[2 * a]! - coords[2 * o]!;
      const uy = coords[2 * a + 1]! - coords[2 * o + 1]!;
      const wx = coords[2 * b]! - coords[2 * o]!;
      const wy = coords[2 * b + 1]! - coords[2 * o + 1]!;
      const dot = ux * wx + uy * wy;
      if (dot >= OBTUSE_COS * Math.sqrt((ux * ux + uy * uy) * (wx * wx + wy * wy))) continue;
      // (c) a chord at a sharp corner encroached by a boundary vertex is left alone.
      if ((sharpIn(a, d) || sharpIn(b, d)) && isBoundary[o] === 1) continue;
      splitChord(c);
    }
  }

  // (b) bad triangles, worst first.
  const badT: number[] = [];
  const badScore: number[] = [];
  const B = ctx.ratioBound;
  const graded = ctx.sizeField?.graded === true;
  for (let t = 0; t < nt; t++) {
    const d = triDomain[t]!;
    if (d < 0) continue;
    const i0 = triangles[3 * t]!;
    const i1 = triangles[3 * t + 1]!;
    const i2 = triangles[3 * t + 2]!;
    const x0 = coords[2 * i0]!,
      y0 = coords[2 * i0 + 1]!;
    const x1 = coords[2 * i1]!,
      y1 = coords[2 * i1 + 1]!;
    const x2 = coords[2 * i2]!,
      y2 = coords[2 * i2 + 1]!;
    const l01 = (x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0);
    const l12 = (x2 - x1) * (x2 - x1) + (y2 - y1) * (y2 - y1);
    const l20 = (x0 - x2) * (x0 - x2) + (y0 - y2) * (y0 - y2);
    let lmin2 = l01;
    let opp = i2;
    if (l12 < lmin2) {
      lmin2 = l12;
      opp = i0;
    }
    if (l20 < lmin2) {
      lmin2 = l20;
      opp = i1;
    }
    const lmax2 = Math.max(l01, l12, l20);
    if (lmin2 < minLen2) continue;
    const area2 = Math.abs((x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0));
    const R = area2 > 0 ? Math.sqrt(l01 * l12 * l20) / (2 * area2) : Infinity;
    let cap = ctx.lengthCap[d]!;
    if (graded) cap = Math.min(cap, LENGTH_CAP * ctx.sizeField!.at((x0 + x1 + x2) / 3, (y0 + y1 + y2) / 3));
    const score = Math.max(R / Math.sqrt(lmin2) / B, Math.sqrt(lmax2) / cap);
    if (!(score > 1)) continue;
    if (sharpIn(opp, d)) continue;
    badT.push(t);
    badScore.push(score);
  }
  const order = badT.map((_, i) => i);
  order.sort((p, q) => badScore[q]! - badScore[p]! || badT[p]! - badT[q]!);

  const newPoints: number[] = [];
  if (order.length > 0) {
    // Diametral circles of the chords.
    const grid = new SegmentGrid(
      chords.count,
      (i, out) => {
        const a = chords.a[i]!;
        const b = chords.b[i]!;
        const mx = 0.5 * (coords[2 * a]! + coords[2 * b]!);
        const my = 0.5 * (coords[2 * a + 1]! + coords[2 * b + 1]!);
        const r = 0.5 * Math.hypot(coords[2 * b]! - coords[2 * a]!, coords[2 * b + 1]! - coords[2 * a + 1]!);
        out[0] = mx - r;
        out[1] = my - r;
        out[2] = mx + r;
        out[3] = my + r;
      },
      ctx.h,
      pointBounds(coords, cdt.nPoints, ctx.h),
    );
    const maxSteps = 4 * Math.ceil(Math.sqrt(nt)) + 1000;
    for (const i of order) {
      const t = badT[i]!;
      const i0 = triangles[3 * t]!;
      const i1 = triangles[3 * t + 1]!;
      const i2 = triangles[3 * t + 2]!;
      const ax = coords[2 * i0]!,
        ay = coords[2 * i0 + 1]!;
      const bx = coords[2 * i1]! - ax,
        by = coords[2 * i1 + 1]! - ay;
      const cx = coords[2 * i2]! - ax,
        cy = coords[2 * i2 + 1]! - ay;
      const dd = 2 * (bx * cy - by * cx);
      if (dd === 0) continue;
      const b2 = bx * bx + by * by;
      const c2 = cx * cx + cy * cy;
      const ox = (cy * b2 - by * c2) / dd;
      const oy = (bx * c2 - cx * b2) / dd;
      const R = Math.hypot(ox, oy);
      const px = ax + ox;
      const py = ay + oy;
      // A circumcentre inside a chord's diametral circle splits the chord instead.
      let encroached = false;
      if (px >= grid.x0 && py >= grid.y0 && px < grid.x0 + grid.nx * grid.cell && py < grid.y0 + grid.ny * grid.cell) {
        const cell = grid.clampY(py) * grid.nx + grid.clampX(px);
        for (let q = grid.start[cell]!; q < grid.start[cell + 1]!; q++) {
          const c = grid.items[q]!;
          const a = chords.a[c]!;
          const b = chords.b[c]!;
          const mx = 0.5 * (coords[2 * a]! + coords[2 * b]!);
          const my = 0.5 * (coords[2 * a + 1]! + coords[2 * b + 1]!);
          const r2 = 0.25 * ((coords[2 * b]! - coords[2 * a]!) ** 2 + (coords[2 * b + 1]! - coords[2 * a + 1]!) ** 2);
          if ((px - mx) ** 2 + (py - my) ** 2 < r2 * (1 - 1e-9)) {
            encroached = true;
            splitChord(c);
          }
        }
      }
      if (encroached) continue;
      const w = walk(cdt, t, px, py, maxSteps);
      if (w.chord >= 0) {
        splitChord(w.chord);
        continue;
      }
      if (w.tri < 0) continue;
      if (accepted.near(px, py, 0.5 * R)) continue;
      accepted.add(px, py);
      newPoints.push(px, py);
    }
  }
  return { chordSplits, newPoints };
}
