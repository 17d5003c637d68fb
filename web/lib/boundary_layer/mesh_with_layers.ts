// Boundary layers as a run: the domain less the layers (offset_loops.ts) is meshed by
// the method, the strips are filled in against its mesh (layer_strip.ts), and the whole
// mesh is measured again by the core (one definition of every quality figure). The
// stages' own results (triangulation, field, layout) are those of the domain less the
// layers: that is the domain the method partitioned.

import { findGeometricCorners } from '../analysis/corners.js';
import type { CoreQuadMesh } from '../core/session.js';
import { unwrapCoreResult } from '../core/unwrap.js';
import { InputError, InternalError } from '../errors.js';
import { parseGeometry } from '../geometry/parse_geometry.js';
import { GeometryError, type Geometry } from '../geometry/types.js';
import { fmt } from '../geometry/vec.js';
import type { MeshOptions, MeshResult, MeshRunControl, Mesher } from '../mesher.js';
import type { BoundaryLayerReport } from '../report.js';
import { inputFigures, measuredQuadFigures } from '../report_builder.js';
import { fillLayerStrips } from './layer_strip.js';
import { planOffsetLoops, type OffsetPlan } from './offset_loops.js';

/** Above this ratio of the outer mesh's first quads to the last layer a warning says how to smooth the transition. */
const OUTER_RATIO_WARNING = 5;

export function meshWithBoundaryLayers(
  mesher: Mesher,
  geometry: Geometry,
  backgroundSize: number,
  options: MeshOptions,
  control: MeshRunControl,
): MeshResult {
  const started = performance.now();
  const reducedOf = (plan: OffsetPlan): Geometry => {
    try {
      return parseGeometry(plan.input, options);
    } catch (error) {
      if (!(error instanceof GeometryError)) throw error;
      const t = plan.thickness.map((x) => fmt(x)).join(', ');
      throw new GeometryError(
        error.kind,
        `the domain less its boundary layers (thickness ${t}) is not valid: ${error.message} (a curve "<wall>~layer" is the offset of wall curve "<wall>"; fewer or thinner layers may fit)`,
      );
    }
  };
  let plan = planOffsetLoops(geometry, backgroundSize);
  let reduced = reducedOf(plan);
  let planMs = performance.now() - started;
  let result: MeshResult;
  const fallbackWarnings: string[] = [];
  try {
    result = mesher.mesh(reduced, { ...options, symmetry: false }, control);
  } catch (error) {
    // The domain less the layers is valid input, so bad input past its reading is
    // counts that cannot balance; the fans fix theirs (one segment a chord): mitres
    // where the turn allows fix none. Else, or if that fails too, the first error.
    if (!(error instanceof InputError) || plan.fanChords.length === 0) throw error;
    const t1 = performance.now();
    const mitred = planOffsetLoops(geometry, backgroundSize, { mitresForFans: true });
    if (mitred.fanChords.length === plan.fanChords.length) throw error;
    const again = reducedOf(mitred);
    const replanMs = performance.now() - t1;
    try {
      result = mesher.mesh(again, { ...options, symmetry: false }, control);
    } catch {
      throw error;
    }
    fallbackWarnings.push(
      `boundary layers: ${plan.fanChords.length - mitred.fanChords.length} fanned corner(s) meshed with mitres instead: ` +
        `the fans' chords (one segment each) could not be balanced with the blocks beside them (${error.message})`,
    );
    plan = mitred;
    reduced = again;
    planMs += replanMs;
  }
  const t0 = performance.now();
  const strip = fillLayerStrips(result.quads, result.quads.vertexCurve, reduced, geometry, plan);
  const measured = unwrapCoreResult(
    mesher.module.measureQuadMesh({
      positions: strip.mesh.positions,
      quads: strip.mesh.quads,
      quadDomain: strip.mesh.quadDomain,
      boundaryEdges: strip.boundaryEdges,
    }),
    'boundary layers',
  );
  strip.mesh.scaledJacobian.set(measured.scaledJacobian);
  const q = measured.quality;
  if (q.inverted > 0 || !q.conforming)
    throw new InternalError(
      `boundary layers: the mesh with its layers has ${q.inverted} inverted quad(s) and ${q.nonConformingEdges} non-conforming edge(s) ` +
        `(layers' thickness ${plan.thickness.map((x) => fmt(x)).join(', ')}; the outer mesh alone was valid)`,
    );
  const corners = findGeometricCorners(geometry);
  const report = result.report;
  report.input = inputFigures(geometry, corners);
  report.quad = { ...report.quad, ...measuredQuadFigures(q, geometry, corners) };
  const layers = geometry.boundaryLayers ?? [];
  report.boundaryLayers = layers.map((b, i): BoundaryLayerReport => ({
    curves: b.curves.map((c) => geometry.curves[c]!.id),
    firstHeight: b.firstHeight,
    growth: b.growth,
    layers: b.layers,
    thickness: plan.thickness[i]!,
    ...strip.figures[i]!,
  }));
  report.boundaryLayers.forEach((b, i) => {
    if (b.outerRatioMax > OUTER_RATIO_WARNING)
      report.warnings.push(
        `boundary layers: layer ${i} (curves ${b.curves.map((c) => `"${c}"`).join(', ')}): the quads next to the layers are up to ` +
          `${fmt(b.outerRatioMax)} times as high as the last layer (${fmt(b.firstHeight * b.growth ** (b.layers - 1))}); ` +
          `a "sizeField" near those curves with "sizeMin" about ${fmt(b.firstHeight * b.growth ** b.layers)}, or more layers, makes the transition smooth`,
      );
  });
  report.warnings.push(...fallbackWarnings);
  report.timingsMs['boundaryLayers'] = Math.round((planMs + performance.now() - t0) * 100) / 100;
  report.timingsMs.total = Math.round((performance.now() - started) * 100) / 100;
  // The outer mesh's blocks and grids stay as the core made them; the strips are blocks
  // of their own (quadBlock past the last block), not in blockGrids; their grids are
  // result.layerGrids.
  const quads: CoreQuadMesh = {
    ...result.quads,
    ...strip.mesh,
    vertexCurve: strip.vertexCurve,
    minAngleDeg: measured.minAngleDeg,
    valence: measured.valence,
    quality: q,
  };
  return { ...result, geometry, corners, layersGeometry: reduced, layerGrids: strip.grids, quads, report };
}
