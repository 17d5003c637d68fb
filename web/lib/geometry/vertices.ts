// Geometric vertices: curve end points merged within the tolerance, so that curves
// meeting there share one vertex (a closed curve contributes only its start).

import type { Vec2 } from './types.js';

export interface CurveEnds {
  readonly start: Vec2;
  readonly end: Vec2;
  readonly closed: boolean;
}

export interface VertexTable {
  readonly points: Vec2[];
  readonly curves: number[][];
  readonly startVertex: number[];
  readonly endVertex: number[];
}

/** Spatial hash with cells of 4 tol: a match lies in the 3 x 3 cells around a point. */
export function mergeEndpoints(curves: readonly CurveEnds[], tol: number): VertexTable {
  const cell = Math.max(4 * tol, Number.MIN_VALUE);
  const grid = new Map<string, number[]>();
  const points: Vec2[] = [];
  const users: number[][] = [];
  const find = (p: Vec2): number => {
    const ix = Math.floor(p[0] / cell);
    const iy = Math.floor(p[1] / cell);
    for (let dx = -1; dx <= 1; dx++) {
      for (let dy = -1; dy <= 1; dy++) {
        for (const v of grid.get(`${ix + dx},${iy + dy}`) ?? []) {
          const q = points[v]!;
          if (Math.hypot(q[0] - p[0], q[1] - p[1]) <= tol) return v;
        }
      }
    }
    const v = points.length;
    points.push(p);
    users.push([]);
    const key = `${ix},${iy}`;
    const list = grid.get(key);
    if (list) list.push(v);
    else grid.set(key, [v]);
    return v;
  };
  const startVertex: number[] = [];
  const endVertex: number[] = [];
  curves.forEach((c, i) => {
    const s = find(c.start);
    const e = c.closed ? s : find(c.end);
    startVertex.push(s);
    endVertex.push(e);
    users[s]!.push(i);
    if (e !== s) users[e]!.push(i);
  });
  return { points, curves: users, startVertex, endVertex };
}
