// The size of the shape being edited, for the controls' default sizes (a boundary
// layer's first height, a size field's fine size): the diagonal of the parsed
// geometry's bounding box, so that a shape given only by svg paths gets its own scale.
import { parseGeometry } from '../lib/geometry/parse_geometry.js';
import type { GeometryJson } from './document.js';

/** The diagonal of the points the JSON lists (arcs by centre and radius), or 1. */
function listedPointsDiagonal(geometry: GeometryJson): number {
  let lo = [Infinity, Infinity];
  let hi = [-Infinity, -Infinity];
  const add = (x: number, y: number): void => {
    lo = [Math.min(lo[0]!, x), Math.min(lo[1]!, y)];
    hi = [Math.max(hi[0]!, x), Math.max(hi[1]!, y)];
  };
  for (const c of geometry.curves) {
    for (const p of c.points ?? []) add(p[0], p[1]);
    if (c.center && c.radius) {
      add(c.center[0] - c.radius, c.center[1] - c.radius);
      add(c.center[0] + c.radius, c.center[1] + c.radius);
    }
  }
  const d = Math.hypot(hi[0]! - lo[0]!, hi[1]! - lo[1]!);
  return Number.isFinite(d) && d > 0 ? d : 1;
}

/**
 * The bounding-box diagonal of the shape: the parsed geometry's (every curve kind,
 * svg paths included); while the sketch does not parse (mid-edit), that of the points
 * it lists.
 */
export function shapeDiagonal(geometry: GeometryJson): number {
  try {
    const d = parseGeometry(geometry).diagonal;
    if (Number.isFinite(d) && d > 0) return d;
  } catch {
    // an unfinished sketch: the listed points below
  }
  return listedPointsDiagonal(geometry);
}
