// A typed wrapper over the core's CoreSession (bindings/embind.cpp): one background
// mesh, every stage's result on it, failures as typed errors, and the WebAssembly
// memory freed by dispose() (Embind objects are not garbage collected).
import type {
  CoreField,
  CoreLayout,
  CoreQuadMesh,
  QuadMeshCoreOptions,
  CoreMeshInput,
  CoreMeshSummary,
  CoreSession,
  CoreSingularities,
  CrossquadModule,
  FieldIterationInfo,
  FieldSolveOptions,
} from '../../../build-wasm/crossquad.mjs';
import { unwrapCoreResult } from './unwrap.js';

export type { CoreField, CoreLayout, CoreQuadMesh, QuadMeshCoreOptions, CoreSingularities, FieldIterationInfo, FieldSolveOptions };

export class Session {
  private core: CoreSession | undefined;
  readonly summary: CoreMeshSummary;
  /** With input.mirrorAxes: the unfolded full mesh every later result refers to. */
  readonly mesh: CoreMeshInput | undefined;

  constructor(module: CrossquadModule, input: CoreMeshInput) {
    this.core = new module.CoreSession();
    try {
      const loaded = unwrapCoreResult(this.core.load(input), 'background triangulation');
      this.summary = loaded.summary;
      this.mesh = loaded.mesh;
    } catch (error) {
      this.dispose();
      throw error;
    }
  }

  private get live(): CoreSession {
    if (!this.core) throw new Error('crossquad session used after dispose()');
    return this.core;
  }

  /** Paper section 2: the unit representation field. */
  solveField(options: FieldSolveOptions = {}, onIteration?: (info: FieldIterationInfo) => boolean | void): CoreField {
    return unwrapCoreResult(this.live.solveField(options, onIteration), 'cross field');
  }

  /** Paper section 3.1: singularities of the solved field, concave corners, winding checks. */
  findSingularities(): CoreSingularities {
    return unwrapCoreResult(this.live.findSingularities(), 'singularities');
  }

  /** Paper sections 3.2, 3.3: separatrices and the block layout. */
  buildLayout(options: { mode?: 'joint' | 'separate' } = {}): CoreLayout {
    return unwrapCoreResult(this.live.buildLayout(options), 'block layout');
  }

  /**
   * Paper section 4: the block-structured quad mesh. `snapToCurves` receives every
   * point the core placed on a boundary or interface curve, once, and returns them
   * moved onto the exact curves.
   */
  meshBlocks(options: QuadMeshCoreOptions, snapToCurves?: (curves: Int32Array, points: Float64Array) => Float64Array): CoreQuadMesh {
    return unwrapCoreResult(this.live.meshBlocks(options, snapToCurves), 'quad mesh');
  }

  /** The layout as an SVG picture (after buildLayout). */
  layoutSvg(): string {
    return unwrapCoreResult(this.live.layoutSvg(), 'layout picture').svg;
  }

  dispose(): void {
    this.core?.delete();
    this.core = undefined;
  }
}
