// The pipeline as a user calls it: geometry JSON in, every stage's result and the
// report out. One short function per stage, called in order (DESIGN.md).
import { findGeometricCorners, type GeometricCorner } from './analysis/corners.js';
import { loadCrossquadModule, type CrossquadModule, type LoadModuleOptions } from './core/load_module.js';
import { Session, type CoreField, type CoreLayout, type CoreSingularities, type FieldIterationInfo, type FieldSolveOptions } from './core/session.js';
import { unwrapCoreResult } from './core/unwrap.js';
import { InputError } from './errors.js';
import { parseGeometry } from './geometry/parse_geometry.js';
import type { Geometry, GeometryOptions } from './geometry/types.js';
import type { Report } from './report.js';
import { triangulate } from './triangulation/triangulate.js';
import type { Triangulation } from './triangulation/types.js';
import type { CoreMeshInput, CoreMeshSummary } from '../../build-wasm/crossquad.mjs';

export type MeshMode = 'joint' | 'separate';

export interface MeshOptions extends GeometryOptions {
  /** Target quad edge length. Default: bounding box diagonal / 50. */
  size?: number;
  /** Background triangulation edge length. Default: min(size, diagonal / 100). */
  backgroundSize?: number;
  mode?: MeshMode;
  /** Normalisation method and tolerance of the field solve (section 2.4). */
  field?: FieldSolveOptions;
  /** Called after every normalisation iteration; return false to stop. */
  onFieldIteration?: (info: FieldIterationInfo) => boolean | void;
}

export interface ResolvedMeshOptions {
  size: number;
  backgroundSize: number;
  mode: MeshMode;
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
  options: ResolvedMeshOptions;
  report: Report;
}

function checkPositive(name: string, value: number | undefined): void {
  if (value !== undefined && !(Number.isFinite(value) && value > 0))
    throw new InputError(`option ${name} must be a positive finite number, got ${String(value)}`);
}

/** The defaults of ../shared/CONTRACT.md section 2. */
export function resolveMeshOptions(geometry: Geometry, options: MeshOptions): ResolvedMeshOptions {
  checkPositive('size', options.size);
  checkPositive('backgroundSize', options.backgroundSize);
  const mode = options.mode ?? 'joint';
  if (mode !== 'joint' && mode !== 'separate') throw new InputError(`option mode must be "joint" or "separate", got "${String(mode)}"`);
  const size = options.size ?? geometry.diagonal / 50;
  const backgroundSize = options.backgroundSize ?? Math.min(size, geometry.diagonal / 100);
  // A background finer than this would take minutes for nothing (about 1e7 triangles).
  const finest = geometry.diagonal / 4000;
  if (backgroundSize < finest)
    throw new InputError(`backgroundSize ${backgroundSize} is finer than diagonal / 4000 = ${finest}; use a larger --background-size`);
  return { size, backgroundSize, mode };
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

function elapsed(start: number): number {
  return Math.round((performance.now() - start) * 100) / 100;
}

export class Mesher {
  readonly module: CrossquadModule;

  constructor(module: CrossquadModule) {
    this.module = module;
  }

  /** Check a triangulation in the core: adjacency, orientation, tags, figures. */
  analyzeTriangulation(geometry: Geometry, triangulation: Triangulation): CoreMeshSummary {
    const result = this.module.analyzeTriangulation(coreMeshInput(geometry, triangulation));
    return unwrapCoreResult(result, 'background triangulation').summary;
  }

  /** Run every stage that exists on `input` (geometry JSON text, object or parsed Geometry). */
  mesh(input: unknown, options: MeshOptions = {}): MeshResult {
    const started = performance.now();
    const geometry = isGeometry(input) ? input : parseGeometry(input, options);
    const resolved = resolveMeshOptions(geometry, options);
    const corners = findGeometricCorners(geometry);

    const triangulateStart = performance.now();
    const triangulation = triangulate(geometry, { size: resolved.backgroundSize });
    const triangulateMs = elapsed(triangulateStart);

    const coreStart = performance.now();
    const session = new Session(this.module, coreMeshInput(geometry, triangulation));
    let field: CoreField, singularities: CoreSingularities, layout: CoreLayout, layoutSvg: string;
    let fieldMs: number, singularitiesMs: number, layoutMs: number;
    try {
      const fieldStart = performance.now();
      field = session.solveField(options.field ?? {}, options.onFieldIteration);
      fieldMs = elapsed(fieldStart);
      const singularitiesStart = performance.now();
      singularities = session.findSingularities();
      singularitiesMs = elapsed(singularitiesStart);
      const layoutStart = performance.now();
      layout = session.buildLayout({ mode: resolved.mode });
      layoutMs = elapsed(layoutStart);
      layoutSvg = session.layoutSvg();
    } finally {
      session.dispose();
    }
    const coreSummary = session.summary;
    const coreMs = elapsed(coreStart) - fieldMs - singularitiesMs - layoutMs;

    const q = triangulation.quality;
    const warnings: string[] = [];
    if (!field.converged)
      warnings.push(
        field.cancelled
          ? `field normalisation cancelled after ${field.iterations} iterations`
          : `field normalisation did not converge in ${field.iterations} iterations (last change ${field.finalMaxChange.toExponential(2)})`,
      );
    for (const loop of singularities.loops)
      if (!loop.resolved)
        warnings.push(
          `boundary loop ${loop.loop} of domain "${geometry.domains[loop.domain]?.id}" is under-resolved: the field winds ` +
            `${loop.discreteWinding} times along it, the geometry says ${loop.geometricWinding}; use a smaller --background-size`,
        );
    for (const d of layout.defects)
      warnings.push(`layout: ${d.what} near (${d.x.toPrecision(4)}, ${d.y.toPrecision(4)})${d.repaired ? ' (repaired)' : ''}`);
    if (q.obtuseOppositeConstrained > 0)
      warnings.push(`${q.obtuseOppositeConstrained} triangles have an obtuse angle opposite a boundary or interface edge`);
    const report: Report = {
      input: {
        domains: geometry.domains.length,
        curves: geometry.curves.length,
        corners: corners.length,
        concaveCorners: corners.filter((c) => c.concave).length,
      },
      triangulation: {
        vertices: coreSummary.vertices,
        triangles: coreSummary.triangles,
        minAngleDeg: coreSummary.minAngleDeg,
        p1MinAngleDeg: q.p1MinAngleDeg,
        maxAngleDeg: coreSummary.maxAngleDeg,
        minEdgeOverH: coreSummary.minEdgeLength / resolved.backgroundSize,
        maxEdgeOverH: coreSummary.maxEdgeLength / resolved.backgroundSize,
        obtuseOppositeConstrained: coreSummary.obtuseOppositeConstrained,
        boundaryVertices: coreSummary.constrainedVertices,
        constrainedEdges: coreSummary.constrainedEdges,
        interfaceEdges: coreSummary.interfaceEdges,
        refinementRounds: q.refinementRounds,
      },
      field: {
        iterations: field.iterations,
        energyLinear: field.energyLinear,
        energyFinal: field.energyFinal,
        maxNormDeviation: field.maxNormDeviation,
        linearSolves: field.linearSolves,
        solver: field.solver,
        converged: field.converged,
      },
      singularities: {
        valence3: singularities.valence3,
        valence5: singularities.valence5,
        list: singularities.singularities.map((s) => ({
          x: s.x,
          y: s.y,
          valence: s.valence,
          domain: geometry.domains[s.domain]?.id ?? String(s.domain),
        })),
        concaveCorners: singularities.concaveCorners.length,
        boundaryResolved: singularities.boundaryResolved,
      },
      layout: {
        blocks: layout.blocks.length,
        threeSided: layout.threeSided,
        separatrices: layout.separatrices.length,
        defects: layout.defects.length,
        unrepairedDefects: layout.defects.filter((d) => !d.repaired).length,
        smallestBlockSideOverH: layout.smallestBlockSide / layout.h,
      },
      options: resolved,
      timingsMs: { triangulate: triangulateMs, mesh: coreMs, field: fieldMs, singularities: singularitiesMs, separatrices: Math.round(layout.secondsSeparatrices * 1e5) / 100, layout: layoutMs, total: elapsed(started) },
      warnings,
    };
    return { geometry, corners, triangulation, coreSummary, field, singularities, layout, layoutSvg, options: resolved, report };
  }
}

function isGeometry(value: unknown): value is Geometry {
  return typeof value === 'object' && value !== null && 'diagonal' in value && 'vertices' in value && 'bbox' in value;
}

/** Load the WebAssembly core and return a mesher bound to it. */
export async function createMesher(options: LoadModuleOptions = {}): Promise<Mesher> {
  return new Mesher(await loadCrossquadModule(options));
}
