// The TriangulationQuality figures of a finished triangulation.
import type { TriangulationQuality } from './types.js';

const BINS_PER_DEG = 1000;

/**
 * xy: normalised coordinates; triangles: any orientation; constrained: per half-edge
 * 3t+k (edge from vertex k to k+1) 1 when it is a boundary / interface edge; h normalised.
 */
export function computeQuality(
  xy: Float64Array,
  triangles: Uint32Array,
  constrained: Uint8Array,
  h: number,
): Pick<
  TriangulationQuality,
  'minAngleDeg' | 'p1MinAngleDeg' | 'maxAngleDeg' | 'minEdgeOverH' | 'maxEdgeOverH' | 'obtuseOppositeConstrained'
> {
  const nt = triangles.length / 3;
  const hist = new Uint32Array(60 * BINS_PER_DEG + 2);
  let minA = Infinity;
  let maxA = -Infinity;
  let minL2 = Infinity;
  let maxL2 = -Infinity;
  let obtuse = 0;
  const toDeg = 180 / Math.PI;
  const len2 = new Float64Array(3);
  for (let t = 0; t < nt; t++) {
    const i0 = triangles[3 * t]!;
    const i1 = triangles[3 * t + 1]!;
    const i2 = triangles[3 * t + 2]!;
    const x0 = xy[2 * i0]!,
      y0 = xy[2 * i0 + 1]!;
    const x1 = xy[2 * i1]!,
      y1 = xy[2 * i1 + 1]!;
    const x2 = xy[2 * i2]!,
      y2 = xy[2 * i2 + 1]!;
    // edge k runs from vertex k to k+1; the angle opposite it sits at vertex k+2
    len2[0] = (x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0);
    len2[1] = (x2 - x1) * (x2 - x1) + (y2 - y1) * (y2 - y1);
    len2[2] = (x0 - x2) * (x0 - x2) + (y0 - y2) * (y0 - y2);
    const cross = Math.abs((x1 - x0) * (y2 - y0) - (y1 - y0) * (x2 - x0));
    let kmin = 0;
    let kmax = 0;
    for (let k = 1; k < 3; k++) {
      if (len2[k]! < len2[kmin]!) kmin = k;
      if (len2[k]! > len2[kmax]!) kmax = k;
    }
    // angle opposite edge k: atan2(cross, dot of the two other edges at that vertex);
    // dot = (l_a + l_b - l_k) / 2 by the law of cosines.
    const dmin = 0.5 * (len2[(kmin + 1) % 3]! + len2[(kmin + 2) % 3]! - len2[kmin]!);
    const dmax = 0.5 * (len2[(kmax + 1) % 3]! + len2[(kmax + 2) % 3]! - len2[kmax]!);
    const mn = Math.atan2(cross, dmin) * toDeg;
    const mx = Math.atan2(cross, dmax) * toDeg;
    for (let k = 0; k < 3; k++) {
      if (!constrained[3 * t + k]) continue;
      const la = len2[(k + 1) % 3]!;
      const lb = len2[(k + 2) % 3]!;
      const dot = 0.5 * (la + lb - len2[k]!);
      if (dot < -1e-9 * Math.sqrt(la * lb)) obtuse++;
    }
    if (mn < minA) minA = mn;
    if (mx > maxA) maxA = mx;
    hist[Math.min(hist.length - 1, Math.floor(mn * BINS_PER_DEG))]!++;
    if (len2[kmin]! < minL2) minL2 = len2[kmin]!;
    if (len2[kmax]! > maxL2) maxL2 = len2[kmax]!;
  }
  let p1 = nt > 0 ? minA : 0;
  if (nt > 0) {
    const target = Math.floor(0.01 * (nt - 1)) + 1;
    let acc = 0;
    for (let i = 0; i < hist.length; i++) {
      acc += hist[i]!;
      if (acc >= target) {
        p1 = Math.max(minA, i / BINS_PER_DEG);
        break;
      }
    }
  }
  return {
    minAngleDeg: nt > 0 ? minA : 0,
    p1MinAngleDeg: p1,
    maxAngleDeg: nt > 0 ? maxA : 0,
    minEdgeOverH: nt > 0 ? Math.sqrt(minL2) / h : 0,
    maxEdgeOverH: nt > 0 ? Math.sqrt(maxL2) / h : 0,
    obtuseOppositeConstrained: obtuse,
  };
}
