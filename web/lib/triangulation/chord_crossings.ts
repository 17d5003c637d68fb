// Step 2 of TRIANGULATION.md: split chords that cross (or overlap, or touch another
// chord away from a shared end) at their curve-parameter midpoint until none do.
import type { Geometry } from '../geometry/types.js';
import type { Normalisation } from './normalise.js';
import type { PointStore } from './points.js';
import { applySplits, splitParameter, type Boundary } from './sample_curves.js';
import { buildChords, type ChordSet } from './chords.js';
import { SegmentGrid, pointBounds, segmentDistance2 } from './segment_grid.js';
import { TriangulationError } from './errors.js';

const TOUCH2 = 1e-24; // (1e-12 of the diagonal)^2
/** Chords shorter than this (the 1e-9 merge tolerance) are not split. */
const MIN_SPLIT = 2e-9;

function orient(ax: number, ay: number, bx: number, by: number, cx: number, cy: number): number {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

/** Do chords i and j cross, overlap or touch (other than at a shared end)? */
export function chordsConflict(xy: Float64Array, ch: ChordSet, i: number, j: number): boolean {
  const a = ch.a[i]!;
  const b = ch.b[i]!;
  const c = ch.a[j]!;
  const d = ch.b[j]!;
  if ((a === c && b === d) || (a === d && b === c)) return true;
  let p = -1;
  let q = -1;
  let r = -1;
  if (a === c) [p, q, r] = [a, b, d];
  else if (a === d) [p, q, r] = [a, b, c];
  else if (b === c) [p, q, r] = [b, a, d];
  else if (b === d) [p, q, r] = [b, a, c];
  if (p >= 0) {
    // Collinear chords with a shared end conflict only if they overlap (P7).
    const ux = xy[2 * q]! - xy[2 * p]!;
    const uy = xy[2 * q + 1]! - xy[2 * p + 1]!;
    const vx = xy[2 * r]! - xy[2 * p]!;
    const vy = xy[2 * r + 1]! - xy[2 * p + 1]!;
    const cr = ux * vy - uy * vx;
    const dot = ux * vx + uy * vy;
    return dot > 0 && Math.abs(cr) <= 1e-12 * Math.hypot(ux, uy) * Math.hypot(vx, vy);
  }
  const ax = xy[2 * a]!,
    ay = xy[2 * a + 1]!,
    bx = xy[2 * b]!,
    by = xy[2 * b + 1]!;
  const cx = xy[2 * c]!,
    cy = xy[2 * c + 1]!,
    dx = xy[2 * d]!,
    dy = xy[2 * d + 1]!;
  const o1 = orient(ax, ay, bx, by, cx, cy);
  const o2 = orient(ax, ay, bx, by, dx, dy);
  const o3 = orient(cx, cy, dx, dy, ax, ay);
  const o4 = orient(cx, cy, dx, dy, bx, by);
  if (((o1 > 0 && o2 < 0) || (o1 < 0 && o2 > 0)) && ((o3 > 0 && o4 < 0) || (o3 < 0 && o4 > 0))) return true;
  // An end on (or within 1e-12 of) the other chord.
  return (
    segmentDistance2(cx, cy, ax, ay, bx, by) < TOUCH2 ||
    segmentDistance2(dx, dy, ax, ay, bx, by) < TOUCH2 ||
    segmentDistance2(ax, ay, cx, cy, dx, dy) < TOUCH2 ||
    segmentDistance2(bx, by, cx, cy, dx, dy) < TOUCH2
  );
}

/** Find conflicting chord pairs with a grid hash (cell h/2). */
export function findConflicts(xy: Float64Array, ch: ChordSet, n: number, h: number): [number, number][] {
  const bounds = pointBounds(xy, n, h);
  const grid = new SegmentGrid(
    ch.count,
    (i, out) => {
      const a = ch.a[i]!;
      const b = ch.b[i]!;
      out[0] = Math.min(xy[2 * a]!, xy[2 * b]!) - 1e-12;
      out[1] = Math.min(xy[2 * a + 1]!, xy[2 * b + 1]!) - 1e-12;
      out[2] = Math.max(xy[2 * a]!, xy[2 * b]!) + 1e-12;
      out[3] = Math.max(xy[2 * a + 1]!, xy[2 * b + 1]!) + 1e-12;
    },
    0.5 * h,
    bounds,
  );
  const seen = new Set<number>();
  const out: [number, number][] = [];
  const ncell = grid.nx * grid.ny;
  for (let k = 0; k < ncell; k++) {
    const s = grid.start[k]!;
    const e = grid.start[k + 1]!;
    for (let x = s; x < e; x++) {
      const i = grid.items[x]!;
      for (let y = x + 1; y < e; y++) {
        const j = grid.items[y]!;
        if (chordsConflict(xy, ch, i, j)) {
          const key = i < j ? i * ch.count + j : j * ch.count + i;
          if (!seen.has(key)) {
            seen.add(key);
            out.push(i < j ? [i, j] : [j, i]);
          }
        }
      }
    }
  }
  return out;
}

/** Split crossing chords until none cross; returns the number of splits. Throws when the curves
 * really intersect (the splitting does not converge). */
export function resolveChordCrossings(
  boundary: Boundary,
  geometry: Geometry,
  norm: Normalisation,
  points: PointStore,
  h: number,
  maxPasses = 40,
): number {
  let total = 0;
  for (let pass = 0; pass <= maxPasses; pass++) {
    const ch = buildChords(boundary);
    const conflicts = findConflicts(points.xy, ch, points.n, h);
    if (conflicts.length === 0) return total;
    const chordLength = (i: number): number => {
      const a = ch.a[i]!;
      const b = ch.b[i]!;
      return Math.hypot(points.xy[2 * b]! - points.xy[2 * a]!, points.xy[2 * b + 1]! - points.xy[2 * a + 1]!);
    };
    // Splitting further would go below the merge tolerance: the curves really meet.
    const stuck = pass === maxPasses || conflicts.some(([i, j]) => chordLength(i) < MIN_SPLIT || chordLength(j) < MIN_SPLIT);
    if (stuck) {
      const [i, j] = conflicts.find(([p, q]) => ch.curve[p] !== ch.curve[q]) ?? conflicts[0]!;
      const ci = geometry.curves[ch.curve[i]!]!;
      const cj = geometry.curves[ch.curve[j]!]!;
      const a = ch.a[i]!;
      const x = points.xy[2 * a]! / norm.scale + norm.cx;
      const y = points.xy[2 * a + 1]! / norm.scale + norm.cy;
      const what = ci === cj ? `curve '${ci.id}' crosses or touches itself` : `curves '${ci.id}' and '${cj.id}' cross, touch or overlap`;
      throw new TriangulationError('intersection', `${what} near (${x.toPrecision(6)}, ${y.toPrecision(6)})`);
    }
    const chosen = new Set<number>();
    for (const [i, j] of conflicts) {
      chosen.add(i);
      chosen.add(j);
    }
    const splits = new Map<number, { k: number; t: number }[]>();
    for (const i of chosen) {
      const c = ch.curve[i]!;
      const t = splitParameter(boundary.curves[c]!, ch.t0[i]!, ch.t1[i]!, false, false, geometry.curves[c]!);
      let list = splits.get(c);
      if (!list) splits.set(c, (list = []));
      list.push({ k: ch.pos[i]!, t });
    }
    total += applySplits(boundary, geometry, norm, points, splits);
  }
  return total;
}
