// The Poincare-Hopf minimum of the irregular interior vertices of a quad mesh of the
// geometry (report.quad.irregularMinimum): what no partition can do without, so the
// measure of how many irregular vertices a mesh spends beyond it.
import type { Geometry } from '../geometry/types.js';
import type { GeometricCorner } from './corners.js';

/**
 * Quads a corner of interior angle `angleDeg` gets in a mesh that keeps its angles
 * near 90 degrees: round(angle / 90), and at least one.
 */
export function quadsAtCorner(angleDeg: number): number {
  return Math.max(1, Math.round(angleDeg / 90));
}

/**
 * Per domain, S = 4 chi - sum over its corners of (2 - q), chi = 2 - (its loops), q the
 * corner's quads (quadsAtCorner): the index sum its interior vertices must carry, each
 * of valence 3 giving +1 and each of valence 5 -1 (a vertex of valence v gives 4 - v),
 * so at least |S| irregular vertices when every corner gets its q quads. Summed over the
 * domains (one mesh per domain; a joint mesh may share the irregularity of two domains
 * on their interface, where no interior vertex is counted).
 */
export function irregularMinimum(geometry: Geometry, corners: readonly GeometricCorner[]): number {
  let total = 0;
  geometry.domains.forEach((_, d) => (total += Math.abs(poincareHopfTerm(geometry, corners, d))));
  return total;
}

/**
 * The signed S = 4 chi - sum over its corners of (2 - q) of domain `d` (see
 * irregularMinimum): #valence 3 - #valence 5 of its interior vertices, for the
 * singularities of a field as for a mesh.
 */
export function poincareHopfTerm(geometry: Geometry, corners: readonly GeometricCorner[], d: number): number {
  let s = 4 * (2 - geometry.domains[d]!.loops.length);
  for (const c of corners) if (c.domain === d) s -= 2 - quadsAtCorner(c.angleDeg);
  return s;
}
