// Step 1 of TRIANGULATION.md: sample every curve once (shared curves keep one set of
// point ids), curvature-adaptive per smooth piece, with slope-limited grading.
//
// A sample is identified on its curve by t = piece + u (u in [0, 1] of that piece), so
// a chord (consecutive samples) always lies in the piece floor(t0) and later splits can
// be evaluated on the exact curve.
import type { Curve, CurveSample, Geometry } from '../geometry/types.js';
import type { Normalisation } from './normalise.js';
import { PointStore } from './points.js';
import { TriangulationError } from './errors.js';
import type { BackgroundSizeField } from './background_size.js';

export interface BoundarySample {
  /** Point id in the PointStore. */
  id: number;
  /** piece + u. */
  t: number;
}

/** Dense table of a piece: parameter u against normalised arc length s. */
export interface PieceTable {
  u: Float64Array;
  s: Float64Array;
  /** Normalised arc length of the piece. */
  length: number;
}

export interface CurveSampling {
  curve: number;
  closed: boolean;
  /** From the curve's start to its end; for a closed curve the last id equals the first. */
  samples: BoundarySample[];
  tables: PieceTable[];
}

export interface Boundary {
  /** Per geometry curve; null for curves that no loop uses. */
  curves: (CurveSampling | null)[];
  /** Point ids < cornerCount are corners (geometry vertices and piece joints). */
  cornerCount: number;
  /** Geometry vertex index -> point id (-1 when unused). */
  vertexPoint: Int32Array;
  /** How many domains use each curve (0, 1 or 2). */
  curveUses: Int32Array;
}

const SLOPE = 0.3;
/** Largest dense table per piece. */
const MAX_TABLE = 400000;

export function evaluateAt(curve: Curve, t: number): CurveSample {
  const np = curve.pieces.length;
  let k = Math.floor(t);
  if (k >= np) k = np - 1;
  if (k < 0) k = 0;
  const u = Math.min(1, Math.max(0, t - k));
  return curve.pieces[k]!.evaluate(u);
}

/** Arc length at parameter u by linear interpolation in the table. */
export function arcAt(table: PieceTable, u: number): number {
  const us = table.u;
  const m = us.length - 1;
  if (u <= 0) return 0;
  if (u >= 1) return table.length;
  let i = Math.min(m - 1, Math.floor(u * m));
  // The table is uniform in u, so i is the right interval up to rounding.
  while (i > 0 && us[i]! > u) i--;
  while (i < m - 1 && us[i + 1]! < u) i++;
  const f = (u - us[i]!) / (us[i + 1]! - us[i]!);
  return table.s[i]! + f * (table.s[i + 1]! - table.s[i]!);
}

/** Parameter u at arc length s (binary search). */
export function paramAt(table: PieceTable, s: number): number {
  const ss = table.s;
  const m = ss.length - 1;
  if (s <= 0) return 0;
  if (s >= table.length) return 1;
  let lo = 0;
  let hi = m;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (ss[mid]! <= s) lo = mid;
    else hi = mid;
  }
  const ds = ss[hi]! - ss[lo]!;
  const f = ds > 0 ? (s - ss[lo]!) / ds : 0;
  return table.u[lo]! + f * (table.u[hi]! - table.u[lo]!);
}

interface DenseTable {
  u: Float64Array;
  s: Float64Array;
  /** |curvature| in normalised units */
  k: Float64Array;
  /** The points, normalised (for the background size field). */
  x: Float64Array;
  y: Float64Array;
}

function denseTable(piece: Curve['pieces'][number], m: number, norm: Normalisation): DenseTable {
  const { scale } = norm;
  const u = new Float64Array(m + 1);
  const s = new Float64Array(m + 1);
  const k = new Float64Array(m + 1);
  const xs = new Float64Array(m + 1);
  const ys = new Float64Array(m + 1);
  let px = 0;
  let py = 0;
  for (let i = 0; i <= m; i++) {
    const ui = i / m;
    const e = piece.evaluate(ui);
    u[i] = ui;
    k[i] = Math.abs(e.curvature) / scale;
    const x = e.point[0] * scale;
    const y = e.point[1] * scale;
    if (i > 0) s[i] = s[i - 1]! + Math.hypot(x - px, y - py);
    px = x;
    py = y;
    xs[i] = (e.point[0] - norm.cx) * scale;
    ys[i] = (e.point[1] - norm.cy) * scale;
  }
  // Rescale the chord sums to the exact length.
  const total = s[m]!;
  const exact = piece.length * scale;
  if (total > 0 && Number.isFinite(exact) && exact > 0) {
    const f = exact / total;
    for (let i = 0; i <= m; i++) s[i] = s[i]! * f;
  }
  return { u, s, k, x: xs, y: ys };
}

/**
 * Sample parameters (u values strictly inside (0, 1)) for one piece.
 * Returns the interior sample u values and the piece table.
 */
function samplePiece(
  piece: Curve['pieces'][number],
  hLocal: number,
  maxTurn: number,
  norm: Normalisation,
  minCount: number,
  sizeField: BackgroundSizeField | undefined,
): { us: number[]; table: PieceTable } {
  const L = piece.length * norm.scale;
  let m = Math.min(MAX_TABLE, Math.max(64, Math.ceil((16 * L) / hLocal)));
  let tab = denseTable(piece, m, norm);
  // Near a narrow gap the background size field asks for less than hLocal: the table
  // then resolves that size as it resolves hLocal elsewhere.
  const fieldAt = (i: number): number => (sizeField?.graded ? sizeField.at(tab.x[i]!, tab.y[i]!) : Infinity);
  if (sizeField?.graded) {
    let finest = hLocal;
    for (let i = 0; i <= m; i++) finest = Math.min(finest, fieldAt(i));
    if (finest < hLocal) {
      m = Math.min(MAX_TABLE, Math.max(m, Math.ceil((16 * L) / finest)));
      tab = denseTable(piece, m, norm);
    }
  }
  // Make the table fine enough to resolve the turning: no table step may turn by more
  // than maxTurn / 16 (the parameter may concentrate the curvature, e.g. at a nose).
  for (let attempt = 0; attempt < 6 && m < MAX_TABLE; attempt++) {
    let worst = 0;
    for (let i = 1; i <= m; i++) {
      const g = 0.5 * (tab.k[i]! + tab.k[i - 1]!) * (tab.s[i]! - tab.s[i - 1]!);
      if (g > worst) worst = g;
    }
    if (worst <= maxTurn / 16) break;
    m = Math.min(MAX_TABLE, Math.ceil((m * worst) / (maxTurn / 16)) + 1);
    tab = denseTable(piece, m, norm);
  }
  const { u, s, k } = tab;
  const sigma = new Float64Array(m + 1);
  for (let i = 0; i <= m; i++) {
    const ki = k[i]!;
    sigma[i] = Math.min(ki > 0 ? Math.min(hLocal, maxTurn / ki) : hLocal, fieldAt(i));
  }
  for (let i = 1; i <= m; i++) sigma[i] = Math.min(sigma[i]!, sigma[i - 1]! + SLOPE * (s[i]! - s[i - 1]!));
  for (let i = m - 1; i >= 0; i--) sigma[i] = Math.min(sigma[i]!, sigma[i + 1]! + SLOPE * (s[i + 1]! - s[i]!));
  // F = integral ds / sigma, G = integral |curvature| ds (the tangent turn).
  const F = new Float64Array(m + 1);
  const G = new Float64Array(m + 1);
  for (let i = 1; i <= m; i++) {
    const ds = s[i]! - s[i - 1]!;
    F[i] = F[i - 1]! + 0.5 * ds * (1 / sigma[i]! + 1 / sigma[i - 1]!);
    G[i] = G[i - 1]! + 0.5 * ds * (k[i]! + k[i - 1]!);
  }
  const Ftot = F[m]!;
  let n = Math.max(minCount, 1, Math.round(Ftot));
  let idx: Float64Array = new Float64Array(0);
  const place = (count: number): Float64Array => {
    // fractional table positions of the count-1 interior samples
    const out = new Float64Array(count - 1);
    let j = 0;
    for (let q = 1; q < count; q++) {
      const f = (q * Ftot) / count;
      while (j < m - 1 && F[j + 1]! < f) j++;
      const dF = F[j + 1]! - F[j]!;
      out[q - 1] = j + (dF > 0 ? Math.min(1, Math.max(0, (f - F[j]!) / dF)) : 0);
    }
    return out;
  };
  const interp = (arr: Float64Array, x: number): number => {
    const j = Math.min(m - 1, Math.floor(x));
    const f = x - j;
    return arr[j]! + f * (arr[j + 1]! - arr[j]!);
  };
  for (let attempt = 0; attempt < 8; attempt++) {
    idx = place(n);
    let worst = 0;
    let prev = 0;
    for (let q = 0; q <= idx.length; q++) {
      const g = q < idx.length ? interp(G, idx[q]!) : G[m]!;
      worst = Math.max(worst, g - prev);
      prev = g;
    }
    const limit = 0.9 * maxTurn;
    if (worst <= limit) break;
    n = Math.max(n + 1, Math.ceil((n * worst) / limit));
  }
  const placed: number[] = [];
  for (let q = 0; q < idx.length; q++) placed.push(interp(u, idx[q]!));
  // Closeness measured between the exact points: where the parameter is degenerate (a
  // Bezier control point on its end point, at a tight bend of an icon outline) a
  // parameter gap says nothing about the distance.
  const at = (x: number): readonly [number, number] => {
    const p = piece.evaluate(x).point;
    return [p[0] * norm.scale, p[1] * norm.scale];
  };
  const distance = (a: number, b: number): number => {
    const p = at(a),
      q = at(b);
    return Math.hypot(q[0] - p[0], q[1] - p[1]);
  };
  const knots = piece.knots ?? [];
  const us = dropCoincidentSamples(includeKnots(placed, knots, distance), knots, distance, Math.max(0, minCount - 1));
  return { us, table: { u, s, length: s[m]! } };
}

/**
 * Samples closer than this (normalised units) to a neighbour are dropped. Such pairs
 * come from a degenerate parameter (a vanishing derivative at a tight bend packs many
 * parameter values onto almost one point): on the 2^-32 snap grid they can become one
 * position under two point ids, a zero-length chord whose neighbours "touch" and that
 * no split can separate (chords below MIN_SPLIT, 2e-9, are not split). Well above the
 * snap step (2.3e-10), far below any sample spacing the sizes ask for (h >= 1e-6).
 */
export const MIN_SAMPLE_GAP = 1e-8;

/**
 * The interior samples `us` of a piece without those within MIN_SAMPLE_GAP of the
 * previous kept one, of the piece's end, or of a knot (knots and the piece ends are
 * always kept). At least `keep` samples stay (a closed curve of one or two pieces
 * needs its minimum count).
 */
export function dropCoincidentSamples(
  us: readonly number[],
  knots: readonly number[],
  distance: (a: number, b: number) => number,
  keep = 0,
): number[] {
  const fixed = new Set(knots);
  const out: number[] = [];
  let last = 0; // the last kept parameter (0: the piece start)
  let lastFixed = true;
  let dropped = 0;
  const canDrop = (): boolean => us.length - dropped - 1 >= keep;
  for (const u of us) {
    const isFixed = fixed.has(u);
    if (distance(last, u) < MIN_SAMPLE_GAP) {
      if (!isFixed && canDrop()) {
        dropped++;
        continue;
      }
      if (isFixed && !lastFixed && canDrop()) {
        out.pop();
        dropped++;
      }
    }
    out.push(u);
    last = u;
    lastFixed = isFixed;
  }
  // The piece end is kept: drop an ordinary sample just before it.
  if (out.length > 0 && !lastFixed && distance(last, 1) < MIN_SAMPLE_GAP && canDrop()) out.pop();
  return out;
}

/**
 * Make every knot of the piece (a point where it bends without being a corner) a
 * sample: the nearest sample moves onto it when it is within 10% of the gap (so no
 * gap grows by more than 10%: samples are placed at 0.9 of the allowed tangent turn,
 * and stay within it), else the knot is added. Without this a polyline vertex turning
 * less than the corner angle would be cut off by a chord. `distance` measures the
 * gaps (default: in the parameter; the sampler passes the distance between the exact
 * points, since next to a vanishing derivative a sample a fair parameter step from the
 * knot may lie on the knot's point).
 */
export function includeKnots(
  us: readonly number[],
  knots: readonly number[],
  distance: (a: number, b: number) => number = (a, b) => Math.abs(b - a),
): number[] {
  const all = [0, ...us, 1];
  for (const k of knots) {
    if (!(k > 0 && k < 1)) continue;
    let i = 1;
    while (i < all.length - 1 && all[i]! < k) i++;
    const prev = all[i - 1]!,
      next = all[i]!;
    if (next === k || prev === k) continue;
    const toPrev = distance(prev, k);
    const toNext = distance(k, next);
    const gap = toPrev + toNext;
    if (i < all.length - 1 && toNext < 0.1 * gap) all[i] = k;
    else if (i - 1 > 0 && toPrev < 0.1 * gap) all[i - 1] = k;
    else all.splice(i, 0, k);
  }
  return all.slice(1, -1);
}

export interface SamplingOptions {
  /** normalised target size */
  h: number;
  /** radians */
  maxTurn: number;
  /** Finer than h near narrow gaps (background_size.ts). */
  sizeField?: BackgroundSizeField;
}

export function sampleCurves(geometry: Geometry, norm: Normalisation, points: PointStore, opts: SamplingOptions): Boundary {
  const nc = geometry.curves.length;
  const curveUses = new Int32Array(nc);
  const curveSize = new Float64Array(nc).fill(Infinity);
  for (const d of geometry.domains) {
    for (const loop of d.loops) {
      for (const lc of loop.curves) {
        if (lc.curve < 0 || lc.curve >= nc) {
          throw new TriangulationError('empty', `domain '${d.id}' refers to curve index ${lc.curve}, which does not exist`);
        }
        curveUses[lc.curve]!++;
        if (d.size !== undefined && d.size > 0) curveSize[lc.curve] = Math.min(curveSize[lc.curve]!, d.size);
      }
    }
  }
  const tol = 1e-9;
  const vertexPoint = new Int32Array(geometry.vertices.length).fill(-1);
  // Corners first: used geometry vertices, then piece joints.
  for (const c of geometry.curves) {
    if (curveUses[c.index] === 0) continue;
    if (!(c.length * norm.scale > tol)) {
      throw new TriangulationError('degenerate', `curve '${c.id}' is shorter than the merge tolerance (1e-9 of the bbox diagonal)`);
    }
    if (c.pieces.length === 0) throw new TriangulationError('degenerate', `curve '${c.id}' has no pieces`);
    for (const v of [c.startVertex, c.endVertex]) {
      if (vertexPoint[v] === -1) {
        const gv = geometry.vertices[v];
        if (!gv) throw new TriangulationError('degenerate', `curve '${c.id}' refers to a missing vertex ${v}`);
        vertexPoint[v] = points.add(
          (gv.point[0] - norm.cx) * norm.scale,
          (gv.point[1] - norm.cy) * norm.scale,
          true,
          gv.point[0],
          gv.point[1],
        );
      }
    }
  }
  const jointIds: number[][] = [];
  for (const c of geometry.curves) {
    const ids: number[] = [];
    if (curveUses[c.index] !== 0) {
      for (let k = 1; k < c.pieces.length; k++) {
        const p = c.pieces[k]!.evaluate(0).point;
        ids.push(points.add((p[0] - norm.cx) * norm.scale, (p[1] - norm.cy) * norm.scale, true, p[0], p[1]));
      }
    }
    jointIds.push(ids);
  }
  const cornerCount = points.n;
  const curves: (CurveSampling | null)[] = [];
  for (const c of geometry.curves) {
    if (curveUses[c.index] === 0) {
      curves.push(null);
      continue;
    }
    let hLocal = opts.h;
    if (c.size !== undefined && c.size > 0) hLocal = Math.min(hLocal, c.size * norm.scale);
    if (Number.isFinite(curveSize[c.index]!)) hLocal = Math.min(hLocal, curveSize[c.index]! * norm.scale);
    const samples: BoundarySample[] = [{ id: vertexPoint[c.startVertex]!, t: 0 }];
    const tables: PieceTable[] = [];
    const np = c.pieces.length;
    for (let k = 0; k < np; k++) {
      const piece = c.pieces[k]!;
      if (!(piece.length * norm.scale > tol)) {
        throw new TriangulationError('degenerate', `curve '${c.id}' has a piece (${k}) shorter than the merge tolerance`);
      }
      const minCount = c.closed && np === 1 ? 3 : c.closed && np === 2 ? 2 : 1;
      const { us, table } = samplePiece(piece, hLocal, opts.maxTurn, norm, minCount, opts.sizeField);
      tables.push(table);
      for (const u of us) {
        const p = piece.evaluate(u).point;
        samples.push({ id: points.add((p[0] - norm.cx) * norm.scale, (p[1] - norm.cy) * norm.scale, true, p[0], p[1]), t: k + u });
      }
      const endId = k < np - 1 ? jointIds[c.index]![k]! : vertexPoint[c.endVertex]!;
      samples.push({ id: endId, t: k + 1 });
    }
    curves.push({ curve: c.index, closed: c.closed, samples, tables });
  }
  return { curves, cornerCount, vertexPoint, curveUses };
}

/** Parameter t of a split of the chord (t0, t1) of a curve: the arc-length midpoint, or a
 * power-of-two distance from a sharp corner at one end. With the curve, the split point
 * is checked on the exact curve (splitOnCurve). */
export function splitParameter(
  sampling: CurveSampling,
  t0: number,
  t1: number,
  sharpStart: boolean,
  sharpEnd: boolean,
  curve?: Curve,
): number {
  const k = Math.min(sampling.tables.length - 1, Math.floor(t0));
  const table = sampling.tables[k]!;
  const s0 = arcAt(table, t0 - k);
  const s1 = arcAt(table, Math.min(1, t1 - k));
  const len = s1 - s0;
  let s = 0.5 * (s0 + s1);
  if (sharpStart !== sharpEnd && len > 0) {
    const d = Math.pow(2, Math.round(Math.log2(0.5 * len)));
    if (d > 0.2 * len && d < 0.8 * len) s = sharpStart ? s0 + d : s1 - d;
  }
  let u = paramAt(table, s);
  // Keep the split strictly inside the chord.
  const u0 = t0 - k;
  const u1 = Math.min(1, t1 - k);
  if (!(u > u0 && u < u1)) u = 0.5 * (u0 + u1);
  if (curve !== undefined && len > 0) u = splitOnCurve(curve.pieces[k]!, u0, u1, u, (s - s0) / len);
  return k + u;
}

/**
 * The split u of the chord (u0, u1) of a piece, checked on the exact curve: the table
 * interpolates u linearly between its entries, which next to a vanishing derivative
 * (a Bezier control point on its end point) can put the point almost onto a chord end
 * (on the 2^-32 snap grid: onto it, a zero-length chord that no split separates). When
 * the point's share of the distance from the ends, |P - P0| / (|P - P0| + |P - P1|), is
 * more than a quarter off the wanted `share` (arc-length share; the two agree closely
 * on a chord that turns by at most maxTurn), it is found by bisection.
 */
export function splitOnCurve(piece: Curve['pieces'][number], u0: number, u1: number, u: number, share: number): number {
  const p0 = piece.evaluate(u0).point;
  const p1 = piece.evaluate(u1).point;
  const shareAt = (x: number): number => {
    const p = piece.evaluate(x).point;
    const a = Math.hypot(p[0] - p0[0], p[1] - p0[1]);
    const b = Math.hypot(p[0] - p1[0], p[1] - p1[1]);
    return a + b > 0 ? a / (a + b) : 0.5;
  };
  if (Math.abs(shareAt(u) - share) <= 0.25 * Math.min(share, 1 - share)) return u;
  let lo = u0;
  let hi = u1;
  for (let i = 0; i < 64; i++) {
    const mid = 0.5 * (lo + hi);
    if (!(mid > lo && mid < hi)) break;
    if (shareAt(mid) < share) lo = mid;
    else hi = mid;
  }
  const r = 0.5 * (lo + hi);
  return r > u0 && r < u1 ? r : u;
}

/** Insert split samples: splits maps curve index -> list of (position k of the chord, t). */
export function applySplits(
  boundary: Boundary,
  geometry: Geometry,
  norm: Normalisation,
  points: PointStore,
  splits: Map<number, { k: number; t: number }[]>,
): number {
  let added = 0;
  for (const [ci, list] of splits) {
    const sampling = boundary.curves[ci]!;
    const curve = geometry.curves[ci]!;
    list.sort((a, b) => a.k - b.k || a.t - b.t);
    const out: BoundarySample[] = [];
    let j = 0;
    const old = sampling.samples;
    for (let k = 0; k < old.length; k++) {
      out.push(old[k]!);
      while (j < list.length && list[j]!.k === k) {
        const { t } = list[j]!;
        j++;
        const last = out[out.length - 1]!;
        if (!(t > last.t) || k + 1 >= old.length || !(t < old[k + 1]!.t)) continue;
        const p = evaluateAt(curve, t).point;
        out.push({ id: points.add((p[0] - norm.cx) * norm.scale, (p[1] - norm.cy) * norm.scale, true, p[0], p[1]), t });
        added++;
      }
    }
    sampling.samples = out;
  }
  return added;
}
