// The quality floor of issue 17 (item 7) as a measure: every quad's scaled Jacobian at
// least QUALITY_FLOOR, except a quad with a vertex at an input corner sharper than
// SHARP_CORNER_DEG, which cannot do better than the sine of that angle (its angle
// there is at most the corner's): there the floor is that sine, less a tenth for the
// chords (a curved side's first chord leaves the corner at a slightly different angle
// than its tangent).
import type { GeometricCorner } from './corners.js';
import type { QuadMeshData } from '../quad_mesh.js';

export const QUALITY_FLOOR = 0.3;
export const SHARP_CORNER_DEG = 17;

export interface QualityFloorCheck {
  /** Quads below their floor. */
  below: number;
  /** The quad furthest below its floor (by scaled Jacobian minus floor), if any. */
  worst?: { quad: number; scaledJacobian: number; floor: number; at: [number, number] };
  /** Quads whose floor was lowered by a sharp corner. */
  exempted: number;
}

/** The floor of each quad: QUALITY_FLOOR, or 0.9 sin(angle) at a sharper corner. */
export function quadFloors(quads: QuadMeshData, corners: readonly GeometricCorner[]): Float64Array {
  const n = quads.quads.length / 4;
  const floors = new Float64Array(n).fill(QUALITY_FLOOR);
  const sharp = corners.filter((c) => c.angleDeg < SHARP_CORNER_DEG);
  if (sharp.length === 0) return floors;
  const p = quads.positions;
  let scale = 0;
  for (let i = 0; i < p.length; ++i) scale = Math.max(scale, Math.abs(p[i]!));
  const tol = 1e-9 * Math.max(1, scale);
  const sharpVertex = new Map<number, number>(); // vertex -> floor
  for (let v = 0; v < p.length / 2; ++v)
    for (const c of sharp)
      if (Math.hypot(p[2 * v]! - c.point[0], p[2 * v + 1]! - c.point[1]) <= tol) {
        const f = 0.9 * Math.sin((c.angleDeg * Math.PI) / 180);
        sharpVertex.set(v, Math.min(sharpVertex.get(v) ?? QUALITY_FLOOR, f));
      }
  for (let q = 0; q < n; ++q)
    for (let k = 0; k < 4; ++k) {
      const f = sharpVertex.get(quads.quads[4 * q + k]!);
      if (f !== undefined) floors[q] = Math.min(floors[q]!, f);
    }
  return floors;
}

/** Counts the quads below their floor (quadFloors) and names the worst. */
export function checkQualityFloor(quads: QuadMeshData, corners: readonly GeometricCorner[]): QualityFloorCheck {
  const floors = quadFloors(quads, corners);
  const out: QualityFloorCheck = { below: 0, exempted: 0 };
  let worstGap = 0;
  for (let q = 0; q < floors.length; ++q) {
    const floor = floors[q]!;
    if (floor < QUALITY_FLOOR) ++out.exempted;
    const sj = quads.scaledJacobian[q]!;
    if (!(sj >= floor)) {
      ++out.below;
      const gap = floor - sj;
      if (!(gap <= worstGap)) {
        worstGap = gap;
        let x = 0;
        let y = 0;
        for (let k = 0; k < 4; ++k) {
          const v = quads.quads[4 * q + k]!;
          x += quads.positions[2 * v]! / 4;
          y += quads.positions[2 * v + 1]! / 4;
        }
        out.worst = { quad: q, scaledJacobian: sj, floor, at: [x, y] };
      }
    }
  }
  return out;
}
