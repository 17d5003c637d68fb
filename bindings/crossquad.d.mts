// Hand-written types of the Embind module (Emscripten 3.1.6 cannot emit them).
// Keep in step with bindings/embind.cpp.

export interface CoreMeshInput {
  positions: Float64Array;
  triangles: Uint32Array;
  triangleDomain: Int32Array;
  constrainedEdges: Uint32Array;
  constrainedEdgeCurve: Int32Array;
  tangentVertex: Uint32Array;
  tangentCurve: Int32Array;
  tangentDirection: Float64Array;
  cornerVertices: Uint32Array;
  domainCount: number;
  curveCount: number;
}

export interface CoreMeshSummary {
  vertices: number;
  triangles: number;
  edges: number;
  constrainedEdges: number;
  interfaceEdges: number;
  constrainedVertices: number;
  loopsPerDomain: Int32Array;
  areaPerDomain: Float64Array;
  minEdgeLength: number;
  maxEdgeLength: number;
  minAngleDeg: number;
  maxAngleDeg: number;
  obtuseOppositeConstrained: number;
}

export interface CoreFailure {
  ok: false;
  /** 'input': the data handed in is wrong; 'internal': the core failed. */
  errorKind: 'input' | 'internal';
  error: string;
}

export type CoreResult<T> = ({ ok: true } & T) | CoreFailure;

export interface CrossquadModule {
  analyzeTriangulation(input: CoreMeshInput): CoreResult<{ summary: CoreMeshSummary }>;
  HEAP8: Int8Array;
}

export interface CrossquadModuleOptions {
  wasmBinary?: ArrayBuffer | Uint8Array;
  locateFile?: (path: string, prefix: string) => string;
  instantiateWasm?: (
    imports: WebAssembly.Imports,
    done: (instance: WebAssembly.Instance) => void,
  ) => object;
}

declare function createCrossquadModule(options?: CrossquadModuleOptions): Promise<CrossquadModule>;
export default createCrossquadModule;
