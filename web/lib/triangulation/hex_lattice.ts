// Step 3 of TRIANGULATION.md: the interior hexagonal lattice. Points inside the union of
// the domains (scanline even-odd against the curves used by exactly one domain) and not
// within 0.65 h of a chord or 0.75 h of a sample.
import type { PointStore } from './points.js';
import type { ChordSet } from './chords.js';
import { SegmentGrid, pointBounds, segmentDistance2 } from './segment_grid.js';
import { TriangulationError } from './errors.js';
import type { BackgroundSizeField } from './background_size.js';

export const CHORD_DROP = 0.65;
export const SAMPLE_DROP = 0.75;
/**
 * A lattice of spacing s keeps its points where the background size field asks for
 * at least this times s (graded lattices, addGradedLattice).
 */
export const LEVEL_KEEP = 0.75;

export interface LatticeOptions {
  /** normalised spacing */
  h: number;
  rotation: number;
  /** refuse to make more lattice points than this */
  maxPoints: number;
  /** Only points where this holds (normalised coordinates). */
  keep?: (x: number, y: number) => boolean;
}

/** Append the lattice points; returns how many were added. */
export function addHexLattice(points: PointStore, chords: ChordSet, curveUses: Int32Array, opts: LatticeOptions): number {
  const { h, rotation } = opts;
  const xy = points.xy;
  const nb = points.n;
  const cs = Math.cos(rotation);
  const sn = Math.sin(rotation);
  const dy = (h * Math.sqrt(3)) / 2;
  // Rotated coordinates of the boundary samples.
  const ru = new Float64Array(nb);
  const rv = new Float64Array(nb);
  let vmin = Infinity;
  let vmax = -Infinity;
  for (let i = 0; i < nb; i++) {
    const x = xy[2 * i]!;
    const y = xy[2 * i + 1]!;
    ru[i] = x * cs + y * sn;
    rv[i] = -x * sn + y * cs;
    if (rv[i]! < vmin) vmin = rv[i]!;
    if (rv[i]! > vmax) vmax = rv[i]!;
  }
  const j0 = Math.ceil(vmin / dy);
  const j1 = Math.floor(vmax / dy);
  const rows = Math.max(0, j1 - j0 + 1);
  if (rows > 4 * Math.sqrt(opts.maxPoints) + 16) {
    throw new TriangulationError('too-large', `size ${h} of the diagonal gives more than ${opts.maxPoints} lattice points`);
  }
  const rowRange = (lo: number, hi: number): [number, number] => {
    // rows j with lo <= j*dy < hi
    let a = Math.ceil(lo / dy);
    if (a * dy < lo) a++;
    let b = Math.ceil(hi / dy) - 1;
    if ((b + 1) * dy < hi) b++;
    if (b * dy >= hi) b--;
    return [Math.max(a, j0), Math.min(b, j1)];
  };
  const rowCount = new Int32Array(rows + 1);
  for (let c = 0; c < chords.count; c++) {
    if (curveUses[chords.curve[c]!] !== 1) continue;
    const va = rv[chords.a[c]!]!;
    const vb = rv[chords.b[c]!]!;
    const [a, b] = rowRange(Math.min(va, vb), Math.max(va, vb));
    for (let j = a; j <= b; j++) rowCount[j - j0 + 1]!++;
  }
  for (let r = 0; r < rows; r++) rowCount[r + 1]! += rowCount[r]!;
  const cross = new Float64Array(rowCount[rows]!);
  const fill = rowCount.slice(0, rows);
  for (let c = 0; c < chords.count; c++) {
    if (curveUses[chords.curve[c]!] !== 1) continue;
    const ia = chords.a[c]!;
    const ib = chords.b[c]!;
    const va = rv[ia]!;
    const vb = rv[ib]!;
    const ua = ru[ia]!;
    const ub = ru[ib]!;
    const [a, b] = rowRange(Math.min(va, vb), Math.max(va, vb));
    for (let j = a; j <= b; j++) {
      const v = j * dy;
      cross[fill[j - j0]!++] = ua + ((v - va) / (vb - va)) * (ub - ua);
    }
  }
  // Count first, so that a too-small size fails before allocating.
  let estimate = 0;
  for (let r = 0; r < rows; r++) {
    const row = cross.subarray(rowCount[r]!, rowCount[r + 1]!);
    row.sort();
    for (let k = 0; k + 1 < row.length; k += 2) estimate += (row[k + 1]! - row[k]!) / h + 1;
  }
  if (estimate > opts.maxPoints) {
    throw new TriangulationError(
      'too-large',
      `the size gives about ${Math.round(estimate)} lattice points, more than the limit ${opts.maxPoints}`,
    );
  }
  // Grid of all chords for the drop test.
  const cell = SAMPLE_DROP * h;
  const grid = new SegmentGrid(
    chords.count,
    (i, out) => {
      const a = chords.a[i]!;
      const b = chords.b[i]!;
      out[0] = Math.min(xy[2 * a]!, xy[2 * b]!);
      out[1] = Math.min(xy[2 * a + 1]!, xy[2 * b + 1]!);
      out[2] = Math.max(xy[2 * a]!, xy[2 * b]!);
      out[3] = Math.max(xy[2 * a + 1]!, xy[2 * b + 1]!);
    },
    cell,
    pointBounds(xy, nb, 2 * h),
  );
  const rc2 = CHORD_DROP * CHORD_DROP * h * h;
  const rs2 = SAMPLE_DROP * SAMPLE_DROP * h * h;
  const ca = chords.a;
  const cb = chords.b;
  points.reserve(Math.ceil(estimate));
  let added = 0;
  const keep = opts.keep;
  for (let r = 0; r < rows; r++) {
    const j = r + j0;
    const v = j * dy;
    const off = (j & 1) !== 0 ? 0.5 * h : 0;
    const s = rowCount[r]!;
    const e = rowCount[r + 1]!;
    for (let k = s; k + 1 < e; k += 2) {
      const i0 = Math.ceil((cross[k]! - off) / h);
      const i1 = Math.floor((cross[k + 1]! - off) / h);
      for (let i = i0; i <= i1; i++) {
        const u = i * h + off;
        const x = u * cs - v * sn;
        const y = u * sn + v * cs;
        const gx = grid.clampX(x);
        const gy = grid.clampY(y);
        let drop = false;
        for (let yy = Math.max(0, gy - 1); yy <= Math.min(grid.ny - 1, gy + 1) && !drop; yy++) {
          for (let xx = Math.max(0, gx - 1); xx <= Math.min(grid.nx - 1, gx + 1) && !drop; xx++) {
            const c0 = grid.start[yy * grid.nx + xx]!;
            const c1 = grid.start[yy * grid.nx + xx + 1]!;
            for (let q = c0; q < c1; q++) {
              const ch = grid.items[q]!;
              const a = ca[ch]!;
              const b = cb[ch]!;
              const ax = points.xy[2 * a]!;
              const ay = points.xy[2 * a + 1]!;
              const bx = points.xy[2 * b]!;
              const by = points.xy[2 * b + 1]!;
              const da = (x - ax) * (x - ax) + (y - ay) * (y - ay);
              const db = (x - bx) * (x - bx) + (y - by) * (y - by);
              if (da < rs2 || db < rs2 || segmentDistance2(x, y, ax, ay, bx, by) < rc2) {
                drop = true;
                break;
              }
            }
          }
        }
        if (!drop && keep !== undefined && !keep(x, y)) drop = true;
        if (!drop) {
          points.add(x, y, false);
          added++;
        }
      }
    }
  }
  return added;
}

/**
 * The lattice of a background graded at narrow gaps (background_size.ts): spacing h
 * where the size field asks for at least LEVEL_KEEP h, and nested lattices of spacing
 * h / 2, h / 4, ... where it asks for less, each where the field asks for its own
 * spacing (LEVEL_KEEP s to 2 LEVEL_KEEP s), the finest wherever the field is below
 * that. The refinement (refine.ts) then mends the seams between levels in a few rounds
 * instead of filling the fine part from nothing (36 rounds on the aerofoil, each a
 * full rebuild). Returns how many points were added.
 */
export function addGradedLattice(
  points: PointStore,
  chords: ChordSet,
  curveUses: Int32Array,
  opts: LatticeOptions,
  sizeField: BackgroundSizeField | undefined,
): number {
  if (!sizeField?.graded) return addHexLattice(points, chords, curveUses, opts);
  let added = addHexLattice(points, chords, curveUses, { ...opts, keep: (x, y) => sizeField.at(x, y) >= LEVEL_KEEP * opts.h });
  for (let s = opts.h / 2; ; s /= 2) {
    const finest = LEVEL_KEEP * s <= sizeField.minSize;
    added += addHexLattice(points, chords, curveUses, {
      ...opts,
      h: s,
      keep: (x, y) => {
        const wanted = sizeField.at(x, y);
        return wanted < 2 * LEVEL_KEEP * s && (finest || wanted >= LEVEL_KEEP * s);
      },
    });
    if (finest) break;
  }
  return added;
}
