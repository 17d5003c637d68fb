// A `polyline` curve: straight segments; a vertex is a corner only where the turn
// exceeds the corner angle, otherwise it stays inside a piece. Closed when its
// first and last points coincide.

import { GeometryError, type Vec2 } from './types.js';
import type { CurveShape, BuildContext } from './curve_shape.js';
import { linePiece, splitAtCorners } from './piece.js';
import { dist } from './vec.js';

/** Drop consecutive repeats (within tol): they carry no shape and would make zero-length segments. */
export function dedupePoints(points: readonly Vec2[], tol: number): Vec2[] {
  const out: Vec2[] = [];
  for (const p of points) {
    const last = out[out.length - 1];
    if (last === undefined || dist(last, p) > tol) out.push(p);
  }
  return out;
}

/**
 * Distinct points of a point-list curve and whether it closes. A closed list keeps its
 * last point exactly equal to the first, so the curve ends where it starts.
 */
export function closedPointList(
  id: string,
  kind: string,
  points: readonly Vec2[],
  tol: number,
  minOpen: number,
): { points: Vec2[]; closed: boolean } {
  const pts = dedupePoints(points, tol);
  const closed = pts.length >= 3 && dist(pts[0]!, pts[pts.length - 1]!) <= tol;
  if (closed) pts[pts.length - 1] = pts[0]!;
  const distinct = closed ? pts.length - 1 : pts.length;
  const needed = closed ? 3 : minOpen;
  if (distinct < needed) {
    if (distinct <= 1 && points.length >= 2) {
      throw new GeometryError('zero-length', `curve "${id}" (${kind}) has zero length: all its points coincide`);
    }
    throw new GeometryError(
      'too-few-points',
      `curve "${id}" (${kind}) has ${distinct} distinct point${distinct === 1 ? '' : 's'}; ` +
        `a${closed ? ' closed' : 'n open'} ${kind} needs at least ${needed}`,
    );
  }
  return { points: pts, closed };
}

/**
 * The points without those closer than `featureTol` to the point kept before them
 * (SMALL_FEATURE_RELATIVE in parse_geometry.ts); the two ends stay (they join other
 * curves), so a short last segment drops the point before the end instead. Returns
 * the input when that would leave fewer than `keep` points.
 */
export function mergeShortSegments(points: readonly Vec2[], featureTol: number, keep: number): readonly Vec2[] {
  if (!(featureTol > 0) || points.length <= keep) return points;
  const out: Vec2[] = [points[0]!];
  for (let i = 1; i + 1 < points.length; i++) if (dist(out[out.length - 1]!, points[i]!) > featureTol) out.push(points[i]!);
  const end = points[points.length - 1]!;
  while (out.length > 1 && dist(out[out.length - 1]!, end) <= featureTol) out.pop();
  out.push(end);
  return out.length >= keep ? out : points;
}

export function buildPolyline(id: string, points: readonly Vec2[], ctx: BuildContext): CurveShape {
  const deduped = closedPointList(id, 'polyline', points, ctx.tol, 2);
  const pts = mergeShortSegments(deduped.points, ctx.featureTol ?? 0, deduped.closed ? 4 : 2);
  const closed = deduped.closed;
  const segments = [];
  for (let i = 0; i + 1 < pts.length; i++) segments.push(linePiece(pts[i]!, pts[i + 1]!));
  return { type: 'polyline', closed, pieces: splitAtCorners(segments, ctx.cornerRad) };
}
