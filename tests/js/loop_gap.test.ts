// The narrowest gap between two loops of a domain (web/lib/analysis/loop_gap.ts); the
// default background size (mesher.ts) no longer follows it (background_grading.test.ts).
import { describe, expect, it } from 'vitest';

import { narrowestLoopGap } from '../../web/lib/analysis/loop_gap.js';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';
import { defaultBackgroundSize } from '../../web/lib/mesher.js';
import { box, boxIds, circle } from './geometry_helpers.js';

function squareWithHole(gap: number) {
  return parseGeometry({
    curves: [...box('o', 0, 0, 1, 1), ...box('h', 0.3, gap, 0.7, 0.4)],
    domains: [{ id: 'plate', loops: [boxIds('o'), boxIds('h')] }],
  });
}

describe('narrowest loop gap', () => {
  it('finds a hole close to the outer boundary, with where', () => {
    const g = narrowestLoopGap(squareWithHole(0.004), 0.05);
    expect(g).toBeDefined();
    expect(g!.width).toBeCloseTo(0.004, 12);
    expect(g!.at[1]).toBeCloseTo(0.002, 12);
    expect(g!.at[0]).toBeGreaterThanOrEqual(0.3);
    expect(g!.at[0]).toBeLessThanOrEqual(0.7);
  });

  it('ignores gaps wider than the reach and domains with one loop', () => {
    expect(narrowestLoopGap(squareWithHole(0.2), 0.05)).toBeUndefined();
    const disk = parseGeometry({ curves: [circle('c', [0, 0], 1)], domains: [{ id: 'd', loops: [['c']] }] });
    expect(narrowestLoopGap(disk, 0.5)).toBeUndefined();
  });

  it('measures a curved gap within the chord sag', () => {
    // A circular hole of radius 0.3 centred 0.31 above the bottom side: gap 0.01.
    const g = parseGeometry({
      curves: [...box('o', 0, 0, 1, 1), circle('h', [0.5, 0.31], 0.3)],
      domains: [{ id: 'plate', loops: [boxIds('o'), ['h']] }],
    });
    const gap = narrowestLoopGap(g, 0.05);
    expect(gap).toBeDefined();
    expect(gap!.width).toBeGreaterThanOrEqual(0.01 - 1e-12);
    expect(gap!.width).toBeLessThan(0.011);
  });

  it('leaves the default background size at diagonal / 100 whatever the gaps (the triangulation grades them)', () => {
    for (const gap of [0.0005, 0.005, 0.2]) {
      const g = squareWithHole(gap);
      expect(defaultBackgroundSize(g)).toBeCloseTo(g.diagonal / 100, 12);
    }
  });
});
