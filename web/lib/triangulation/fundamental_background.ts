// The background of a mirror-symmetric input (src/symmetry/mirror_unfolding.hpp):
// the fundamental domain (the half or quarter, web/lib/geometry/fundamental_domain.ts)
// is triangulated, handed to the core with its axes, and the core's unfolded full
// mesh becomes the Triangulation every later stage and view refers to.
import type { CoreMeshInput } from '../../../build-wasm/crossquad.mjs';
import type { FundamentalDomain } from '../geometry/fundamental_domain.js';
import type { MirrorAxis } from '../geometry/mirror_symmetry.js';
import type { Triangulation } from './types.js';

/**
 * The core input for the fundamental domain's triangulation, from `input` (its
 * coreMeshInput against the INPUT geometry: domain and curve counts of the input):
 * curve indices of the input geometry (a cut curve is tagged with the curve it is part
 * of), axis k as curve `input.curveCount + k`, and the axes.
 */
export function fundamentalCoreInput(input: CoreMeshInput, domain: FundamentalDomain, axes: readonly MirrorAxis[]): CoreMeshInput {
  const n = input.curveCount;
  const source = (c: number): number => {
    const s = domain.sourceCurve[c];
    if (s === undefined) throw new Error(`fundamental domain: curve ${c} has no source curve`);
    return s >= 0 ? s : n + (-s - 1);
  };
  return {
    ...input,
    constrainedEdgeCurve: Int32Array.from(input.constrainedEdgeCurve, source),
    tangentCurve: Int32Array.from(input.tangentCurve, source),
    curveCount: n + axes.length,
    mirrorAxes: axes.map((a, k) => ({
      point: [a.point[0], a.point[1]],
      direction: [a.direction[0], a.direction[1]],
      curve: n + k,
      curveMirror: Int32Array.from(a.curveMirror),
    })),
  };
}

/**
 * The full domain's triangulation from the core's unfolded mesh. The quality figures
 * are the fundamental domain's (a reflection keeps every angle and length); the
 * counts are the full mesh's. `tangentPiece` is -1: the pieces are those of the cut
 * curves, which the full geometry does not have.
 */
export function unfoldedTriangulation(fundamental: Triangulation, mesh: CoreMeshInput): Triangulation {
  const boundary = new Uint8Array(mesh.positions.length / 2);
  for (const v of mesh.constrainedEdges) boundary[v] = 1;
  let boundaryVertices = 0;
  for (const b of boundary) boundaryVertices += b;
  return {
    positions: mesh.positions,
    triangles: mesh.triangles,
    triangleDomain: mesh.triangleDomain,
    constrainedEdges: mesh.constrainedEdges,
    constrainedEdgeCurve: mesh.constrainedEdgeCurve,
    tangentVertex: mesh.tangentVertex,
    tangentCurve: mesh.tangentCurve,
    tangentDirection: mesh.tangentDirection,
    tangentPiece: new Int32Array(mesh.tangentVertex.length).fill(-1),
    cornerVertices: mesh.cornerVertices,
    quality: {
      ...fundamental.quality,
      vertices: mesh.positions.length / 2,
      triangles: mesh.triangles.length / 3,
      boundaryVertices,
      constrainedEdges: mesh.constrainedEdgeCurve.length,
    },
  };
}
