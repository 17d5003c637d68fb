// Public surface of the geometry reader.

export * from './types.js';
export { parseGeometry, RELATIVE_TOLERANCE } from './parse_geometry.js';
export { parseSvgPath } from './svg_path.js';
export type { SvgPath, SvgSegment } from './svg_path.js';
