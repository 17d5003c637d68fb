// What each layer draws, as flat 2D arrays computed from a MeshResult. The canvas
// layers (layers.ts) and the demo's SVG export both draw from these, so the two
// pictures agree.
import type { CoreLayout } from '../../build-wasm/crossquad.mjs';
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
      const a = t.triangles[i + k]!,
        b = t.triangles[i + ((k + 1) % 3)]!;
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
    const a = t.constrainedEdges[2 * i]!,
      b = t.constrainedEdges[2 * i + 1]!;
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
    const x = positions[2 * v]! / spacing,
      y = positions[2 * v + 1]! / spacing;
    const i = Math.floor(x),
      j = Math.floor(y);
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
    const x = positions[2 * v]!,
      y = positions[2 * v + 1]!;
    const theta = Math.atan2(field[2 * v + 1]!, field[2 * v]!) / 4;
    const c = Math.cos(theta) * armLength,
      s = Math.sin(theta) * armLength;
    out.set([x - c, y - s, x + c, y + s, x + s, y - c, x - s, y + c], 8 * i);
  });
  return out;
}

/** The representation vectors u themselves, as arrows (length scaled by |u|, which the linear field has < 1). */
export function vectorSegments(positions: Float64Array, field: Float64Array, vertices: Uint32Array, length: number): Segments {
  const out = new Float64Array(12 * vertices.length);
  vertices.forEach((v, i) => {
    const x = positions[2 * v]!,
      y = positions[2 * v + 1]!;
    const ux = field[2 * v]! * length,
      uy = field[2 * v + 1]! * length;
    const tx = x + ux,
      ty = y + uy;
    // Arrow head: two short strokes back from the tip at +-25 degrees.
    const hx = -ux * 0.3,
      hy = -uy * 0.3;
    const c = Math.cos(0.45),
      s = Math.sin(0.45);
    out.set([x, y, tx, ty, tx, ty, tx + c * hx - s * hy, ty + s * hx + c * hy, tx, ty, tx + c * hx + s * hy, ty - s * hx + c * hy], 12 * i);
  });
  return out;
}

// ---- the partition stage ----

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
    let t0 = -Infinity,
      t1 = Infinity;
    for (let k = 0; k < 2; ++k) {
      const lo = min[k]! - margin,
        hi = max[k]! + margin,
        p = point[k]!,
        d = direction[k]!;
      if (Math.abs(d) < 1e-15) {
        if (p < lo || p > hi) t1 = -Infinity; // parallel to this slab and outside it
        continue;
      }
      const a = (lo - p) / d,
        b = (hi - p) / d;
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

/** Polylines packed as points + offsets (offsets count points, one more than polylines). */
function unpack(points: Float64Array, offsets: Uint32Array): Float64Array[] {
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

/** The separatrices, block outlines and block sides of a layout; undefined without one. */
export function layoutDrawing(layout: CoreLayout | undefined): LayoutDrawing | undefined {
  if (!layout) return undefined;
  const edges = unpack(layout.edgePoints, layout.edgePointOffsets);
  const separatrices = unpack(layout.separatrixPoints, layout.separatrixPointOffsets);
  const blockPolygons: Float64Array[] = [];
  const blockDomains: number[] = [];
  for (const block of layout.blocks) {
    const pts: number[] = [];
    for (const side of block.sides)
      side.edges.forEach((e, k) => {
        const p = edges[e];
        if (!p) return;
        const reversed = side.reversed[k] ?? false;
        const m = p.length / 2;
        for (let i = 0; i < m; ++i) {
          const j = reversed ? m - 1 - i : i;
          const x = p[2 * j]!,
            y = p[2 * j + 1]!;
          const last = pts.length;
          if (last >= 2 && pts[last - 2] === x && pts[last - 1] === y) continue;
          pts.push(x, y);
        }
      });
    if (pts.length >= 4 && pts[0] === pts[pts.length - 2] && pts[1] === pts[pts.length - 1]) pts.length -= 2;
    blockPolygons.push(Float64Array.from(pts));
    blockDomains.push(block.domain);
  }
  return { separatrices, blockPolygons, blockDomains, edges };
}

/** Every quad edge once. */
export function quadEdgeSegments(q: QuadMeshData): Segments {
  const n = q.positions.length / 2;
  const seen = new Set<number>();
  const out: number[] = [];
  for (let i = 0; i < q.quads.length; i += 4)
    for (let k = 0; k < 4; ++k) {
      const a = q.quads[i + k]!,
        b = q.quads[i + ((k + 1) % 4)]!;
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
      const a = t.triangles[3 * i + k]!,
        b = t.triangles[3 * i + ((k + 1) % 3)]!,
        c = t.triangles[3 * i + ((k + 2) % 3)]!;
      const ux = p[2 * b]! - p[2 * a]!,
        uy = p[2 * b + 1]! - p[2 * a + 1]!;
      const vx = p[2 * c]! - p[2 * a]!,
        vy = p[2 * c + 1]! - p[2 * a + 1]!;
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
      const a = q.quads[4 * i + k]!,
        b = q.quads[4 * i + ((k + 1) % 4)]!,
        c = q.quads[4 * i + ((k + 3) % 4)]!;
      const ux = p[2 * b]! - p[2 * a]!,
        uy = p[2 * b + 1]! - p[2 * a + 1]!;
      const vx = p[2 * c]! - p[2 * a]!,
        vy = p[2 * c + 1]! - p[2 * a + 1]!;
      smallest = Math.min(smallest, (Math.atan2(Math.abs(ux * vy - uy * vx), ux * vx + uy * vy) * 180) / Math.PI);
    }
    out[i] = smallest;
  }
  return out;
}
