// Dispatch a raw curve record to its builder, and the extent of the raw input that
// sets the tolerance (known before any curve is built).

import type { Vec2 } from './types.js';
import type { BuildContext, CurveShape } from './curve_shape.js';
import type { RawCurve } from './read_input.js';
import { buildArc } from './arc.js';
import { buildLine } from './line.js';
import { buildPolyline } from './polyline.js';
import { buildSpline } from './spline.js';
import { buildSvg } from './svg_path.js';

export function buildCurve(raw: RawCurve, ctx: BuildContext): CurveShape {
  switch (raw.type) {
    case 'line':
      return buildLine(raw.id, raw.points, ctx);
    case 'polyline':
      return buildPolyline(raw.id, raw.points, ctx);
    case 'spline':
      return buildSpline(raw.id, raw.points, ctx);
    case 'arc':
      return buildArc(raw.id, raw.center, raw.radius, raw.startDeg, raw.endDeg);
    case 'svg':
      return buildSvg(raw.id, raw.path, ctx);
  }
}

/** Points that define a curve: its points, an arc's bounding square, svg end and control points. */
function definingPoints(raw: RawCurve): Vec2[] {
  switch (raw.type) {
    case 'line':
    case 'polyline':
    case 'spline':
      return [...raw.points];
    case 'arc': {
      const [x, y] = raw.center;
      const r = Math.abs(raw.radius);
      return [
        [x - r, y - r],
        [x + r, y + r],
      ];
    }
    case 'svg':
      return raw.path.segments.flatMap((s): Vec2[] => {
        if (s.kind === 'C') return [s.from, s.c1, s.c2, s.to];
        if (s.kind === 'Q') return [s.from, s.c, s.to];
        return [s.from, s.to];
      });
  }
}

/** Diagonal of the bounding box of every defining point: the scale of the tolerance. */
export function rawExtent(curves: readonly RawCurve[]): number {
  let x0 = Infinity;
  let y0 = Infinity;
  let x1 = -Infinity;
  let y1 = -Infinity;
  for (const c of curves) {
    for (const [x, y] of definingPoints(c)) {
      x0 = Math.min(x0, x);
      y0 = Math.min(y0, y);
      x1 = Math.max(x1, x);
      y1 = Math.max(y1, y);
    }
  }
  return x1 >= x0 ? Math.hypot(x1 - x0, y1 - y0) : 0;
}
