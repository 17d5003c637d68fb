// Shared invariant checks of a Triangulation, for the triangulation tests.
import { expect } from 'vitest';
import type { Geometry } from '../../web/lib/geometry/types.js';
import type { Triangulation } from '../../web/lib/triangulation/types.js';

export interface CheckOptions {
  h: number;
  /** exact area per domain; when absent, from the loops' signed areas */
  areas?: number[];
  /** relative area tolerance on top of the chord (sampling) error bound */
  areaRelTol?: number;
  uniform: boolean;
  maxTurnDeg?: number;
  /** min angle required away from sharp corners */
  minAngleDeg?: number;
}

export function domainAreasFromLoops(g: Geometry): number[] {
  return g.domains.map((d) => {
    let a = 0;
    d.loops.forEach((l, i) => (a += i === 0 ? Math.abs(l.signedArea) : -Math.abs(l.signedArea)));
    return a;
  });
}

function angleBetweenLines(ax: number, ay: number, bx: number, by: number): number {
  // angle in [0, 90] degrees between two directions, sign ignored
  const c = Math.abs(ax * bx + ay * by) / (Math.hypot(ax, ay) * Math.hypot(bx, by));
  return (Math.acos(Math.min(1, c)) * 180) / Math.PI;
}

export function checkTriangulation(tr: Triangulation, g: Geometry, o: CheckOptions): void {
  const { positions: P, triangles: T, triangleDomain: D } = tr;
  const nv = P.length / 2;
  const nt = T.length / 3;
  const maxTurn = o.maxTurnDeg ?? 20;
  expect(nt).toBeGreaterThan(0);
  expect(tr.quality.vertices).toBe(nv);
  expect(tr.quality.triangles).toBe(nt);
  expect(D.length).toBe(nt);
  for (let i = 0; i < P.length; i++) expect(Number.isFinite(P[i]!)).toBe(true);

  // CCW with positive area, domain tags in range, area per domain
  const areas = new Float64Array(g.domains.length);
  let badOrient = 0;
  const used = new Uint8Array(nv);
  for (let t = 0; t < nt; t++) {
    const a = T[3 * t]!,
      b = T[3 * t + 1]!,
      c = T[3 * t + 2]!;
    used[a] = used[b] = used[c] = 1;
    const ar =
      0.5 * ((P[2 * b]! - P[2 * a]!) * (P[2 * c + 1]! - P[2 * a + 1]!) - (P[2 * b + 1]! - P[2 * a + 1]!) * (P[2 * c]! - P[2 * a]!));
    if (!(ar > 0)) badOrient++;
    const d = D[t]!;
    expect(d >= 0 && d < g.domains.length).toBe(true);
    areas[d]! += ar;
  }
  expect(badOrient).toBe(0);
  for (let i = 0; i < nv; i++) expect(used[i]).toBe(1);

  // edges: every chord an edge, every open edge constrained, domain changes only across constraints
  const key = (a: number, b: number): number => (a < b ? a * nv + b : b * nv + a);
  const edges = new Map<number, number[]>(); // -> triangle ids
  for (let t = 0; t < nt; t++) {
    for (let k = 0; k < 3; k++) {
      const kk = key(T[3 * t + k]!, T[3 * t + ((k + 1) % 3)]!);
      const l = edges.get(kk);
      if (l) l.push(t);
      else edges.set(kk, [t]);
    }
  }
  const E = tr.constrainedEdges;
  const EC = tr.constrainedEdgeCurve;
  const ne = E.length / 2;
  expect(EC.length).toBe(ne);
  expect(tr.quality.constrainedEdges).toBe(ne);
  const consd = new Map<number, number>();
  const uses = new Int32Array(g.curves.length);
  for (const d of g.domains) for (const l of d.loops) for (const lc of l.curves) uses[lc.curve]!++;
  let missing = 0;
  let interfaceBad = 0;
  for (let i = 0; i < ne; i++) {
    const kk = key(E[2 * i]!, E[2 * i + 1]!);
    consd.set(kk, EC[i]!);
    const tris = edges.get(kk);
    if (!tris) {
      missing++;
      continue;
    }
    expect(EC[i]! >= 0 && EC[i]! < g.curves.length).toBe(true);
    if (uses[EC[i]!] === 2) {
      // interface: the same edge (same point ids) seen by a triangle of each domain
      if (tris.length !== 2 || D[tris[0]!] === D[tris[1]!]) interfaceBad++;
    } else if (tris.length !== 1) interfaceBad++;
  }
  expect(missing).toBe(0);
  expect(interfaceBad).toBe(0);
  let openUntagged = 0;
  for (const [kk, tris] of edges) {
    expect(tris.length).toBeLessThanOrEqual(2);
    if (tris.length === 1 && !consd.has(kk)) openUntagged++;
    if (tris.length === 2 && D[tris[0]!] !== D[tris[1]!] && !consd.has(kk)) openUntagged++;
  }
  expect(openUntagged).toBe(0);

  // obtuse angles opposite constrained edges, min angle, edge lengths
  let obtuse = 0;
  let minAngle = 180;
  let minLen = Infinity;
  let maxLen = 0;
  for (let t = 0; t < nt; t++) {
    for (let k = 0; k < 3; k++) {
      const a = T[3 * t + k]!,
        b = T[3 * t + ((k + 1) % 3)]!,
        c = T[3 * t + ((k + 2) % 3)]!;
      const ux = P[2 * a]! - P[2 * c]!,
        uy = P[2 * a + 1]! - P[2 * c + 1]!;
      const wx = P[2 * b]! - P[2 * c]!,
        wy = P[2 * b + 1]! - P[2 * c + 1]!;
      const ang = (Math.abs(Math.atan2(ux * wy - uy * wx, ux * wx + uy * wy)) * 180) / Math.PI;
      if (consd.has(key(a, b)) && ang > 90 + 1e-6) obtuse++;
      minAngle = Math.min(minAngle, ang);
      const l = Math.hypot(P[2 * b]! - P[2 * a]!, P[2 * b + 1]! - P[2 * a + 1]!);
      minLen = Math.min(minLen, l);
      maxLen = Math.max(maxLen, l);
    }
  }
  expect(obtuse).toBe(0);
  expect(tr.quality.obtuseOppositeConstrained).toBe(0);
  expect(Math.abs(minAngle - tr.quality.minAngleDeg)).toBeLessThan(1e-6);
  if (o.minAngleDeg !== undefined) expect(minAngle).toBeGreaterThanOrEqual(o.minAngleDeg);
  expect(maxLen / o.h).toBeLessThanOrEqual(2);
  if (o.uniform) expect(minLen / o.h).toBeGreaterThanOrEqual(0.5);
  expect(Math.abs(maxLen / o.h - tr.quality.maxEdgeOverH)).toBeLessThan(1e-6);

  // tangents: unit, per (vertex, curve, piece); turn between consecutive samples <= maxTurn
  const tv = tr.tangentVertex,
    tc = tr.tangentCurve,
    tp = tr.tangentPiece,
    td = tr.tangentDirection;
  expect(tc.length).toBe(tv.length);
  expect(tp.length).toBe(tv.length);
  expect(td.length).toBe(2 * tv.length);
  const tan = new Map<string, [number, number]>();
  const perVertex = new Map<number, number>();
  for (let i = 0; i < tv.length; i++) {
    expect(Math.abs(Math.hypot(td[2 * i]!, td[2 * i + 1]!) - 1)).toBeLessThan(1e-9);
    tan.set(`${tv[i]}:${tc[i]}:${tp[i]}`, [td[2 * i]!, td[2 * i + 1]!]);
    perVertex.set(tv[i]!, (perVertex.get(tv[i]!) ?? 0) + 1);
  }
  let worstTurn = 0;
  let worstChordTangent = 0;
  for (let i = 0; i < ne; i++) {
    const a = E[2 * i]!,
      b = E[2 * i + 1]!,
      c = EC[i]!;
    let found = false;
    for (let p = 0; p < g.curves[c]!.pieces.length; p++) {
      const ta = tan.get(`${a}:${c}:${p}`);
      const tb = tan.get(`${b}:${c}:${p}`);
      if (!ta || !tb) continue;
      found = true;
      worstTurn = Math.max(worstTurn, angleBetweenLines(ta[0], ta[1], tb[0], tb[1]));
      const cx = P[2 * b]! - P[2 * a]!,
        cy = P[2 * b + 1]! - P[2 * a + 1]!;
      worstChordTangent = Math.max(worstChordTangent, angleBetweenLines(ta[0], ta[1], cx, cy), angleBetweenLines(tb[0], tb[1], cx, cy));
    }
    expect(found).toBe(true);
  }
  expect(worstTurn).toBeLessThanOrEqual(maxTurn + 1e-9);
  expect(worstChordTangent).toBeLessThanOrEqual(maxTurn + 1e-6);
  // every boundary vertex has a tangent; every geometry vertex is a corner vertex with >= 2 entries
  // (one for a closed one-piece curve's start)
  const corners = new Set(tr.cornerVertices);
  for (const v of g.vertices) {
    let hit = -1;
    for (const cv of corners) {
      if (Math.hypot(P[2 * cv]! - v.point[0], P[2 * cv + 1]! - v.point[1]) <= 1e-12 * g.diagonal) hit = cv;
    }
    expect(hit).toBeGreaterThanOrEqual(0);
    const single = v.curves.length === 1 && g.curves[v.curves[0]!]!.closed && g.curves[v.curves[0]!]!.pieces.length === 1;
    expect(perVertex.get(hit) ?? 0).toBeGreaterThanOrEqual(single ? 1 : 2);
  }
  for (let i = 0; i < ne; i++) {
    expect(perVertex.has(E[2 * i]!)).toBe(true);
    expect(perVertex.has(E[2 * i + 1]!)).toBe(true);
  }

  // area per domain: the chords cut off at most ~ L^2 * turn / 12 per chord
  const exact = o.areas ?? domainAreasFromLoops(g);
  const chordErr = new Float64Array(g.domains.length);
  const curveDomains: number[][] = g.curves.map(() => []);
  for (const d of g.domains) for (const l of d.loops) for (const lc of l.curves) curveDomains[lc.curve]!.push(d.index);
  for (let i = 0; i < ne; i++) {
    const a = E[2 * i]!,
      b = E[2 * i + 1]!,
      c = EC[i]!;
    const L2 = (P[2 * b]! - P[2 * a]!) ** 2 + (P[2 * b + 1]! - P[2 * a + 1]!) ** 2;
    let turn = 0;
    for (let p = 0; p < g.curves[c]!.pieces.length; p++) {
      const ta = tan.get(`${a}:${c}:${p}`);
      const tb = tan.get(`${b}:${c}:${p}`);
      if (ta && tb) turn = Math.max(turn, (angleBetweenLines(ta[0], ta[1], tb[0], tb[1]) * Math.PI) / 180);
    }
    for (const d of curveDomains[c]!) chordErr[d]! += (L2 * turn) / 12;
  }
  const total = exact.reduce((s, x) => s + x, 0);
  for (let d = 0; d < g.domains.length; d++) {
    const tol = 2 * chordErr[d]! + (o.areaRelTol ?? 1e-9) * total;
    expect(Math.abs(areas[d]! - exact[d]!)).toBeLessThanOrEqual(tol);
    expect(Math.abs(areas[d]! - exact[d]!)).toBeLessThanOrEqual(1e-2 * exact[d]!);
  }
}
