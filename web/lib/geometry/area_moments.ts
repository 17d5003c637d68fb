// Area, centroid and central second moments of the union of a geometry's domains. The
// axis search puts every candidate axis through the centroid and takes the principal
// axes as candidate directions, which keeps the search rotation invariant.

import type { Geometry, Vec2 } from './types.js';
import type { CurveSampling } from './curve_foot.js';

export interface AreaMoments {
  readonly area: number;
  readonly centroid: Vec2;
  /** Central second moments: integrals of x^2, y^2, xy over the area about the centroid. */
  readonly ixx: number;
  readonly iyy: number;
  readonly ixy: number;
}

const GAUSS4_X = [0.06943184420297371, 0.33000947820757187, 0.6699905217924281, 0.9305681557970263];
const GAUSS4_W = [0.17392742256872692, 0.3260725774312731, 0.3260725774312731, 0.17392742256872692];

/** Running sums of the Green's-theorem integrals of [area, x, y, x^2, y^2, xy] over an area. */
type MomentSums = [number, number, number, number, number, number];

/**
 * Add the boundary path a -> m -> b (m on the exact curve half way in parameter) as
 * the quadratic through the three points: the polygon formulas' chord error would be
 * O(h^2), far above the symmetry tolerance; the quadratic's is O(h^4). The integrands
 * are polynomials of degree <= 7 in t, so four Gauss points are exact for the quadratic.
 */
function addQuadraticPath(sum: MomentSums, a: Vec2, m: Vec2, b: Vec2): void {
  const bx = 4 * m[0] - 3 * a[0] - b[0];
  const by = 4 * m[1] - 3 * a[1] - b[1];
  const cx = 2 * a[0] - 4 * m[0] + 2 * b[0];
  const cy = 2 * a[1] - 4 * m[1] + 2 * b[1];
  for (let g = 0; g < 4; g++) {
    const t = GAUSS4_X[g]!;
    const w = GAUSS4_W[g]!;
    const x = a[0] + t * (bx + t * cx);
    const y = a[1] + t * (by + t * cy);
    const dx = bx + 2 * t * cx;
    const dy = by + 2 * t * cy;
    sum[0] += w * 0.5 * (x * dy - y * dx);
    sum[1] += w * 0.5 * x * x * dy;
    sum[2] -= w * 0.5 * y * y * dx;
    sum[3] += (w * x * x * x * dy) / 3;
    sum[4] -= (w * y * y * y * dx) / 3;
    sum[5] += w * 0.5 * x * x * y * dy;
  }
}

/** Moments of the union of the domains (outer loops minus holes), shifted to `origin` for conditioning. */
export function areaMoments(geometry: Geometry, samplings: readonly CurveSampling[], origin: Vec2): AreaMoments | undefined {
  const sum: MomentSums = [0, 0, 0, 0, 0, 0];
  const local = (p: Vec2): Vec2 => [p[0] - origin[0], p[1] - origin[1]];
  for (const d of geometry.domains) {
    for (const loop of d.loops) {
      // Run every loop with the domain on its left, so holes subtract.
      const flip = (loop.indexInDomain === 0) !== loop.signedArea > 0;
      for (const lc of loop.curves) {
        const curve = geometry.curves[lc.curve]!;
        const s = samplings[lc.curve]!;
        const backwards = lc.reversed !== flip;
        for (let i = 0; i + 1 < s.points.length; i++) {
          if (s.piece[i] !== s.piece[i + 1]) continue;
          const mid = curve.pieces[s.piece[i]!]!.evaluate(0.5 * (s.u[i]! + s.u[i + 1]!)).point;
          const a = local(s.points[i]!);
          const b = local(s.points[i + 1]!);
          if (backwards) addQuadraticPath(sum, b, local(mid), a);
          else addQuadraticPath(sum, a, local(mid), b);
        }
      }
    }
  }
  const [area, mx, my, ixx, iyy, ixy] = sum;
  if (!(area > 0) || !Number.isFinite(area)) return undefined;
  const cx = mx / area;
  const cy = my / area;
  return {
    area,
    centroid: [cx + origin[0], cy + origin[1]],
    ixx: ixx - area * cx * cx,
    iyy: iyy - area * cy * cy,
    ixy: ixy - area * cx * cy,
  };
}
