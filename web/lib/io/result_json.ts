// The `.json` output: the full result as plain JSON (typed arrays become arrays).
import type { MeshResult } from '../mesher.js';

export function resultJson(result: MeshResult): object {
  const t = result.triangulation;
  return {
    name: result.geometry.name,
    report: result.report,
    domains: result.geometry.domains.map((d) => d.id),
    curves: result.geometry.curves.map((c) => c.id),
    corners: result.corners,
    triangulation: {
      positions: Array.from(t.positions),
      triangles: Array.from(t.triangles),
      triangleDomain: Array.from(t.triangleDomain),
      constrainedEdges: Array.from(t.constrainedEdges),
      constrainedEdgeCurve: Array.from(t.constrainedEdgeCurve),
    },
  };
}
