// Second-order (9-node) quads for the .msh and .vtk writers (`--order 2`): a node at
// the middle of every mesh edge, on the exact curve for the edges along boundaries
// and interfaces (projected onto it: for an arc, the midpoint of the arc), and one
// inside every quad where the transfinite (Coons) interpolation of its four sides
// puts the centre, x_c = (sum of the mid-side nodes) / 2 - (sum of the corners) / 4,
// so that a quad with a curved side gets its centre moved with that side.
import { projectPointsToCurves } from '../analysis/project_to_curve.js';
import type { Curve } from '../geometry/types.js';
import type { QuadMeshData } from '../quad_mesh.js';

export interface SecondOrderMesh {
  /** The corners (the first-order vertices, same indices), then the mid-side nodes, then the centres. */
  positions: Float64Array;
  /** 9 per quad: 4 corners, the mid-side nodes of sides 01, 12, 23, 30, the centre (Gmsh and VTK order). */
  quads: Uint32Array;
  /** 3 per curve edge of the first-order mesh (same order): its two ends, its mid-side node. */
  curveEdges: Uint32Array;
}

export function secondOrderMesh(mesh: QuadMeshData, curves: readonly Curve[]): SecondOrderMesh {
  const n = mesh.positions.length / 2;
  const q = mesh.quads.length / 4;
  const key = (a: number, b: number): number => (a < b ? a * n + b : b * n + a);
  const midOf = new Map<number, number>();
  const mids: number[] = [];
  for (let k = 0; k < q; ++k)
    for (let j = 0; j < 4; ++j) {
      const a = mesh.quads[4 * k + j]!,
        b = mesh.quads[4 * k + ((j + 1) % 4)]!;
      const id = key(a, b);
      if (midOf.has(id)) continue;
      midOf.set(id, n + mids.length / 2);
      mids.push(0.5 * (mesh.positions[2 * a]! + mesh.positions[2 * b]!), 0.5 * (mesh.positions[2 * a + 1]! + mesh.positions[2 * b + 1]!));
    }
  // The mid-side nodes of curve edges, onto their curves in one batch.
  const ce = mesh.curveEdges;
  const onCurve: number[] = []; // curve edges that bound a quad
  const midIndex: number[] = []; // their mid-side node, an index into mids
  for (let i = 0; i < mesh.curveEdgeCurve.length; ++i) {
    const m = midOf.get(key(ce[2 * i]!, ce[2 * i + 1]!));
    if (m === undefined) continue;
    onCurve.push(i);
    midIndex.push(m - n);
  }
  const points = Float64Array.from(midIndex.flatMap((m) => [mids[2 * m]!, mids[2 * m + 1]!]));
  const moved = projectPointsToCurves(
    curves,
    Int32Array.from(onCurve, (i) => mesh.curveEdgeCurve[i]!),
    points,
  );
  midIndex.forEach((m, k) => {
    mids[2 * m] = moved[2 * k]!;
    mids[2 * m + 1] = moved[2 * k + 1]!;
  });
  const positions = new Float64Array(2 * (n + mids.length / 2 + q));
  positions.set(mesh.positions);
  positions.set(mids, 2 * n);
  const quads = new Uint32Array(9 * q);
  const centre0 = n + mids.length / 2;
  for (let k = 0; k < q; ++k) {
    let cx = 0,
      cy = 0;
    for (let j = 0; j < 4; ++j) {
      const a = mesh.quads[4 * k + j]!,
        b = mesh.quads[4 * k + ((j + 1) % 4)]!;
      const m = midOf.get(key(a, b))!;
      quads[9 * k + j] = a;
      quads[9 * k + 4 + j] = m;
      cx += positions[2 * m]! / 2 - positions[2 * a]! / 4;
      cy += positions[2 * m + 1]! / 2 - positions[2 * a + 1]! / 4;
    }
    quads[9 * k + 8] = centre0 + k;
    positions[2 * (centre0 + k)] = cx;
    positions[2 * (centre0 + k) + 1] = cy;
  }
  const curveEdges = new Uint32Array(3 * mesh.curveEdgeCurve.length);
  for (let i = 0; i < mesh.curveEdgeCurve.length; ++i) {
    const a = ce[2 * i]!,
      b = ce[2 * i + 1]!;
    curveEdges.set([a, b, midOf.get(key(a, b)) ?? a], 3 * i);
  }
  return { positions, quads, curveEdges };
}
