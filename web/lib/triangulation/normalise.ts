// Step 0 of TRIANGULATION.md: move the bbox centre to (0, 0) and scale the diagonal to 1.
import type { Geometry, Vec2 } from '../geometry/types.js';

export interface Normalisation {
  cx: number;
  cy: number;
  /** normalised = (input - centre) * scale */
  scale: number;
}

export function normalisationOf(geometry: Geometry): Normalisation {
  const { min, max } = geometry.bbox;
  const dx = max[0] - min[0];
  const dy = max[1] - min[1];
  const diagonal = Math.hypot(dx, dy);
  return { cx: 0.5 * (min[0] + max[0]), cy: 0.5 * (min[1] + max[1]), scale: 1 / diagonal };
}

export function toNormalised(n: Normalisation, p: Vec2): [number, number] {
  return [(p[0] - n.cx) * n.scale, (p[1] - n.cy) * n.scale];
}
