// The pipeline as a user calls it: geometry JSON in, every stage's result and the
// report out. `mesh` runs the stages of PipelineRun in order (DESIGN.md); a failing
// stage throws with the report of the stages that did run attached.
import type { GeometricCorner } from './analysis/corners.js';
import { checkQualityFloor, QUALITY_FLOOR, SHARP_CORNER_DEG, type QualityFloorCheck } from './analysis/quality_floor.js';
import {
  backgroundSizeLadder,
  isRetriable,
  resolveRetries,
  retryFits,
  retryWarning,
  RETRY_TRIANGLE_BUDGET,
  type RetryAttempt,
} from './background_retry.js';
import { loadCrossquadModule, type CrossquadModule, type LoadModuleOptions } from './core/load_module.js';
import type { CoreField, CoreLayout, CoreQuadMesh, CoreSingularities, FieldIterationInfo, FieldSolveOptions } from './core/session.js';
import { InputError, InternalError } from './errors.js';
import { parseGeometry } from './geometry/parse_geometry.js';
import { GeometryError, type Geometry, type GeometryOptions } from './geometry/types.js';
import type { StructuredGrid } from './io/plot3d.js';
import { PipelineRun, type MeshMode, type ResolvedMeshOptions } from './pipeline_run.js';
import { meshWithBoundaryLayers } from './boundary_layer/mesh_with_layers.js';
import { buildReport } from './report_builder.js';
import type { CompleteReport } from './report.js';
import type { Triangulation } from './triangulation/types.js';
import type { CoreMeshSummary } from '../../build-wasm/crossquad.mjs';

export { coreMeshInput, PipelineRun } from './pipeline_run.js';
export type { MeshMode, ResolvedMeshOptions } from './pipeline_run.js';

export interface MeshOptions extends GeometryOptions {
  /** Target quad edge length. Default: bounding box diagonal / 50. */
  size?: number;
  /** Background triangulation edge length. Default: diagonal / 100 (defaultBackgroundSize); finer in gaps between loops narrower than 1.5 times it. */
  backgroundSize?: number;
  mode?: MeshMode;
  /**
   * Mesh a mirror-symmetric input (one axis, or two perpendicular ones, that cross
   * the boundary only at smooth points) on its half or quarter and reflect the
   * results, so that field, layout and quads are exactly symmetric. Default true.
   */
  symmetry?: boolean;
  /** Normalisation method and tolerance of the field solve (section 2.4). */
  field?: FieldSolveOptions;
  /** Called after every normalisation iteration; return false to stop. */
  onFieldIteration?: (info: FieldIterationInfo) => boolean | void;
  /**
   * How many other background sizes to try when a run fails after the input checks
   * (background_retry.ts; default: all 12 of the ladder; 0: fail at once). Every
   * retry is listed in report.retries and in a warning.
   */
  retries?: number;
}

export interface MeshResult {
  geometry: Geometry;
  corners: GeometricCorner[];
  triangulation: Triangulation;
  /** The core's own check of the triangulation (computed in C++). */
  coreSummary: CoreMeshSummary;
  field: CoreField;
  singularities: CoreSingularities;
  layout: CoreLayout;
  /** The layout drawn as SVG (boundary, separatrices, singularities, blocks). */
  layoutSvg: string;
  quads: CoreQuadMesh;
  options: ResolvedMeshOptions;
  report: CompleteReport;
  /**
   * With boundary layers: the domain less the layers, which the stages above (triangulation,
   * field, layout) were solved on; `quads` is its mesh with the layers' strips added.
   */
  layersGeometry?: Geometry;
  /**
   * With boundary layers: the strips as structured grids (each offset run, each fan's
   * whole layers, each quad of a fan's first layer), beside the outer mesh's grids in
   * `quads` (io/plot3d.ts meshGrids gives both).
   */
  layerGrids?: StructuredGrid[];
}

/** The stages `mesh` runs, in order, as `onProgress` names them. */
export type MeshStage = 'triangulate' | 'field' | 'singularities' | 'separatrices' | 'quads';

export interface MeshRunControl {
  /**
   * Called after each stage with the stage just finished and how many of the 5 are
   * done; a retried run (MeshOptions.retries) counts again from 1 on each attempt.
   */
  onProgress?: (stage: MeshStage, done: number, total: number) => void;
  /**
   * Checked between stages and after every field iteration: once aborted, the run
   * stops and throws `signal.reason` (the WebAssembly memory is freed). A run in a
   * Web Worker (createWorkerMesher) is also stopped mid-stage.
   */
  signal?: AbortSignal;
}

function checkPositive(name: string, value: number | undefined): void {
  if (value !== undefined && !(Number.isFinite(value) && value > 0))
    throw new InputError(`option ${name} must be a positive finite number, got ${String(value)}`);
}

/**
 * The default background size: diagonal / 100 whatever the quad size (the paper's
 * point: the partition is made once, and refining the quads must not refine the
 * field solve; at the paper's 9000-quad case this is 7,000 instead of 19,000
 * triangles, the same blocks, 2.5 times less field time). A gap between two loops of
 * a domain narrower than 1.5 times it (the aerofoil's slots) is resolved by the
 * triangulation itself, finer there only (TriangulationOptions.gradeNarrowGaps): the
 * default was once lowered to 1.5 times the narrowest gap everywhere, which put the
 * aerofoil's 6 x 4 box at its slots' resolution (25,828 vertices instead of 5,827).
 */
export function defaultBackgroundSize(geometry: Geometry): number {
  return geometry.diagonal / 100;
}

/** The defaults of ../shared/CONTRACT.md section 2. */
export function resolveMeshOptions(geometry: Geometry, options: MeshOptions): ResolvedMeshOptions {
  checkPositive('size', options.size);
  checkPositive('backgroundSize', options.backgroundSize);
  const mode = options.mode ?? 'joint';
  if (mode !== 'joint' && mode !== 'separate') throw new InputError(`option mode must be "joint" or "separate", got "${String(mode)}"`);
  const size = options.size ?? geometry.diagonal / 50;
  const backgroundSize = options.backgroundSize ?? defaultBackgroundSize(geometry);
  // A background finer than this would take minutes for nothing (about 1e7 triangles).
  const finest = geometry.diagonal / 4000;
  if (backgroundSize < finest)
    throw new InputError(`backgroundSize ${backgroundSize} is finer than diagonal / 4000 = ${finest}; use a larger --background-size`);
  // More than about 1e7 quads would exhaust the 2 GB WebAssembly heap.
  if (size < geometry.diagonal / 5000) throw new InputError(`size ${size} is finer than diagonal / 5000 = ${geometry.diagonal / 5000}`);
  if (options.symmetry !== undefined && typeof options.symmetry !== 'boolean')
    throw new InputError(`option symmetry must be true or false, got ${String(options.symmetry)}`);
  // A segment count (or a grading) on a curve that a mirror axis cuts would have to be
  // shared out between its halves: such inputs are meshed whole.
  const fixedCounts =
    geometry.sizeField !== undefined ||
    (geometry.boundaryLayers?.length ?? 0) > 0 ||
    geometry.curves.some((c) => c.segments !== undefined || c.grading !== undefined);
  return { size, backgroundSize, mode, symmetry: (options.symmetry ?? true) && !fixedCounts };
}

function isGeometry(value: unknown): value is Geometry {
  return typeof value === 'object' && value !== null && 'diagonal' in value && 'vertices' in value && 'bbox' in value;
}

export class Mesher {
  readonly module: CrossquadModule;

  constructor(module: CrossquadModule) {
    this.module = module;
  }

  /** Parse and check the input and options; the stages then run one call at a time. */
  start(input: unknown, options: MeshOptions = {}): PipelineRun {
    const geometry = isGeometry(input) ? input : parseGeometry(input, options);
    if (geometry.boundaryLayers && geometry.boundaryLayers.length > 0)
      throw new InputError('a geometry with "boundaryLayers" is meshed by mesh(), not stage by stage');
    return new PipelineRun(this.module, geometry, resolveMeshOptions(geometry, options));
  }

  /**
   * Run every stage on `input` (geometry JSON text, object or parsed Geometry). When a
   * stage fails for a reason that may be an accident of the background triangulation,
   * the run is repeated on other background sizes (options.retries); the error thrown
   * when all fail is the first attempt's, with its partial report and results.
   */
  mesh(input: unknown, options: MeshOptions = {}, control: MeshRunControl = {}): MeshResult {
    const started = performance.now();
    const { signal } = control;
    if (signal?.aborted) throw signal.reason ?? new DOMException('crossquad run aborted', 'AbortError');
    const geometry = isGeometry(input) ? input : parseGeometry(input, options);
    const resolved = resolveMeshOptions(geometry, options);
    if (geometry.boundaryLayers && geometry.boundaryLayers.length > 0)
      return meshWithBoundaryLayers(this, geometry, resolved.backgroundSize, options, control);
    const retries = resolveRetries(options.retries);
    const sizes = backgroundSizeLadder(resolved.backgroundSize, retries, geometry.diagonal / 4000);
    const attempts: RetryAttempt[] = [];
    let firstError: unknown;
    let firstTriangles = 0; // of the first attempt's background triangulation
    let spent = 0; // estimated triangles of the retries so far (RETRY_TRIANGLE_BUDGET)
    let skipped = 0;
    for (const backgroundSize of sizes) {
      if (attempts.length > 0) {
        const total = retryFits(sizes[0]!, firstTriangles, backgroundSize, spent);
        if (total === undefined) {
          ++skipped;
          continue;
        }
        spent = total;
      }
      // A symmetric input meshed on its half or quarter that fails is tried on the
      // whole domain on the same background before the next size (unless retries: 0).
      let symmetry = resolved.symmetry;
      for (;;) {
        const run = new PipelineRun(this.module, geometry, { ...resolved, backgroundSize, symmetry });
        try {
          let result = this.meshOnce(run, options, control, started);
          if (attempts.length === 0 && retries > 0 && options.backgroundSize === undefined)
            result = this.refineForQuality(result, geometry, { ...resolved, backgroundSize, symmetry }, options, control, started);
          if (attempts.length > 0) {
            result.report.retries = attempts;
            result.report.warnings.unshift(retryWarning(attempts, backgroundSize));
          }
          return result;
        } catch (error) {
          firstError ??= error;
          const aborted = signal?.aborted && error === (signal.reason ?? error);
          if (aborted || !isRetriable(error)) throw attempts.length === 0 ? error : withRetries(error, attempts, 0);
          if (attempts.length === 0) firstTriangles = (error as InternalError).partialReport?.triangulation?.triangles ?? 0;
          const stage = (error as InternalError).stage ?? 'unknown';
          const message = error instanceof Error ? error.message : String(error);
          attempts.push({ backgroundSize, stage: run.mirrorAxes.length > 0 ? `${stage} (on the symmetric part)` : stage, error: message });
          if (run.mirrorAxes.length === 0 || retries === 0) break;
          symmetry = false;
        }
      }
    }
    throw withRetries(firstError, attempts.slice(1), skipped);
  }

  /**
   * A mesh with quads below the quality floor (analysis/quality_floor.ts) is meshed
   * again on a background half as fine, once, when the retries' triangle budget allows:
   * what stays below the floor on real shapes is a feature smaller than the background
   * edges (an icon's serif notch 0.003 deep at a background size of 0.014), where the
   * field and so the layout are not resolved; a finer quad size alone does not help
   * (the notch keeps its 0.21 at a fifth of the quad size), a finer background does
   * (0.46). The better of the two meshes is kept (fewer quads below, then the higher
   * minimum); report.qualityRefinement says what was tried.
   */
  private refineForQuality(
    first: MeshResult,
    geometry: Geometry,
    resolved: ResolvedMeshOptions,
    options: MeshOptions,
    control: MeshRunControl,
    started: number,
  ): MeshResult {
    const before = checkQualityFloor(first.quads, first.corners);
    if (before.below === 0) return first;
    const finer = resolved.backgroundSize / 2;
    const triangles = first.report.triangulation.triangles;
    if (finer < geometry.diagonal / 4000 || retryFits(resolved.backgroundSize, triangles, finer, 0) === undefined) {
      first.report.warnings.push(qualityFloorWarning(before, undefined));
      return first;
    }
    let second: MeshResult | undefined;
    try {
      second = this.meshOnce(new PipelineRun(this.module, geometry, { ...resolved, backgroundSize: finer }), options, control, started);
    } catch (error) {
      if (control.signal?.aborted) throw error;
    }
    const after = second ? checkQualityFloor(second.quads, second.corners) : undefined;
    const better =
      second !== undefined &&
      after !== undefined &&
      (after.below < before.below ||
        (after.below === before.below && second.report.quad.scaledJacobian.min > first.report.quad.scaledJacobian.min));
    const kept = better ? second! : first;
    kept.report.qualityRefinement = {
      backgroundSize: resolved.backgroundSize,
      below: before.below,
      worst: before.worst ? { scaledJacobian: before.worst.scaledJacobian, floor: before.worst.floor, at: before.worst.at } : undefined,
      finerBackgroundSize: finer,
      finerBelow: after?.below,
      kept: better ? 'finer' : 'first',
    };
    kept.report.warnings.unshift(qualityFloorWarning(before, { finer, after, kept: better }));
    return kept;
  }

  /** One attempt: every stage on `run`, which is disposed of on return. */
  private meshOnce(run: PipelineRun, options: MeshOptions, control: MeshRunControl, started: number): MeshResult {
    const { signal, onProgress } = control;
    const stopIfAborted = (): void => {
      if (signal?.aborted) throw signal.reason ?? new DOMException('crossquad run aborted', 'AbortError');
    };
    let done = 0;
    let stage: MeshStage = 'triangulate';
    let layoutSvg: string | undefined;
    const finished = (next: MeshStage): void => {
      onProgress?.(stage, ++done, 5);
      stage = next;
      stopIfAborted();
    };
    try {
      run.triangulate();
      finished('field');
      run.solveField(options.field ?? {}, (info) => {
        const goOn = options.onFieldIteration?.(info);
        return goOn !== false && !signal?.aborted;
      });
      finished('singularities');
      run.findSingularities();
      finished('separatrices');
      run.partition();
      layoutSvg = run.layoutSvg();
      finished('quads');
      run.meshBlocks();
      onProgress?.('quads', ++done, 5);
      stopIfAborted();
      // Every stage ran, so every section is there.
      const report = buildReport(run, performance.now() - started) as CompleteReport;
      return {
        geometry: run.geometry,
        corners: run.corners,
        triangulation: run.triangulation!,
        coreSummary: run.coreSummary!,
        field: run.field!,
        singularities: run.singularities!,
        layout: run.layout!,
        layoutSvg: layoutSvg!,
        quads: run.quads!,
        options: run.options,
        report,
      };
    } catch (error) {
      if (error instanceof GeometryError || (signal?.aborted && error === (signal.reason ?? error))) throw error;
      // Attach what did run, so a caller (the CLI's --report) can show it.
      const partial = buildReport(run, performance.now() - started);
      const message = error instanceof Error ? error.message : String(error);
      const wrapped = error instanceof InputError || error instanceof InternalError ? error : new InternalError(message);
      if (wrapped instanceof InternalError) wrapped.stage = stage;
      // Not retried (background_retry.ts): the module may be in a bad state.
      if (wrapped instanceof InternalError && !isRetriable(error)) wrapped.retriable = false;
      wrapped.partialReport = { ...partial, error: { message } };
      // Typed arrays of the stages that ran, so a viewer can still draw them.
      wrapped.partialResults = {
        triangulation: run.triangulation,
        field: run.field,
        singularities: run.singularities,
        layout: run.layout,
        layoutSvg,
      };
      throw wrapped;
    } finally {
      run.dispose();
    }
  }
}

/** What the quality refinement did, as a warning. */
function qualityFloorWarning(
  before: QualityFloorCheck,
  tried: { finer: number; after: QualityFloorCheck | undefined; kept: boolean } | undefined,
): string {
  const w = before.worst;
  const first =
    `${before.below} quad(s) below the quality floor (${QUALITY_FLOOR}, less at corners sharper than ${SHARP_CORNER_DEG} degrees)` +
    (w ? `, the worst ${w.scaledJacobian.toFixed(3)} near (${w.at[0].toPrecision(4)}, ${w.at[1].toPrecision(4)})` : '');
  if (!tried) return `${first}; a background twice as fine would exceed the retries' budget of ${RETRY_TRIANGLE_BUDGET} triangles`;
  const result = tried.after ? `${tried.after.below} below there` : 'it failed there';
  return tried.kept
    ? `meshed again on a background of size ${tried.finer.toPrecision(3)} (half the first): the first mesh had ${first}; ${result}`
    : `the mesh has ${first}; a background of size ${tried.finer.toPrecision(3)} did no better (${result})`;
}

/** `error` (the first attempt's) with the later failed attempts in its message and report. */
function withRetries(error: unknown, later: RetryAttempt[], skipped: number): unknown {
  if ((later.length === 0 && skipped === 0) || !(error instanceof InternalError)) return error;
  const sizes = later.map((a) => a.backgroundSize.toPrecision(3)).join(', ');
  const tried = later.length > 0 ? `also failed on ${later.length} other background size(s): ${sizes}` : 'not retried';
  const budget =
    skipped > 0 ? `; ${skipped} other size(s) not tried: the retries' budget of ${RETRY_TRIANGLE_BUDGET} background triangles` : '';
  const wrapped = new InternalError(`${error.message} (${tried}${budget})`);
  wrapped.stage = error.stage;
  wrapped.partialResults = error.partialResults;
  if (error.partialReport) wrapped.partialReport = { ...error.partialReport, error: { message: wrapped.message }, retries: later };
  return wrapped;
}

/** Load the WebAssembly core and return a mesher bound to it. */
export async function createMesher(options: LoadModuleOptions = {}): Promise<Mesher> {
  return new Mesher(await loadCrossquadModule(options));
}
