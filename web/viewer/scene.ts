// Puts a MeshResult into the viewer's layers: what a page that meshes with the
// library calls to draw every stage. The field layers can show a step-through
// snapshot instead of the final field. Stages that have not run (a failed run's
// partialResults) leave their layers empty.
import * as THREE from 'three';

import type { CoreSingularities } from '../lib/core/session.js';
import type { MeshResult } from '../lib/mesher.js';
import { COLOURS } from '../lib/palette.js';
import { markers, quadFill, thickLines, thinLines, triangleFill, blockFill, segmentColours } from './layers.js';
import {
  axisSegments,
  boundarySegments,
  crossSegments,
  glyphVertices,
  layoutDrawing,
  polylineSegments,
  quadEdgeSegments,
  triangleEdgeSegments,
  vectorSegments,
  type LayoutDrawing,
} from './stage_data.js';
import type { LayerName, Viewer } from './viewer.js';

/**
 * What the viewer draws: a MeshResult, or the stages of one that ran (the
 * triangulation at least; field, singularities, layout and quads when they ran).
 */
export type ViewableResult = Pick<MeshResult, 'triangulation' | 'geometry' | 'options'> &
  Partial<Pick<MeshResult, 'field' | 'singularities' | 'layout' | 'quads' | 'report'>>;

export interface FieldView {
  field: Float64Array;
  singularities: CoreSingularities;
}

/** Field glyphs (crosses, vectors) every this many background sizes h. */
export const GLYPH_SPACING_H = 2.5;

export function glyphSpacing(result: Pick<MeshResult, 'options'>): number {
  return GLYPH_SPACING_H * result.options.backgroundSize;
}

/** Which layers have something to draw for this result. */
export function availableLayers(result: ViewableResult | undefined): Set<LayerName> {
  const out = new Set<LayerName>();
  if (!result) return out;
  out.add('triangles').add('triangleEdges').add('boundary');
  if (result.field?.field?.length) out.add('vectors').add('crosses');
  if (result.singularities) out.add('singularities');
  const layout = layoutDrawing(result.layout);
  if (layout?.separatrices.length) out.add('separatrices');
  if (result.report?.symmetry?.axes.length) out.add('mirrorAxes');
  if (layout?.blockPolygons.length) out.add('blocks').add('blockEdges');
  if (result.quads?.quads.length) out.add('quads').add('quadEdges');
  return out;
}

export function singularityXY(s: CoreSingularities, valence: number): number[] {
  return s.singularities.filter((x) => x.valence === valence).flatMap((x) => [x.x, x.y]);
}

function singularityLayer(s: CoreSingularities): THREE.Group {
  const group = new THREE.Group();
  const corners = s.concaveCorners.flatMap((c) => [c.x, c.y]);
  if (corners.length) group.add(markers(corners, COLOURS.concaveCorner, 9));
  group.add(markers(singularityXY(s, 3), COLOURS.valence3, 13));
  group.add(markers(singularityXY(s, 5), COLOURS.valence5, 13));
  return group;
}

/** The field layers only (used by the step-through mode on every step). */
export function showField(viewer: Viewer, result: Pick<MeshResult, 'triangulation' | 'options'>, view: FieldView): void {
  const t = result.triangulation;
  const spacing = glyphSpacing(result);
  let glyphs: ReturnType<typeof glyphVertices> | undefined;
  const glyphsOnce = (): ReturnType<typeof glyphVertices> => (glyphs ??= glyphVertices(t.positions, spacing));
  viewer.setLayer('crosses', () => thickLines(crossSegments(t.positions, view.field, glyphsOnce(), 0.38 * spacing), COLOURS.cross, 1.4));
  viewer.setLayer('vectors', () => thickLines(vectorSegments(t.positions, view.field, glyphsOnce(), 0.7 * spacing), COLOURS.vector, 1.4));
  viewer.setLayer('singularities', singularityLayer(view.singularities));
}

export function showResult(viewer: Viewer, result: ViewableResult, view?: FieldView): LayoutDrawing | undefined {
  const t = result.triangulation;
  // Builders: a layer hidden when the result arrives is built when it is first shown.
  viewer.setLayer('triangles', () => triangleFill(t));
  viewer.setLayer('triangleEdges', () => thinLines(triangleEdgeSegments(t), COLOURS.triangleEdge, 0.9));
  viewer.setLayer('boundary', thickLines(boundarySegments(t), COLOURS.boundary, 2.2));
  if (result.field?.field?.length && (view || result.singularities))
    showField(viewer, result, view ?? { field: result.field.field, singularities: result.singularities! });
  else for (const name of ['crosses', 'vectors', 'singularities'] as const) viewer.setLayer(name, undefined);

  const layout = layoutDrawing(result.layout);
  viewer.setLayer(
    'separatrices',
    layout?.separatrices.length ? thickLines(polylineSegments(layout.separatrices), COLOURS.separatrix, 2.4) : undefined,
  );
  const polygons = layout?.blockPolygons;
  viewer.setLayer('blocks', polygons?.length ? () => blockFill(polygons) : undefined);
  const edges = layout?.edges;
  if (edges?.length) {
    viewer.setLayer('blockEdges', () => {
      const segments = polylineSegments(edges);
      return thickLines(segments, segmentColours(new Array<string>(segments.length / 4).fill(COLOURS.blockEdge)), 1.8);
    });
  } else viewer.setLayer('blockEdges', undefined);

  // Mirror axes: the stages ran on the part on one side of each, then were reflected.
  const axes = result.report?.symmetry?.axes ?? [];
  const { min, max } = result.geometry.bbox;
  viewer.setLayer(
    'mirrorAxes',
    axes.length ? thickLines(axisSegments(axes, min, max, 0.03 * result.geometry.diagonal), COLOURS.mirrorAxis, 1.6) : undefined,
  );

  const quads = result.quads?.quads.length ? result.quads : undefined;
  viewer.setLayer('quads', quads ? quadFill(quads) : undefined);
  viewer.setLayer('quadEdges', quads ? thinLines(quadEdgeSegments(quads), COLOURS.quadEdge) : undefined);
  return layout;
}

export function clearResult(viewer: Viewer): void {
  const names: LayerName[] = [
    'triangles',
    'triangleEdges',
    'boundary',
    'crosses',
    'vectors',
    'singularities',
    'separatrices',
    'mirrorAxes',
    'blocks',
    'blockEdges',
    'quads',
    'quadEdges',
  ];
  for (const name of names) viewer.setLayer(name, undefined);
}

/** Frames the result's geometry (its bounding box) in the view. */
export function fitResult(viewer: Viewer, result: Pick<MeshResult, 'geometry'>): void {
  const { min, max } = result.geometry.bbox;
  viewer.fit({ minX: min[0], minY: min[1], maxX: max[0], maxY: max[1] });
}
