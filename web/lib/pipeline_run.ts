// The pipeline stage by stage, for teaching views and for callers that want to look
// at (or stop after) any step: each call runs one stage of the paper on the result of
// the previous one and keeps it. `Mesher.mesh` is these calls in order.
import { findGeometricCorners, type GeometricCorner } from './analysis/corners.js';
import { loopGapSites } from './analysis/loop_gap.js';
import { projectPointsToCurves } from './analysis/project_to_curve.js';
import type { CrossquadModule } from './core/load_module.js';
import {
  Session,
  type CoreField,
  type CoreLayout,
  type CoreQuadMesh,
  type CoreSingularities,
  type FieldIterationInfo,
  type FieldSolveOptions,
} from './core/session.js';
import { InputError } from './errors.js';
import type { Geometry } from './geometry/types.js';
import { fundamentalDomain } from './geometry/fundamental_domain.js';
import { findMirrorAxes, type MirrorAxis } from './geometry/mirror_symmetry.js';
import { fundamentalCoreInput, unfoldedTriangulation } from './triangulation/fundamental_background.js';
import { GAP_RESOLUTION } from './triangulation/background_size.js';
import { triangulate } from './triangulation/triangulate.js';
import type { Triangulation } from './triangulation/types.js';
import type { CoreMeshInput, CoreMeshSummary } from '../../build-wasm/crossquad.mjs';

export type MeshMode = 'joint' | 'separate';

export interface ResolvedMeshOptions {
  size: number;
  backgroundSize: number;
  mode: MeshMode;
  /** Mesh a mirror-symmetric input on its half or quarter and reflect (exactly symmetric results). */
  symmetry: boolean;
}

/** The flat arrays the core takes (no call per element). */
export function coreMeshInput(geometry: Geometry, t: Triangulation): CoreMeshInput {
  return {
    positions: t.positions,
    triangles: t.triangles,
    triangleDomain: t.triangleDomain,
    constrainedEdges: t.constrainedEdges,
    constrainedEdgeCurve: t.constrainedEdgeCurve,
    tangentVertex: t.tangentVertex,
    tangentCurve: t.tangentCurve,
    tangentDirection: t.tangentDirection,
    cornerVertices: t.cornerVertices,
    domainCount: geometry.domains.length,
    curveCount: geometry.curves.length,
  };
}

function sizesOf(items: readonly { size: number | undefined }[]): Float64Array {
  return Float64Array.from(items, (item) => item.size ?? 0);
}

/** A knot whose two tangents differ by less than this (degrees) is no kink. */
const KINK_TURN_DEG = 1;

/**
 * Where the curves bend without a corner, as x, y pairs: the knots of their smooth
 * pieces (a polyline's vertices, joints of svg segments) where the tangent turns by
 * KINK_TURN_DEG or more (a smooth joint of two Beziers is none). The core puts a mesh
 * point on each where it can, since a chord across one cuts it off, and does not
 * slide it away.
 */
function kinkPointsOf(curves: Geometry['curves']): Float64Array {
  const xy: number[] = [];
  const du = 1e-7;
  for (const curve of curves)
    for (const piece of curve.pieces)
      for (const u of piece.knots ?? []) {
        const [ax, ay] = piece.evaluate(Math.max(0, u - du)).tangent;
        const [bx, by] = piece.evaluate(Math.min(1, u + du)).tangent;
        const turnDeg = (Math.abs(Math.atan2(ax * by - ay * bx, ax * bx + ay * by)) * 180) / Math.PI;
        if (turnDeg < KINK_TURN_DEG) continue;
        const [x, y] = piece.evaluate(u).point;
        xy.push(x, y);
      }
  return Float64Array.from(xy);
}

/**
 * The mirror axes of a geometry, found once per parsed geometry (a retried run asks
 * again). A failure of the detection never stops a run: the input is meshed whole and
 * the error becomes a warning.
 */
const axesOfGeometry = new WeakMap<Geometry, { axes: MirrorAxis[]; error?: string }>();
function mirrorAxesOf(geometry: Geometry): { axes: MirrorAxis[]; error?: string } {
  let found = axesOfGeometry.get(geometry);
  if (!found) {
    let error: string | undefined;
    const axes = findMirrorAxes(geometry, { onError: (e) => void (error = e instanceof Error ? e.message : String(e)) });
    found = error === undefined ? { axes } : { axes, error };
    axesOfGeometry.set(geometry, found);
  }
  return found;
}

/** Milliseconds each stage took. */
export type StageTimings = Partial<
  Record<'symmetry' | 'triangulate' | 'mesh' | 'field' | 'singularities' | 'separatrices' | 'layout' | 'quads', number>
>;

export class PipelineRun {
  readonly geometry: Geometry;
  readonly options: ResolvedMeshOptions;
  readonly corners: GeometricCorner[];
  readonly timingsMs: StageTimings = {};
  triangulation?: Triangulation;
  /** The mirror axes the run used (empty: the whole domain was solved). */
  mirrorAxes: MirrorAxis[] = [];
  /** Why the mirror symmetry detection failed (the input was then meshed whole). */
  symmetryError?: string;
  /** With mirror axes: the triangulation of the fundamental domain the stages ran on. */
  fundamentalTriangulation?: Triangulation;
  coreSummary?: CoreMeshSummary;
  field?: CoreField;
  singularities?: CoreSingularities;
  layout?: CoreLayout;
  quads?: CoreQuadMesh;
  private readonly module: CrossquadModule;
  private session?: Session;

  constructor(module: CrossquadModule, geometry: Geometry, options: ResolvedMeshOptions) {
    this.module = module;
    this.geometry = geometry;
    this.options = options;
    this.corners = findGeometricCorners(geometry);
  }

  private timed<T>(stage: keyof StageTimings, body: () => T): T {
    const start = performance.now();
    const result = body();
    this.timingsMs[stage] = Math.round((performance.now() - start) * 100) / 100;
    return result;
  }

  private get core(): Session {
    if (!this.session) throw new InputError('triangulate() must run before the core stages');
    return this.session;
  }

  /** The background triangulation T_h (paper 1.2), checked by the core. */
  triangulate(): Triangulation {
    this.dispose();
    const found: { axes: MirrorAxis[]; error?: string } = this.options.symmetry
      ? this.timed('symmetry', () => mirrorAxesOf(this.geometry))
      : { axes: [] };
    this.mirrorAxes = found.axes;
    this.symmetryError = found.error;
    this.fundamentalTriangulation = undefined;
    if (this.mirrorAxes.length === 0) {
      const t = this.timed('triangulate', () => triangulate(this.geometry, { size: this.options.backgroundSize }));
      this.triangulation = t;
      this.session = this.timed('mesh', () => new Session(this.module, coreMeshInput(this.geometry, t)));
      this.coreSummary = this.session.summary;
      return t;
    }
    // A mirror-symmetric input: triangulate the half (quarter), the core unfolds it.
    const axes = this.mirrorAxes;
    const { domain, half } = this.timed('triangulate', () => {
      const domain = fundamentalDomain(this.geometry, axes);
      // The gaps of the whole input (TriangulationOptions.gapSites).
      const size = this.options.backgroundSize;
      const gapSites = loopGapSites(this.geometry, size / GAP_RESOLUTION);
      return { domain, half: triangulate(domain.geometry, { size, gapSites }) };
    });
    this.fundamentalTriangulation = half;
    const session = this.timed(
      'mesh',
      () => new Session(this.module, fundamentalCoreInput(coreMeshInput(this.geometry, half), domain, axes)),
    );
    this.session = session;
    if (!session.mesh) throw new Error('the core did not return the unfolded mesh of the fundamental domain');
    this.triangulation = unfoldedTriangulation(half, session.mesh);
    this.coreSummary = session.summary;
    return this.triangulation;
  }

  /** Section 2: the unit representation field; `onIteration` sees every normalisation iteration. */
  solveField(options: FieldSolveOptions = {}, onIteration?: (info: FieldIterationInfo) => boolean | void): CoreField {
    this.field = this.timed('field', () => this.core.solveField(options, onIteration));
    return this.field;
  }

  /** Section 3.1: singularities (valence 3 and 5), concave corners, boundary winding checks. */
  findSingularities(): CoreSingularities {
    this.singularities = this.timed('singularities', () => this.core.findSingularities());
    return this.singularities;
  }

  /** Sections 3.2 and 3.3: separatrices traced from every singularity and concave corner, and the blocks. */
  partition(): CoreLayout {
    const layout = this.timed('layout', () => this.core.buildLayout({ mode: this.options.mode }));
    this.timingsMs.separatrices = Math.round(layout.secondsSeparatrices * 1e5) / 100;
    this.layout = layout;
    return layout;
  }

  /**
   * Section 3.2: the separatrices from every singularity and concave corner, as
   * polylines. The core traces them and builds the partition in one pass (the
   * clean-up of nearly coincident lines needs both), so this runs partition().
   */
  traceSeparatrices(): { separatrices: CoreLayout['separatrices']; points: Float64Array; offsets: Uint32Array } {
    const layout = this.layout ?? this.partition();
    return { separatrices: layout.separatrices, points: layout.separatrixPoints, offsets: layout.separatrixPointOffsets };
  }

  /** The layout drawn as SVG (after partition). */
  layoutSvg(): string {
    return this.core.layoutSvg();
  }

  /** Section 4: the conforming block-structured quad mesh, boundary points on the exact curves. */
  meshBlocks(): CoreQuadMesh {
    const curves = this.geometry.curves;
    const fixed = curves.some((c) => c.segments !== undefined);
    try {
      this.quads = this.timed('quads', () =>
        this.core.meshBlocks(
          {
            size: this.options.size,
            curveSizes: sizesOf(curves),
            domainSizes: sizesOf(this.geometry.domains),
            ...(fixed ? { curveSegments: Int32Array.from(curves, (c) => c.segments ?? 0) } : {}),
            ...(curves.some((c) => c.grading)
              ? {
                  curveGrading: Float64Array.from(curves, (c) => c.grading?.ratio ?? 0),
                  curveGradingBump: Int32Array.from(curves, (c) => (c.grading?.bump ? 1 : 0)),
                  curveStart: Float64Array.from(curves.flatMap((c) => [...this.geometry.vertices[c.startVertex]!.point])),
                }
              : {}),
            ...(this.geometry.sizeField
              ? { sizeField: { ...this.geometry.sizeField, curves: Int32Array.from(this.geometry.sizeField.curves) } }
              : {}),
            kinkPoints: kinkPointsOf(curves),
          },
          (curveOfPoint, points) => projectPointsToCurves(curves, curveOfPoint, points),
        ),
      );
    } catch (error) {
      // The core names curves by index ("curve #3 (7)"); the user's counts that the
      // blocks cannot keep are the user's to change: an InputError naming the curves.
      if (fixed && error instanceof Error && /keep the segment counts asked for/.test(error.message))
        throw new InputError(error.message.replace(/curve #(\d+)/g, (_, k: string) => `curve "${curves[Number(k)]?.id ?? k}"`));
      throw error;
    }
    return this.quads;
  }

  /** Frees the WebAssembly memory of the core session (results already returned stay valid). */
  dispose(): void {
    this.session?.dispose();
    this.session = undefined;
  }
}
