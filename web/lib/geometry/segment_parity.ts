// A quad mesh of a domain has an even number of boundary edges (4 quads = 2 interior
// edges + boundary edges, counting each edge from each quad), so segment counts fixed
// on every curve round a domain (`"segments"`) must add up to an even number. Checked
// when the geometry is read, so that the message names the curves; the interval
// assignment then keeps the counts or says which curves it could not.
import { GeometryError, type Curve, type Domain } from './types.js';

/** Throws GeometryError('odd-segments') for a domain whose every curve has a count and whose total is odd. */
export function checkSegmentParity(
  curves: readonly Pick<Curve, 'id' | 'segments'>[],
  domains: readonly Pick<Domain, 'id' | 'loops'>[],
): void {
  for (const d of domains) {
    const used = [...new Set(d.loops.flatMap((loop) => loop.curves.map((lc) => lc.curve)))];
    if (used.length === 0 || used.some((c) => curves[c]!.segments === undefined)) continue;
    const total = used.reduce((sum, c) => sum + curves[c]!.segments!, 0);
    if (total % 2 === 0) continue;
    const list = used.map((c) => `"${curves[c]!.id}" ${curves[c]!.segments}`).join(', ');
    throw new GeometryError(
      'odd-segments',
      `domain "${d.id}": the segment counts of its curves add up to ${total} (${list}); a quad mesh of a domain has an even number of boundary edges, so change one of them by one`,
    );
  }
}
