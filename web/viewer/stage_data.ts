// What each layer draws, as flat 2D arrays computed from a MeshResult. The canvas
// layers (layers.ts) and the SVG export (demo/export_svg.ts) both draw from these,
// so the two pictures agree. The partition and quad stages are read by feature
// detection: MeshResult gets `layout` and `quads` when those stages land, and their
// layers appear then without further changes here.
import type { QuadMeshData } from '../lib/quad_mesh.js';
import type { Triangulation } from '../lib/triangulation/types.js';

/** Segments as x0, y0, x1, y1 per segment. */
export type Segments = Float64Array;

/** Every triangle edge once. */
export function triangleEdgeSegments(t: Triangulation): Segments {
  const seen = new Set<number>();
  const n = t.positions.length / 2;
  const out: number[] = [];
  const p = t.positions;
  for (let i = 0; i < t.triangles.length; i += 3)
    for (let k = 0; k < 3; ++k) {
      const a = t.triangles[i + k]!, b = t.triangles[i + ((k + 1) % 3)]!;
      const key = Math.min(a, b) * n + Math.max(a, b);
      if (seen.has(key)) continue;
      seen.add(key);
      out.push(p[2 * a]!, p[2 * a + 1]!, p[2 * b]!, p[2 * b + 1]!);
    }
  return Float64Array.from(out);
}

/** Boundary and interface edges of the triangulation. */
export function boundarySegments(t: Triangulation): Segments {
  const k = t.constrainedEdges.length / 2;
  const out = new Float64Array(4 * k);
  const p = t.positions;
  for (let i = 0; i < k; ++i) {
    const a = t.constrainedEdges[2 * i]!, b = t.constrainedEdges[2 * i + 1]!;
    out.set([p[2 * a]!, p[2 * a + 1]!, p[2 * b]!, p[2 * b + 1]!], 4 * i);
  }
  return out;
}

/**
 * Vertices to draw field glyphs at: one per cell of a grid with the given spacing
 * (the vertex nearest the cell centre), so glyphs do not overlap at any h.
 */
export function glyphVertices(positions: Float64Array, spacing: number): Uint32Array {
  const best = new Map<string, { v: number; d: number }>();
  for (let v = 0; v < positions.length / 2; ++v) {
    const x = positions[2 * v]! / spacing, y = positions[2 * v + 1]! / spacing;
    const i = Math.floor(x), j = Math.floor(y);
    const d = (x - i - 0.5) ** 2 + (y - j - 0.5) ** 2;
    const key = `${i},${j}`;
    const old = best.get(key);
    if (!old || d < old.d) best.set(key, { v, d });
  }
  return Uint32Array.from([...best.values()].map((b) => b.v).sort((a, b) => a - b));
}

/**
 * The crosses of the field (paper section 2.1): u = (cos 4t, sin 4t) stands for the
 * four directions t + k pi/2. Each cross is two segments through the vertex.
 */
export function crossSegments(positions: Float64Array, field: Float64Array, vertices: Uint32Array, armLength: number): Segments {
  const out = new Float64Array(8 * vertices.length);
  vertices.forEach((v, i) => {
    const x = positions[2 * v]!, y = positions[2 * v + 1]!;
    const theta = Math.atan2(field[2 * v + 1]!, field[2 * v]!) / 4;
    const c = Math.cos(theta) * armLength, s = Math.sin(theta) * armLength;
    out.set([x - c, y - s, x + c, y + s, x + s, y - c, x - s, y + c], 8 * i);
  });
  return out;
}

/** The representation vectors u themselves, as arrows (length scaled by |u|, which the linear field has < 1). */
export function vectorSegments(positions: Float64Array, field: Float64Array, vertices: Uint32Array, length: number): Segments {
  const out = new Float64Array(12 * vertices.length);
  vertices.forEach((v, i) => {
    const x = positions[2 * v]!, y = positions[2 * v + 1]!;
    const ux = field[2 * v]! * length, uy = field[2 * v + 1]! * length;
    const tx = x + ux, ty = y + uy;
    // Arrow head: two short strokes back from the tip at +-25 degrees.
    const hx = -ux * 0.3, hy = -uy * 0.3;
    const c = Math.cos(0.45), s = Math.sin(0.45);
    out.set([x, y, tx, ty, tx, ty, tx + c * hx - s * hy, ty + s * hx + c * hy, tx, ty, tx + c * hx + s * hy, ty - s * hx + c * hy], 12 * i);
  });
  return out;
}

// ---- the partition stage (feature-detected) ----

/** A polyline given as interleaved numbers, [x, y] pairs or {x, y} objects. */
export function polylineXY(polyline: unknown): Float64Array {
  if (polyline instanceof Float64Array || polyline instanceof Float32Array) return Float64Array.from(polyline);
  if (!Array.isArray(polyline)) return new Float64Array(0);
  if (polyline.length === 0) return new Float64Array(0);
  if (typeof polyline[0] === 'number') return Float64Array.from(polyline as number[]);
  const out = new Float64Array(2 * polyline.length);
  polyline.forEach((p: unknown, i) => {
    if (Array.isArray(p)) out.set([Number(p[0]), Number(p[1])], 2 * i);
    else if (typeof p === 'object' && p !== null) out.set([Number((p as { x: number }).x), Number((p as { y: number }).y)], 2 * i);
  });
  return out;
}

/**
 * Mirror axes (point, unit direction) as segments across the box [min, max] widened
 * by `margin` on every side: where each line enters and leaves it (slab clipping). An
 * axis that misses the box gives no segment.
 */
export function axisSegments(
  axes: readonly { point: readonly [number, number]; direction: readonly [number, number] }[],
  min: readonly [number, number],
  max: readonly [number, number],
  margin: number,
): Segments {
  const out: number[] = [];
  for (const { point, direction } of axes) {
    let t0 = -Infinity, t1 = Infinity;
    for (let k = 0; k < 2; ++k) {
      const lo = min[k]! - margin, hi = max[k]! + margin, p = point[k]!, d = direction[k]!;
      if (Math.abs(d) < 1e-15) {
        if (p < lo || p > hi) t1 = -Infinity;  // parallel to this slab and outside it
        continue;
      }
      const a = (lo - p) / d, b = (hi - p) / d;
      t0 = Math.max(t0, Math.min(a, b));
      t1 = Math.min(t1, Math.max(a, b));
    }
    if (!(t1 > t0)) continue;
    out.push(point[0] + t0 * direction[0], point[1] + t0 * direction[1], point[0] + t1 * direction[0], point[1] + t1 * direction[1]);
  }
  return Float64Array.from(out);
}

export function polylineSegments(polylines: readonly Float64Array[]): Segments {
  let count = 0;
  for (const p of polylines) count += Math.max(0, p.length / 2 - 1);
  const out = new Float64Array(4 * count);
  let at = 0;
  for (const p of polylines)
    for (let i = 0; i + 3 < p.length; i += 2) {
      out.set([p[i]!, p[i + 1]!, p[i + 2]!, p[i + 3]!], at);
      at += 4;
    }
  return out;
}

interface LayoutEdgeLike {
  polyline?: unknown;
  separatrix?: number;
  curve?: number;
}
interface BlockLike {
  domain?: number;
  polygon?: unknown;
  sides?: { edges?: number[]; reversed?: boolean[] }[];
}
interface LayoutLike {
  edges?: LayoutEdgeLike[];
  blocks?: BlockLike[];
  separatrices?: { polyline?: unknown }[];
  /** The core's flat form (CoreLayout): polyline e is points offsets[e] .. offsets[e + 1] - 1. */
  edgePoints?: Float64Array;
  edgePointOffsets?: Uint32Array;
  edgeSeparatrix?: Int32Array;
  separatrixPoints?: Float64Array;
  separatrixPointOffsets?: Uint32Array;
}

/** Polylines packed as points + offsets (offsets count points, one more than polylines). */
function unpack(points: Float64Array | undefined, offsets: Uint32Array | undefined): Float64Array[] | undefined {
  if (!points || !offsets) return undefined;
  const out: Float64Array[] = [];
  for (let i = 0; i + 1 < offsets.length; ++i) out.push(points.slice(2 * offsets[i]!, 2 * offsets[i + 1]!));
  return out;
}

export interface LayoutDrawing {
  separatrices: Float64Array[];
  /** Closed block outlines (first point not repeated), one per block. */
  blockPolygons: Float64Array[];
  blockDomains: number[];
  /** Every layout edge (block sides). */
  edges: Float64Array[];
}

/** The separatrices and blocks of `result.layout`, whatever exact shape it has; undefined when absent. */
export function layoutDrawing(layout: unknown): LayoutDrawing | undefined {
  if (typeof layout !== 'object' || layout === null) return undefined;
  const l = layout as LayoutLike;
  const edges = unpack(l.edgePoints, l.edgePointOffsets) ?? (l.edges ?? []).map((e) => polylineXY(e.polyline));
  const separatrices =
    unpack(l.separatrixPoints, l.separatrixPointOffsets) ?? (l.separatrices ?? []).map((s) => polylineXY((s as { polyline?: unknown }).polyline));
  if (separatrices.length === 0)
    edges.forEach((e, i) => ((l.edgeSeparatrix?.[i] ?? l.edges?.[i]?.separatrix ?? -1) >= 0 ? separatrices.push(e) : undefined));
  const blockPolygons: Float64Array[] = [];
  const blockDomains: number[] = [];
  for (const block of l.blocks ?? []) {
    let polygon = block.polygon !== undefined ? polylineXY(block.polygon) : undefined;
    if (!polygon) {
      const pts: number[] = [];
      for (const side of block.sides ?? [])
        (side.edges ?? []).forEach((e, k) => {
          const p = edges[e];
          if (!p) return;
          const reversed = side.reversed?.[k] ?? false;
          const m = p.length / 2;
          for (let i = 0; i < m; ++i) {
            const j = reversed ? m - 1 - i : i;
            const x = p[2 * j]!, y = p[2 * j + 1]!;
            const last = pts.length;
            if (last >= 2 && pts[last - 2] === x && pts[last - 1] === y) continue;
            pts.push(x, y);
          }
        });
      if (pts.length >= 4 && pts[0] === pts[pts.length - 2] && pts[1] === pts[pts.length - 1]) pts.length -= 2;
      polygon = Float64Array.from(pts);
    }
    blockPolygons.push(polygon);
    blockDomains.push(block.domain ?? 0);
  }
  return { separatrices, blockPolygons, blockDomains, edges };
}

/** `result.quads` when the quad stage has run and looks like QuadMeshData. */
export function quadData(quads: unknown): QuadMeshData | undefined {
  if (typeof quads !== 'object' || quads === null) return undefined;
  const q = quads as Partial<QuadMeshData>;
  if (!(q.positions instanceof Float64Array) || !(q.quads instanceof Uint32Array)) return undefined;
  return q as QuadMeshData;
}

/** Every quad edge once. */
export function quadEdgeSegments(q: QuadMeshData): Segments {
  const n = q.positions.length / 2;
  const seen = new Set<number>();
  const out: number[] = [];
  for (let i = 0; i < q.quads.length; i += 4)
    for (let k = 0; k < 4; ++k) {
      const a = q.quads[i + k]!, b = q.quads[i + ((k + 1) % 4)]!;
      const key = Math.min(a, b) * n + Math.max(a, b);
      if (seen.has(key)) continue;
      seen.add(key);
      out.push(q.positions[2 * a]!, q.positions[2 * a + 1]!, q.positions[2 * b]!, q.positions[2 * b + 1]!);
    }
  return Float64Array.from(out);
}

/** Minimum angle (degrees) of each triangle, for the quality histogram. */
export function triangleMinAngles(t: Triangulation): Float64Array {
  const m = t.triangles.length / 3;
  const out = new Float64Array(m);
  const p = t.positions;
  for (let i = 0; i < m; ++i) {
    let smallest = 180;
    for (let k = 0; k < 3; ++k) {
      const a = t.triangles[3 * i + k]!, b = t.triangles[3 * i + ((k + 1) % 3)]!, c = t.triangles[3 * i + ((k + 2) % 3)]!;
      const ux = p[2 * b]! - p[2 * a]!, uy = p[2 * b + 1]! - p[2 * a + 1]!;
      const vx = p[2 * c]! - p[2 * a]!, vy = p[2 * c + 1]! - p[2 * a + 1]!;
      const angle = (Math.atan2(Math.abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180) / Math.PI;
      smallest = Math.min(smallest, angle);
    }
    out[i] = smallest;
  }
  return out;
}

/** Minimum corner angle (degrees) of each quad. */
export function quadMinAngles(q: QuadMeshData): Float64Array {
  const count = q.quads.length / 4;
  const out = new Float64Array(count);
  const p = q.positions;
  for (let i = 0; i < count; ++i) {
    let smallest = 180;
    for (let k = 0; k < 4; ++k) {
      const a = q.quads[4 * i + k]!, b = q.quads[4 * i + ((k + 1) % 4)]!, c = q.quads[4 * i + ((k + 3) % 4)]!;
      const ux = p[2 * b]! - p[2 * a]!, uy = p[2 * b + 1]! - p[2 * a + 1]!;
      const vx = p[2 * c]! - p[2 * a]!, vy = p[2 * c + 1]! - p[2 * a + 1]!;
      smallest = Math.min(smallest, (Math.atan2(Math.abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180) / Math.PI);
    }
    out[i] = smallest;
  }
  return out;
}
