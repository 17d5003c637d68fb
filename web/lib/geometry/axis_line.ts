// A mirror axis as a directed line: the signed side of a point and its reflection.
// Shared by the axis search (mirror_symmetry.ts), the crossing analysis
// (axis_crossings.ts) and the cutting of the fundamental domain, which must all agree
// on which side is kept (the left).

import type { Vec2 } from './types.js';
import { cross, sub } from './vec.js';

/** The line part of an axis: what the reflection and the crossing analysis need. */
export interface AxisLine {
  readonly point: Vec2;
  readonly direction: Vec2;
}

/** > 0 on the left of the directed axis. */
export const signedDistance = (axis: AxisLine, p: Vec2): number => cross(axis.direction, sub(p, axis.point));

export function reflectPoint(axis: AxisLine, p: Vec2): Vec2 {
  const dx = p[0] - axis.point[0];
  const dy = p[1] - axis.point[1];
  const [d0, d1] = axis.direction;
  const t = dx * d0 + dy * d1;
  return [axis.point[0] + 2 * t * d0 - dx, axis.point[1] + 2 * t * d1 - dy];
}

export const axisOfAngle = (point: Vec2, angle: number): AxisLine => ({ point, direction: [Math.cos(angle), Math.sin(angle)] });

/** Angle of a direction modulo 180 degrees, in [0, pi). */
export function angleMod180(a: number): number {
  const r = a % Math.PI;
  return r < 0 ? r + Math.PI : r;
}
