// The final block-structured quad mesh as the library hands it out and as the file
// writers take it: flat typed arrays, like every stage.

export interface QuadMeshData {
  /** n vertices, interleaved x, y. */
  positions: Float64Array;
  /** q quads, 4 vertex indices each, counter-clockwise. */
  quads: Uint32Array;
  /** Domain index of each quad. */
  quadDomain: Int32Array;
  /** Block index of each quad. */
  quadBlock: Int32Array;
  /** Scaled Jacobian of each quad (CONTRACT.md section 3). */
  scaledJacobian: Float64Array;
  /** Mesh edges on boundary and interface curves, 2 vertex indices each. */
  curveEdges: Uint32Array;
  /** Curve index of each of those edges. */
  curveEdgeCurve: Int32Array;
}

/** Names for the physical groups of the written files. */
export interface MeshNames {
  domains: readonly string[];
  curves: readonly string[];
}
