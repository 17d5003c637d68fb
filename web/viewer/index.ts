// crossquad/viewer: draws what the library computes, with three.js (a peer
// dependency of the package: install `three` beside `crossquad` to use this module).
//
//   import { createMesher } from 'crossquad';
//   import { createViewer, showResult, fitResult } from 'crossquad/viewer';
//   const viewer = createViewer(document.getElementById('view')!);
//   const result = (await createMesher()).mesh(geometry);
//   showResult(viewer, result);
//   fitResult(viewer, result);
//
// The demo and the walkthrough use this module as any page would.
export { createViewer, LAYER_ORDER } from './viewer.js';
export type { Viewer, LayerName, Bounds, WorldPoint, PointerHooks, PressHandler } from './viewer.js';
export { showResult, showField, clearResult, availableLayers, fitResult, glyphSpacing, singularityXY, GLYPH_SPACING_H } from './scene.js';
export type { ViewableResult, FieldView } from './scene.js';
export { thinLines, thickLines, triangleFill, vertexScalarFill, quadFill, blockFill, markers, segmentColours } from './layers.js';
export {
  triangleEdgeSegments,
  boundarySegments,
  glyphVertices,
  crossSegments,
  vectorSegments,
  axisSegments,
  polylineSegments,
  layoutDrawing,
  quadEdgeSegments,
  triangleMinAngles,
  quadMinAngles,
} from './stage_data.js';
export type { Segments, LayoutDrawing } from './stage_data.js';
export * from '../lib/palette.js';
export { CrossquadViewElement, defineCrossquadView, layerNamesOf } from './crossquad_view.js';
