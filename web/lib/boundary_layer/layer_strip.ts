// Boundary layers, step 3: the strip of quads between each wall and its offset, filled
// in after the method has meshed the domain less the layers (offset_loops.ts). Every
// mesh vertex on an offset curve is the outer end of a ray: its foot on the wall (the
// wall point its offset polyline chord interpolates, evaluated on the exact curve) is
// the ray's wall vertex, and the layers' vertices sit on the segment between at
// heights firstHeight x (1 + g + ... + g^(k-1)), scaled so that the last is the outer
// vertex. Neighbouring rays make the strip's quads, so the strip shares the outer mesh's
// vertices on the offset and is conforming with it by construction.
//
// At a fanned corner every ray starts at the corner: the first layer there would be
// triangles, so each two neighbouring gaps make one quad with the corner as a vertex
// (the fan has an even number of chords); from the second layer on the quads are whole.
//
// At a corner block (offset_loops.ts CornerBlock) the two strips' end rays start at the
// block's feet on the walls, not at the corner, and the block between them is an n x n
// grid at the layers' heights along both walls.
//
// The strips are structured grids too (`LayerStrip.grids`, for Plot3D output): each
// offset run one grid, i along the wall and j from the wall outwards; each fan one grid
// of its whole layers (j from its first layer's ring) and one 1 x 1 grid per quad of
// its first layer (two gaps wide, the corner a vertex: no i x j grid holds those); each
// corner block one n x n grid.

import type { QuadMeshData } from '../quad_mesh.js';
import type { BoundaryLayerReport } from '../report.js';
import type { BoundaryLayer, Geometry, Vec2 } from '../geometry/types.js';
import { InternalError } from '../errors.js';
import { add, cross, dist, dot, fmtPoint, lerp, norm, scale, sub } from '../geometry/vec.js';
import type { StructuredGrid } from '../io/plot3d.js';
import type { FanChord, OffsetCurve, OffsetPlan, OffsetRun } from './offset_loops.js';

/** What one boundary layer achieved, over its rays: the report's figures (report.ts BoundaryLayerReport). */
export type LayerStripFigures = Omit<BoundaryLayerReport, 'curves' | 'firstHeight' | 'growth' | 'layers' | 'thickness'>;

export interface LayerStrip {
  mesh: QuadMeshData;
  /** Per vertex: its curve in the input geometry, -1 off curves and at corners of several (as CoreQuadMesh.vertexCurve). */
  vertexCurve: Int32Array;
  /** Per boundary layer. */
  figures: LayerStripFigures[];
  /** Mesh edges that must bound exactly one quad (the conformity check's boundary). */
  boundaryEdges: Uint32Array;
  /** The strips as structured grids, counter-clockwise (their block: quadBlock of their quads). */
  grids: StructuredGrid[];
}

/** The chain of vertices of edges a -> b that follow each other (from the one no edge ends at; a cycle from its first edge, its first vertex again at the end). */
function chainEdges(edges: readonly (readonly [number, number])[]): number[] {
  const next = new Map<number, number>();
  const ends = new Set<number>();
  for (const [a, b] of edges) {
    next.set(a, b);
    ends.add(b);
  }
  let start = edges[0]![0];
  for (const [a] of edges)
    if (!ends.has(a)) {
      start = a;
      break;
    }
  const chain = [start];
  for (let v = next.get(start); v !== undefined && chain.length <= edges.length; v = next.get(v)) chain.push(v);
  return chain;
}

/** The layer heights' cumulative fractions of the thickness: 0, s_1 / T, ..., 1. */
function layerFractions(b: BoundaryLayer): number[] {
  const out = [0];
  let s = 0;
  let h = b.firstHeight;
  for (let k = 0; k < b.layers; k++) {
    s += h;
    out.push(s);
    h *= b.growth;
  }
  return out.map((x) => x / s);
}

/** The foot on the wall of a point on a run's polyline; at a corner of the wall (the polyline's end there) the ray's height per unit length. */
function footOnRun(
  run: OffsetRun,
  x: Vec2,
): { point: Vec2; tangent: Vec2; corner: number | undefined; along: number | undefined; block: number | undefined } {
  let best = 0;
  let bestT = 0;
  let bestD = Infinity;
  for (let j = 0; j + 1 < run.points.length; j++) {
    const a = run.points[j]!;
    const b = run.points[j + 1]!;
    const ab = sub(b, a);
    const l2 = dot(ab, ab);
    const t = l2 > 0 ? Math.min(1, Math.max(0, dot(sub(x, a), ab) / l2)) : 0;
    const d = dist(x, lerp(a, b, t));
    if (d < bestD) {
      bestD = d;
      best = j;
      bestT = t;
    }
  }
  const fa = run.feet[best]!;
  const fb = run.feet[best + 1]!;
  const e = fa.piece.evaluate(fa.u + (fb.u - fa.u) * bestT);
  const last = run.points.length - 2;
  const atStart = best === 0 && bestT < 1e-9;
  const atEnd = best === last && bestT > 1 - 1e-9;
  const corner = atStart ? run.cornerAtStart : atEnd ? run.cornerAtEnd : undefined;
  const along = atStart ? run.alongAtStart : atEnd ? run.alongAtEnd : undefined;
  const block = atStart ? run.blockAtStart : atEnd ? run.blockAtEnd : undefined;
  return { point: e.point, tangent: e.tangent, corner, along, block };
}

/**
 * Adds the strips to `outer` (the mesh of the domain less the layers, whose curves are
 * `reduced`'s). Curve tags of the result are indices into `original`.
 */
export function fillLayerStrips(
  outer: QuadMeshData,
  outerVertexCurve: Int32Array,
  reduced: Geometry,
  original: Geometry,
  plan: OffsetPlan,
): LayerStrip {
  const layers = original.boundaryLayers ?? [];
  const fractions = layers.map(layerFractions);
  const originalIndex = new Map(original.curves.map((c) => [c.id, c.index] as const));
  const offsetOf = (curve: number): OffsetCurve | undefined => plan.curves.get(reduced.curves[curve]!.id);
  const px = (v: number): Vec2 => [outer.positions[2 * v]!, outer.positions[2 * v + 1]!];

  // Directed edges of the outer quads: which way round each strip edge is seen from outside.
  const directed = new Map<string, number>();
  const nq = outer.quads.length / 4;
  for (let q = 0; q < nq; q++)
    for (let k = 0; k < 4; k++) directed.set(`${outer.quads[4 * q + k]},${outer.quads[4 * q + ((k + 1) % 4)]}`, q);

  // Strip edges and kept curve edges.
  const stripEdges: { a: number; b: number; curve: OffsetCurve }[] = [];
  const curveEdges: number[] = [];
  const curveEdgeCurve: number[] = [];
  for (let e = 0; e < outer.curveEdgeCurve.length; e++) {
    const c = outer.curveEdgeCurve[e]!;
    const a = outer.curveEdges[2 * e]!;
    const b = outer.curveEdges[2 * e + 1]!;
    const off = offsetOf(c);
    if (off) stripEdges.push({ a, b, curve: off });
    else {
      curveEdges.push(a, b);
      curveEdgeCurve.push(originalIndex.get(reduced.curves[c]!.id) ?? -1);
    }
  }

  // Each outer vertex's ray: its foot, the wall tangent there (none at a fan corner), its layer.
  interface Ray {
    foot: Vec2;
    /** The wall's tangent at the foot; undefined at a corner of the wall. */
    tangent: Vec2 | undefined;
    /** Height over the wall per unit length of the ray (1 but on a mitre's bisector and an end ray). */
    heightScale: number;
    /** The curve (input index) an end ray runs along, where the layer ends at it. */
    along: number | undefined;
    layer: number;
    fan: number;
    wall: number; // index of its wall vertex in the result
    inner: number[]; // result indices of its layer vertices 1 .. n-1
    outer: number; // its outer vertex (an outer mesh vertex on the offset)
  }
  const rays = new Map<number, Ray>();
  // At a corner block's far corner each of the two strips has its own ray (from its
  // foot of the block), by block and side (0: the run before the corner, 1: after).
  const blockRays = new Map<string, Ray>();
  const fanCorner = new Map<number, FanChord>();
  for (const s of stripEdges)
    if (s.curve.kind === 'fan') {
      fanCorner.set(s.a, s.curve);
      fanCorner.set(s.b, s.curve);
    }
  const positions: number[] = Array.from(outer.positions);
  const addVertex = (p: Vec2): number => {
    positions.push(p[0], p[1]);
    return positions.length / 2 - 1;
  };
  const fanWall = new Map<number, number>();
  const newRay = (v: number, layer: number, foot: Vec2, wall: number, more: Partial<Ray> = {}): Ray => {
    const fr = fractions[layer]!;
    const inner: number[] = [];
    for (let k = 1; k + 1 < fr.length; k++) inner.push(addVertex(lerp(foot, px(v), fr[k]!)));
    return { foot, tangent: undefined, heightScale: 1, along: undefined, layer, fan: -1, wall, inner, outer: v, ...more };
  };
  const rayOf = (v: number, curve: OffsetCurve): Ray => {
    const known = rays.get(v);
    if (known) return known;
    if (curve.kind === 'fan') {
      const wall = fanWall.get(curve.fan) ?? addVertex(curve.corner);
      fanWall.set(curve.fan, wall);
      const ray = newRay(v, curve.layer, curve.corner, wall, { fan: curve.fan });
      rays.set(v, ray);
      return ray;
    }
    const chord = fanCorner.get(v);
    if (chord) return rayOf(v, chord); // a fan's end ray: the fan's, from its corner
    const f = footOnRun(curve, px(v));
    const more: Partial<Ray> = { tangent: f.corner === undefined ? f.tangent : undefined, heightScale: f.corner ?? 1, along: f.along };
    if (f.block !== undefined) {
      const key = `${f.block}:${plan.cornerBlocks[f.block]!.runA === curve.id ? 0 : 1}`;
      const ray = blockRays.get(key) ?? newRay(v, curve.layer, f.point, addVertex(f.point), more);
      blockRays.set(key, ray);
      return ray;
    }
    const ray = newRay(v, curve.layer, f.point, addVertex(f.point), more);
    rays.set(v, ray);
    return ray;
  };
  // The result index of ray v's vertex at layer k (0 = wall, n = the outer vertex).
  const at = (v: number, ray: Ray, k: number): number => (k === 0 ? ray.wall : k === ray.inner.length + 1 ? v : ray.inner[k - 1]!);

  const quads: number[] = Array.from(outer.quads);
  const quadDomain: number[] = Array.from(outer.quadDomain);
  let nextBlock = 0;
  for (const b of outer.quadBlock) nextBlock = Math.max(nextBlock, b + 1);
  const quadBlock: number[] = Array.from(outer.quadBlock);
  const stripQuads = new Array<number>(layers.length).fill(0);
  const pushQuad = (v: readonly number[], domain: number, layer: number): void => {
    quads.push(...v);
    quadDomain.push(domain);
    quadBlock.push(nextBlock + layer);
    stripQuads[layer]!++;
  };
  // Fans: their rays in order, to pair the first layer's gaps.
  const fanRays = new Map<number, { rays: number[]; domain: number }>();
  // Runs: their edges as the strip quads run them (wall side a -> b), for the grids.
  const runEdges = new Map<string, { edges: [number, number][]; domain: number; run: OffsetRun }>();
  for (const s of stripEdges) {
    // Seen from the outer quad as a -> b: the strip quad runs a -> b too on its outer side reversed.
    let a = s.a;
    let b = s.b;
    let q = directed.get(`${a},${b}`);
    if (q === undefined) {
      q = directed.get(`${b},${a}`)!;
      [a, b] = [b, a];
    }
    const domain = outer.quadDomain[q]!;
    const ra = rayOf(a, s.curve);
    const rb = rayOf(b, s.curve);
    const n = ra.inner.length + 1;
    const collapsed = s.curve.kind === 'fan';
    for (let k = collapsed ? 1 : 0; k < n; k++)
      pushQuad([at(a, ra, k), at(b, rb, k), at(b, rb, k + 1), at(a, ra, k + 1)], domain, s.curve.layer);
    if (s.curve.kind === 'fan') {
      const f = fanRays.get(s.curve.fan) ?? { rays: new Array<number>(plan.fanChords[s.curve.fan]! + 1).fill(-1), domain };
      // Which end of the chord is its first ray.
      const first = dist(px(s.a), s.curve.points[0]) <= dist(px(s.b), s.curve.points[0]) ? s.a : s.b;
      f.rays[s.curve.index] = first;
      f.rays[s.curve.index + 1] = first === s.a ? s.b : s.a;
      fanRays.set(s.curve.fan, f);
    }
    if (!collapsed) {
      const r = runEdges.get(s.curve.id) ?? { edges: [], domain, run: s.curve as OffsetRun };
      r.edges.push([a, b]);
      runEdges.set(s.curve.id, r);
      curveEdges.push(ra.wall, rb.wall);
      curveEdgeCurve.push((s.curve as OffsetRun).wallCurve);
    }
  }
  // Where a layer ends at a curve, its end ray's edges are on that curve.
  for (const [v, ray] of rays) {
    if (ray.along === undefined) continue;
    const chain = [ray.wall, ...ray.inner, v];
    for (let k = 0; k + 1 < chain.length; k++) {
      curveEdges.push(chain[k]!, chain[k + 1]!);
      curveEdgeCurve.push(ray.along);
    }
  }
  const grids: StructuredGrid[] = [];
  const gridOf = (block: number, domain: number, M: number, N: number, node: (i: number, j: number) => number): StructuredGrid => {
    const nodes = new Uint32Array((M + 1) * (N + 1));
    for (let j = 0; j <= N; j++) for (let i = 0; i <= M; i++) nodes[j * (M + 1) + i] = node(i, j);
    return { block, domain, M, N, nodes };
  };
  for (const [, r] of runEdges) {
    const chain = chainEdges(r.edges);
    const n = fractions[r.run.layer]!.length - 1;
    grids.push(gridOf(nextBlock + r.run.layer, r.domain, chain.length - 1, n, (i, j) => at(chain[i]!, rayOf(chain[i]!, r.run), j)));
  }
  for (const [, f] of fanRays) {
    const first = rays.get(f.rays[0]!)!;
    const layer = first.layer;
    const l1 = (v: number): number => at(v, rays.get(v)!, 1);
    for (let i = 0; i + 2 < f.rays.length; i += 2) {
      const v = [first.wall, l1(f.rays[i]!), l1(f.rays[i + 1]!), l1(f.rays[i + 2]!)];
      const p = v.map((k) => [positions[2 * k]!, positions[2 * k + 1]!] as Vec2);
      const area = cross(sub(p[2]!, p[0]!), sub(p[3]!, p[1]!));
      const quad = area >= 0 ? v : [v[0]!, v[3]!, v[2]!, v[1]!];
      pushQuad(quad, f.domain, layer);
      grids.push(gridOf(nextBlock + layer, f.domain, 1, 1, (a, b) => quad[b === 0 ? a : 3 - a]!));
    }
    // Its whole layers, rays in the order that makes them counter-clockwise.
    const n = first.inner.length + 1;
    if (n < 2) continue;
    const p = (v: number, k: number): Vec2 => {
      const w = at(v, rays.get(v)!, k);
      return [positions[2 * w]!, positions[2 * w + 1]!];
    };
    const r0 = f.rays[0]!,
      r1 = f.rays[1]!;
    const ccw = cross(sub(p(r1, 1), p(r0, 1)), sub(p(r0, 2), p(r0, 1))) > 0;
    const order = ccw ? f.rays : [...f.rays].reverse();
    grids.push(gridOf(nextBlock + layer, f.domain, order.length - 1, n - 1, (i, j) => at(order[i]!, rays.get(order[i]!)!, j + 1)));
  }

  // Corner blocks: node (i, j) = corner + f_i (footA - corner) + f_j (footB - corner)
  // with the layers' fractions f; the column i = n is the first strip's end ray, the
  // row j = n the second's, so the block shares their vertices.
  plan.cornerBlocks.forEach((b, index) => {
    const ra = blockRays.get(`${index}:0`);
    const rb = blockRays.get(`${index}:1`);
    if (!ra || !rb) throw new InternalError(`boundary layers: corner block ${index} at ${fmtPoint(b.corner)} has no strip on one side`);
    const fr = fractions[b.layer]!;
    const n = fr.length - 1;
    const da = sub(b.footA, b.corner);
    const db = sub(b.footB, b.corner);
    const node: number[][] = [];
    for (let i = 0; i <= n; i++) {
      node.push([]);
      for (let j = 0; j <= n; j++)
        node[i]!.push(
          i === n
            ? at(ra.outer, ra, j)
            : j === n
              ? at(rb.outer, rb, i)
              : addVertex(add(b.corner, add(scale(da, fr[i]!), scale(db, fr[j]!)))),
        );
    }
    for (let i = 0; i < n; i++) {
      curveEdges.push(node[i]![0]!, node[i + 1]![0]!);
      curveEdgeCurve.push(b.wallA);
      curveEdges.push(node[0]![i]!, node[0]![i + 1]!);
      curveEdgeCurve.push(b.wallB);
    }
    // Counter-clockwise with i along footA's side when da x db > 0, else transposed.
    const ccw = cross(da, db) > 0;
    const g = (i: number, j: number): number => (ccw ? node[i]![j]! : node[j]![i]!);
    const domain = runEdges.get(b.runA)?.domain ?? 0;
    for (let j = 0; j < n; j++) for (let i = 0; i < n; i++) pushQuad([g(i, j), g(i + 1, j), g(i + 1, j + 1), g(i, j + 1)], domain, b.layer);
    grids.push(gridOf(nextBlock + b.layer, domain, n, n, g));
  });

  // Figures per layer.
  const figures: LayerStripFigures[] = layers.map(() => ({
    firstHeightAchieved: { min: Infinity, max: 0 },
    growthMax: 0,
    orthogonalityMaxDeg: 0,
    outerRatioMax: 0,
    rays: 0,
    cornerRays: 0,
    fans: 0,
    cornerBlocks: 0,
    quads: 0,
  }));
  for (const b of plan.cornerBlocks) figures[b.layer]!.cornerBlocks++;
  const pos = (k: number): Vec2 => [positions[2 * k]!, positions[2 * k + 1]!];
  // The outer mesh's edge inward from each offset vertex (the longest edge of its quads that is not on the offset).
  const inwardEdge = new Map<number, number>();
  const onOffset = new Set([...rays.keys(), ...[...blockRays.values()].map((r) => r.outer)]);
  for (let q = 0; q < nq; q++)
    for (let k = 0; k < 4; k++) {
      const v = outer.quads[4 * q + k]!;
      const w = outer.quads[4 * q + ((k + 1) % 4)]!;
      if (onOffset.has(v) !== onOffset.has(w)) {
        const o = onOffset.has(v) ? v : w;
        inwardEdge.set(o, Math.max(inwardEdge.get(o) ?? 0, dist(px(v), px(w))));
      }
    }
  for (const ray of [...rays.values(), ...blockRays.values()]) {
    const v = ray.outer;
    const f = figures[ray.layer]!;
    f.rays++;
    const chain = [ray.wall, ...ray.inner, v].map(pos);
    const heights = chain.slice(1).map((p, k) => dist(p, chain[k]!));
    // The first layer's height over the wall: on a mitre's bisector the first vertex is
    // that far from both sides' lines, a cos(half the turn) of the ray's first edge.
    const first = heights[0]! * ray.heightScale;
    f.firstHeightAchieved.min = Math.min(f.firstHeightAchieved.min, first);
    f.firstHeightAchieved.max = Math.max(f.firstHeightAchieved.max, first);
    if (!ray.tangent) f.cornerRays++;
    for (let k = 1; k < heights.length; k++) f.growthMax = Math.max(f.growthMax, heights[k]! / heights[k - 1]!);
    const last = heights[heights.length - 1]!;
    const inward = inwardEdge.get(v);
    if (inward !== undefined) f.outerRatioMax = Math.max(f.outerRatioMax, inward / last);
    if (ray.tangent) {
      const r = sub(chain[1]!, chain[0]!);
      const sin = Math.abs(cross(ray.tangent, r)) / (norm(ray.tangent) * norm(r));
      f.orthogonalityMaxDeg = Math.max(f.orthogonalityMaxDeg, (Math.acos(Math.min(1, sin)) * 180) / Math.PI);
    }
  }
  for (const [, fr] of fanRays) figures[rays.get(fr.rays[0]!)!.layer]!.fans++;
  figures.forEach((f, i) => (f.quads = stripQuads[i]!));

  const mesh: QuadMeshData = {
    positions: Float64Array.from(positions),
    quads: Uint32Array.from(quads),
    quadDomain: Int32Array.from(quadDomain),
    quadBlock: Int32Array.from(quadBlock),
    scaledJacobian: new Float64Array(quads.length / 4), // filled by the caller's measurement
    curveEdges: Uint32Array.from(curveEdges),
    curveEdgeCurve: Int32Array.from(curveEdgeCurve),
  };
  // Curve tags of the vertices: the outer mesh's mapped to the input's curves (its
  // vertices on the offsets are inside the domain now), the walls' from their edges.
  const vertexCurve = new Int32Array(positions.length / 2).fill(-1);
  outerVertexCurve.forEach((c, v) => {
    if (c >= 0 && !offsetOf(c)) vertexCurve[v] = originalIndex.get(reduced.curves[c]!.id) ?? -1;
  });
  for (let e = 0; e < curveEdgeCurve.length; e++)
    for (const v of [curveEdges[2 * e]!, curveEdges[2 * e + 1]!]) {
      if (v < outerVertexCurve.length) continue;
      const c = curveEdgeCurve[e]!;
      vertexCurve[v] = vertexCurve[v] === -1 || vertexCurve[v] === c ? c : -1;
    }
  return { mesh, vertexCurve, figures, boundaryEdges: Uint32Array.from(curveEdges), grids };
}
