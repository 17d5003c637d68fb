// Mirror symmetry of a parsed geometry: the axes the fundamental-domain meshing can
// use (fundamental_domain.ts triangulates only the part on one side, the core solves
// there and mirrors). An axis is accepted only when reflecting the input gives the
// input back to a tight tolerance, curve by curve and domain by domain, and when the
// axis meets the boundary at right angles only (axis_crossings.ts): the core imposes
// the cross field aligned with the axis along it, which is the symmetric field exactly there.
//
// The search is rotation invariant: every candidate axis passes through the area
// centroid, with directions taken from the shape itself (principal axes of the area,
// or for an isotropic area the directions to its vertices and corners), so a rotated
// input yields the rotated axes. The x and y directions are extra candidates only.

import type { Curve, Geometry, SmoothPiece, Vec2 } from './types.js';
import { angleMod180, axisOfAngle, reflectPoint, type AxisLine } from './axis_line.js';
import { areaMoments, type AreaMoments } from './area_moments.js';
import { axisCrossings } from './axis_crossings.js';
import { footOnCurve, pieceTurn, sampleCurve, type CurveIndex } from './curve_foot.js';
import { KNOT_MIN_TURN } from './piece.js';
import { PointGrid } from './point_grid.js';
import { cross, dot, sub, turnAngle } from './vec.js';

export interface MirrorAxis {
  /** A point on the axis and its unit direction, in input coordinates. */
  readonly point: Vec2;
  readonly direction: Vec2;
  /** curveMirror[c]: index (Geometry.curves) of the curve that is the mirror image of curve c; c itself for a curve the axis maps onto itself (e.g. one the axis crosses). */
  readonly curveMirror: Int32Array;
}

/** Default "maps onto" tolerance, relative to Geometry.diagonal. */
export const DEFAULT_MIRROR_TOLERANCE = 1e-7;
/**
 * Joints and knots turning more than this are corners: the reader's own threshold for
 * keeping a polyline vertex as a knot (it cuts flatter joints by chords), so every
 * knot it keeps is a feature.
 */
const CORNER_TURN = KNOT_MIN_TURN;
/** A knot's sides are sampled this far from it (in the piece's parameter): far below any sub-piece, far above rounding. */
const KNOT_SIDE = 1e-9;
/**
 * At most this many candidate directions are tried, the complete list first (see
 * candidateAngles): it bounds the search on inputs with many features (a 2000-gon).
 */
export const MAX_CANDIDATE_DIRECTIONS = 720;
/** Relative eigenvalue gap of the area's second moment above which the principal axes are the candidates. */
const ANISOTROPY = 1e-6;
/** The centroid from samples is good to far better than this (relative): the loose stage before refinement. */
const LOOSE_RELATIVE = 1e-5;

// ---------------------------------------------------------------------------------
// Corner features and candidate directions

const turnBetween = (ta: Vec2, tb: Vec2): number => Math.abs(turnAngle(ta, tb));

/** Points of a piece's inner knots where its tangent turns by more than CORNER_TURN (a polyline vertex inside a compound piece). */
function kinkedKnots(piece: SmoothPiece): Vec2[] {
  const out: Vec2[] = [];
  for (const u of piece.knots ?? []) {
    if (turnBetween(piece.evaluate(u - KNOT_SIDE).tangent, piece.evaluate(u + KNOT_SIDE).tangent) > CORNER_TURN)
      out.push(piece.evaluate(u).point);
  }
  return out;
}

/**
 * Points every symmetry must map onto each other: the ends of open curves (a curve
 * maps onto a curve, so ends onto ends), the joints of pieces where the tangent turns
 * (corners), the start of a closed curve that is a corner, and the kinks inside
 * pieces (knots: a regular 250-gon given as one polyline is one piece with 249 knots,
 * and its start vertex must map onto a knot). The start of a smooth closed curve is
 * arbitrary (a circle's start angle) and is no feature.
 */
function cornerFeatures(geometry: Geometry): Vec2[] {
  const out: Vec2[] = [];
  const isCorner = (a: SmoothPiece, b: SmoothPiece): boolean => turnBetween(a.evaluate(1).tangent, b.evaluate(0).tangent) > CORNER_TURN;
  const vertexFeature = new Array<boolean>(geometry.vertices.length).fill(false);
  for (const c of geometry.curves) {
    const np = c.pieces.length;
    if (!c.closed) {
      vertexFeature[c.startVertex] = true;
      vertexFeature[c.endVertex] = true;
    } else if (np > 0 && isCorner(c.pieces[np - 1]!, c.pieces[0]!)) vertexFeature[c.startVertex] = true;
    for (let k = 1; k < np; k++) if (isCorner(c.pieces[k - 1]!, c.pieces[k]!)) out.push(c.pieces[k]!.evaluate(0).point);
    for (const p of c.pieces) for (const k of kinkedKnots(p)) out.push(k);
  }
  geometry.vertices.forEach((v, i) => {
    if (vertexFeature[i]) out.push(v.point);
  });
  return out;
}

/** The feature farthest from c (the first of those within looseTol of the farthest), or undefined. */
function farthestFeature(c: Vec2, features: readonly Vec2[], looseTol: number): { f0: Vec2; r0: number } | undefined {
  let best: { f0: Vec2; r0: number } | undefined;
  for (const f of features) {
    const r = Math.hypot(f[0] - c[0], f[1] - c[1]);
    if (best === undefined || r > best.r0 + looseTol) best = { f0: f, r0: r };
  }
  return best;
}

/**
 * The directions that contain every mirror axis of an isotropic area with corner
 * features: an axis through the centroid c either passes through the feature f0
 * farthest from c or maps it to another feature f at the same distance, and is then
 * the perpendicular bisector of f0 f. At most one direction per feature.
 */
function featureAxisAngles(c: Vec2, features: readonly Vec2[], looseTol: number): number[] {
  const far = farthestFeature(c, features, looseTol);
  if (far === undefined) return [];
  const { f0, r0 } = far;
  const out: number[] = [];
  if (r0 > looseTol) out.push(Math.atan2(f0[1] - c[1], f0[0] - c[0]));
  for (const f of features) {
    const r = Math.hypot(f[0] - c[0], f[1] - c[1]);
    const chord = Math.hypot(f[0] - f0[0], f[1] - f0[1]);
    if (Math.abs(r - r0) > looseTol || chord <= looseTol) continue;
    out.push(Math.atan2(f[1] - f0[1], f[0] - f0[0]) + 0.5 * Math.PI);
  }
  return out;
}

/** Directions to the points from c and their perpendiculars: extra candidates (a disk has no feature at all). */
function pointAngles(c: Vec2, points: readonly Vec2[], looseTol: number): number[] {
  const out: number[] = [];
  for (const p of points) {
    if (Math.hypot(p[0] - c[0], p[1] - c[1]) <= looseTol) continue;
    const a = Math.atan2(p[1] - c[1], p[0] - c[0]);
    out.push(a, a + 0.5 * Math.PI);
  }
  return out;
}

/** The distinct directions mod pi in angle order: neighbours closer than 1e-9 are one, and so are 179.9999999 and 0. */
function sortedDistinct(angles: readonly number[]): number[] {
  const sorted = angles.map(angleMod180).sort((a, b) => a - b);
  const out: number[] = [];
  for (const a of sorted) {
    const last = out[out.length - 1];
    if (last === undefined || a - last > 1e-9) out.push(a);
  }
  if (out.length > 1 && out[0]! + Math.PI - out[out.length - 1]! <= 1e-9) out.pop();
  return out;
}

/** Index of the entry of the sorted list nearest to a (mod pi). */
function nearestIndex(sorted: readonly number[], a: number): number {
  let lo = 0;
  let hi = sorted.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (sorted[mid]! < a) lo = mid + 1;
    else hi = mid;
  }
  const gap = (i: number): number => {
    const d = Math.abs(sorted[(i + sorted.length) % sorted.length]! - a);
    return Math.min(d, Math.PI - d);
  };
  return gap(lo - 1) <= gap(lo) ? (lo - 1 + sorted.length) % sorted.length : lo % sorted.length;
}

/**
 * The distinct directions of the prioritised list in angle order, at most `cap`: when
 * there are more, the ones first in the list are kept. Under the cap the result does
 * not depend on the order at all.
 */
function cappedAngles(prioritised: readonly number[], cap: number): number[] {
  const all = sortedDistinct(prioritised);
  if (all.length <= cap) return all;
  const kept = new Set<number>();
  for (const a of prioritised) {
    if (kept.size >= cap) break;
    kept.add(nearestIndex(all, angleMod180(a)));
  }
  return [...kept].sort((a, b) => a - b).map((i) => all[i]!);
}

/**
 * Candidate directions (angles mod pi). With distinct eigenvalues of the second
 * moment every mirror axis is a principal axis, so those two are complete. For an
 * isotropic area (disk, square, gear) featureAxisAngles is complete; the directions
 * to every vertex and feature (and their perpendiculars) are extras.
 *
 * The list is capped at MAX_CANDIDATE_DIRECTIONS, the complete part first: an input
 * with fewer than MAX_CANDIDATE_DIRECTIONS - 4 features loses no real axis to the
 * cap, only extras. Beyond that (a 2000-gon: 2000 bisector directions) the
 * directions of the features listed last are dropped; the axes found are still true
 * ones (every candidate passes the full check), possibly fewer or none, and the input
 * is then meshed on a half or whole: slower, never wrong.
 */
function candidateAngles(
  geometry: Geometry,
  m: AreaMoments,
  features: readonly Vec2[],
  curveCentres: readonly Vec2[],
  looseTol: number,
): number[] {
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
    // No spread: 10^5 arguments overflow the stack.
    for (const a of featureAxisAngles(c, features, looseTol)) angles.push(a);
    for (const a of pointAngles(c, geometry.vertices.map((v) => v.point).concat(features), looseTol)) angles.push(a);
    // Round holes have no corner: the directions to their centres are the axes of
    // three holes on a circle, which nothing above offers (a circle's start is arbitrary).
    for (const a of pointAngles(c, curveCentres, looseTol)) angles.push(a);
  }
  return cappedAngles(angles, MAX_CANDIDATE_DIRECTIONS);
}

// ---------------------------------------------------------------------------------
// Curve and domain correspondence under a reflection

interface SymmetryContext {
  readonly geometry: Geometry;
  readonly indexes: readonly CurveIndex[];
  readonly features: readonly Vec2[];
  readonly featureGrid: PointGrid;
  /** Every sample of every curve, with the same origin and cell as each curve's own grid, and the curve it belongs to. */
  readonly sampleGrid: PointGrid;
  readonly sampleCurve: Int32Array;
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
  const onTarget = (p: Vec2): boolean =>
    (footOnCurve(target, reflectPoint(axis, p), ctx.reach, iterations, tol)?.distance ?? Infinity) <= tol;
  // A straight piece onto a straight curve: the distance to a segment is convex along
  // a segment, so the piece's two ends within tol put all of it within tol (a polygon's
  // sides need 2 tests each, not every sample and midpoint).
  const targetStraight = target.curve.pieces.length === 1 && pieceTurn(target.curve.pieces[0]!) === 0;
  const straight = curve.pieces.map((p) => targetStraight && pieceTurn(p) === 0);
  for (let k = 0; k < s.points.length; k += stride) {
    const piece = s.piece[k]!;
    if (straight[piece]) {
      // Its first and last samples (k may be inside it at a stride), then past it.
      let first = k;
      let last = k;
      while (first > 0 && s.piece[first - 1] === piece) --first;
      while (last + 1 < s.points.length && s.piece[last + 1] === piece) ++last;
      if (!onTarget(s.points[first]!) || !onTarget(s.points[last]!)) return false;
      k = last + 1 - stride;
      continue;
    }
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
 * The curves that can pass reflectsOnto(a, b) at all, in index order: its first test
 * is that b has a sample within `reach` of the reflection of a's first sample, and
 * sampleGrid scans the same cells as b's own grid, so no image is missed. Mostly one
 * or two curves (those sharing the reflected vertex), which keeps the matching linear.
 */
function imageCandidates(ctx: SymmetryContext, axis: AxisLine, a: number): readonly number[] {
  const first = ctx.indexes[a]!.sampling.points[0];
  // A curve without samples (a degenerate input) passes against anything: try all.
  if (first === undefined) return ctx.geometry.curves.map((c) => c.index);
  const owners = new Set<number>();
  for (const i of ctx.sampleGrid.within(reflectPoint(axis, first), ctx.reach)) owners.add(ctx.sampleCurve[i]!);
  return [...owners].sort((x, y) => x - y);
}

/**
 * The curve bijection of the reflection (an involution), or undefined when some curve
 * has no image. Each curve's image is the first of its candidates (imageCandidates,
 * in index order) that passes: every 16th sample first (a wrong pairing fails within
 * a few), then all unless `coarseOnly` (the loose stage before refinement only needs
 * the pairing).
 */
function curveMirrorMap(ctx: SymmetryContext, axis: AxisLine, tol: number, coarseOnly = false): Int32Array | undefined {
  const curves = ctx.geometry.curves;
  const map = new Int32Array(curves.length).fill(-1);
  for (const a of curves) {
    let image = -1;
    for (const bi of imageCandidates(ctx, axis, a.index)) {
      const b = curves[bi]!;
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
    // Loop keys are distinct (a curve is in one loop of a domain): key -> loop index.
    const loopOfKey = new Map<string, number>();
    d.loops.forEach((l, li) => {
      const k = key(l.curves.map((lc) => lc.curve));
      if (!loopOfKey.has(k)) loopOfKey.set(k, li);
    });
    for (let li = 0; li < d.loops.length; li++) {
      const target = loopOfKey.get(key(d.loops[li]!.curves.map((lc) => map[lc.curve]!)));
      if (target === undefined || (li === 0) !== (target === 0)) return false;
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
  // ~300 rows fit two unknowns (more only average rounding noise, at a cost that
  // dominated the search on polygons); the residual is the normal component, insensitive to
  // the foot's tangential error, so 30 golden-section steps are plenty. The stride runs
  // over all samples in turn, not per curve: 250 short curves give 300 rows, not 500.
  const stride = Math.max(1, Math.floor(total / 300));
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
    /** Samples of the curves before this one: row k of the whole list is every stride-th. */
    let seen = 0;
    for (const ix of ctx.indexes) {
      const target = ctx.indexes[map[ix.curve.index]!]!;
      for (let k = (stride - (seen % stride)) % stride; k < ix.sampling.points.length; k += stride) {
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
      seen += ix.sampling.points.length;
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
  const samples: Vec2[] = [];
  const owner: number[] = [];
  for (const ix of indexes) {
    for (const p of ix.sampling.points) {
      samples.push(p);
      owner.push(ix.curve.index);
    }
  }
  return {
    geometry,
    indexes,
    features,
    featureGrid: new PointGrid(features, origin, Math.max(looseTol, diag / 1000)),
    sampleGrid: new PointGrid(samples, origin, maxLen),
    sampleCurve: Int32Array.from(owner),
    reach: Math.max(maxLen, 4 * looseTol),
    tol: relTol * diag,
    looseTol,
  };
}

/** An axis that passed screenAxis; verified lazily (verifyAxis, memoised in `map`: undefined = not yet, null = fails). */
interface ScreenedAxis {
  readonly axis: AxisLine;
  readonly angle: number;
  map?: Int32Array | null;
}

/**
 * Every test of the file header but the tight curve bijection, on the axis refined
 * from this candidate: undefined when one fails. Cheapest test first (each is a
 * necessary condition, so the order does not change the answer): the crossings take
 * a few samples per piece and reject the true symmetries through corners and kinks,
 * half the candidates of a regular polygon.
 */
function screenAxis(ctx: SymmetryContext, candidate: AxisLine): ScreenedAxis | undefined {
  // Loose stage: the centroid and a principal direction are inexact.
  if (!featuresMap(ctx, candidate, ctx.looseTol)) return undefined;
  const loose = curveMirrorMap(ctx, candidate, ctx.looseTol, true);
  if (loose === undefined) return undefined;
  const { axis, angle } = orientAxis(refineAxis(ctx, candidate, loose));
  if (!featuresMap(ctx, axis, ctx.tol)) return undefined;
  const crossing = axisCrossings(ctx.geometry, axis, ctx.tol);
  if (!crossing.ok) return undefined;
  // The axis must run through some domain, not only along holes or outside.
  const inside = crossing.crossings.domainCrossings.some((list) => {
    for (let i = 0; i + 1 < list.length; i += 2) if (list[i + 1]!.position - list[i]!.position > ctx.tol) return true;
    return false;
  });
  return inside ? { axis, angle } : undefined;
}

/** The curve bijection to the tight tolerance, domain by domain (every sample: the costly test, run once per axis). */
function verifyAxis(ctx: SymmetryContext, s: ScreenedAxis): Int32Array | undefined {
  if (s.map === undefined) {
    const map = curveMirrorMap(ctx, s.axis, ctx.tol);
    s.map = map !== undefined && domainsMapToThemselves(ctx.geometry, map) ? map : null;
  }
  return s.map ?? undefined;
}

const mirrorAxis = (s: ScreenedAxis, map: Int32Array): MirrorAxis => ({
  point: s.axis.point,
  direction: s.axis.direction,
  curveMirror: map,
});

/**
 * Up to two axes: a perpendicular pair if there is one (the first, in angle order,
 * whose smaller axis has a partner), else the accepted axis of smallest angle. The
 * candidates run in angle order, and each one that passes tries its perpendicular at
 * once, so a symmetric input stops at its first pair (gear12: 2 full checks, not 12).
 * The tight bijection of an axis is only checked when the answer depends on it: for
 * a pair, for a duplicate, or at the end for the smallest single axis (a 250-gon has
 * 125 axes and no pair: one bijection check instead of 125). The answer is that of
 * checking every axis in full.
 */
function searchAxes(ctx: SymmetryContext, centroid: Vec2, angles: readonly number[]): MirrorAxis[] {
  const passed: ScreenedAxis[] = [];
  for (const angle of angles) {
    const found = screenAxis(ctx, axisOfAngle(centroid, angle));
    if (!found) continue;
    // Two candidates may refine to the same axis: skip it when that one is accepted.
    const parallel = (a: ScreenedAxis): boolean => Math.abs(cross(a.axis.direction, found.axis.direction)) <= 1e-9;
    if (passed.some((a) => parallel(a) && verifyAxis(ctx, a) !== undefined)) continue;
    const partner = screenAxis(ctx, axisOfAngle(found.axis.point, found.angle + 0.5 * Math.PI));
    if (partner && Math.abs(dot(partner.axis.direction, found.axis.direction)) <= 1e-7) {
      const foundMap = verifyAxis(ctx, found);
      if (foundMap === undefined) continue;
      const partnerMap = verifyAxis(ctx, partner);
      if (partnerMap !== undefined) {
        const pair = [mirrorAxis(found, foundMap), mirrorAxis(partner, partnerMap)];
        return found.angle <= partner.angle ? pair : [pair[1]!, pair[0]!];
      }
    }
    passed.push(found);
  }
  for (const s of [...passed].sort((a, b) => a.angle - b.angle)) {
    const map = verifyAxis(ctx, s);
    if (map !== undefined) return [mirrorAxis(s, map)];
  }
  return [];
}

/** Centre (arc-length centroid of the chords) of every closed curve's sampling: a candidate direction, not a feature (it is only as exact as the sampling). */
function closedCurveCentres(geometry: Geometry, indexes: readonly CurveIndex[]): Vec2[] {
  const out: Vec2[] = [];
  geometry.curves.forEach((curve, i) => {
    const pts = indexes[i]?.sampling.points ?? [];
    if (!curve.closed || pts.length < 3) return;
    let x = 0,
      y = 0,
      total = 0;
    for (let k = 0; k < pts.length; ++k) {
      const a = pts[k]!,
        b = pts[(k + 1) % pts.length]!;
      const len = Math.hypot(b[0] - a[0], b[1] - a[1]);
      x += 0.5 * (a[0] + b[0]) * len;
      y += 0.5 * (a[1] + b[1]) * len;
      total += len;
    }
    if (total > 0) out.push([x / total, y / total]);
  });
  return out;
}

function findAxesOrThrow(geometry: Geometry, relTol: number): MirrorAxis[] {
  if (!(geometry.diagonal > 0) || !Number.isFinite(geometry.diagonal) || geometry.curves.length === 0) return [];
  const ctx = buildContext(geometry, relTol);
  const moments = areaMoments(
    geometry,
    ctx.indexes.map((ix) => ix.sampling),
    [0.5 * (geometry.bbox.min[0] + geometry.bbox.max[0]), 0.5 * (geometry.bbox.min[1] + geometry.bbox.max[1])],
  );
  if (moments === undefined) return [];
  const centres = closedCurveCentres(geometry, ctx.indexes);
  return searchAxes(ctx, moments.centroid, candidateAngles(geometry, moments, ctx.features, centres, ctx.looseTol));
}

export interface MirrorSearchOptions {
  /** "Maps onto" tolerance relative to Geometry.diagonal, in (0, 1e-2); else DEFAULT_MIRROR_TOLERANCE. */
  relativeTolerance?: number;
  /**
   * Called with the error when the search throws, before it returns no axis. The
   * search never fails the caller (the input is then meshed whole, which is correct),
   * but a programming error must not pass silently as "no symmetry": the mesher turns
   * it into a report warning, the tests into a failure. An error thrown by onError
   * itself propagates.
   */
  onError?: (error: unknown) => void;
}

/** 0, 1 or 2 (then perpendicular) mirror axes of the geometry that the fundamental-domain meshing can use. Deterministic. */
export function findMirrorAxes(geometry: Geometry, options?: MirrorSearchOptions): MirrorAxis[] {
  const requested = options?.relativeTolerance;
  const relTol = typeof requested === 'number' && requested > 0 && requested < 1e-2 ? requested : DEFAULT_MIRROR_TOLERANCE;
  try {
    return findAxesOrThrow(geometry, relTol);
  } catch (error) {
    // Bad or degenerate input (missing pieces, non-finite points) or a bug: no axis.
    options?.onError?.(error);
    return [];
  }
}
