// The fundamental domain of a mirror-symmetric geometry: the part of every domain on
// the kept side of its axes (the left of each directed axis), bounded by the kept
// parts of the input curves and by straight segments along the axes. The core solves
// on it and mirrors the result, so a symmetric input gives an exactly symmetric mesh.
//
// Curves are cut where they cross an axis (parameters from the crossing analysis of
// axis_crossings.ts, bisected to rounding); each kept run of an input curve between
// two cuts becomes one new curve of restricted pieces; along each axis the crossings
// of a domain's loops, in axis order, alternate out/in (scan line), and every inside
// interval on the kept side of the other axis becomes a line curve. Cut points are
// shared by the curve parts and the axis segments (same coordinates, one vertex), so
// every loop closes exactly.

import type { Curve, Domain, Geometry, GeometryVertex, Loop, LoopCurve, SmoothPiece, Vec2 } from './types.js';
import { linePiece, type PieceImpl } from './piece.js';
import { denseCurvePoints, DENSE_LENGTH_FRACTION } from './dense_sampling.js';
import { signedDistance, type AxisLine } from './axis_line.js';
import { axisCrossings, ON_AXIS_RELATIVE, type AxisCrossings } from './axis_crossings.js';
import { DEFAULT_MIRROR_TOLERANCE, type MirrorAxis } from './mirror_symmetry.js';
import { restrictPiece } from './restricted_piece.js';
import { cross, dot } from './vec.js';
import { boundingBox } from './parse_geometry.js';

export interface FundamentalDomain {
  /** The part of the input on the kept side of every axis: the LEFT side of each directed axis (cross(direction, p - point) >= 0), with every axis piece inside a domain added as a straight curve. A valid Geometry that `triangulate` (web/lib/triangulation/triangulate.ts) accepts. */
  readonly geometry: Geometry;
  /** Per curve of `geometry`: the index of the input curve it is part of, or -(k + 1) for a segment of axis k. */
  readonly sourceCurve: Int32Array;
}

// ---------------------------------------------------------------------------------
// Vertices of the new geometry, by identity key

class VertexTable {
  readonly points: Vec2[] = [];
  private readonly byKey = new Map<string, number>();
  /** The vertex of this key; created at `point` the first time. */
  get(key: string, point: Vec2): number {
    const known = this.byKey.get(key);
    if (known !== undefined) return known;
    this.byKey.set(key, this.points.length);
    this.points.push(point);
    return this.points.length - 1;
  }
}

/** A new curve with what the loops need to run it. */
interface NewCurve {
  readonly id: string;
  readonly type: Curve['type'];
  readonly closed: boolean;
  readonly pieces: readonly SmoothPiece[];
  readonly startVertex: number;
  readonly endVertex: number;
  readonly size: number | undefined;
  readonly source: number;
}

// ---------------------------------------------------------------------------------
// Cutting the input curves

/** A point where a run of a curve starts or ends: piece k at parameter u. */
interface Stop {
  readonly piece: number;
  readonly u: number;
  readonly point: Vec2;
  readonly key: string;
}

/** A run's pieces as (piece, u0, u1) from stop a to stop b, wrapping past the end of a closed curve. */
function runSegments(np: number, a: Stop, b: Stop, wraps: boolean): [number, number, number][] {
  const out: [number, number, number][] = [];
  const push = (k: number, u0: number, u1: number): void => {
    if (u1 > u0) out.push([k, u0, u1]);
  };
  const span = (ka: number, ua: number, kb: number, ub: number): void => {
    if (ka === kb) return push(ka, ua, ub);
    push(ka, ua, 1);
    for (let k = ka + 1; k < kb; k++) push(k, 0, 1);
    push(kb, 0, ub);
  };
  if (wraps) {
    span(a.piece, a.u, np - 1, 1);
    span(0, 0, b.piece, b.u);
  } else span(a.piece, a.u, b.piece, b.u);
  return out;
}

/** Is the run on the kept side of every axis? Tested at the middle of its longest segment. */
function runKept(curve: Curve, segments: readonly [number, number, number][], axes: readonly AxisLine[]): boolean {
  let best = segments[0]!;
  for (const s of segments) if ((s[2] - s[1]) * curve.pieces[s[0]]!.length > (best[2] - best[1]) * curve.pieces[best[0]]!.length) best = s;
  const p = curve.pieces[best[0]]!.evaluate(0.5 * (best[1] + best[2])).point;
  return axes.every((a) => signedDistance(a, p) > 0);
}

/** The kept runs of one input curve as new curves (an uncut kept curve is kept whole, with its id). */
function cutCurve(
  curve: Curve,
  geometry: Geometry,
  axes: readonly AxisLine[],
  crossings: readonly AxisCrossings[],
  vertices: VertexTable,
): NewCurve[] {
  const np = curve.pieces.length;
  const cuts = crossings.flatMap((c) => c.cuts[curve.index]!).sort((a, b) => a.piece - b.piece || a.u - b.u);
  const vStart = geometry.vertices[curve.startVertex]!;
  const vEnd = geometry.vertices[curve.endVertex]!;
  const start: Stop = { piece: 0, u: 0, point: vStart.point, key: `v${vStart.index}` };
  const end: Stop = { piece: np - 1, u: 1, point: vEnd.point, key: `v${vEnd.index}` };
  const startOnAxis = crossings.some((c) => c.vertexOnAxis[curve.startVertex]);
  const whole = cuts.length === 0 && !(curve.closed && startOnAxis);
  if (whole) {
    if (!runKept(curve, runSegments(np, start, end, false), axes)) return [];
    const sv = vertices.get(start.key, start.point);
    const ev = curve.closed ? sv : vertices.get(end.key, end.point);
    return [
      {
        id: curve.id,
        type: curve.type,
        closed: curve.closed,
        pieces: curve.pieces,
        startVertex: sv,
        endVertex: ev,
        size: curve.size,
        source: curve.index,
      },
    ];
  }
  const stops: Stop[] = cuts.map((c) => ({ piece: c.piece, u: c.u, point: c.point, key: c.key }));
  // A closed curve cut off its start runs from its last cut over the start to its first.
  const runs: [Stop, Stop, boolean][] = [];
  if (curve.closed && !startOnAxis) {
    for (let i = 0; i + 1 < stops.length; i++) runs.push([stops[i]!, stops[i + 1]!, false]);
    runs.push([stops[stops.length - 1]!, stops[0]!, true]);
  } else {
    const all = [start, ...stops, end];
    for (let i = 0; i + 1 < all.length; i++) runs.push([all[i]!, all[i + 1]!, false]);
  }
  const out: NewCurve[] = [];
  for (const [a, b, wraps] of runs) {
    const segments = runSegments(np, a, b, wraps);
    if (segments.length === 0) throw new Error(`fundamentalDomain: curve "${curve.id}" has an empty run between two cuts`);
    if (!runKept(curve, segments, axes)) continue;
    const pieces = segments.map(([k, u0, u1], i) => {
      const piece = curve.pieces[k]!;
      if (u0 === 0 && u1 === 1) return piece;
      const s = i === 0 ? a.point : piece.evaluate(u0).point;
      const e = i === segments.length - 1 ? b.point : piece.evaluate(u1).point;
      return restrictPiece(piece, u0, u1, s, e);
    });
    out.push({
      id: `${curve.id}#${out.length + 1}`,
      type: curve.type,
      closed: false,
      pieces,
      startVertex: vertices.get(a.key, a.point),
      endVertex: vertices.get(b.key, b.point),
      size: curve.size,
      source: curve.index,
    });
  }
  return out;
}

// ---------------------------------------------------------------------------------
// Axis segments

/** Intersection of two non-parallel axes. */
function axesMeet(a: AxisLine, b: AxisLine): Vec2 {
  const det = cross(a.direction, b.direction);
  const t = cross([b.point[0] - a.point[0], b.point[1] - a.point[1]], b.direction) / det;
  return [a.point[0] + t * a.direction[0], a.point[1] + t * a.direction[1]];
}

/** An axis segment inside a domain, running along the axis (the kept part is on its left). */
interface AxisSegment {
  readonly domain: number;
  readonly from: { key: string; point: Vec2 };
  readonly to: { key: string; point: Vec2 };
}

/**
 * The inside intervals of axis k per domain (between the 2i-th and (2i+1)-th
 * crossing of its loops), clipped to the kept side of the other axis: the part of
 * the other side is dropped, and an interval the other axis crosses ends at the
 * axes' intersection, the corner of the quarter.
 */
function axisSegments(k: number, axes: readonly AxisLine[], crossings: AxisCrossings, zeroTol: number): AxisSegment[] {
  const other = axes.length === 2 ? axes[1 - k]! : undefined;
  const corner = other ? { key: 'axes', point: axesMeet(axes[0]!, axes[1]!) } : undefined;
  const out: AxisSegment[] = [];
  crossings.domainCrossings.forEach((list, domain) => {
    for (let i = 0; i + 1 < list.length; i += 2) {
      const a = list[i]!;
      const b = list[i + 1]!;
      if (other === undefined || corner === undefined) {
        out.push({ domain, from: a, to: b });
        continue;
      }
      const sa = signedDistance(other, a.point);
      const sb = signedDistance(other, b.point);
      if (Math.abs(sa) <= zeroTol || Math.abs(sb) <= zeroTol) {
        throw new Error(`fundamentalDomain: the boundary crosses both axes at one point (${a.point[0]}, ${a.point[1]})`);
      }
      if (sa > 0 && sb > 0) out.push({ domain, from: a, to: b });
      else if (sa > 0) out.push({ domain, from: a, to: corner });
      else if (sb > 0) out.push({ domain, from: corner, to: b });
    }
  });
  return out;
}

// ---------------------------------------------------------------------------------
// Loops of the new domains

const areaTermOf = (c: NewCurve): number => c.pieces.reduce((s, p) => s + ((p as Partial<PieceImpl>).areaTerm ?? NaN), 0);

/** Counter-clockwise angle from direction a to direction b, in [0, 2 pi). */
function ccwAngle(a: Vec2, b: Vec2): number {
  const t = Math.atan2(cross(a, b), dot(a, b));
  return t < 0 ? t + 2 * Math.PI : t;
}

/**
 * Chain a domain's directed edges (kept curve parts in the direction that has the
 * domain on the left, axis segments along the axis) into loops: the outer loop
 * (positive area) first, the holes (negative) after. At a vertex two loops share (a
 * pinch, pinch.ts) the loop goes on along the edge first clockwise from the one it
 * arrives by: the edge bounding the same wedge of the domain.
 */
function chainDomainLoops(name: string, curves: readonly NewCurve[], edges: readonly LoopCurve[]): Loop[] {
  const startOf = (e: LoopCurve): number => (e.reversed ? curves[e.curve]!.endVertex : curves[e.curve]!.startVertex);
  const endOf = (e: LoopCurve): number => (e.reversed ? curves[e.curve]!.startVertex : curves[e.curve]!.endVertex);
  const tangent = (e: LoopCurve, atEnd: boolean): Vec2 => {
    const ps = curves[e.curve]!.pieces;
    return atEnd ? ps[ps.length - 1]!.evaluate(1).tangent : ps[0]!.evaluate(0).tangent;
  };
  /** Direction from the edge's end back into it, and from its start into it. */
  const rayIn = (e: LoopCurve): Vec2 => {
    const t = tangent(e, !e.reversed);
    return e.reversed ? t : [-t[0], -t[1]];
  };
  const rayOut = (e: LoopCurve): Vec2 => {
    const t = tangent(e, e.reversed);
    return e.reversed ? [-t[0], -t[1]] : t;
  };
  const outgoing = new Map<number, number[]>();
  edges.forEach((e, i) => {
    if (curves[e.curve]!.closed) return;
    const list = outgoing.get(startOf(e)) ?? [];
    list.push(i);
    outgoing.set(startOf(e), list);
  });
  const used = new Array<boolean>(edges.length).fill(false);
  const loops: { curves: LoopCurve[]; signedArea: number }[] = [];
  edges.forEach((_, i) => {
    if (used[i]) return;
    const run: LoopCurve[] = [];
    let at = i;
    for (;;) {
      used[at] = true;
      const e = edges[at]!;
      run.push(e);
      if (curves[e.curve]!.closed) break;
      const candidates = (outgoing.get(endOf(e)) ?? []).filter((k) => k === i || !used[k]);
      let next = candidates[0];
      if (candidates.length > 1) {
        const back = rayIn(e);
        let best = Infinity;
        for (const k of candidates) {
          const turn = ccwAngle(rayOut(edges[k]!), back);
          if (turn > 0 && turn < best) [best, next] = [turn, k];
        }
      }
      if (next === undefined)
        throw new Error(`fundamentalDomain: a loop of domain "${name}" does not close after curve "${curves[e.curve]!.id}"`);
      if (next === i) break;
      if (used[next]) throw new Error(`fundamentalDomain: the loops of domain "${name}" do not chain`);
      at = next;
    }
    const signedArea = 0.5 * run.reduce((s, e) => s + (e.reversed ? -1 : 1) * areaTermOf(curves[e.curve]!), 0);
    loops.push({ curves: run, signedArea });
  });
  const outer = loops.filter((l) => l.signedArea > 0);
  if (outer.length !== 1)
    throw new Error(`fundamentalDomain: domain "${name}" has ${outer.length} outer loops on the kept side (expected 1)`);
  const ordered = [outer[0]!, ...loops.filter((l) => !(l.signedArea > 0))];
  return ordered.map((l, indexInDomain) => ({ curves: l.curves, signedArea: l.signedArea, indexInDomain }));
}

/** Bounding box of dense samples of the curves (like the reader's). */

/** The axes must be one, or two perpendicular ones, with unit directions. */
function checkAxes(axes: readonly MirrorAxis[]): void {
  if (axes.length > 2) throw new Error(`fundamentalDomain: at most 2 axes, got ${axes.length}`);
  for (const a of axes) {
    if (!(Math.abs(Math.hypot(a.direction[0], a.direction[1]) - 1) < 1e-9) || !a.point.every(Number.isFinite)) {
      throw new Error('fundamentalDomain: an axis has a non-unit direction or a non-finite point');
    }
  }
  if (axes.length === 2 && Math.abs(dot(axes[0]!.direction, axes[1]!.direction)) > 1e-7) {
    throw new Error('fundamentalDomain: two axes must be perpendicular');
  }
}

export function fundamentalDomain(geometry: Geometry, axes: readonly MirrorAxis[]): FundamentalDomain {
  checkAxes(axes);
  if (axes.length === 0) return { geometry, sourceCurve: Int32Array.from(geometry.curves, (c) => c.index) };
  const tol = DEFAULT_MIRROR_TOLERANCE * geometry.diagonal;
  const crossings = axes.map((axis, k) => {
    const r = axisCrossings(geometry, axis, tol);
    if (!r.ok) throw new Error(`fundamentalDomain: axis ${k} does not fit the geometry: ${r.reason}`);
    return r.crossings;
  });
  const vertices = new VertexTable();
  const curves: NewCurve[] = [];
  /** Per input curve: its kept parts (indices into curves), in curve order. */
  const parts: number[][] = geometry.curves.map(() => []);
  const used = new Array<boolean>(geometry.curves.length).fill(false);
  for (const d of geometry.domains) for (const l of d.loops) for (const lc of l.curves) used[lc.curve] = true;
  for (const c of geometry.curves) {
    if (!used[c.index]) continue;
    for (const nc of cutCurve(c, geometry, axes, crossings, vertices)) {
      parts[c.index]!.push(curves.length);
      curves.push(nc);
    }
  }
  const zeroTol = ON_AXIS_RELATIVE * geometry.diagonal;
  const domainEdges: LoopCurve[][] = geometry.domains.map(() => []);
  for (const d of geometry.domains) {
    for (const loop of d.loops) {
      // Run the loop with the domain on its left: outer counter-clockwise, holes clockwise.
      const flip = (loop.indexInDomain === 0) !== loop.signedArea > 0;
      const uses = flip ? [...loop.curves].reverse() : loop.curves;
      for (const lc of uses) {
        const reversed = lc.reversed !== flip;
        const list = reversed ? [...parts[lc.curve]!].reverse() : parts[lc.curve]!;
        for (const nc of list) domainEdges[d.index]!.push({ curve: nc, reversed });
      }
    }
  }
  axes.forEach((_, k) => {
    axisSegments(k, axes, crossings[k]!, zeroTol).forEach((s, j) => {
      const from = vertices.get(s.from.key, s.from.point);
      const to = vertices.get(s.to.key, s.to.point);
      if (from === to) throw new Error(`fundamentalDomain: axis ${k} has a segment of zero length`);
      domainEdges[s.domain]!.push({ curve: curves.length, reversed: false });
      curves.push({
        id: `mirror-axis-${k}#${j + 1}`,
        type: 'line',
        closed: false,
        pieces: [linePiece(vertices.points[from]!, vertices.points[to]!)],
        startVertex: from,
        endVertex: to,
        size: undefined,
        source: -(k + 1),
      });
    });
  });
  const domains: Domain[] = geometry.domains.map((d) => ({
    id: d.id,
    index: d.index,
    size: d.size,
    loops: chainDomainLoops(d.id, curves, domainEdges[d.index]!),
  }));
  const outCurves: Curve[] = curves.map((c, index) => ({
    id: c.id,
    index,
    type: c.type,
    closed: c.closed,
    pieces: c.pieces,
    length: c.pieces.reduce((s, p) => s + p.length, 0),
    startVertex: c.startVertex,
    endVertex: c.endVertex,
    size: c.size,
    // Inputs with fixed counts are meshed whole (resolveMeshOptions): a count on a
    // curve the axis cuts would have to be halved.
    segments: undefined,
    grading: undefined,
  }));
  const users: number[][] = vertices.points.map(() => []);
  outCurves.forEach((c) => {
    users[c.startVertex]!.push(c.index);
    if (c.endVertex !== c.startVertex) users[c.endVertex]!.push(c.index);
  });
  const outVertices: GeometryVertex[] = vertices.points.map((point, index) => ({ index, point, curves: users[index]! }));
  // The same dense sampling as the reader's (parseGeometry) box.
  const bbox = boundingBox(
    curves.map((c) => denseCurvePoints(c.pieces as PieceImpl[], DENSE_LENGTH_FRACTION * geometry.diagonal).map((d) => d.p)),
  );
  const diagonal = Math.hypot(bbox.max[0] - bbox.min[0], bbox.max[1] - bbox.min[1]);
  return {
    geometry: { name: geometry.name, curves: outCurves, vertices: outVertices, domains, bbox, diagonal },
    sourceCurve: Int32Array.from(curves, (c) => c.source),
  };
}
