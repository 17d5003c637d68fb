// Cubic and quadratic Bezier segments as exact parametric pieces (svg C/S/Q/T, and
// the spline's segments after conversion from Catmull-Rom).

import type { Vec2 } from './types.js';
import { makeParamPiece, type PieceImpl } from './piece.js';

/** See QuadratureOptions: the area term is exact, the length good to ~1e-12 for a tame cubic. */
const CUBIC_QUADRATURE = { quad: 4, areaQuad: 1 } as const;

export function cubicPiece(b0: Vec2, b1: Vec2, b2: Vec2, b3: Vec2): PieceImpl {
  const comb = (w0: number, w1: number, w2: number, w3: number, i: 0 | 1): number => w0 * b0[i] + w1 * b1[i] + w2 * b2[i] + w3 * b3[i];
  return makeParamPiece(
    {
      pos(u) {
        const v = 1 - u;
        const w = [v * v * v, 3 * v * v * u, 3 * v * u * u, u * u * u] as const;
        return [comb(w[0], w[1], w[2], w[3], 0), comb(w[0], w[1], w[2], w[3], 1)];
      },
      d1(u) {
        const v = 1 - u;
        const w = [-3 * v * v, 3 * v * v - 6 * u * v, 6 * u * v - 3 * u * u, 3 * u * u] as const;
        return [comb(w[0], w[1], w[2], w[3], 0), comb(w[0], w[1], w[2], w[3], 1)];
      },
      d2(u) {
        const w = [6 * (1 - u), 6 * (3 * u - 2), 6 * (1 - 3 * u), 6 * u] as const;
        return [comb(w[0], w[1], w[2], w[3], 0), comb(w[0], w[1], w[2], w[3], 1)];
      },
    },
    CUBIC_QUADRATURE,
  );
}

/** A quadratic is the cubic with control points 2/3 of the way to its middle one. */
export function quadraticPiece(q0: Vec2, q1: Vec2, q2: Vec2): PieceImpl {
  const c1: Vec2 = [q0[0] + (2 / 3) * (q1[0] - q0[0]), q0[1] + (2 / 3) * (q1[1] - q0[1])];
  const c2: Vec2 = [q2[0] + (2 / 3) * (q1[0] - q2[0]), q2[1] + (2 / 3) * (q1[1] - q2[1])];
  return cubicPiece(q0, c1, c2, q2);
}
