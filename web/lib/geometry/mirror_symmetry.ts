// Mirror symmetry of a parsed geometry: the axes the fundamental-domain meshing can
// use (fundamental_domain.ts triangulates only the part on one side, the core solves
// there and mirrors). An axis is accepted only when reflecting the input gives the
// input back to a tight tolerance, curve by curve and domain by domain, and when the
// axis meets the boundary at right angles only: the core imposes the cross field
// aligned with the axis along it, which is the symmetric field exactly there.
//
// The search is rotation invariant: every candidate axis passes through the area
// centroid, with directions taken from the shape itself (principal axes of the area,
// or for an isotropic area the directions to its vertices and corners), so a rotated
// input yields the rotated axes. The x and y directions are extra candidates only.

import type { Curve, Geometry, SmoothPiece, Vec2 } from './types.js';
import type { PieceImpl } from './piece.js';
import { cross, dot, sub } from './vec.js';

export interface MirrorAxis {
  /** A point on the axis and its unit direction, in input coordinates. */
  readonly point: Vec2;
  readonly direction: Vec2;
  /** curveMirror[c]: index (Geometry.curves) of the curve that is the mirror image of curve c; c itself for a curve the axis maps onto itself (e.g. one the axis crosses). */
  readonly curveMirror: Int32Array;
}

/** The line part of an axis: what the reflection and the crossing analysis need. */
export interface AxisLine {
  readonly point: Vec2;
  readonly direction: Vec2;
}

/** Default "maps onto" tolerance, relative to Geometry.diagonal. */
export const DEFAULT_MIRROR_TOLERANCE = 1e-7;
/** A point this close to an axis (relative to the diagonal) lies on it: below the reader's own merge tolerance. */
export const ON_AXIS_RELATIVE = 1e-9;
/** A crossing tangent may deviate this much (radians) from the axis normal: a true symmetric crossing is exact to rounding. */
const RIGHT_ANGLE_TOLERANCE = 1e-6;
/** Joint turns above this (radians, 0.5 degree, like KNOT_MIN_TURN) make a joint a corner. */
const CORNER_TURN = (0.5 * Math.PI) / 180;
/** Relative eigenvalue gap of the area's second moment above which the principal axes are the candidates. */
const ANISOTROPY = 1e-6;
/** The centroid from samples is good to far better than this (relative): the loose stage before refinement. */
const LOOSE_RELATIVE = 1e-5;

// ---------------------------------------------------------------------------------
// Reflection

/** > 0 on the left of the directed axis. */
export const signedDistance = (axis: AxisLine, p: Vec2): number => cross(axis.direction, sub(p, axis.point));

export function reflectPoint(axis: AxisLine, p: Vec2): Vec2 {
  const dx = p[0] - axis.point[0];
  const dy = p[1] - axis.point[1];
  const [d0, d1] = axis.direction;
  const t = dx * d0 + dy * d1;
  return [axis.point[0] + 2 * t * d0 - dx, axis.point[1] + 2 * t * d1 - dy];
}

const axisOfAngle = (point: Vec2, angle: number): AxisLine => ({ point, direction: [Math.cos(angle), Math.sin(angle)] });

/** Angle of a direction modulo 180 degrees, in [0, pi). */
function angleMod180(a: number): number {
  const r = a % Math.PI;
  return r < 0 ? r + Math.PI : r;
}

// ---------------------------------------------------------------------------------
// Dense samples of a curve in its pieces' own parameters, and the nearest exact point

/** Samples of one curve, piece by piece (both ends of every piece included). */
interface CurveSampling {
  readonly points: Vec2[];
  readonly piece: number[];
  readonly u: number[];
}

const pieceTurn = (p: SmoothPiece): number => {
  const t = (p as Partial<PieceImpl>).totalTurn;
  return typeof t === 'number' && Number.isFinite(t) ? t : 2 * Math.PI;
};

/** Uniform in u per piece (a compound piece's u runs with arc length), fine in length and turn. */
function sampleCurve(curve: Curve, maxLen: number, maxTurn: number): CurveSampling {
  const out: CurveSampling = { points: [], piece: [], u: [] };
  curve.pieces.forEach((p, k) => {
    const n = Math.min(20000, Math.max(8, Math.ceil(Math.max(p.length / maxLen, (2 * pieceTurn(p)) / maxTurn))));
    for (let i = 0; i <= n; i++) {
      out.points.push(p.evaluate(i / n).point);
      out.piece.push(k);
      out.u.push(i / n);
    }
  });
  return out;
}

/** Uniform grid of points for nearest-point queries (far points are clamped into edge cells). */
class PointGrid {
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
  /** Index of the nearest point within `reach`, or -1. */
  nearest(p: Vec2, reach: number): number {
    const r = Math.min(64, Math.ceil(reach / this.cell));
    const ix = this.index(p[0], 0);
    const iy = this.index(p[1], 1);
    let best = -1;
    let bestD = reach;
    for (let dx = -r; dx <= r; dx++) {
      for (let dy = -r; dy <= r; dy++) {
        for (const i of this.cells.get(this.key(ix + dx, iy + dy)) ?? []) {
          const q = this.points[i]!;
          const d = Math.hypot(q[0] - p[0], q[1] - p[1]);
          if (d <= bestD) {
            bestD = d;
            best = i;
          }
        }
      }
    }
    return best;
  }
}

/** Minimum of f on [a, b] by golden-section search (f unimodal there); returns [x, f(x)]. */
export function goldenMinimum(f: (x: number) => number, a: number, b: number, iterations = 60): [number, number] {
  const g = 0.5 * (Math.sqrt(5) - 1);
  let lo = a;
  let hi = b;
  let x1 = hi - g * (hi - lo);
  let x2 = lo + g * (hi - lo);
  let f1 = f(x1);
  let f2 = f(x2);
  for (let i = 0; i < iterations && hi - lo > 0; i++) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = f(x2);
    }
  }
  let best: [number, number] = f1 <= f2 ? [x1, f1] : [x2, f2];
  for (const x of [a, b]) {
    const fx = f(x);
    if (fx < best[1]) best = [x, fx];
  }
  return best;
}

/** The nearest point of the exact curve: piece, parameter and distance. */
interface Foot {
  readonly piece: number;
  readonly u: number;
  readonly distance: number;
}

/** Curve samples with their grid: what the nearest-point search on one curve needs. */
interface CurveIndex {
  readonly curve: Curve;
  readonly sampling: CurveSampling;
  readonly grid: PointGrid;
}

/**
 * Nearest point of the exact curve to p: the nearest dense sample, then a
 * golden-section search of the parameter on the chords next to it (on both pieces at
 * a joint). A chord polyline would be off by its sag, far above the tolerance.
 */
function footOnCurve(index: CurveIndex, p: Vec2, reach: number, iterations = 60): Foot | undefined {
  const { sampling: s, curve } = index;
  const m = index.grid.nearest(p, reach);
  if (m < 0) return undefined;
  const n = s.points.length;
  const around = [m];
  if (m > 0 && s.piece[m - 1] !== s.piece[m]) around.push(m - 1);
  if (m + 1 < n && s.piece[m + 1] !== s.piece[m]) around.push(m + 1);
  if (curve.closed && m === 0) around.push(n - 1);
  if (curve.closed && m === n - 1) around.push(0);
  let best: Foot | undefined;
  for (const i of around) {
    const k = s.piece[i]!;
    const ua = i > 0 && s.piece[i - 1] === k ? s.u[i - 1]! : s.u[i]!;
    const ub = i + 1 < n && s.piece[i + 1] === k ? s.u[i + 1]! : s.u[i]!;
    const piece = curve.pieces[k]!;
    const [u, d2] = goldenMinimum((x) => {
      const q = piece.evaluate(x).point;
      return (q[0] - p[0]) ** 2 + (q[1] - p[1]) ** 2;
    }, ua, ub, iterations);
    const d = Math.sqrt(d2);
    if (best === undefined || d < best.distance) best = { piece: k, u, distance: d };
  }
  return best;
}

// ---------------------------------------------------------------------------------
// Area, centroid and second moments of the union of the domains

interface AreaMoments {
  readonly area: number;
  readonly centroid: Vec2;
  /** Central second moments: integrals of x^2, y^2, xy over the area about the centroid. */
  readonly ixx: number;
  readonly iyy: number;
  readonly ixy: number;
}

const GAUSS4_X = [0.06943184420297371, 0.33000947820757187, 0.6699905217924281, 0.9305681557970263];
const GAUSS4_W = [0.17392742256872692, 0.3260725774312731, 0.3260725774312731, 0.17392742256872692];

/** Running sums of the Green's-theorem integrals of [area, x, y, x^2, y^2, xy] over an area. */
type MomentSums = [number, number, number, number, number, number];

/**
 * Add the boundary path a -> m -> b (m on the exact curve half way in parameter) as
 * the quadratic through the three points: the polygon formulas' chord error would be
 * O(h^2), far above the symmetry tolerance; the quadratic's is O(h^4). The integrands
 * are polynomials of degree <= 7 in t, so four Gauss points are exact for the quadratic.
 */
function addQuadraticPath(sum: MomentSums, a: Vec2, m: Vec2, b: Vec2): void {
  const bx = 4 * m[0] - 3 * a[0] - b[0];
  const by = 4 * m[1] - 3 * a[1] - b[1];
  const cx = 2 * a[0] - 4 * m[0] + 2 * b[0];
  const cy = 2 * a[1] - 4 * m[1] + 2 * b[1];
  for (let g = 0; g < 4; g++) {
    const t = GAUSS4_X[g]!;
    const w = GAUSS4_W[g]!;
    const x = a[0] + t * (bx + t * cx);
    const y = a[1] + t * (by + t * cy);
    const dx = bx + 2 * t * cx;
    const dy = by + 2 * t * cy;
    sum[0] += w * 0.5 * (x * dy - y * dx);
    sum[1] += w * 0.5 * x * x * dy;
    sum[2] -= w * 0.5 * y * y * dx;
    sum[3] += (w * x * x * x * dy) / 3;
    sum[4] -= (w * y * y * y * dx) / 3;
    sum[5] += w * 0.5 * x * x * y * dy;
  }
}

/** Moments of the union of the domains (outer loops minus holes), shifted to `origin` for conditioning. */
function areaMoments(geometry: Geometry, samplings: readonly CurveSampling[], origin: Vec2): AreaMoments | undefined {
  const sum: MomentSums = [0, 0, 0, 0, 0, 0];
  const local = (p: Vec2): Vec2 => [p[0] - origin[0], p[1] - origin[1]];
  for (const d of geometry.domains) {
    for (const loop of d.loops) {
      // Run every loop with the domain on its left, so holes subtract.
      const flip = loop.indexInDomain === 0 !== loop.signedArea > 0;
      for (const lc of loop.curves) {
        const curve = geometry.curves[lc.curve]!;
        const s = samplings[lc.curve]!;
        const backwards = lc.reversed !== flip;
        for (let i = 0; i + 1 < s.points.length; i++) {
          if (s.piece[i] !== s.piece[i + 1]) continue;
          const mid = curve.pieces[s.piece[i]!]!.evaluate(0.5 * (s.u[i]! + s.u[i + 1]!)).point;
          const a = local(s.points[i]!);
          const b = local(s.points[i + 1]!);
          if (backwards) addQuadraticPath(sum, b, local(mid), a);
          else addQuadraticPath(sum, a, local(mid), b);
        }
      }
    }
  }
  const [area, mx, my, ixx, iyy, ixy] = sum;
  if (!(area > 0) || !Number.isFinite(area)) return undefined;
  const cx = mx / area;
  const cy = my / area;
  return {
    area,
    centroid: [cx + origin[0], cy + origin[1]],
    ixx: ixx - area * cx * cx,
    iyy: iyy - area * cy * cy,
    ixy: ixy - area * cx * cy,
  };
}

// ---------------------------------------------------------------------------------
// Corner features and candidate directions

/**
 * Points every symmetry must map onto each other: the ends of open curves (a curve
 * maps onto a curve, so ends onto ends), the joints of pieces where the tangent turns
 * (corners) and the start of a closed curve that is a corner. The start of a smooth
 * closed curve is arbitrary (a circle's start angle) and is no feature.
 */
function cornerFeatures(geometry: Geometry): Vec2[] {
  const out: Vec2[] = [];
  const isCorner = (a: SmoothPiece, b: SmoothPiece): boolean => {
    const ta = a.evaluate(1).tangent;
    const tb = b.evaluate(0).tangent;
    return Math.abs(Math.atan2(cross(ta, tb), dot(ta, tb))) > CORNER_TURN;
  };
  const vertexFeature = new Array<boolean>(geometry.vertices.length).fill(false);
  for (const c of geometry.curves) {
    const np = c.pieces.length;
    if (!c.closed) {
      vertexFeature[c.startVertex] = true;
      vertexFeature[c.endVertex] = true;
    } else if (isCorner(c.pieces[np - 1]!, c.pieces[0]!)) vertexFeature[c.startVertex] = true;
    for (let k = 1; k < np; k++) if (isCorner(c.pieces[k - 1]!, c.pieces[k]!)) out.push(c.pieces[k]!.evaluate(0).point);
  }
  geometry.vertices.forEach((v, i) => {
    if (vertexFeature[i]) out.push(v.point);
  });
  return out;
}

/**
 * Candidate directions (angles mod pi). With distinct eigenvalues of the second
 * moment every mirror axis is a principal axis, so those two are complete. For an
 * isotropic area (disk, square, gear) a mirror axis either passes through the corner
 * feature f0 farthest from the centroid or maps it to another feature f at the same
 * distance, and is then the perpendicular bisector of f0 f: with the directions to
 * every vertex and feature (and their perpendiculars) the list is complete too.
 */
function candidateAngles(geometry: Geometry, m: AreaMoments, features: readonly Vec2[], looseTol: number): number[] {
  const angles: number[] = [];
  const gap = Math.hypot(m.ixx - m.iyy, 2 * m.ixy);
  const trace = m.ixx + m.iyy;
  const principal = 0.5 * Math.atan2(2 * m.ixy, m.ixx - m.iyy);
  if (gap > ANISOTROPY * trace) {
    angles.push(principal, principal + 0.5 * Math.PI);
  }
  // Near the threshold the principal directions are inexact: take the features too.
  if (gap <= 1e3 * ANISOTROPY * trace) {
    const c = m.centroid;
    angles.push(0, 0.5 * Math.PI);
    const points = [...geometry.vertices.map((v) => v.point), ...features];
    for (const p of points) {
      if (Math.hypot(p[0] - c[0], p[1] - c[1]) <= looseTol) continue;
      const a = Math.atan2(p[1] - c[1], p[0] - c[0]);
      angles.push(a, a + 0.5 * Math.PI);
    }
    let f0: Vec2 | undefined;
    let r0 = -1;
    for (const f of features) {
      const r = Math.hypot(f[0] - c[0], f[1] - c[1]);
      if (r > r0 + looseTol) {
        r0 = r;
        f0 = f;
      }
    }
    if (f0 !== undefined) {
      for (const f of features) {
        const r = Math.hypot(f[0] - c[0], f[1] - c[1]);
        const chord = Math.hypot(f[0] - f0[0], f[1] - f0[1]);
        if (Math.abs(r - r0) > looseTol || chord <= looseTol) continue;
        angles.push(Math.atan2(f[1] - f0[1], f[0] - f0[0]) + 0.5 * Math.PI);
      }
    }
  }
  const sorted = angles.map(angleMod180).sort((a, b) => a - b);
  const out: number[] = [];
  for (const a of sorted) {
    const last = out[out.length - 1];
    if (last === undefined || a - last > 1e-9) out.push(a);
  }
  // 179.9999999 and 0 are one direction.
  if (out.length > 1 && out[0]! + Math.PI - out[out.length - 1]! <= 1e-9) out.pop();
  return out;
}

// ---------------------------------------------------------------------------------
// Curve and domain correspondence under a reflection

interface SymmetryContext {
  readonly geometry: Geometry;
  readonly indexes: readonly CurveIndex[];
  readonly features: readonly Vec2[];
  readonly featureGrid: PointGrid;
  /** Chord bound of the samplings: the reach of every nearest-sample query. */
  readonly reach: number;
  readonly tol: number;
  readonly looseTol: number;
}

/** Every corner feature reflects onto a feature: a cheap test that rejects most wrong candidates. */
function featuresMap(ctx: SymmetryContext, axis: AxisLine, tol: number): boolean {
  return ctx.features.every((f) => ctx.featureGrid.nearest(reflectPoint(axis, f), tol) >= 0);
}

/**
 * Curve i reflects onto curve j: every `stride`-th sample of i and the parameter
 * midpoints after them, reflected, lie within tol of the exact curve j. The parameter
 * search takes 60 golden-section steps (the bracket, a chord, shrinks to 1e-13 of
 * itself) or, for a loose tolerance, 30.
 */
function reflectsOnto(ctx: SymmetryContext, axis: AxisLine, i: number, j: number, stride: number, tol: number): boolean {
  const s = ctx.indexes[i]!.sampling;
  const curve = ctx.geometry.curves[i]!;
  const target = ctx.indexes[j]!;
  const iterations = tol > ctx.tol ? 30 : 60;
  const onTarget = (p: Vec2): boolean => (footOnCurve(target, reflectPoint(axis, p), ctx.reach, iterations)?.distance ?? Infinity) <= tol;
  for (let k = 0; k < s.points.length; k += stride) {
    if (!onTarget(s.points[k]!)) return false;
    if (k + 1 < s.points.length && s.piece[k] === s.piece[k + 1]) {
      const mid = curve.pieces[s.piece[k]!]!.evaluate(0.5 * (s.u[k]! + s.u[k + 1]!)).point;
      if (!onTarget(mid)) return false;
    }
  }
  return true;
}

/** Could curve j be the image of curve i at all? Same kind, same size option, same length, ends onto ends. */
function plausibleImage(ctx: SymmetryContext, axis: AxisLine, a: Curve, b: Curve, tol: number): boolean {
  if (a.closed !== b.closed || a.size !== b.size) return false;
  // Lengths come from quadrature of possibly different representations: 10 tol.
  if (Math.abs(a.length - b.length) > 10 * tol) return false;
  if (a.closed) return true;
  const v = ctx.geometry.vertices;
  const s = reflectPoint(axis, v[a.startVertex]!.point);
  const e = reflectPoint(axis, v[a.endVertex]!.point);
  const near = (p: Vec2, q: Vec2): boolean => Math.hypot(p[0] - q[0], p[1] - q[1]) <= tol;
  const bs = v[b.startVertex]!.point;
  const be = v[b.endVertex]!.point;
  return (near(s, bs) && near(e, be)) || (near(s, be) && near(e, bs));
}

/**
 * The curve bijection of the reflection (an involution), or undefined when some curve
 * has no image. Each pairing is tried on every 16th sample first (a wrong pairing
 * fails within a few), then on all unless `coarseOnly` (the loose stage before
 * refinement only needs the pairing).
 */
function curveMirrorMap(ctx: SymmetryContext, axis: AxisLine, tol: number, coarseOnly = false): Int32Array | undefined {
  const curves = ctx.geometry.curves;
  const map = new Int32Array(curves.length).fill(-1);
  for (const a of curves) {
    let image = -1;
    for (const b of curves) {
      if (!plausibleImage(ctx, axis, a, b, tol)) continue;
      if (reflectsOnto(ctx, axis, a.index, b.index, 16, tol) && (coarseOnly || reflectsOnto(ctx, axis, a.index, b.index, 1, tol))) {
        image = b.index;
        break;
      }
    }
    if (image < 0) return undefined;
    map[a.index] = image;
  }
  for (let i = 0; i < map.length; i++) if (map[map[i]!] !== i) return undefined;
  return map;
}

/**
 * Every domain maps onto itself: each loop's curves onto the curves of one loop of
 * the same domain (the outer loop onto the outer loop), and each curve onto a curve
 * used by the same domains (an interface between A and B onto one between A and B).
 * The domain `size` options are then kept trivially.
 */
function domainsMapToThemselves(geometry: Geometry, map: Int32Array): boolean {
  const users = geometry.curves.map(() => [] as number[]);
  for (const d of geometry.domains) for (const l of d.loops) for (const lc of l.curves) users[lc.curve]!.push(d.index);
  const key = (list: readonly number[]): string => [...list].sort((a, b) => a - b).join(',');
  for (let c = 0; c < map.length; c++) if (key(users[c]!) !== key(users[map[c]!]!)) return false;
  for (const d of geometry.domains) {
    const loopKeys = d.loops.map((l) => key(l.curves.map((lc) => lc.curve)));
    for (let li = 0; li < d.loops.length; li++) {
      const image = key(d.loops[li]!.curves.map((lc) => map[lc.curve]!));
      const target = loopKeys.indexOf(image);
      if (target < 0 || (li === 0) !== (target === 0)) return false;
    }
  }
  return true;
}

// ---------------------------------------------------------------------------------
// Refinement of an axis: the centroid from samples is good to ~1e-11, the core wants
// the axis to rounding (a vertex on the axis must be on it to 1e-12)

/**
 * Gauss-Newton on the axis offset and angle: residuals are the normal distances of
 * reflected samples from their image curves. Levenberg damping keeps an undetermined
 * direction (a disk's axis may turn freely) where it is.
 */
function refineAxis(ctx: SymmetryContext, axis: AxisLine, map: Int32Array): AxisLine {
  const c0 = axis.point;
  let theta = Math.atan2(axis.direction[1], axis.direction[0]);
  let rho = 0;
  let total = 0;
  for (const ix of ctx.indexes) total += ix.sampling.points.length;
  // ~1500 rows fit two unknowns; the residual is the normal component, insensitive to
  // the foot's tangential error, so 30 golden-section steps are plenty.
  const stride = Math.max(1, Math.floor(total / 1500));
  for (let iter = 0; iter < 4; iter++) {
    const d: Vec2 = [Math.cos(theta), Math.sin(theta)];
    const n: Vec2 = [-d[1], d[0]];
    const current: AxisLine = { point: [c0[0] + rho * n[0], c0[1] + rho * n[1]], direction: d };
    let a11 = 0;
    let a12 = 0;
    let a22 = 0;
    let g1 = 0;
    let g2 = 0;
    let worst = 0;
    for (const ix of ctx.indexes) {
      const target = ctx.indexes[map[ix.curve.index]!]!;
      for (let k = 0; k < ix.sampling.points.length; k += stride) {
        const p = ix.sampling.points[k]!;
        const r = reflectPoint(current, p);
        const foot = footOnCurve(target, r, ctx.reach, 30);
        if (foot === undefined) continue;
        const e = target.curve.pieces[foot.piece]!.evaluate(foot.u);
        const nq: Vec2 = [-e.tangent[1], e.tangent[0]];
        const res = dot(nq, sub(r, e.point));
        const rel = sub(p, c0);
        const w = dot(n, rel) - rho;
        const j1 = 2 * dot(nq, n);
        const j2 = 2 * (dot(d, rel) * dot(nq, n) + w * dot(nq, d));
        a11 += j1 * j1;
        a12 += j1 * j2;
        a22 += j2 * j2;
        g1 += j1 * res;
        g2 += j2 * res;
        worst = Math.max(worst, Math.abs(res));
      }
    }
    if (worst <= 1e-6 * ctx.tol) break;
    const lambda = 1e-10 * (a11 + a22) + 1e-300;
    const b11 = a11 + lambda;
    const b22 = a22 + lambda;
    const det = b11 * b22 - a12 * a12;
    if (!(det > 0)) break;
    const dRho = -(b22 * g1 - a12 * g2) / det;
    const dTheta = -(b11 * g2 - a12 * g1) / det;
    if (!Number.isFinite(dRho) || !Number.isFinite(dTheta)) break;
    rho += dRho;
    theta += dTheta;
  }
  const d: Vec2 = [Math.cos(theta), Math.sin(theta)];
  return { point: [c0[0] - rho * d[1], c0[1] + rho * d[0]], direction: d };
}

/**
 * Orient the direction with its angle in [0, pi); an axis within 1e-12 rad of the x
 * or y direction is snapped onto it, so axis-aligned inputs get exact cut points and
 * an x-aligned axis never shows up as 179.99999999 degrees.
 */
function orientAxis(axis: AxisLine): { axis: AxisLine; angle: number } {
  let a = angleMod180(Math.atan2(axis.direction[1], axis.direction[0]));
  if (a > Math.PI - 1e-12 || a < 1e-12) a = 0;
  if (Math.abs(a - 0.5 * Math.PI) < 1e-12) a = 0.5 * Math.PI;
  const direction: Vec2 = a === 0 ? [1, 0] : a === 0.5 * Math.PI ? [0, 1] : [Math.cos(a), Math.sin(a)];
  return { axis: { point: axis.point, direction }, angle: a };
}

// ---------------------------------------------------------------------------------
// Where the boundary meets an axis (also what fundamental_domain.ts cuts at)

/** A point of a curve on the axis, strictly inside the curve: piece `piece` at parameter u (u = 0: the joint before it). */
export interface AxisCut {
  readonly piece: number;
  readonly u: number;
  readonly point: Vec2;
  /** Identity of the point, shared with the AxisCrossing of the same point. */
  readonly key: string;
}

/** A point where a domain's boundary crosses the axis. */
export interface AxisCrossing {
  /** dot(point - axis.point, axis.direction) */
  readonly position: number;
  readonly point: Vec2;
  /** `v${vertex}` at a geometry vertex, else the key of the curve's AxisCut. */
  readonly key: string;
}

export interface AxisCrossings {
  /** Per curve, the cuts inside it in curve order (empty for curves no loop uses). */
  readonly cuts: readonly (readonly AxisCut[])[];
  readonly vertexOnAxis: readonly boolean[];
  /** Per domain, its boundary crossings in axis order: inside the domain between the 2i-th and (2i+1)-th. */
  readonly domainCrossings: readonly (readonly AxisCrossing[])[];
}

export type CrossingResult = { readonly ok: true; readonly crossings: AxisCrossings } | { readonly ok: false; readonly reason: string };

/** Zeros of the signed distance inside one piece, and the sides its ends leave towards. */
interface PieceZeros {
  readonly zeros: { u: number; point: Vec2 }[];
  /** Sign of the distance just after u = 0 and just before u = 1. */
  readonly firstSign: number;
  readonly lastSign: number;
}

class CrossingFailure extends Error {}

const cutKey = (curve: number, piece: number, u: number): string => `c${curve}:${piece}:${u}`;

/** The piece's zeros by sign changes of dense samples, each bisected to rounding; touching and running along fail. */
function pieceZeros(
  piece: SmoothPiece,
  axis: AxisLine,
  ends: readonly [boolean, boolean],
  zeroTol: number,
  touchTol: number,
  maxLen: number,
  what: string,
): PieceZeros {
  const n = Math.min(20000, Math.max(16, Math.ceil(Math.max(piece.length / maxLen, (2 * pieceTurn(piece)) / 0.035))));
  const sd = (u: number): number => signedDistance(axis, piece.evaluate(u).point);
  const s: number[] = [];
  for (let i = 0; i <= n; i++) s.push(sd(i / n));
  for (const [i, on] of [[0, ends[0]], [n, ends[1]]] as const) {
    if (on) s[i] = 0;
    else if (Math.abs(s[i]!) <= touchTol) throw new CrossingFailure(`${what} has a joint within the tolerance of the axis`);
  }
  const sign = s.map((v) => (Math.abs(v) <= zeroTol ? 0 : Math.sign(v)));
  if ((sign[0] === 0 && sign[1] === 0) || (sign[n] === 0 && sign[n - 1] === 0)) throw new CrossingFailure(`${what} runs along the axis`);
  const zeros: { u: number; point: Vec2 }[] = [];
  let last = -1;
  for (let i = 0; i <= n; i++) {
    if (sign[i] === 0) continue;
    if (last >= 0) {
      if (i - last > 2) throw new CrossingFailure(`${what} runs along the axis`);
      if (sign[last] !== sign[i]) zeros.push(bisectZero(piece, axis, last / n, s[last]!, i / n, s[i]!, what));
      else if (i - last === 2) throw new CrossingFailure(`${what} touches the axis`);
    }
    last = i;
  }
  if (last < 0) throw new CrossingFailure(`${what} lies on the axis`);
  // A dip towards the axis between samples without a sign change: a tangential touch.
  for (let i = 0; i <= n; i++) {
    if (sign[i] === 0 || Math.abs(s[i]!) > maxLen) continue;
    const prev = i > 0 ? Math.abs(s[i - 1]!) : Infinity;
    const next = i < n ? Math.abs(s[i + 1]!) : Infinity;
    if (Math.abs(s[i]!) > prev || Math.abs(s[i]!) > next) continue;
    if ((i > 0 && sign[i - 1] !== sign[i]) || (i < n && sign[i + 1] !== sign[i])) continue;
    const [, m] = goldenMinimum((u) => Math.abs(sd(u)), Math.max(0, i - 1) / n, Math.min(n, i + 1) / n);
    if (m <= touchTol) throw new CrossingFailure(`${what} touches the axis`);
  }
  const firstSign = sign.find((v) => v !== 0) ?? 0;
  const lastSign = [...sign].reverse().find((v) => v !== 0) ?? 0;
  return { zeros, firstSign, lastSign };
}

/** Bisection of the sign change in [ua, ub] to rounding; the tangent on both sides of the zero must be normal to the axis. */
function bisectZero(piece: SmoothPiece, axis: AxisLine, ua: number, sa: number, ub: number, sb: number, what: string): { u: number; point: Vec2 } {
  let a = ua;
  let b = ub;
  let fa = sa;
  let fb = sb;
  for (let k = 0; k < 200; k++) {
    const m = 0.5 * (a + b);
    if (!(m > a && m < b)) break;
    const fm = signedDistance(axis, piece.evaluate(m).point);
    if (fm === 0) {
      a = b = m;
      fa = fb = 0;
      break;
    }
    if (Math.sign(fm) === Math.sign(fa)) {
      a = m;
      fa = fm;
    } else {
      b = m;
      fb = fm;
    }
  }
  // A knot at the zero puts a and b on different sub-pieces: both tangents are checked.
  for (const u of [a, b]) {
    if (Math.abs(dot(piece.evaluate(u).tangent, axis.direction)) > RIGHT_ANGLE_TOLERANCE) {
      throw new CrossingFailure(`${what} crosses the axis not at a right angle (a corner or an oblique crossing)`);
    }
  }
  const u = Math.abs(fa) <= Math.abs(fb) ? a : b;
  if (!(u > 0 && u < 1)) throw new CrossingFailure(`${what} crosses the axis at a joint`);
  return { u, point: piece.evaluate(u).point };
}

/** Tangent of a piece at its start (atEnd false) or end, in the running direction. */
function runningTangent(piece: SmoothPiece, reversed: boolean, atEnd: boolean): Vec2 {
  const t = piece.evaluate(atEnd !== reversed ? 1 : 0).tangent;
  return reversed ? [-t[0], -t[1]] : t;
}

/**
 * Where every loop crosses the axis. Fails (with the reason) where the boundary meets
 * the axis other than by crossing it at a right angle at a smooth point: at a corner,
 * obliquely, tangentially, or running along it.
 */
export function axisCrossings(geometry: Geometry, axis: AxisLine, tol: number): CrossingResult {
  try {
    return { ok: true, crossings: crossingsOrThrow(geometry, axis, tol) };
  } catch (e) {
    if (e instanceof CrossingFailure) return { ok: false, reason: e.message };
    throw e;
  }
}

function crossingsOrThrow(geometry: Geometry, axis: AxisLine, tol: number): AxisCrossings {
  const zeroTol = ON_AXIS_RELATIVE * geometry.diagonal;
  const maxLen = geometry.diagonal / 1000;
  const used = new Array<boolean>(geometry.curves.length).fill(false);
  for (const d of geometry.domains) for (const l of d.loops) for (const lc of l.curves) used[lc.curve] = true;
  const vertexOnAxis = geometry.vertices.map((v) => Math.abs(signedDistance(axis, v.point)) <= zeroTol);
  /** Per curve: is the point at joint j (0 = start, np = end) on the axis. */
  const jointOn = geometry.curves.map((c) =>
    c.pieces.map((p, j) => (j === 0 ? vertexOnAxis[c.startVertex]! : Math.abs(signedDistance(axis, p.evaluate(0).point)) <= zeroTol)).concat([vertexOnAxis[c.endVertex]!]),
  );
  const zeros: PieceZeros[][] = geometry.curves.map((c, ci) =>
    used[ci] ? c.pieces.map((p, k) => pieceZeros(p, axis, [jointOn[ci]![k]!, jointOn[ci]![k + 1]!], zeroTol, tol, maxLen, `curve "${c.id}"`)) : [],
  );
  const cuts: AxisCut[][] = geometry.curves.map((c, ci) => {
    const out: AxisCut[] = [];
    if (!used[ci]) return out;
    c.pieces.forEach((p, k) => {
      if (k > 0 && jointOn[ci]![k]) out.push({ piece: k, u: 0, point: p.evaluate(0).point, key: cutKey(ci, k, 0) });
      for (const z of zeros[ci]![k]!.zeros) out.push({ piece: k, u: z.u, point: z.point, key: cutKey(ci, k, z.u) });
    });
    return out;
  });
  const position = (p: Vec2): number => dot(sub(p, axis.point), axis.direction);
  const domainCrossings = geometry.domains.map((d) => {
    const list: AxisCrossing[] = [];
    for (const loop of d.loops) {
      // The loop as one chain of directed pieces; a joint on the axis is checked once per loop.
      const chain: { curve: number; piece: number; reversed: boolean }[] = [];
      for (const lc of loop.curves) {
        const np = geometry.curves[lc.curve]!.pieces.length;
        for (let q = 0; q < np; q++) chain.push({ curve: lc.curve, piece: lc.reversed ? np - 1 - q : q, reversed: lc.reversed });
      }
      chain.forEach((cur, i) => {
        const curve = geometry.curves[cur.curve]!;
        for (const z of zeros[cur.curve]![cur.piece]!.zeros) {
          list.push({ position: position(z.point), point: z.point, key: cutKey(cur.curve, cur.piece, z.u) });
        }
        // The joint at the start of this piece in running order.
        const prev = chain[(i + chain.length - 1) % chain.length]!;
        const j = cur.reversed ? cur.piece + 1 : cur.piece;
        if (!jointOn[cur.curve]![j]) return;
        const tin = runningTangent(geometry.curves[prev.curve]!.pieces[prev.piece]!, prev.reversed, true);
        const tout = runningTangent(curve.pieces[cur.piece]!, cur.reversed, false);
        const name = `curve "${curve.id}"`;
        if (Math.abs(dot(tin, axis.direction)) > RIGHT_ANGLE_TOLERANCE || Math.abs(dot(tout, axis.direction)) > RIGHT_ANGLE_TOLERANCE || dot(tin, tout) <= 0) {
          throw new CrossingFailure(`${name} meets the axis at a corner or not at a right angle`);
        }
        const zp = zeros[prev.curve]![prev.piece]!;
        const zc = zeros[cur.curve]![cur.piece]!;
        const before = prev.reversed ? zp.firstSign : zp.lastSign;
        const after = cur.reversed ? zc.lastSign : zc.firstSign;
        if (before === after) throw new CrossingFailure(`${name} touches the axis at a joint`);
        const np = curve.pieces.length;
        const atVertex = j === 0 || j === np;
        const vertex = j === 0 ? curve.startVertex : curve.endVertex;
        const point = atVertex ? geometry.vertices[vertex]!.point : curve.pieces[j]!.evaluate(0).point;
        list.push({ position: position(point), point, key: atVertex ? `v${vertex}` : cutKey(cur.curve, j, 0) });
      });
    }
    list.sort((a, b) => a.position - b.position || (a.key < b.key ? -1 : a.key > b.key ? 1 : 0));
    if (list.length % 2 !== 0) throw new CrossingFailure(`domain "${d.id}" crosses the axis an odd number of times`);
    return list;
  });
  return { cuts, vertexOnAxis, domainCrossings };
}

// ---------------------------------------------------------------------------------
// The search

function buildContext(geometry: Geometry, relTol: number): SymmetryContext {
  const diag = geometry.diagonal;
  const maxLen = diag / 1000;
  const maxTurn = (2 * Math.PI) / 180;
  const origin = geometry.bbox.min;
  const indexes = geometry.curves.map((curve) => {
    const sampling = sampleCurve(curve, maxLen, maxTurn);
    return { curve, sampling, grid: new PointGrid(sampling.points, origin, maxLen) };
  });
  const features = cornerFeatures(geometry);
  const looseTol = Math.max(LOOSE_RELATIVE, relTol) * diag;
  return {
    geometry,
    indexes,
    features,
    featureGrid: new PointGrid(features, origin, Math.max(looseTol, diag / 1000)),
    reach: Math.max(maxLen, 4 * looseTol),
    tol: relTol * diag,
    looseTol,
  };
}

/** The axis through the centroid at this angle when it passes every test (see the file header), else undefined. */
function acceptAxis(ctx: SymmetryContext, candidate: AxisLine): { axis: MirrorAxis; angle: number } | undefined {
  // Loose stage: the centroid and a principal direction are inexact.
  if (!featuresMap(ctx, candidate, ctx.looseTol)) return undefined;
  const loose = curveMirrorMap(ctx, candidate, ctx.looseTol, true);
  if (loose === undefined) return undefined;
  const { axis, angle } = orientAxis(refineAxis(ctx, candidate, loose));
  // Tight stage: the curve bijection to the tolerance, domain by domain.
  if (!featuresMap(ctx, axis, ctx.tol)) return undefined;
  const map = curveMirrorMap(ctx, axis, ctx.tol);
  if (map === undefined || !domainsMapToThemselves(ctx.geometry, map)) return undefined;
  const crossing = axisCrossings(ctx.geometry, axis, ctx.tol);
  if (!crossing.ok) return undefined;
  // The axis must run through some domain, not only along holes or outside.
  const inside = crossing.crossings.domainCrossings.some((list) => {
    for (let i = 0; i + 1 < list.length; i += 2) if (list[i + 1]!.position - list[i]!.position > ctx.tol) return true;
    return false;
  });
  if (!inside) return undefined;
  return { axis: { point: axis.point, direction: axis.direction, curveMirror: map }, angle };
}

function findAxesOrThrow(geometry: Geometry, relTol: number): MirrorAxis[] {
  if (!(geometry.diagonal > 0) || !Number.isFinite(geometry.diagonal) || geometry.curves.length === 0) return [];
  const ctx = buildContext(geometry, relTol);
  const moments = areaMoments(geometry, ctx.indexes.map((ix) => ix.sampling), [
    0.5 * (geometry.bbox.min[0] + geometry.bbox.max[0]),
    0.5 * (geometry.bbox.min[1] + geometry.bbox.max[1]),
  ]);
  if (moments === undefined) return [];
  // Up to two axes: a perpendicular pair if there is one (the first, in angle order,
  // whose smaller axis has a partner), else the accepted axis of smallest angle. The
  // candidates run in angle order, and each accepted one tries its perpendicular at
  // once, so a symmetric input stops at its first pair (gear12: 2 full checks, not 12).
  const accepted: { axis: MirrorAxis; angle: number }[] = [];
  for (const angle of candidateAngles(geometry, moments, ctx.features, ctx.looseTol)) {
    const found = acceptAxis(ctx, axisOfAngle(moments.centroid, angle));
    // Two candidates may refine to the same axis.
    if (!found || accepted.some((a) => Math.abs(cross(a.axis.direction, found.axis.direction)) <= 1e-9)) continue;
    const partner = acceptAxis(ctx, axisOfAngle(found.axis.point, found.angle + 0.5 * Math.PI));
    if (partner && Math.abs(dot(partner.axis.direction, found.axis.direction)) <= 1e-7) {
      return [found, partner].sort((a, b) => a.angle - b.angle).map((a) => a.axis);
    }
    accepted.push(found);
  }
  accepted.sort((a, b) => a.angle - b.angle);
  return accepted.length > 0 ? [accepted[0]!.axis] : [];
}

/** 0, 1 or 2 (then perpendicular) mirror axes of the geometry that the fundamental-domain meshing can use. Deterministic. */
export function findMirrorAxes(geometry: Geometry, options?: { relativeTolerance?: number }): MirrorAxis[] {
  const requested = options?.relativeTolerance;
  const relTol = typeof requested === 'number' && requested > 0 && requested < 1e-2 ? requested : DEFAULT_MIRROR_TOLERANCE;
  try {
    return findAxesOrThrow(geometry, relTol);
  } catch {
    // Bad or degenerate input (missing pieces, non-finite points): no axis, never an error.
    return [];
  }
}
