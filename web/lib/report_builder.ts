// Builds the report (CONTRACT.md section 3) from whatever stages of a run exist, so
// that a failed run still reports the stages before the failure.
import { irregularMinimum } from './analysis/irregular_minimum.js';
import type { GeometricCorner } from './analysis/corners.js';
import type { CoreQuadQuality } from '../../build-wasm/crossquad.mjs';
import type { Geometry } from './geometry/types.js';
import type { PipelineRun } from './pipeline_run.js';
import type { InputReport, QuadReport, Report } from './report.js';

const round = (ms: number): number => Math.round(ms * 100) / 100;

function warningsOf(run: PipelineRun): string[] {
  const warnings: string[] = [];
  const { field, singularities, layout, quads, triangulation, geometry } = run;
  if (triangulation && triangulation.quality.obtuseOppositeConstrained > 0)
    warnings.push(
      `${triangulation.quality.obtuseOppositeConstrained} triangles have an obtuse angle opposite a boundary or interface edge`,
    );
  if (run.symmetryError) warnings.push(`mirror symmetry not used (the input is meshed whole): ${run.symmetryError}`);
  const summary = run.coreSummary;
  if (summary && summary.narrowPassageEdges > 0)
    warnings.push(
      `${summary.narrowPassageEdges} background edges span a passage of the domain with no vertex across it ` +
        `(narrowest ${summary.narrowestPassage.toPrecision(3)} near (${summary.narrowestPassageX.toPrecision(4)}, ` +
        `${summary.narrowestPassageY.toPrecision(4)})): the field is not resolved there; a --background-size below ` +
        `${(summary.narrowestPassage / 2).toPrecision(2)} resolves it`,
    );
  if (field && !field.converged)
    warnings.push(
      field.cancelled
        ? `field normalisation cancelled after ${field.iterations} iterations`
        : `field normalisation did not converge in ${field.iterations} iterations (last change ${field.finalMaxChange.toExponential(2)})`,
    );
  for (const loop of singularities?.loops ?? [])
    if (!loop.resolved)
      warnings.push(
        `boundary loop ${loop.loop} of domain "${geometry.domains[loop.domain]?.id}" is under-resolved: the field winds ` +
          `${loop.discreteWinding} times along it, the geometry says ${loop.geometricWinding}; use a smaller --background-size`,
      );
  // One line per kind of defect, repaired or not (a layout may repair dozens of
  // slivers): the count, the first one's location and message; the full list is in
  // the .json output.
  const byKind = new Map<string, { count: number; what: string; x: number; y: number }>();
  for (const d of layout?.defects ?? []) {
    const kind = `${d.kind}${d.repaired ? ' (repaired)' : ''}`;
    const entry = byKind.get(kind);
    if (entry) entry.count++;
    else byKind.set(kind, { count: 1, what: d.what, x: d.x, y: d.y });
  }
  for (const [kind, e] of byKind)
    warnings.push(
      `layout: ${e.count > 1 ? `${e.count} x ` : ''}${kind}, ${e.count > 1 ? 'first ' : ''}near ` +
        `(${e.x.toPrecision(4)}, ${e.y.toPrecision(4)}): ${e.what}`,
    );
  for (const w of quads?.warnings ?? []) warnings.push(`quads: ${w}`);
  return warnings;
}

export function buildReport(run: PipelineRun, totalMs: number): Report {
  const { geometry, corners, triangulation, coreSummary, field, singularities, layout, quads } = run;
  const domainId = (d: number): string => geometry.domains[d]?.id ?? String(d);
  const report: Report = {
    input: inputFigures(geometry, corners),
    options: run.options,
    timingsMs: { ...run.timingsMs, total: round(totalMs) },
    warnings: warningsOf(run),
    retries: [],
  };
  if (triangulation && coreSummary) {
    const h = run.options.backgroundSize;
    report.triangulation = {
      vertices: coreSummary.vertices,
      triangles: coreSummary.triangles,
      minAngleDeg: coreSummary.minAngleDeg,
      p1MinAngleDeg: triangulation.quality.p1MinAngleDeg,
      maxAngleDeg: coreSummary.maxAngleDeg,
      minEdgeOverH: coreSummary.minEdgeLength / h,
      maxEdgeOverH: coreSummary.maxEdgeLength / h,
      obtuseOppositeConstrained: coreSummary.obtuseOppositeConstrained,
      narrowPassageEdges: coreSummary.narrowPassageEdges,
      narrowestPassageOverH: coreSummary.narrowestPassage / h,
      boundaryVertices: coreSummary.constrainedVertices,
      constrainedEdges: coreSummary.constrainedEdges,
      interfaceEdges: coreSummary.interfaceEdges,
      refinementRounds: triangulation.quality.refinementRounds,
      finestSize: triangulation.quality.finestSize,
    };
  }
  if (run.mirrorAxes.length > 0)
    report.symmetry = {
      axes: run.mirrorAxes.map((a) => ({ point: [a.point[0], a.point[1]], direction: [a.direction[0], a.direction[1]] })),
      copies: 2 ** run.mirrorAxes.length,
      fundamentalTriangles: run.fundamentalTriangulation?.quality.triangles ?? 0,
    };
  if (field)
    report.field = {
      iterations: field.iterations,
      energyLinear: field.energyLinear,
      energyFinal: field.energyFinal,
      maxNormDeviation: field.maxNormDeviation,
      linearSolves: field.linearSolves,
      solver: field.solver,
      converged: field.converged,
    };
  if (singularities)
    report.singularities = {
      valence3: singularities.valence3,
      valence5: singularities.valence5,
      list: singularities.singularities.map((s) => ({ x: s.x, y: s.y, valence: s.valence, domain: domainId(s.domain) })),
      concaveCorners: singularities.concaveCorners.length,
      boundaryResolved: singularities.boundaryResolved,
    };
  if (layout)
    report.layout = {
      blocks: layout.blocks.length,
      threeSided: layout.threeSided,
      separatrices: layout.separatrices.length,
      defects: layout.defects.length,
      unrepairedDefects: layout.defects.filter((d) => !d.repaired).length,
      smallestBlockSideOverH: layout.smallestBlockSide / layout.h,
      defectsByKind: defectCounts(layout.defects),
    };
  if (quads) {
    report.quad = {
      ...measuredQuadFigures(quads.quality, geometry, corners),
      smoothedBlocks: quads.blockGrids.filter((b) => b.smoothed).length,
      patterns: patternUses(quads.blockGrids),
      patternConversions: quads.patternConversions,
    };
  }
  return report;
}

/** The report's input section: the geometry's counts and its corners. */
export function inputFigures(geometry: Geometry, corners: readonly GeometricCorner[]): InputReport {
  return {
    domains: geometry.domains.length,
    curves: geometry.curves.length,
    corners: corners.length,
    concaveCorners: corners.filter((c) => c.concave).length,
  };
}

/**
 * The quad section's figures that the core measures (measureQuadQuality), with the
 * geometry's Poincare-Hopf minimum beside them; per domain by id. What the quad stage
 * adds (smoothed blocks, patterns, conversions) is the caller's.
 */
export function measuredQuadFigures(
  q: CoreQuadQuality,
  geometry: Geometry,
  corners: readonly GeometricCorner[],
): Omit<QuadReport, 'smoothedBlocks' | 'patterns' | 'patternConversions'> {
  const domainId = (d: number): string => geometry.domains[d]?.id ?? String(d);
  return {
    quads: q.quads,
    triangles: q.triangles,
    vertices: q.vertices,
    irregularInterior: q.irregularInterior,
    irregularMinimum: irregularMinimum(geometry, corners),
    inverted: q.inverted,
    conforming: q.conforming,
    minAngleDeg: q.minAngleDeg,
    scaledJacobian: q.scaledJacobian,
    perDomain: Object.fromEntries(
      q.domains.map((d) => [
        domainId(d.domain),
        {
          quads: d.quads,
          irregularInterior: d.irregularInterior,
          inverted: d.inverted,
          minAngleDeg: d.minAngleDeg,
          scaledJacobian: d.scaledJacobian,
        },
      ]),
    ),
  };
}

/** Blocks and added irregular vertices per pattern, keyed by pattern name. */
function patternUses(
  grids: readonly { pattern: string; patternIrregular: number }[],
): Record<string, { faces: number; irregular: number }> {
  const uses: Record<string, { faces: number; irregular: number }> = {};
  for (const g of grids) {
    const u = (uses[g.pattern] ??= { faces: 0, irregular: 0 });
    u.faces += 1;
    u.irregular += g.patternIrregular;
  }
  return uses;
}

/** How many defects of each kind the layout has, keyed by kind name. */
function defectCounts(defects: readonly { kind: string }[]): Record<string, number> {
  const counts: Record<string, number> = {};
  for (const d of defects) counts[d.kind] = (counts[d.kind] ?? 0) + 1;
  return counts;
}
