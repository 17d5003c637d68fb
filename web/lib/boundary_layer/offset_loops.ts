// Boundary layers, step 1: the domain less the layers. Each wall loop is replaced by its
// offset at the layers' thickness T, made of curves the method then meshes against:
// a polyline per smooth piece of the wall (its points the wall's samples moved by T
// along the normal into the domain), and at a corner of the wall either a mitre point
// (the two offsets meet on the bisector) or, where the wall turns away from the domain
// by more than 75 degrees (FAN_TURN: a trailing edge, a square body's corner), a fan
// of straight chords of one segment each, whose ends are the rays of the fan
// (layer_strip.ts then meshes the corner with
// quads that have the corner as a vertex, two rays apart: an all-quad fan). Where two
// straight walls meet at a domain angle below 120 degrees, the mitre point is the far
// corner of a corner block instead: an n x n grid on the parallelogram between the two
// walls, the two strips ending at its sides (layer_strip.ts fills it).
//
// Why offset, then mesh, then fill: the strip's outer nodes are then the outer mesh's
// nodes on the offset curves, so the two are conforming by construction, and the
// strip's wall nodes are their feet on the wall, so its quads stand on the normals.

import { GeometryError } from '../errors.js';
import type { BoundaryLayer, Curve, Geometry, Loop, LoopCurve, SmoothPiece, Vec2 } from '../geometry/types.js';
import { add, dist, dot, fmt, fmtPoint, lerp, scale, sub, turnAngle } from '../geometry/vec.js';

/** A point of the wall: the piece it is on and its parameter there. */
export interface WallFoot {
  readonly piece: SmoothPiece;
  readonly u: number;
}

/** An offset curve that follows one smooth piece of a wall curve. */
export interface OffsetRun {
  readonly kind: 'run';
  readonly id: string;
  /** Index in the input geometry of the wall curve it follows. */
  readonly wallCurve: number;
  /** Index into Geometry.boundaryLayers. */
  readonly layer: number;
  /** The offset polyline's points, and each one's foot on the wall. */
  readonly points: readonly Vec2[];
  readonly feet: readonly WallFoot[];
  /**
   * When its first (last) point is the offset of a corner of the wall (a mitre or a fan's
   * ray: no normal there), the ray's height over the wall per unit of its length there:
   * cos(half the turn) on a mitre's bisector, 1 on a fan's ray; undefined at a smooth point.
   */
  readonly cornerAtStart: number | undefined;
  readonly cornerAtEnd: number | undefined;
  /**
   * Where the layer ends at another curve (a wall that ends at an inlet): the index in the
   * input geometry of the curve its first (last) ray runs along, else undefined.
   */
  readonly alongAtStart: number | undefined;
  readonly alongAtEnd: number | undefined;
  /** When its first (last) point is the far corner of a corner block: the block (index into OffsetPlan.cornerBlocks). */
  readonly blockAtStart: number | undefined;
  readonly blockAtEnd: number | undefined;
}

/**
 * A corner block: where two straight walls meet at a domain angle below
 * CORNER_BLOCK_ANGLE, the parallelogram corner, footA, mitre, footB (footA on the wall
 * before the corner, footB on the one after, both T / sin(angle) from the corner) is
 * an n x n grid, and the strips end at its sides footA-mitre and footB-mitre. The
 * mitre's vertex is then regular (the block, two strips and the outer mesh's one
 * quad), and the block's quads have the corner's angle, not half of it.
 */
export interface CornerBlock {
  readonly corner: Vec2;
  readonly footA: Vec2;
  readonly footB: Vec2;
  readonly layer: number;
  /** The wall curves (input indices) before and after the corner, and their runs' ids. */
  readonly wallA: number;
  readonly wallB: number;
  readonly runA: string;
  readonly runB: string;
}

/** A chord of a fan round a wall corner: one mesh edge between two rays' ends. */
export interface FanChord {
  readonly kind: 'fan';
  readonly id: string;
  readonly layer: number;
  /** The wall corner every ray of the fan starts from. */
  readonly corner: Vec2;
  /** Which fan (one per fanned corner), and this chord's place in it (0 = first). */
  readonly fan: number;
  readonly index: number;
  readonly points: readonly [Vec2, Vec2];
}

export type OffsetCurve = OffsetRun | FanChord;

export interface OffsetPlan {
  /** The input JSON of the domain less the layers (no "boundaryLayers"). */
  readonly input: Record<string, unknown>;
  /** The offset curves by id. */
  readonly curves: ReadonlyMap<string, OffsetCurve>;
  /** Per boundary layer: its thickness T = firstHeight (growth^n - 1) / (growth - 1). */
  readonly thickness: readonly number[];
  /** Per fan: the number of chords (even). */
  readonly fanChords: readonly number[];
  readonly cornerBlocks: readonly CornerBlock[];
}

/**
 * A wall corner turning away from the domain by more than this gets a fan, else a mitre.
 * At 90 degrees (a square body's corner) both give quads of scaled Jacobian 0.71 at the
 * corner; the fan keeps the first height and the rays' orthogonality, the mitre's ray
 * along the bisector is 1 / cos(45) longer. Below 75 the mitre's quads are the better.
 */
const FAN_TURN = (75 * Math.PI) / 180;
/**
 * Up to this turn a fan may give way to a mitre (OffsetOptions.mitresForFans): its ray
 * along the bisector is then at most 1 / cos(60) = 2 times the thickness.
 */
const MITRE_FALLBACK_TURN = (120 * Math.PI) / 180;

export interface OffsetOptions {
  /**
   * Mitres instead of fans at the corners turning away by at most MITRE_FALLBACK_TURN:
   * a fan's chords keep one segment each, which the interval assignment cannot always
   * balance against the blocks beside it (a U's two inner corners); a mitre fixes no count.
   */
  mitresForFans?: boolean;
}
/**
 * Below this domain angle two straight walls get a corner block instead of a mitre: its
 * quads have the corner's angle (at 90 degrees 1.0 against the mitre's halves, 0.71);
 * at 120 the two are equal (sin 120 = sin 60), above it the mitre's halves are better.
 */
const CORNER_BLOCK_ANGLE = (120 * Math.PI) / 180;
/** A wall is straight near a corner when its points there are this fraction of T from the line. */
const STRAIGHT_FRACTION = 1e-6;
/** A joint turning by less than this is a smooth point of the wall, not a corner. */
const CORNER_TURN = (5 * Math.PI) / 180;
/** Each piece is first cut into this many equal parameter intervals (a closed piece starts and ends at one point). */
const MIN_PIECE_INTERVALS = 8;
/** Widest angle between two rays of a fan. */
const FAN_GAP = (2 * Math.PI) / 3;
/** Narrowest domain angle at a wall corner: a mitre gives the strip's two quads there half of it each (scaled Jacobian sin(30) = 0.5 at 60 degrees). */
const MIN_CORNER_ANGLE = (60 * Math.PI) / 180;
/** The wall's samples turn by at most this between neighbours (the offset's chords follow it). */
const SAMPLE_TURN = (4 * Math.PI) / 180;
/** Where a layer ends at a curve beside the wall, that curve meets the wall at this angle or more (and 180 less it or less). */
const END_ANGLE_MIN = (45 * Math.PI) / 180;
/** An offset chord's sag is at most this fraction of the thickness (so are the rays' errors in length). */
const SAG_FRACTION = 0.01;
/** The offset may come no closer than this fraction of the radius of curvature of a wall concave towards the domain. */
const CONCAVE_FRACTION = 0.5;

export function layerThickness(b: BoundaryLayer): number {
  return b.growth === 1 ? b.layers * b.firstHeight : (b.firstHeight * (b.growth ** b.layers - 1)) / (b.growth - 1);
}

/** One step along a wall loop in its running order: a piece, perhaps run backwards. */
interface PieceStep {
  readonly curve: Curve;
  readonly piece: SmoothPiece;
  readonly reversed: boolean;
}

function pieceSteps(geometry: Geometry, loop: readonly LoopCurve[]): PieceStep[] {
  const steps: PieceStep[] = [];
  for (const lc of loop) {
    const curve = geometry.curves[lc.curve]!;
    const pieces = lc.reversed ? [...curve.pieces].reverse() : curve.pieces;
    for (const piece of pieces) steps.push({ curve, piece, reversed: lc.reversed });
  }
  return steps;
}

/** Point and running tangent of a step at running parameter s in [0, 1]. */
function stepAt(step: PieceStep, s: number): { point: Vec2; tangent: Vec2; curvature: number; u: number } {
  const u = step.reversed ? 1 - s : s;
  const e = step.piece.evaluate(u);
  return step.reversed
    ? { point: e.point, tangent: [-e.tangent[0], -e.tangent[1]], curvature: -e.curvature, u }
    : { point: e.point, tangent: e.tangent, curvature: e.curvature, u };
}

/**
 * Running parameters of a step's samples: at most `ds` apart, turning at most
 * SAMPLE_TURN, and each chord of the offset (`offsetAt`) within `sag` of the offset's
 * point halfway: the outer mesh's vertices lie on those chords, and a ray's length is
 * the thickness less the sag there.
 */
function sampleParameters(step: PieceStep, ds: number, offsetAt: (s: number) => Vec2, sag: number): number[] {
  const knots = (step.piece.knots ?? []).map((k) => (step.reversed ? 1 - k : k));
  const marks = [0, ...knots.sort((a, b) => a - b), 1];
  const out: number[] = [0];
  const split = (a: number, b: number, depth: number): void => {
    const pa = stepAt(step, a);
    const pb = stepAt(step, b);
    const far = dist(pa.point, pb.point) > ds;
    const turned = Math.abs(turnAngle(pa.tangent, pb.tangent)) > SAMPLE_TURN;
    const oa = offsetAt(a);
    const ob = offsetAt(b);
    const sagged = dist(lerp(oa, ob, 0.5), offsetAt(0.5 * (a + b))) > sag;
    if (depth < 24 && (far || turned || sagged)) {
      const m = 0.5 * (a + b);
      split(a, m, depth + 1);
      split(m, b, depth + 1);
    } else out.push(b);
  };
  for (let k = 0; k + 1 < marks.length; k++) {
    const [a, b] = [marks[k]!, marks[k + 1]!];
    if (!(b > a)) continue;
    const n = Math.max(1, Math.ceil(MIN_PIECE_INTERVALS * (b - a)));
    for (let i = 0; i < n; i++) split(a + ((b - a) * i) / n, a + ((b - a) * (i + 1)) / n, 0);
  }
  return out;
}

const rotate = (v: Vec2, a: number): Vec2 => [Math.cos(a) * v[0] - Math.sin(a) * v[1], Math.sin(a) * v[0] + Math.cos(a) * v[1]];

/**
 * Plans the domain less the layers: validates that each boundary layer covers whole
 * loops of one domain, offsets them, and writes the input JSON of what is left.
 * `ds`: the longest chord of an offset polyline (about the background size).
 */
export function planOffsetLoops(geometry: Geometry, ds: number, options: OffsetOptions = {}): OffsetPlan {
  const layers = geometry.boundaryLayers ?? [];
  const root = geometry.input;
  if (typeof root !== 'object' || root === null || Array.isArray(root))
    throw new GeometryError('syntax', 'boundary layers need the input geometry as a JSON object');
  const thickness = layers.map(layerThickness);
  // The loops each layer covers, whole.
  const layerOfCurve = new Map<number, number>();
  layers.forEach((b, i) => {
    for (const c of b.curves) {
      if (layerOfCurve.has(c) && layerOfCurve.get(c) !== i)
        throw new GeometryError('syntax', `"boundaryLayers": curve "${geometry.curves[c]!.id}" is in two boundary layers`);
      layerOfCurve.set(c, i);
    }
  });
  const wallLoops: { domain: number; loop: Loop; layer: number }[] = [];
  const usesOf = new Map<number, number>();
  for (const d of geometry.domains)
    for (const loop of d.loops) {
      const inLayer = loop.curves.filter((lc) => layerOfCurve.has(lc.curve));
      for (const lc of loop.curves) usesOf.set(lc.curve, (usesOf.get(lc.curve) ?? 0) + 1);
      if (inLayer.length === 0) continue;
      const layer = layerOfCurve.get(inLayer[0]!.curve)!;
      const other = inLayer.find((lc) => layerOfCurve.get(lc.curve) !== layer);
      if (other)
        throw new GeometryError(
          'syntax',
          `"boundaryLayers": loop ${loop.indexInDomain + 1} of domain "${d.id}" has curves of two boundary layers ("${geometry.curves[inLayer[0]!.curve]!.id}", "${geometry.curves[other.curve]!.id}"); one layer per loop`,
        );
      wallLoops.push({ domain: d.index, loop, layer });
    }
  for (const c of layerOfCurve.keys()) {
    const id = geometry.curves[c]!.id;
    if ((usesOf.get(c) ?? 0) > 1)
      throw new GeometryError('syntax', `"boundaryLayers": curve "${id}" is an interface between two domains; a wall bounds one`);
    if (id.includes('#'))
      throw new GeometryError('syntax', `"boundaryLayers": curve "${id}" is cut at a pinch of its loop; a wall must be a simple loop`);
  }

  const curves = new Map<string, OffsetCurve>();
  const rawCurves: Record<string, unknown>[] = [];
  const loopIds = new Map<string, string[]>(); // "domain/loop" -> offset curve ids in running order
  const fanChords: number[] = [];
  const cornerBlocks: CornerBlock[] = [];
  const inputCurves = (root as { curves?: unknown[] }).curves ?? [];
  const rawById = new Map<string, Record<string, unknown>>();
  for (const c of inputCurves)
    if (typeof c === 'object' && c !== null) rawById.set(String((c as { id?: unknown }).id), c as Record<string, unknown>);
  const takenIds = new Set(geometry.curves.map((c) => c.id.split('#')[0]!));
  const newId = (base: string): string => {
    let id = `${base}~layer`;
    for (let k = 2; takenIds.has(id); k++) id = `${base}~layer${k}`;
    takenIds.add(id);
    return id;
  };

  /** Copies of the input's curves that a layer's end trims (by id). */
  const trimmed = new Map<string, Record<string, unknown>>();

  for (const { domain, loop, layer } of wallLoops) {
    const d = geometry.domains[domain]!;
    const T = thickness[layer]!;
    const outer = d.loops.reduce((a, b) => (Math.abs(b.signedArea) > Math.abs(a.signedArea) ? b : a));
    const domainOnLeft = loop === outer ? loop.signedArea > 0 : loop.signedArea < 0;
    const inward = (t: Vec2): Vec2 => (domainOnLeft ? [-t[1], t[0]] : [t[1], -t[0]]);
    const isWall = (lc: LoopCurve): boolean => layerOfCurve.has(lc.curve);
    // The loop in running order, started after a curve that is not a wall (if any): its
    // walls then come in chains, each between two other curves (or the whole loop).
    const n = loop.curves.length;
    const first = loop.curves.findIndex((lc, i) => isWall(lc) && !isWall(loop.curves[(i + n - 1) % n]!));
    const order = first < 0 ? loop.curves : [...loop.curves.slice(first), ...loop.curves.slice(0, first)];
    const ids: string[] = [];
    for (let i = 0; i < n;) {
      if (!isWall(order[i]!)) {
        ids.push(geometry.curves[order[i]!.curve]!.id);
        i++;
        continue;
      }
      let j = i;
      while (j < n && isWall(order[j]!)) j++;
      const closed = first < 0;
      const chain = order.slice(i, j);
      const ends = closed ? undefined : { before: order[(i + n - 1) % n]!, after: order[j % n]! };
      ids.push(...offsetChain(chain, ends, { layer, T, domainOnLeft, inward }));
      i = j;
    }
    loopIds.set(`${domain}/${loop.indexInDomain}`, ids);
  }

  /**
   * The offset of one chain of wall curves (in running order): its curves' ids. `ends`:
   * the curves before and after an open chain, along which its first and last rays run.
   */
  function offsetChain(
    chain: readonly LoopCurve[],
    ends: { before: LoopCurve; after: LoopCurve } | undefined,
    c: { layer: number; T: number; domainOnLeft: boolean; inward: (t: Vec2) => Vec2 },
  ): string[] {
    const { layer, T, domainOnLeft, inward } = c;
    const steps = chain.flatMap((lc) => pieceSteps(geometry, [lc]));
    const ids: string[] = [];
    // Per step: its sampled offset points and feet; the joints are filled in below.
    const runs = steps.map((step) => {
      const offsetAt = (s: number): Vec2 => {
        const e = stepAt(step, s);
        return add(e.point, scale(inward(e.tangent), T));
      };
      const params = sampleParameters(step, ds, offsetAt, SAG_FRACTION * T);
      const points: Vec2[] = [];
      const feet: WallFoot[] = [];
      for (const s of params) {
        const e = stepAt(step, s);
        // Concave towards the domain: the offset shrinks and folds at the centre of curvature.
        const towards = domainOnLeft ? e.curvature : -e.curvature;
        if (towards > 0 && T * towards > CONCAVE_FRACTION)
          throw new GeometryError(
            'syntax',
            `"boundaryLayers"[${layer}]: the layers' thickness ${fmt(T)} is more than half the radius of curvature ${fmt(1 / towards)} of curve "${step.curve.id}" near ${fmtPoint(e.point)}, where it is concave; fewer or thinner layers fit`,
          );
        points.push(add(e.point, scale(inward(e.tangent), T)));
        feet.push({ piece: step.piece, u: e.u });
      }
      return { step, points, feet };
    });
    // Joints: step k ends where step k + 1 starts (round a closed chain, the last one too).
    const fansAfter: (Vec2[] | undefined)[] = [];
    const cornerAfter: (number | undefined)[] = [];
    const blockAfter: ({ corner: Vec2; footA: Vec2; footB: Vec2 } | undefined)[] = [];
    const joints = ends ? runs.length - 1 : runs.length;
    for (let k = 0; k < joints; k++) {
      const a = runs[k]!;
      const b = runs[(k + 1) % runs.length]!;
      const t1 = stepAt(a.step, 1).tangent;
      const t2 = stepAt(b.step, 0).tangent;
      const corner = stepAt(b.step, 0).point;
      const n1 = inward(t1);
      const turn = turnAngle(n1, inward(t2)); // the normals turn as the tangents do
      const away = domainOnLeft ? -turn : turn; // > 0: the wall turns away from the domain
      const angle = Math.PI + away; // the domain's angle at the corner
      if (angle < MIN_CORNER_ANGLE)
        throw new GeometryError(
          'syntax',
          `"boundaryLayers"[${layer}]: the domain's angle at ${fmtPoint(corner)} is ${fmt((angle * 180) / Math.PI)} degrees; a boundary layer needs at least ${fmt((MIN_CORNER_ANGLE * 180) / Math.PI)} there`,
        );
      const fanned = away > (options.mitresForFans ? MITRE_FALLBACK_TURN : FAN_TURN);
      cornerAfter[k] = Math.abs(turn) <= CORNER_TURN ? undefined : fanned ? 1 : Math.cos(turn / 2);
      const block =
        Math.abs(turn) > CORNER_TURN && angle < CORNER_BLOCK_ANGLE ? cornerBlockFeet(a.step, b.step, corner, angle, T) : undefined;
      if (block) {
        const mitre = add(block.footA, sub(block.footB, corner));
        a.points[a.points.length - 1] = mitre;
        b.points[0] = mitre;
        a.feet[a.feet.length - 1] = { piece: a.step.piece, u: block.uA };
        b.feet[0] = { piece: b.step.piece, u: block.uB };
        // The strips end at the block's sides: no sample of either whose foot is
        // between the block's foot and the corner.
        cutBack(a, b, mitre, t1, t2, corner, layer, T);
        cutBack(a, undefined, add(block.footA, scale(inward(t1), T)), t1, t2, corner, layer, T);
        cutBack(undefined, b, add(block.footB, scale(inward(t2), T)), t1, t2, corner, layer, T);
        cornerAfter[k] = Math.sin(angle);
        blockAfter[k] = { corner, footA: block.footA, footB: block.footB };
      } else if (fanned) {
        const gaps = 2 * Math.ceil(away / FAN_GAP);
        const rays: Vec2[] = [];
        for (let i = 0; i <= gaps; i++) rays.push(add(corner, scale(rotate(n1, (turn * i) / gaps), T)));
        a.points[a.points.length - 1] = rays[0]!;
        b.points[0] = rays[gaps]!;
        fansAfter[k] = rays;
      } else {
        const mitre = add(corner, scale(rotate(n1, turn / 2), T / Math.cos(turn / 2)));
        a.points[a.points.length - 1] = mitre;
        b.points[0] = mitre;
        // Turning towards the domain, the two sides' offsets cross at the mitre before
        // they reach the corner's normals: their samples past it go (the feet there are
        // then interpolated between the last kept one and the corner).
        if (away < 0) cutBack(a, b, mitre, t1, t2, corner, layer, T);
      }
    }
    // The ends of an open chain: its first and last rays run along the curves beside it.
    let startEnd: { along: number; scale: number } | undefined;
    let endEnd: { along: number; scale: number } | undefined;
    if (ends) {
      const head = runs[0]!;
      const tail = runs[runs.length - 1]!;
      const s0 = endRay(ends.before, 'end', stepAt(head.step, 0), domainOnLeft, layer, T);
      head.points[0] = s0.point;
      cutBack(undefined, head, s0.point, [0, 0], stepAt(head.step, 0).tangent, s0.corner, layer, T);
      startEnd = { along: ends.before.curve, scale: s0.scale };
      const s1 = endRay(ends.after, 'start', stepAt(tail.step, 1), domainOnLeft, layer, T);
      tail.points[tail.points.length - 1] = s1.point;
      cutBack(tail, undefined, s1.point, stepAt(tail.step, 1).tangent, [0, 0], s1.corner, layer, T);
      endEnd = { along: ends.after.curve, scale: s1.scale };
    }
    const runIds = runs.map((r) => newId(r.step.curve.id));
    const blockIndex = blockAfter.map((b, k) => {
      if (!b) return undefined;
      const next = (k + 1) % runs.length;
      cornerBlocks.push({
        ...b,
        layer,
        wallA: runs[k]!.step.curve.index,
        wallB: runs[next]!.step.curve.index,
        runA: runIds[k]!,
        runB: runIds[next]!,
      });
      return cornerBlocks.length - 1;
    });
    for (let k = 0; k < runs.length; k++) {
      const { step, points, feet } = runs[k]!;
      const id = runIds[k]!;
      const wallRaw = rawById.get(step.curve.id);
      const cornerAtStart = k === 0 && startEnd ? startEnd.scale : cornerAfter[(k + runs.length - 1) % runs.length];
      const cornerAtEnd = k === runs.length - 1 && endEnd ? endEnd.scale : cornerAfter[k];
      curves.set(id, {
        kind: 'run',
        id,
        wallCurve: step.curve.index,
        layer,
        points,
        feet,
        cornerAtStart,
        cornerAtEnd,
        alongAtStart: k === 0 ? startEnd?.along : undefined,
        alongAtEnd: k === runs.length - 1 ? endEnd?.along : undefined,
        blockAtStart: k === 0 && startEnd ? undefined : blockIndex[(k + runs.length - 1) % runs.length],
        blockAtEnd: k === runs.length - 1 && endEnd ? undefined : blockIndex[k],
      });
      const extra: Record<string, unknown> = {};
      if (wallRaw?.['size'] !== undefined) extra['size'] = wallRaw['size'];
      if (wallRaw?.['segments'] !== undefined && step.curve.pieces.length === 1) extra['segments'] = wallRaw['segments'];
      rawCurves.push({ id, type: 'polyline', points: points.map((p) => [p[0], p[1]]), ...extra });
      ids.push(id);
      const rays = fansAfter[k];
      if (rays) {
        const fan = fanChords.length;
        fanChords.push(rays.length - 1);
        const corner = stepAt(runs[(k + 1) % runs.length]!.step, 0).point;
        for (let i = 0; i + 1 < rays.length; i++) {
          const cid = newId(`${step.curve.id}~fan${fan}.${i}`);
          curves.set(cid, { kind: 'fan', id: cid, layer, corner, fan, index: i, points: [rays[i]!, rays[i + 1]!] });
          rawCurves.push({ id: cid, type: 'line', points: [rays[i], rays[i + 1]], segments: 1 });
          ids.push(cid);
        }
      }
    }
    return ids;
  }

  /**
   * The feet of a corner block at `corner`, where step a ends and step b starts: the
   * points T / sin(angle) from the corner along each, with their pieces' parameters; or
   * undefined when a wall is not straight there or the foot is past the middle of its step.
   */
  function cornerBlockFeet(
    a: PieceStep,
    b: PieceStep,
    corner: Vec2,
    angle: number,
    T: number,
  ): { footA: Vec2; footB: Vec2; uA: number; uB: number } | undefined {
    const side = T / Math.sin(angle);
    const footOn = (step: PieceStep, fromEnd: boolean): { point: Vec2; u: number } | undefined => {
      // The running parameter at distance `side` from the corner (bisection: the
      // distance grows away from the corner along a straight stretch).
      const at = (t: number): Vec2 => stepAt(step, fromEnd ? 1 - t : t).point;
      if (dist(at(0.5), corner) < side) return undefined;
      let lo = 0,
        hi = 0.5;
      for (let i = 0; i < 60; i++) {
        const m = 0.5 * (lo + hi);
        if (dist(at(m), corner) < side) lo = m;
        else hi = m;
      }
      const t = 0.5 * (lo + hi);
      const foot = at(t);
      for (const f of [0.25, 0.5, 0.75]) {
        const q = at(t * f);
        const d = sub(foot, corner);
        const off = Math.abs(d[0] * (q[1] - corner[1]) - d[1] * (q[0] - corner[0])) / Math.hypot(d[0], d[1]);
        if (off > STRAIGHT_FRACTION * T) return undefined;
      }
      return { point: foot, u: stepAt(step, fromEnd ? 1 - t : t).u };
    };
    const fa = footOn(a, true);
    const fb = footOn(b, false);
    return fa && fb ? { footA: fa.point, footB: fb.point, uA: fa.u, uB: fb.u } : undefined;
  }

  /**
   * Drops the samples of run a's end (past `p` along t1) and of run b's start (before `p`
   * along t2) that the layers' end point p makes fall outside the domain less the layers.
   */
  function cutBack(
    a: { points: Vec2[]; feet: WallFoot[] } | undefined,
    b: { points: Vec2[]; feet: WallFoot[] } | undefined,
    p: Vec2,
    t1: Vec2,
    t2: Vec2,
    corner: Vec2,
    layer: number,
    T: number,
  ): void {
    const past = (q: Vec2, t: Vec2, sign: number): boolean => sign * dot(sub(q, p), t) >= 0;
    while (a && a.points.length > 2 && past(a.points[a.points.length - 2]!, t1, 1)) {
      a.points.splice(a.points.length - 2, 1);
      a.feet.splice(a.feet.length - 2, 1);
    }
    while (b && b.points.length > 2 && past(b.points[1]!, t2, -1)) {
      b.points.splice(1, 1);
      b.feet.splice(1, 1);
    }
    if ((a && past(a.points[a.points.length - 2]!, t1, 1)) || (b && past(b.points[1]!, t2, -1)))
      throw new GeometryError(
        'syntax',
        `"boundaryLayers"[${layer}]: at the corner ${fmtPoint(corner)} the layers' thickness ${fmt(T)} is more than the curves beside it allow; fewer or thinner layers fit`,
      );
  }

  /**
   * A layer's end ray along the curve `side` (a line or polyline beside the wall, meeting
   * it at the wall's end `wallEnd` with its `end` or `start` there in running order): the
   * ray's outer point, where it is the layers' thickness from the wall's line, and its
   * height per unit length. The curve is trimmed there (a copy with the same id).
   */
  function endRay(
    side: LoopCurve,
    at: 'start' | 'end',
    wallEnd: { point: Vec2; tangent: Vec2 },
    domainOnLeft: boolean,
    layer: number,
    T: number,
  ): { point: Vec2; scale: number; corner: Vec2 } {
    const curve = geometry.curves[side.curve]!;
    const wallName = `"boundaryLayers"[${layer}]`;
    if (curve.type !== 'line' && curve.type !== 'polyline')
      throw new GeometryError(
        'syntax',
        `${wallName}: the layer ends at curve "${curve.id}" (${curve.type}); a layer can end only at a line or a polyline`,
      );
    const raw = trimmed.get(curve.id) ?? structuredClone(rawById.get(curve.id)!);
    trimmed.set(curve.id, raw);
    const pts = raw['points'] as [number, number][];
    // The raw point at the wall's end: the curve's running end (`at`) there, flipped if it runs backwards.
    const atRawStart = (at === 'start') !== side.reversed;
    const corner = wallEnd.point;
    const k0 = atRawStart ? 0 : pts.length - 1;
    const k1 = atRawStart ? 1 : pts.length - 2;
    const along = sub(pts[k1]!, pts[k0]!);
    const segment = Math.hypot(along[0], along[1]);
    const dir: Vec2 = [along[0] / segment, along[1] / segment];
    // The domain's angle at the corner between the wall and the side.
    const t = at === 'end' ? wallEnd.tangent : scale(wallEnd.tangent, -1);
    const ccw = (u: Vec2, v: Vec2): number => {
      const a = turnAngle(u, v);
      return a < 0 ? a + 2 * Math.PI : a;
    };
    const angle = at === 'end' ? (domainOnLeft ? ccw(t, dir) : ccw(dir, t)) : domainOnLeft ? ccw(dir, t) : ccw(t, dir);
    if (angle < END_ANGLE_MIN || angle > Math.PI - END_ANGLE_MIN)
      throw new GeometryError(
        'syntax',
        `${wallName}: the layer ends at curve "${curve.id}", which meets the wall at ${fmtPoint(corner)} at ${fmt((angle * 180) / Math.PI)} degrees; a layer can end only where a curve meets the wall at ${fmt((END_ANGLE_MIN * 180) / Math.PI)} to ${fmt(180 - (END_ANGLE_MIN * 180) / Math.PI)} degrees`,
      );
    const length = T / Math.sin(angle);
    if (length >= segment)
      throw new GeometryError(
        'syntax',
        `${wallName}: the layers' thickness ${fmt(T)} runs ${fmt(length)} along curve "${curve.id}" from ${fmtPoint(corner)}, more than its straight segment there (${fmt(segment)}); fewer or thinner layers fit`,
      );
    const point = add(corner, scale(dir, length));
    pts[k0] = [point[0], point[1]];
    if (typeof raw['segments'] === 'number') {
      const left = raw['segments'] - layers[layer]!.layers;
      if (left < 1)
        throw new GeometryError(
          'syntax',
          `${wallName}: curve "${curve.id}" has "segments" ${raw['segments']}, fewer than the layers that run along it`,
        );
      raw['segments'] = left;
    }
    return { point, scale: Math.sin(angle), corner };
  }

  // The input less the walls, with the offset loops in their places.
  const walls = new Set([...layerOfCurve.keys()].map((c) => geometry.curves[c]!.id));
  const offsetsOf = (wallId: string): string[] =>
    [...curves.values()].filter((c) => c.kind === 'run' && geometry.curves[c.wallCurve]!.id === wallId).map((c) => c.id);
  const input: Record<string, unknown> = { ...(root as Record<string, unknown>) };
  delete input['boundaryLayers'];
  input['curves'] = [
    ...inputCurves
      .filter((c) => !walls.has(String((c as { id?: unknown }).id)))
      .map((c) => trimmed.get(String((c as { id?: unknown }).id)) ?? c),
    ...rawCurves,
  ];
  input['domains'] = geometry.domains.map((d) => {
    const rawDomain = ((root as { domains?: unknown[] }).domains?.[d.index] ?? {}) as Record<string, unknown>;
    const rawLoops = (rawDomain['loops'] as unknown[] | undefined) ?? [];
    return { ...rawDomain, loops: rawLoops.map((l, li) => loopIds.get(`${d.index}/${li}`) ?? l) };
  });
  const sizeField = (root as { sizeField?: { curves?: unknown[] } }).sizeField;
  if (sizeField && Array.isArray(sizeField.curves))
    input['sizeField'] = { ...sizeField, curves: sizeField.curves.flatMap((id) => (walls.has(String(id)) ? offsetsOf(String(id)) : [id])) };
  return { input, curves, thickness, fanChords, cornerBlocks };
}
