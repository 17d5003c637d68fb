// The narrowest gap between two boundary loops of one domain (a hole near the outer
// boundary or near another hole, the slot between two aerofoil elements), from the
// exact curves, and the sites along every such gap. The layout merges separatrices
// closer than about half a background edge, so a gap narrower than the background
// size loses the lines inside it: the triangulation is graded finer there
// (triangulation/background_size.ts).
//
// Loops of a domain may share a vertex (a pinch, web/lib/geometry/pinch.ts: a hole
// whose apex touches the outer boundary). There the distance between the loops goes
// to zero by construction, like the two sides of a corner: that is no narrow gap, and
// counting it would drop the default background size to its floor (diagonal / 400)
// and make such inputs slow. Pairs of points that both lie near a vertex the two loops
// share are left out (pinchRadius); what is measured is the gap between the loops
// away from the pinch. The two sides of a pinch wedge of angle theta are
// pinchRadius * sin(theta) apart where they leave that neighbourhood: with the default
// radius of 2 * reach, a wedge of 30 degrees or more is no gap, a narrower one is a gap
// of about 2 * reach * sin(theta) (a sliver does need a finer background), never zero.
import type { Geometry, Vec2 } from '../geometry/types.js';
import { evaluateAt } from '../triangulation/sample_curves.js';

export interface LoopGap {
  /** Shortest distance between two loops of one domain. */
  width: number;
  /** The midpoint of the two closest points. */
  at: Vec2;
  domain: number;
}

/** Polyline of a curve, `perPiece` points per smooth piece (ends included). */
function curvePoints(geometry: Geometry, curve: number, perPiece: number): Vec2[] {
  const c = geometry.curves[curve]!;
  const pts: Vec2[] = [];
  const n = c.pieces.length * perPiece;
  for (let k = 0; k <= n; ++k) pts.push(evaluateAt(c, (k / n) * c.pieces.length).point);
  return pts;
}

function pointSegment(p: Vec2, a: Vec2, b: Vec2): { d: number; q: Vec2 } {
  const abx = b[0] - a[0],
    aby = b[1] - a[1];
  const l2 = abx * abx + aby * aby;
  const t = l2 > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * abx + (p[1] - a[1]) * aby) / l2)) : 0;
  const q: Vec2 = [a[0] + t * abx, a[1] + t * aby];
  return { d: Math.hypot(p[0] - q[0], p[1] - q[1]), q };
}

/** The geometry vertices two loops both pass through (pinches), per pair of loops "i,j" (i < j). */
function sharedVertices(geometry: Geometry, loops: Geometry['domains'][number]['loops']): Map<string, Vec2[]> {
  const sets = loops.map((loop) => {
    const vs = new Set<number>();
    for (const lc of loop.curves) {
      const c = geometry.curves[lc.curve]!;
      vs.add(c.startVertex);
      vs.add(c.endVertex);
    }
    return vs;
  });
  const out = new Map<string, Vec2[]>();
  for (let i = 0; i < sets.length; ++i)
    for (let j = i + 1; j < sets.length; ++j) {
      const shared = [...sets[i]!].filter((v) => sets[j]!.has(v)).map((v) => geometry.vertices[v]!.point);
      if (shared.length > 0) out.set(`${i},${j}`, shared);
    }
  return out;
}

/**
 * Every point of a domain's loops (curves sampled at `perPiece` points per piece:
 * polyline pieces are straight, exact; arcs and splines: a gap is overestimated by at
 * most the chord sag) that lies within `reach` of another loop of the same domain, with
 * that distance: the sites of the narrow gaps (the whole length of an aerofoil's slot,
 * both sides; along a long straight side only at those points: between two of them
 * the size asked rises by 0.3 times half their spacing). A pair of points both within
 * `pinchRadius` of a vertex their two loops share (a pinch) is no gap (see the file
 * comment); default 2 * reach.
 */
export function loopGapSites(geometry: Geometry, reach: number, perPiece = 64, pinchRadius = 2 * reach): LoopGap[] {
  const sites: LoopGap[] = [];
  for (const [d, domain] of geometry.domains.entries()) {
    if (domain.loops.length < 2) continue;
    const pinches = sharedVertices(geometry, domain.loops);
    const nearPinch = (la: number, lb: number, p: Vec2, q: Vec2): boolean => {
      const shared = pinches.get(la < lb ? `${la},${lb}` : `${lb},${la}`);
      if (shared === undefined) return false;
      return shared.some((v) => Math.hypot(p[0] - v[0], p[1] - v[1]) < pinchRadius && Math.hypot(q[0] - v[0], q[1] - v[1]) < pinchRadius);
    };
    // At most about 200,000 points per domain (a huge polyline is sampled at its vertices).
    let pieces = 0;
    for (const loop of domain.loops) for (const lc of loop.curves) pieces += geometry.curves[lc.curve]!.pieces.length;
    const perPieceHere = Math.max(1, Math.min(perPiece, Math.floor(200000 / pieces)));
    const loops = domain.loops.map((loop) => loop.curves.flatMap((lc) => curvePoints(geometry, lc.curve, perPieceHere)));
    // Segments in a uniform grid of cells of size `reach`, tagged with their loop.
    const cells = new Map<string, { a: Vec2; b: Vec2; loop: number }[]>();
    const key = (x: number, y: number): string => `${Math.floor(x / reach)},${Math.floor(y / reach)}`;
    for (const [li, pts] of loops.entries())
      for (let i = 0; i + 1 < pts.length; ++i) {
        const a = pts[i]!,
          b = pts[i + 1]!;
        // Cells of both ends and the midpoint: segments are shorter than a cell here.
        for (const p of [a, b, [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2] as Vec2]) {
          const k = key(p[0], p[1]);
          const list = cells.get(k) ?? [];
          if (!list.some((s) => s.a === a && s.b === b)) list.push({ a, b, loop: li });
          cells.set(k, list);
        }
      }
    for (const [li, pts] of loops.entries())
      for (const p of pts) {
        const cx = Math.floor(p[0] / reach),
          cy = Math.floor(p[1] / reach);
        let nearest: LoopGap | undefined;
        for (let dx = -1; dx <= 1; ++dx)
          for (let dy = -1; dy <= 1; ++dy)
            for (const s of cells.get(`${cx + dx},${cy + dy}`) ?? []) {
              if (s.loop === li) continue;
              const { d: dist, q } = pointSegment(p, s.a, s.b);
              if (dist < reach && (nearest === undefined || dist < nearest.width) && !nearPinch(li, s.loop, p, q))
                nearest = { width: dist, at: [(p[0] + q[0]) / 2, (p[1] + q[1]) / 2], domain: d };
            }
        if (nearest !== undefined) sites.push(nearest);
      }
  }
  return sites;
}

/** The narrowest loop-to-loop gap narrower than `reach` (loopGapSites), or undefined. */
export function narrowestLoopGap(geometry: Geometry, reach: number, perPiece = 64, pinchRadius = 2 * reach): LoopGap | undefined {
  let best: LoopGap | undefined;
  for (const site of loopGapSites(geometry, reach, perPiece, pinchRadius)) if (best === undefined || site.width < best.width) best = site;
  return best;
}
