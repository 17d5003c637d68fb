// Segments far below any mesh size (SMALL_FEATURE_RELATIVE x the extent) are merged
// into their neighbours by the reader: the rounding steps that icon sets and map data
// leave where a path closes or two strokes join.
import { describe, expect, it } from 'vitest';

import { parseGeometry, SMALL_FEATURE_RELATIVE } from '../../web/lib/geometry/parse_geometry.js';
import { dropHairSpikes, mergeShortSvgSegments, parseSvgPath } from '../../web/lib/geometry/svg_path.js';
import { mergeShortSegments } from '../../web/lib/geometry/polyline.js';
import type { Geometry } from '../../web/lib/geometry/types.js';

const svgLoop = (d: string): Geometry => parseGeometry({ curves: [{ id: 'p', type: 'svg', d }], domains: [{ id: 'd', loops: [['p']] }] });

/** Corners of the geometry (joints between pieces of its closed curves). */
const cornerCount = (g: Geometry): number => g.curves.reduce((n, c) => n + c.pieces.length, 0);

describe('small features of the drawing', () => {
  it('a closing step of one grid unit (whatsapp) is merged: no corners appear there', () => {
    // A unit square whose path ends 4e-5 beside its start: Z adds a 4e-5 line, two
    // sharp corners a hair apart.
    const step = svgLoop('M 0 0 L 1 0 L 1 1 L 0 1 L 0.00004 0.00002 Z');
    expect(cornerCount(step)).toBe(4);
    const c = step.curves[0]!;
    expect(c.closed).toBe(true);
    // The last segment now ends on the start.
    const end = c.pieces[c.pieces.length - 1]!.evaluate(1).point;
    expect(Math.hypot(end[0], end[1])).toBeLessThan(1e-12);
    expect(step.domains[0]!.loops[0]!.signedArea).toBeCloseTo(1, 4);
  });

  it('a hair where the path closes (tumblr) is dropped: the segment before it ends where the hair does', () => {
    // The unit square drawn from (0.3, 0) on its bottom; the path comes back along the
    // bottom 0.00008 above it, 0.00046 past its start, and returns to the start (a
    // 10-degree spike narrower than the small-feature size, 1.4e-4 here), as tumblr's
    // path closes. The spike's corners go: the pieces are the plain square's
    // (its four sides, the bottom one split where the path starts), and so is the area.
    const square = svgLoop('M 0.3 0 L 0 0 L 0 1 L 1 1 L 1 0 Z');
    const hair = svgLoop('M 0.3 0 L 0 0 L 0 1 L 1 1 L 1 0.00008 L 0.29954 0.00008 L 0.3 0 Z');
    expect(cornerCount(hair)).toBe(cornerCount(square));
    expect(hair.domains[0]!.loops[0]!.signedArea).toBeCloseTo(-1, 4);
  });

  it('keeps a spike wider than the small-feature size, and a hair whose path does not go on along it', () => {
    // The same spike 0.002 wide: a feature, its two corners stay.
    const square = svgLoop('M 0.3 0 L 0 0 L 0 1 L 1 1 L 1 0 Z');
    const spike = svgLoop('M 0.3 0 L 0 0 L 0 1 L 1 1 L 1 0.002 L 0.2954 0.002 L 0.3 0 Z');
    expect(cornerCount(spike)).toBe(cornerCount(square) + 1);
    // A hair at a corner where the path turns away after it: dropping it would cut the corner.
    const segs = parseSvgPath('M 1 1 L 1 0.00008 L 0.29954 0.00008 L 0.3 0 L 0.3 -1', 'p').segments;
    expect(dropHairSpikes(segs, 1.4e-4, false)).toHaveLength(4);
  });

  it('keeps a segment twenty times the small-feature size (a deliberate chamfer)', () => {
    const e = 10 * SMALL_FEATURE_RELATIVE * Math.SQRT2;
    const g = svgLoop(`M 0 0 L 1 0 L 1 ${1 - e} L ${1 - e} 1 L 0 1 Z`);
    expect(cornerCount(g)).toBe(5);
  });

  it('moves the inner end of a short segment, never the path ends; a cubic keeps its start tangent', () => {
    const segs = parseSvgPath('M 0 0 L 1 0 L 1.00001 0 C 1.5 0.5 1.5 1 1 1', 'p').segments;
    const merged = mergeShortSvgSegments(segs, 1e-4);
    expect(merged).toHaveLength(2);
    expect(merged[0]!.from).toEqual([0, 0]);
    const cubic = merged[1]!;
    expect(cubic.kind).toBe('C');
    if (cubic.kind !== 'C') return;
    expect(cubic.from).toEqual([1, 0]);
    expect(cubic.c1[0]).toBeCloseTo(1.5 - 0.00001, 12);
    expect(cubic.to).toEqual([1, 1]);
    // A short last segment: the one before it ends on the path's end.
    const tail = mergeShortSvgSegments(parseSvgPath('M 0 0 L 1 0 L 1 1 L 1.00002 1', 'p').segments, 1e-4);
    expect(tail).toHaveLength(2);
    expect(tail[1]!.to).toEqual([1.00002, 1]);
  });

  it('a curve flattened into many short steps is thinned, not cut off by one chord', () => {
    // A unit square with a quarter-circle corner (r = 0.5) drawn as 10,000 line steps
    // of 8e-5 each, below the small-feature size (1.4e-4 here).
    let d = 'M 0 0 L 0.5 0';
    for (let k = 1; k <= 10000; ++k) {
      const a = -Math.PI / 2 + (k / 10000) * (Math.PI / 2);
      d += ` L ${0.5 + 0.5 * Math.cos(a)} ${0.5 + 0.5 * Math.sin(a)}`;
    }
    d += ' L 1 1 L 0 1 Z';
    const g = svgLoop(d);
    const area = 1 - 0.25 + (Math.PI * 0.25) / 4;
    expect(g.domains[0]!.loops[0]!.signedArea).toBeCloseTo(area, 6);
  });

  it('does not move the end of an arc (its centre would move by sqrt(r x the step))', () => {
    // A step of 2e-3 in a 24-unit box (extent about 27: below 1e-4 x extent) before a
    // half circle of radius 12: the line before the step takes it.
    const g = svgLoop('M 0 0 L 23.999 0 L 23.999 12 L 24.001 12 A 12 12 0 0 1 0 12 Z');
    let top = -Infinity;
    for (const c of g.curves)
      for (const piece of c.pieces) for (let k = 0; k <= 200; ++k) top = Math.max(top, piece.evaluate(k / 200).point[1]);
    expect(top).toBeCloseTo(24, 2); // 24.0005: the chord is 24.001 > 2r, the radius grows (SVG F.6.6); moving the arc gave 23.89
  });

  it('a cubic loop with a short chord but a long length stays', () => {
    const segs = parseSvgPath('M 0 0 L 1 0 C 2 1 0 1 1.00001 0', 'p').segments;
    expect(mergeShortSvgSegments(segs, 1e-4)).toHaveLength(2);
  });

  it('polylines drop a point closer than the size to the one kept before it; the ends stay', () => {
    const pts: [number, number][] = [
      [0, 0],
      [1, 0],
      [1.00001, 0.00001],
      [1, 1],
      [0, 1],
      [0.00001, 0],
      [0, 0],
    ];
    const merged = mergeShortSegments(pts, 1e-4, 4);
    expect(merged).toEqual([
      [0, 0],
      [1, 0],
      [1, 1],
      [0, 1],
      [0, 0],
    ]);
    // Never below the points a closed polyline needs.
    const tiny: [number, number][] = [
      [0, 0],
      [0.00001, 0],
      [0.00001, 0.00001],
      [0, 0.00001],
      [0, 0],
    ];
    expect(mergeShortSegments(tiny, 1e-4, 4)).toBe(tiny);
  });
});
