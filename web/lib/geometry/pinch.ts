// Pinches: loops that touch themselves or each other at isolated points, as icon sets
// draw them (a figure-eight outline whose lobes meet at one vertex, a hole whose apex
// touches the outer boundary). A pinch is a point that is a vertex of every passage
// through it: a curve end, or a point the input names inside a curve (a polyline
// vertex, a spline point, an svg segment end), within the merge tolerance. A curve is
// cut at such a point, so every pinch becomes a geometry vertex; each loop is then
// split there into simple loops: an outer loop into lobes (one domain each; a lobe
// inside another is a hole of it), a hole into holes. Loops of a domain may share a
// pinch vertex. Passages that cross there, or leave it in the same direction (touching
// along a curve), are refused with the point and the curves. A vertex of one passage
// on the smooth inside of another (the diamond corner on a straight edge) is no pinch:
// the reader's crossing check still refuses it as touching.

import { GeometryError, type CurveGrading, type CurveType, type LoopCurve, type PinchMode, type Vec2 } from './types.js';
import { splitAtCorners, type PieceImpl } from './piece.js';
import { denseCurvePoints, pointInPolygon } from './dense_sampling.js';
import { fmtPoint } from './vec.js';

/**
 * Two directions leaving a pinch closer than this (radians) are one: the passages
 * run on together (touch along a curve, or are tangent), which is no isolated point.
 * An angle, so independent of the scale; far below any wedge a mesher could fill.
 */
export const PINCH_MIN_RAY_ANGLE = 1e-6;

/** A curve as the reader holds it: built pieces, merged end vertices. */
export interface ReaderCurve {
  readonly id: string;
  readonly type: CurveType;
  readonly closed: boolean;
  readonly pieces: readonly PieceImpl[];
  readonly startVertex: number;
  readonly endVertex: number;
  readonly size: number | undefined;
  /** The exact segment count of the whole curve (`"segments"`), if asked for. */
  readonly segments: number | undefined;
  /** Its grading (`"grading"`), if asked for. */
  readonly grading: CurveGrading | undefined;
  /** The input curve this is (part of): its id names it in messages. */
  readonly sourceId: string;
}

export interface ReaderDomain {
  readonly id: string;
  readonly size: number | undefined;
  /** Chained loops; loops[0] is the outer boundary. */
  readonly loops: readonly (readonly LoopCurve[])[];
}

export interface PinchInput {
  readonly curves: readonly ReaderCurve[];
  readonly vertexPoints: readonly Vec2[];
  readonly domains: readonly ReaderDomain[];
  /** Points closer than this are one (the reader's merge tolerance). */
  readonly tol: number;
  readonly cornerRad: number;
  /** Chord length of the dense sampling that decides which lobe lies inside which. */
  readonly maxChord: number;
  readonly mode: PinchMode;
}

export interface PinchResult {
  readonly curves: readonly ReaderCurve[];
  readonly vertexPoints: readonly Vec2[];
  readonly domains: readonly ReaderDomain[];
  /** Vertices where loops of one domain may meet (checked here: they touch, never cross). */
  readonly pinchVertices: ReadonlySet<number>;
}

const loopName = (loop: number, domainId: string): string => `loop ${loop + 1} of domain "${domainId}"`;

// ---------------------------------------------------------------------------------
// Where curves meet at points the input names

/** The leaf pieces of a curve in order: their joints are the input's points inside it. */
function leavesOf(curve: ReaderCurve): PieceImpl[] {
  const out: PieceImpl[] = [];
  const walk = (p: PieceImpl): void => {
    if (p.parts === undefined || p.parts.length === 0) out.push(p);
    else for (const q of p.parts) walk(q);
  };
  for (const p of curve.pieces) walk(p);
  return out;
}

/** A point a curve names: its end vertex, or the joint before leaf `joint` (>= 1). */
interface Member {
  readonly curve: number;
  /** -1 for a vertex member. */
  readonly joint: number;
  readonly vertex: number;
}

interface Site {
  readonly point: Vec2;
  readonly members: Member[];
}

/**
 * Groups of named points within tol of a group's first point. A uniform grid with
 * numeric keys over the points' box: cells of 4 tol, but at most 2^24 a side.
 */
class SiteGrid {
  readonly sites: Site[] = [];
  private readonly cells = new Map<number, number[]>();
  private readonly cell: number;
  constructor(
    private readonly tol: number,
    private readonly origin: Vec2,
    span: number,
  ) {
    this.cell = Math.max(4 * tol, span / 2 ** 24, Number.MIN_VALUE);
  }
  add(p: Vec2, m: Member): void {
    const ix = Math.floor((p[0] - this.origin[0]) / this.cell) + 1;
    const iy = Math.floor((p[1] - this.origin[1]) / this.cell) + 1;
    for (let dx = -1; dx <= 1; dx++) {
      for (let dy = -1; dy <= 1; dy++) {
        for (const s of this.cells.get((ix + dx) * 2 ** 25 + iy + dy) ?? []) {
          const q = this.sites[s]!.point;
          if (Math.hypot(q[0] - p[0], q[1] - p[1]) <= this.tol) {
            this.sites[s]!.members.push(m);
            return;
          }
        }
      }
    }
    const key = ix * 2 ** 25 + iy;
    const list = this.cells.get(key);
    if (list) list.push(this.sites.length);
    else this.cells.set(key, [this.sites.length]);
    this.sites.push({ point: p, members: [m] });
  }
}

/**
 * Flags the points that may lie within tol of another: those sharing a cell with
 * another in one of four grids of cells of at least 4 tol, shifted by half a cell in
 * x, y or both (two points within tol share a cell in one of them). Sorting typed
 * keys keeps this fast for millions of polyline points, which almost never match.
 */
function closeToAnother(xs: Float64Array, ys: Float64Array, tol: number): { flags: Uint8Array; origin: Vec2; span: number } {
  const n = xs.length;
  let [x0, y0, x1, y1] = [Infinity, Infinity, -Infinity, -Infinity];
  for (let i = 0; i < n; i++) {
    x0 = Math.min(x0, xs[i]!);
    y0 = Math.min(y0, ys[i]!);
    x1 = Math.max(x1, xs[i]!);
    y1 = Math.max(y1, ys[i]!);
  }
  const span = Math.max(x1 - x0, y1 - y0, 0);
  const flags = new Uint8Array(n);
  const origin: Vec2 = [x0, y0];
  if (n < 2) return { flags, origin, span };
  const cell = Math.max(4 * tol, span / 2 ** 24, Number.MIN_VALUE);
  const keys = new Float64Array(n);
  for (const [sx, sy] of [
    [0, 0],
    [0.5, 0],
    [0, 0.5],
    [0.5, 0.5],
  ] as const) {
    for (let i = 0; i < n; i++) {
      keys[i] = (Math.floor((xs[i]! - x0) / cell + sx) + 1) * 2 ** 25 + Math.floor((ys[i]! - y0) / cell + sy) + 1;
    }
    const sorted = keys.slice().sort();
    const shared = new Set<number>();
    for (let i = 1; i < n; i++) if (sorted[i] === sorted[i - 1]) shared.add(sorted[i]!);
    if (shared.size === 0) continue;
    for (let i = 0; i < n; i++) if (shared.has(keys[i]!)) flags[i] = 1;
  }
  return { flags, origin, span };
}

// ---------------------------------------------------------------------------------
// Cutting curves at their pinch joints

interface Cut {
  /** Per input curve: the new curves it became, in curve order. */
  readonly parts: number[][];
  readonly curves: ReaderCurve[];
  readonly vertexPoints: Vec2[];
  /** Vertices made from a point inside a curve (not a curve end before). */
  readonly sites: Set<number>;
}

function cutCurves(input: PinchInput, leaves: readonly (PieceImpl[] | undefined)[], sites: readonly Site[]): Cut {
  const vertexPoints = [...input.vertexPoints];
  const siteVertices = new Set<number>();
  /** Per curve: leaf joint -> vertex, for the joints to cut at. */
  const cutsOf = input.curves.map(() => new Map<number, number>());
  for (const s of sites) {
    const vm = s.members.find((m) => m.joint < 0);
    const vertex = vm ? vm.vertex : vertexPoints.push(s.point) - 1;
    siteVertices.add(vertex);
    for (const m of s.members) if (m.joint >= 0) cutsOf[m.curve]!.set(m.joint, vertex);
  }
  const curves: ReaderCurve[] = input.curves.map((c) => c);
  const parts: number[][] = input.curves.map((_, i) => [i]);
  input.curves.forEach((c, ci) => {
    const cuts = cutsOf[ci]!;
    if (cuts.size === 0) return;
    const lv = leaves[ci]!;
    const n = lv.length;
    const joints = [...cuts.keys()].sort((a, b) => a - b);
    // Runs as [first leaf, leaf count, start vertex, end vertex].
    const runs: [number, number, number, number][] = [];
    if (!c.closed || siteVertices.has(c.startVertex)) {
      const bounds = [0, ...joints, n];
      const at = (k: number): number => (k === 0 ? c.startVertex : k === bounds.length - 1 ? c.endVertex : cuts.get(bounds[k]!)!);
      for (let k = 0; k + 1 < bounds.length; k++) runs.push([bounds[k]!, bounds[k + 1]! - bounds[k]!, at(k), at(k + 1)]);
    } else {
      // A closed curve cut away from its start: the last run wraps over the start.
      for (let k = 0; k < joints.length; k++) {
        const a = joints[k]!;
        const b = k + 1 < joints.length ? joints[k + 1]! : joints[0]! + n;
        runs.push([a, b - a, cuts.get(a)!, cuts.get(joints[(k + 1) % joints.length]!)!]);
      }
    }
    const list: number[] = [];
    runs.forEach(([first, count, sv, ev], k) => {
      const slice: PieceImpl[] = [];
      for (let i = 0; i < count; i++) slice.push(lv[(first + i) % n]!);
      const part: ReaderCurve = {
        // A closed curve cut once is only started at the cut: it keeps its id.
        id: runs.length === 1 ? c.id : `${c.id}#${k + 1}`,
        type: c.type,
        closed: sv === ev,
        pieces: splitAtCorners(slice, input.cornerRad),
        startVertex: sv,
        endVertex: ev,
        size: c.size,
        // A curve cut at a pinch into parts: which part gets how many is not the
        // user's to say any more; the parts are free (a closed curve cut once keeps it).
        segments: runs.length === 1 ? c.segments : undefined,
        grading: runs.length === 1 ? c.grading : undefined,
        sourceId: c.sourceId,
      };
      // The first part keeps the curve's place (its index tags the mesh edges); the others go last.
      if (k === 0) curves[ci] = part;
      else curves.push(part);
      list.push(k === 0 ? ci : curves.length - 1);
    });
    parts[ci] = list;
  });
  return { parts, curves, vertexPoints, sites: siteVertices };
}

/** A loop with every cut curve replaced by its parts, in the loop's running direction. */
function substitute(loop: readonly LoopCurve[], parts: readonly number[][]): LoopCurve[] {
  const out: LoopCurve[] = [];
  for (const lc of loop) {
    const list = parts[lc.curve]!;
    const ordered = lc.reversed ? [...list].reverse() : list;
    for (const curve of ordered) out.push({ curve, reversed: lc.reversed });
  }
  return out;
}

// ---------------------------------------------------------------------------------
// Passages through a vertex: touching or crossing

const startOf = (curves: readonly ReaderCurve[], lc: LoopCurve): number =>
  lc.reversed ? curves[lc.curve]!.endVertex : curves[lc.curve]!.startVertex;

/** Direction from the use's start vertex into the curve. */
function rayOut(c: ReaderCurve, reversed: boolean): number {
  const t = reversed ? c.pieces[c.pieces.length - 1]!.evaluate(1).tangent : c.pieces[0]!.evaluate(0).tangent;
  return reversed ? Math.atan2(-t[1], -t[0]) : Math.atan2(t[1], t[0]);
}

/** Direction from the use's end vertex back into the curve. */
function rayIn(c: ReaderCurve, reversed: boolean): number {
  const t = reversed ? c.pieces[0]!.evaluate(0).tangent : c.pieces[c.pieces.length - 1]!.evaluate(1).tangent;
  return reversed ? Math.atan2(t[1], t[0]) : Math.atan2(-t[1], -t[0]);
}

interface Passage {
  readonly domain: number;
  readonly loop: number;
  /** The uses arriving and leaving. */
  readonly from: LoopCurve;
  readonly to: LoopCurve;
  readonly rayIn: number;
  readonly rayOut: number;
}

/** Counter-clockwise angle from a to b, in [0, 2 pi). */
function ccw(a: number, b: number): number {
  const d = (b - a) % (2 * Math.PI);
  return d < 0 ? d + 2 * Math.PI : d;
}

const angleGap = (a: number, b: number): number => Math.min(ccw(a, b), ccw(b, a));

/** Does q run from one side of p to the other (the rays interleave round the vertex)? */
function crosses(p: Passage, q: Passage): boolean {
  const span = ccw(p.rayIn, p.rayOut);
  return ccw(p.rayIn, q.rayIn) < span !== ccw(p.rayIn, q.rayOut) < span;
}

function leaveTogether(p: Passage, q: Passage): boolean {
  for (const a of [p.rayIn, p.rayOut]) for (const b of [q.rayIn, q.rayOut]) if (angleGap(a, b) < PINCH_MIN_RAY_ANGLE) return true;
  return false;
}

function passageCurves(curves: readonly ReaderCurve[], p: Passage): string {
  const a = curves[p.from.curve]!.sourceId;
  const b = curves[p.to.curve]!.sourceId;
  return a === b ? `curve "${a}"` : `curves "${a}" and "${b}"`;
}

/** The error for two passages of one domain that cross or run on together at `at`. */
function passageError(
  curves: readonly ReaderCurve[],
  domainId: string,
  p: Passage,
  q: Passage,
  at: string,
  together: boolean,
): GeometryError {
  const a = passageCurves(curves, p);
  const b = passageCurves(curves, q);
  const who = a === b ? `${a} passes there twice` : `${a} and ${b} pass there`;
  const how = together ? `${who}, in the same direction: not an isolated point` : `${who}, one across the other`;
  const what = together ? `touch tangentially or along a curve at ${at}` : `cross at ${at}`;
  if (p.loop === q.loop)
    return new GeometryError('self-intersection', `${loopName(p.loop, domainId)} intersects itself: its passages ${what} (${how})`);
  if (p.loop === 0 || q.loop === 0) {
    return new GeometryError(
      'hole-outside',
      `hole ${loopName(Math.max(p.loop, q.loop), domainId)} and its outer boundary ${what} (${how})`,
    );
  }
  return new GeometryError(
    'holes-overlap',
    `holes ${Math.min(p.loop, q.loop) + 1} and ${Math.max(p.loop, q.loop) + 1} of domain "${domainId}" ${what} (${how})`,
  );
}

/**
 * Every vertex two passages of one domain go through: check they only touch there,
 * and return those vertices. Passages of different domains are compared only at the
 * new vertices (at a vertex the input already had, the reader's other checks decide).
 */
function checkPassages(
  input: PinchInput,
  curves: readonly ReaderCurve[],
  vertexPoints: readonly Vec2[],
  loops: readonly LoopCurve[][][],
  sites: ReadonlySet<number>,
): Set<number> {
  const at = new Map<number, Passage[]>();
  loops.forEach((domainLoops, di) =>
    domainLoops.forEach((loop, li) =>
      loop.forEach((to, k) => {
        const from = loop[(k + loop.length - 1) % loop.length]!;
        const v = startOf(curves, to);
        const list = at.get(v) ?? [];
        list.push({
          domain: di,
          loop: li,
          from,
          to,
          rayIn: rayIn(curves[from.curve]!, from.reversed),
          rayOut: rayOut(curves[to.curve]!, to.reversed),
        });
        at.set(v, list);
      }),
    ),
  );
  const pinches = new Set<number>();
  for (const [v, list] of at) {
    if (list.length < 2) continue;
    const point = fmtPoint(vertexPoints[v]!);
    const isSite = sites.has(v);
    for (let i = 0; i < list.length; i++) {
      for (let j = i + 1; j < list.length; j++) {
        const p = list[i]!;
        const q = list[j]!;
        if (p.domain !== q.domain) {
          if (
            !isSite ||
            p.from.curve === q.from.curve ||
            p.from.curve === q.to.curve ||
            p.to.curve === q.from.curve ||
            p.to.curve === q.to.curve
          )
            continue;
          if (crosses(p, q) || leaveTogether(p, q)) {
            const da = input.domains[p.domain]!.id;
            const db = input.domains[q.domain]!.id;
            throw new GeometryError(
              'overlapping-domains',
              `domains "${da}" and "${db}" overlap: ${passageCurves(curves, p)} and ${passageCurves(curves, q)} cross or touch at ${point}`,
            );
          }
          continue;
        }
        const domainId = input.domains[p.domain]!.id;
        const together = leaveTogether(p, q);
        if (together || crosses(p, q)) throw passageError(curves, domainId, p, q, point, together);
        if (p.loop === q.loop && !isSite && input.mode !== 'split-all') {
          // A listed loop through one of its curve ends twice: as before pinches were read.
          throw new GeometryError(
            'self-intersection',
            `${loopName(p.loop, domainId)} passes twice through ${point} (a loop listed curve by curve may pass a vertex once; option pinches: "split-all" splits it into loops touching there)`,
          );
        }
        pinches.add(v);
      }
    }
  }
  return pinches;
}

// ---------------------------------------------------------------------------------
// Splitting loops and domains

/** A closed walk split at its repeated vertices into simple loops (each a run between two visits). */
function simpleLoops(curves: readonly ReaderCurve[], walk: readonly LoopCurve[]): LoopCurve[][] {
  const out: LoopCurve[][] = [];
  const stack: LoopCurve[] = [];
  const onStack = new Map<number, number>();
  for (const lc of walk) {
    const v = startOf(curves, lc);
    const at = onStack.get(v);
    if (at !== undefined) {
      const cycle = stack.splice(at);
      for (const c of cycle) onStack.delete(startOf(curves, c));
      out.push(cycle);
    }
    onStack.set(v, stack.length);
    stack.push(lc);
  }
  out.push(stack);
  return out;
}

interface SubLoop {
  readonly curves: LoopCurve[];
  readonly polygon: Vec2[];
  /** A point of the loop away from its vertices: the middle of one of its chords. */
  readonly probe: Vec2;
  /** Position of its first use in the walk it came from (orders the lobes). */
  readonly first: number;
}

function subLoops(curves: readonly ReaderCurve[], walk: readonly LoopCurve[], dense: (curve: number) => Vec2[]): SubLoop[] {
  const position = new Map(walk.map((lc, i) => [lc, i] as const));
  return simpleLoops(curves, walk).map((loop) => {
    // The loop as a closed polygon (last point not repeated), as loopPolygon makes it.
    const polygon: Vec2[] = [];
    let first = Infinity;
    for (const lc of loop) {
      const pts = dense(lc.curve);
      const run = lc.reversed ? [...pts].reverse() : pts;
      for (let k = 0; k + 1 < run.length; k++) polygon.push(run[k]!);
      first = Math.min(first, position.get(lc)!);
    }
    const m = Math.floor(polygon.length / 2);
    const a = polygon[m]!;
    const b = polygon[(m + 1) % polygon.length]!;
    return { curves: loop, polygon, probe: [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2], first };
  });
}

/** How many of the other loops contain each loop. */
function depths(loops: readonly SubLoop[]): number[] {
  return loops.map((x, i) => loops.filter((y, j) => j !== i && pointInPolygon(x.probe, y.polygon)).length);
}

function uniqueDomainId(wanted: string, taken: Set<string>): string {
  let id = wanted;
  for (let k = 2; taken.has(id); k++) id = `${wanted}.${k}`;
  taken.add(id);
  return id;
}

/**
 * The domains after splitting every loop into simple loops: the lobes of an outer
 * loop (the sub-loops no other contains) become domains, the first keeping the id,
 * the others appended as "<id>#2", ...; a sub-loop inside a lobe is a hole of it; a
 * hole's sub-loops are holes.
 */
function splitDomains(
  input: PinchInput,
  curves: readonly ReaderCurve[],
  loops: readonly LoopCurve[][][],
  dense: (curve: number) => Vec2[],
  pinches: ReadonlySet<number>,
): ReaderDomain[] {
  const out: ReaderDomain[] = [];
  const appended: ReaderDomain[] = [];
  const taken = new Set(input.domains.map((d) => d.id));
  const at = (loop: SubLoop): string => {
    const v = loop.curves.map((lc) => startOf(curves, lc)).find((x) => pinches.has(x));
    return v === undefined ? '' : ` at ${fmtPoint(input.vertexPoints[v] ?? [NaN, NaN])}`;
  };
  input.domains.forEach((d, di) => {
    const walks = loops[di]!;
    const outer = subLoops(curves, walks[0]!, dense);
    const holes = walks.slice(1).map((w) => subLoops(curves, w, dense));
    if (outer.length === 1 && holes.every((h) => h.length === 1)) {
      out.push({ id: d.id, size: d.size, loops: walks });
      return;
    }
    const outerDepth = depths(outer);
    const deep = outer.findIndex((_, i) => outerDepth[i]! > 1);
    if (deep >= 0) {
      throw new GeometryError(
        'self-intersection',
        `${loopName(0, d.id)} touches itself${at(outer[deep]!)} around a lobe inside a lobe inside it; give the inner part as a domain of its own`,
      );
    }
    holes.forEach((subs, h) => {
      const hd = depths(subs);
      const inner = subs.findIndex((_, i) => hd[i]! > 0);
      if (inner >= 0) {
        throw new GeometryError(
          'self-intersection',
          `hole ${loopName(h + 1, d.id)} touches itself${at(subs[inner]!)} around part of the domain; give that part as a domain of its own`,
        );
      }
    });
    const lobes = outer.filter((_, i) => outerDepth[i] === 0).sort((a, b) => a.first - b.first);
    const lobeHoles: LoopCurve[][][] = lobes.map(() => []);
    const place = (hole: SubLoop): void => {
      const k = lobes.findIndex((lobe) => pointInPolygon(hole.probe, lobe.polygon));
      // A hole in no lobe stays with the first: the reader's hole check names it.
      lobeHoles[Math.max(0, k)]!.push(hole.curves);
    };
    outer.filter((_, i) => outerDepth[i] === 1).forEach(place);
    for (const subs of holes) subs.forEach(place);
    lobes.forEach((lobe, k) => {
      const domain: ReaderDomain = {
        id: k === 0 ? d.id : uniqueDomainId(`${d.id}#${k + 1}`, taken),
        size: d.size,
        loops: [lobe.curves, ...lobeHoles[k]!],
      };
      (k === 0 ? out : appended).push(domain);
    });
  });
  return [...out, ...appended];
}

/** Vertices renumbered to those the curves use, in their old order. */
function compactVertices(
  curves: readonly ReaderCurve[],
  points: readonly Vec2[],
  pinches: ReadonlySet<number>,
): { curves: ReaderCurve[]; points: Vec2[]; pinches: Set<number> } {
  const used = new Array<boolean>(points.length).fill(false);
  for (const c of curves) used[c.startVertex] = used[c.endVertex] = true;
  const map = new Int32Array(points.length).fill(-1);
  const out: Vec2[] = [];
  points.forEach((p, v) => {
    if (used[v]) map[v] = out.push(p) - 1;
  });
  return {
    curves: curves.map((c) => ({ ...c, startVertex: map[c.startVertex]!, endVertex: map[c.endVertex]! })),
    points: out,
    pinches: new Set([...pinches].map((v) => map[v]!)),
  };
}

// ---------------------------------------------------------------------------------

/**
 * Find the pinches of the chained loops, cut the curves there and split the loops and
 * domains (see the file comment). Input without pinches comes back as it is.
 */
export function resolvePinches(input: PinchInput): PinchResult {
  const unchanged: PinchResult = {
    curves: input.curves,
    vertexPoints: input.vertexPoints,
    domains: input.domains,
    pinchVertices: new Set(),
  };
  if (input.mode === 'refuse') return unchanged;
  const used = new Array<boolean>(input.curves.length).fill(false);
  for (const d of input.domains) for (const loop of d.loops) for (const lc of loop) used[lc.curve] = true;
  const leaves = input.curves.map((c, i) => (used[i] ? leavesOf(c) : undefined));
  // Every named point: curve ends first, so that a point inside a curve joins the vertex it touches.
  const members: Member[] = [];
  const seenVertex = new Set<number>();
  input.curves.forEach((c, i) => {
    if (!used[i]) return;
    for (const v of [c.startVertex, c.endVertex]) {
      if (seenVertex.has(v)) continue;
      seenVertex.add(v);
      members.push({ curve: i, joint: -1, vertex: v });
    }
  });
  const vertexCount = members.length;
  let jointCount = 0;
  for (const lv of leaves) if (lv !== undefined) jointCount += lv.length - 1;
  const xs = new Float64Array(vertexCount + jointCount);
  const ys = new Float64Array(vertexCount + jointCount);
  members.forEach((m, k) => {
    [xs[k], ys[k]] = input.vertexPoints[m.vertex]!;
  });
  let k = vertexCount;
  leaves.forEach((lv) => {
    if (lv === undefined) return;
    for (let j = 1; j < lv.length; j++, k++) [xs[k], ys[k]] = lv[j]!.start;
  });
  // Only the few points with another close by are grouped one by one.
  const near = closeToAnother(xs, ys, input.tol);
  const grid = new SiteGrid(input.tol, near.origin, near.span);
  for (let i = 0; i < vertexCount; i++) if (near.flags[i]) grid.add([xs[i]!, ys[i]!], members[i]!);
  k = vertexCount;
  leaves.forEach((lv, ci) => {
    if (lv === undefined) return;
    for (let j = 1; j < lv.length; j++, k++) if (near.flags[k]) grid.add([xs[k]!, ys[k]!], { curve: ci, joint: j, vertex: -1 });
  });
  const sites = grid.sites.filter((s) => s.members.length >= 2 && s.members.some((m) => m.joint >= 0));

  const cut = cutCurves(input, leaves, sites);
  const loops = input.domains.map((d) => d.loops.map((loop) => substitute(loop, cut.parts)));
  const pinches = checkPassages(input, cut.curves, cut.vertexPoints, loops, cut.sites);
  if (sites.length === 0 && pinches.size === 0) return unchanged;

  const denseCache = new Map<number, Vec2[]>();
  const dense = (curve: number): Vec2[] => {
    let pts = denseCache.get(curve);
    if (pts === undefined) {
      pts = denseCurvePoints(cut.curves[curve]!.pieces, input.maxChord).map((d) => d.p);
      denseCache.set(curve, pts);
    }
    return pts;
  };
  const domains = splitDomains({ ...input, vertexPoints: cut.vertexPoints }, cut.curves, loops, dense, pinches);
  const compact = compactVertices(cut.curves, cut.vertexPoints, pinches);
  return { curves: compact.curves, vertexPoints: compact.points, domains, pinchVertices: compact.pinches };
}
