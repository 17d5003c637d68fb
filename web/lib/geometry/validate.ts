// Geometric validity of the chained loops: no crossings or touching (within a
// curve, a loop, between a hole and its outer boundary, between holes, between
// domains), every hole inside its outer loop and outside the other holes, and no
// domain inside another. Loops may share only the pinch vertices pinch.ts checked.
// Works on a dense sampling; the first fault found is thrown.

import { GeometryError, type LoopCurve, type Vec2 } from './types.js';
import type { DensePoint, PieceImpl } from './piece.js';
import { findChordConflict, type Chord } from './chord_conflicts.js';
import { loopPolygon, pointInPolygon } from './dense_sampling.js';
import { fmtPoint } from './vec.js';

export interface ValidationCurve {
  readonly id: string;
  readonly startVertex: number;
  readonly endVertex: number;
  readonly pieces: readonly PieceImpl[];
}

export interface ValidationDomain {
  readonly id: string;
  readonly loops: readonly (readonly LoopCurve[])[];
}

export interface ValidationInput {
  readonly curves: readonly ValidationCurve[];
  /** Dense points of every curve, start to end. */
  readonly curvePoints: readonly (readonly Vec2[])[];
  /** The same points with where they lie on the exact curve. */
  readonly curveDense: readonly (readonly DensePoint[])[];
  readonly vertexPoints: readonly Vec2[];
  readonly domains: readonly ValidationDomain[];
  /** Closer than this is touching. */
  readonly eps: number;
  /** Vertices where loops of a domain may meet (pinch.ts checked that they only touch there). */
  readonly pinchVertices?: ReadonlySet<number>;
}

interface Use {
  readonly domain: number;
  readonly loop: number;
}

const loopName = (loop: number, domainId: string): string => `loop ${loop + 1} of domain "${domainId}"`;

function curveUses(input: ValidationInput): Use[][] {
  const uses: Use[][] = input.curves.map(() => []);
  input.domains.forEach((d, di) => d.loops.forEach((loop, li) => loop.forEach((lc) => uses[lc.curve]!.push({ domain: di, loop: li }))));
  return uses;
}

/** Chords of every curve some domain uses; curve ends carry their vertex id. */
function buildChords(input: ValidationInput, uses: readonly Use[][]): Chord[] {
  const chords: Chord[] = [];
  let nextId = input.vertexPoints.length;
  input.curves.forEach((c, ci) => {
    if (uses[ci]!.length === 0) return;
    const pts = input.curveDense[ci]!;
    const ids = pts.map((_, k) => (k === 0 ? c.startVertex : k === pts.length - 1 ? c.endVertex : nextId++));
    for (let k = 0; k + 1 < pts.length; k++) {
      const from = pts[k]!;
      const to = pts[k + 1]!;
      // A chord ending on the next leaf's start runs to the end of its own leaf.
      const u1 = to.leaf === from.leaf ? to.u : 1;
      chords.push({ a: from.p, b: to.p, ia: ids[k]!, ib: ids[k + 1]!, curve: ci, leaf: from.leaf, u0: from.u, u1 });
    }
  });
  return chords;
}

/** Name the fault two touching curves make, from the loops they belong to. */
function conflictError(input: ValidationInput, uses: readonly Use[][], a: number, b: number, near: Vec2): GeometryError {
  const ca = input.curves[a]!.id;
  const cb = input.curves[b]!.id;
  const where = `near ${fmtPoint(near)}`;
  if (a === b) {
    return new GeometryError('self-intersection', `curve "${ca}" crosses or touches itself ${where}`);
  }
  for (const ua of uses[a]!) {
    for (const ub of uses[b]!) {
      if (ua.domain !== ub.domain) continue;
      const dom = input.domains[ua.domain]!.id;
      if (ua.loop === ub.loop) {
        return new GeometryError(
          'self-intersection',
          `${loopName(ua.loop, dom)} intersects itself: curves "${ca}" and "${cb}" cross or touch ${where}`,
        );
      }
      if (ua.loop === 0 || ub.loop === 0) {
        const hole = Math.max(ua.loop, ub.loop);
        return new GeometryError(
          'hole-outside',
          `hole ${loopName(hole, dom)} touches or crosses its outer boundary: curves "${ca}" and "${cb}" ${where}`,
        );
      }
      return new GeometryError(
        'holes-overlap',
        `holes ${ua.loop + 1} and ${ub.loop + 1} of domain "${dom}" touch or overlap: curves "${ca}" and "${cb}" ${where}`,
      );
    }
  }
  const da = input.domains[uses[a]![0]!.domain]!.id;
  const db = input.domains[uses[b]![0]!.domain]!.id;
  return new GeometryError(
    'overlapping-domains',
    `domains "${da}" and "${db}" overlap: curves "${ca}" and "${cb}" cross or touch ${where}`,
  );
}

/** Vertices visited by a loop, in order (a closed curve visits only its start). */
function loopVertices(input: ValidationInput, loop: readonly LoopCurve[]): number[] {
  return loop.map((lc) => {
    const c = input.curves[lc.curve]!;
    return lc.reversed ? c.endVertex : c.startVertex;
  });
}

/** A loop may pass a vertex once; two loops of a domain may not share one, but at a pinch. */
function checkVertexTouching(input: ValidationInput): void {
  input.domains.forEach((d) => {
    const owner = new Map<number, number>();
    d.loops.forEach((loop, li) => {
      for (const v of loopVertices(input, loop)) {
        if (input.pinchVertices?.has(v)) continue;
        const prev = owner.get(v);
        const at = fmtPoint(input.vertexPoints[v]!);
        if (prev === li) {
          throw new GeometryError('self-intersection', `${loopName(li, d.id)} passes twice through ${at}`);
        }
        if (prev !== undefined) {
          if (prev === 0) {
            throw new GeometryError('hole-outside', `hole ${loopName(li, d.id)} touches its outer boundary at ${at}`);
          }
          throw new GeometryError('holes-overlap', `holes ${prev + 1} and ${li + 1} of domain "${d.id}" touch at ${at}`);
        }
        owner.set(v, li);
      }
    });
  });
}

/** A point on the curve away from its ends. */
function midPoint(input: ValidationInput, curve: number): Vec2 {
  const pts = input.curvePoints[curve]!;
  return pts[Math.floor(pts.length / 2)]!;
}

function checkHoles(input: ValidationInput, polygons: readonly (readonly Vec2[][])[]): void {
  input.domains.forEach((d, di) => {
    const polys = polygons[di]!;
    for (let h = 1; h < d.loops.length; h++) {
      const p = midPoint(input, d.loops[h]![0]!.curve);
      if (!pointInPolygon(p, polys[0]!)) {
        throw new GeometryError('hole-outside', `hole ${loopName(h, d.id)} lies outside the domain's outer boundary (loop 1)`);
      }
      for (let g = 1; g < h; g++) {
        const q = midPoint(input, d.loops[g]![0]!.curve);
        if (pointInPolygon(p, polys[g]!) || pointInPolygon(q, polys[h]!)) {
          throw new GeometryError('holes-overlap', `holes ${g + 1} and ${h + 1} of domain "${d.id}" overlap: one lies inside the other`);
        }
      }
    }
  });
}

function insideDomain(p: Vec2, polys: readonly Vec2[][]): boolean {
  if (!pointInPolygon(p, polys[0]!)) return false;
  for (let h = 1; h < polys.length; h++) if (pointInPolygon(p, polys[h]!)) return false;
  return true;
}

/** Domain a inside domain b: a point of a's outer boundary not shared with b lies in b. */
function checkDomainPair(input: ValidationInput, polygons: readonly (readonly Vec2[][])[], a: number, b: number): void {
  const da = input.domains[a]!;
  const db = input.domains[b]!;
  const inB = new Set<number>();
  for (const loop of db.loops) for (const lc of loop) inB.add(lc.curve);
  const outerA = da.loops[0]!;
  const own = outerA.filter((lc) => !inB.has(lc.curve));
  const overlap = (): GeometryError =>
    new GeometryError('overlapping-domains', `domains "${da.id}" and "${db.id}" overlap: "${da.id}" lies inside "${db.id}"`);
  if (own.length === 0) {
    const outerB = new Set(db.loops[0]!.map((lc) => lc.curve));
    if (outerA.every((lc) => outerB.has(lc.curve))) throw overlap();
    return;
  }
  for (const lc of own) if (insideDomain(midPoint(input, lc.curve), polygons[b]!)) throw overlap();
}

export function validateGeometry(input: ValidationInput): void {
  const uses = curveUses(input);
  checkVertexTouching(input);
  const conflict = findChordConflict(buildChords(input, uses), input.eps);
  if (conflict) throw conflictError(input, uses, conflict.curveA, conflict.curveB, conflict.near);
  const polygons = input.domains.map((d) => d.loops.map((loop) => loopPolygon(input.curvePoints, loop)));
  checkHoles(input, polygons);
  for (let a = 0; a < input.domains.length; a++) {
    for (let b = 0; b < input.domains.length; b++) if (a !== b) checkDomainPair(input, polygons, a, b);
  }
}
