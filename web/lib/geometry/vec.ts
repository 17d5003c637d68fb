// Small 2D vector helpers shared by the geometry files; plain tuples, no classes.

import type { Vec2 } from './types.js';

export const add = (a: Vec2, b: Vec2): Vec2 => [a[0] + b[0], a[1] + b[1]];
export const sub = (a: Vec2, b: Vec2): Vec2 => [a[0] - b[0], a[1] - b[1]];
export const scale = (a: Vec2, s: number): Vec2 => [a[0] * s, a[1] * s];
export const dot = (a: Vec2, b: Vec2): number => a[0] * b[0] + a[1] * b[1];
export const cross = (a: Vec2, b: Vec2): number => a[0] * b[1] - a[1] * b[0];
export const norm = (a: Vec2): number => Math.hypot(a[0], a[1]);
export const dist = (a: Vec2, b: Vec2): number => Math.hypot(a[0] - b[0], a[1] - b[1]);
export const lerp = (a: Vec2, b: Vec2, t: number): Vec2 => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t];

/** Unit vector along a; the zero vector stays zero (callers check lengths first). */
export function normalize(a: Vec2): Vec2 {
  const n = norm(a);
  return n > 0 ? [a[0] / n, a[1] / n] : [0, 0];
}

/** Signed angle (radians, in [-pi, pi]) that turns direction a into direction b. */
export const turnAngle = (a: Vec2, b: Vec2): number => Math.atan2(cross(a, b), dot(a, b));

/** Short, stable number formatting for error messages. */
export function fmt(x: number): string {
  if (!Number.isFinite(x)) return String(x);
  const r = Number(x.toPrecision(6));
  return Object.is(r, -0) ? '0' : String(r);
}

export const fmtPoint = (p: Vec2): string => `(${fmt(p[0])}, ${fmt(p[1])})`;
