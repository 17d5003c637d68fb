// The `.json` output: the full result as plain JSON (typed arrays become arrays):
// triangulation, field, singularities, separatrices and blocks, quads, report.
import type { MeshResult } from '../mesher.js';

const plain = (a: ArrayLike<number>): number[] => Array.from(a);

function polylines(points: Float64Array, offsets: Uint32Array): number[][] {
  const out: number[][] = [];
  for (let i = 0; i + 1 < offsets.length; ++i) out.push(plain(points.subarray(2 * offsets[i]!, 2 * offsets[i + 1]!)));
  return out;
}

export function resultJson(result: MeshResult): object {
  const t = result.triangulation;
  const l = result.layout;
  const q = result.quads;
  return {
    name: result.geometry.name,
    report: result.report,
    domains: result.geometry.domains.map((d) => d.id),
    curves: result.geometry.curves.map((c) => c.id),
    corners: result.corners,
    triangulation: {
      positions: plain(t.positions),
      triangles: plain(t.triangles),
      triangleDomain: plain(t.triangleDomain),
      constrainedEdges: plain(t.constrainedEdges),
      constrainedEdgeCurve: plain(t.constrainedEdgeCurve),
    },
    field: {
      representationVectors: plain(result.field.field),
      linear: plain(result.field.linearField),
      energyHistory: plain(result.field.energyHistory),
    },
    singularities: result.singularities.singularities,
    concaveCorners: result.singularities.concaveCorners,
    separatrices: l.separatrices.map((s, i) => ({ ...s, polyline: polylines(l.separatrixPoints, l.separatrixPointOffsets)[i] })),
    layout: {
      nodes: l.nodes,
      edges: polylines(l.edgePoints, l.edgePointOffsets).map((polyline, e) => ({
        from: l.edgeFrom[e],
        to: l.edgeTo[e],
        curve: l.edgeCurve[e],
        separatrix: l.edgeSeparatrix[e],
        segments: q.edgeSegments[e],
        polyline,
      })),
      blocks: l.blocks,
      defects: l.defects,
    },
    quads: {
      vertices: plain(q.positions),
      quads: plain(q.quads),
      quadDomain: plain(q.quadDomain),
      quadBlock: plain(q.quadBlock),
      scaledJacobian: plain(q.scaledJacobian),
      minAngleDeg: plain(q.minAngleDeg),
      curveEdges: plain(q.curveEdges),
      curveEdgeCurve: plain(q.curveEdgeCurve),
    },
  };
}
