// Exact boundary tangents: one entry per (boundary vertex, curve piece meeting there),
// evaluated on the exact curve at the sample's parameter.
import type { Geometry } from '../geometry/types.js';
import type { Boundary } from './sample_curves.js';

export interface Tangents {
  vertex: Uint32Array;
  curve: Int32Array;
  piece: Int32Array;
  direction: Float64Array;
}

/** vertexMap: point id -> output vertex id (-1 if unused). */
export function boundaryTangents(geometry: Geometry, boundary: Boundary, vertexMap: Int32Array): Tangents {
  const rows: { v: number; c: number; p: number; x: number; y: number }[] = [];
  const seen = new Set<string>();
  const push = (id: number, c: number, p: number, u: number): void => {
    const v = vertexMap[id]!;
    if (v < 0) return;
    const key = `${v}:${c}:${p}`;
    if (seen.has(key)) return;
    seen.add(key);
    const tg = geometry.curves[c]!.pieces[p]!.evaluate(u).tangent;
    const n = Math.hypot(tg[0], tg[1]) || 1;
    rows.push({ v, c, p, x: tg[0] / n, y: tg[1] / n });
  };
  for (const s of boundary.curves) {
    if (!s) continue;
    const np = geometry.curves[s.curve]!.pieces.length;
    for (const smp of s.samples) {
      const k = Math.floor(smp.t);
      if (smp.t === k) {
        if (k >= 1) push(smp.id, s.curve, k - 1, 1);
        if (k < np) push(smp.id, s.curve, k, 0);
      } else {
        push(smp.id, s.curve, Math.min(k, np - 1), smp.t - k);
      }
    }
  }
  rows.sort((a, b) => a.v - b.v || a.c - b.c || a.p - b.p);
  const m = rows.length;
  const out: Tangents = {
    vertex: new Uint32Array(m),
    curve: new Int32Array(m),
    piece: new Int32Array(m),
    direction: new Float64Array(2 * m),
  };
  rows.forEach((r, i) => {
    out.vertex[i] = r.v;
    out.curve[i] = r.c;
    out.piece[i] = r.p;
    out.direction[2 * i] = r.x;
    out.direction[2 * i + 1] = r.y;
  });
  return out;
}
