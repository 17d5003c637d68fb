// projectToCurve (the snap of mesh points onto the exact curves): the nearest-box-first
// search with a per-curve sample table must find what a search of every piece finds.
import { describe, expect, it } from 'vitest';

import { projectPointsToCurves, projectToCurve } from '../../web/lib/analysis/project_to_curve.js';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';
import type { Curve, Vec2 } from '../../web/lib/geometry/types.js';

/** A 12-tooth gear as one svg path: straight flanks and arcs, 48 pieces. */
function gearCurve(): Curve {
  const teeth = 12,
    rIn = 0.8,
    rOut = 1;
  const pt = (r: number, a: number): string => `${(r * Math.cos(a)).toFixed(9)} ${(r * Math.sin(a)).toFixed(9)}`;
  const step = (2 * Math.PI) / teeth;
  let d = `M ${pt(rIn, 0)}`;
  for (let t = 0; t < teeth; ++t) {
    const a = t * step;
    d += ` L ${pt(rOut, a + 0.2 * step)} A ${rOut} ${rOut} 0 0 1 ${pt(rOut, a + 0.45 * step)}`;
    d += ` L ${pt(rIn, a + 0.65 * step)} A ${rIn} ${rIn} 0 0 1 ${pt(rIn, a + step)}`;
  }
  const g = parseGeometry({ curves: [{ id: 'g', type: 'svg', d: d + ' Z' }], domains: [{ id: 'd', loops: [['g']] }] });
  return g.curves[0]!;
}

/** Every piece, densely sampled: the reference the pruned search must match. */
function bruteForce(curve: Curve, p: Vec2): number {
  let best = Infinity;
  for (const piece of curve.pieces)
    for (let k = 0; k <= 20000; ++k) {
      const q = piece.evaluate(k / 20000).point;
      best = Math.min(best, Math.hypot(q[0] - p[0], q[1] - p[1]));
    }
  return best;
}

describe('projectToCurve', () => {
  const gear = gearCurve();

  it('finds the nearest point of a many-piece curve, as a search of every piece does', () => {
    expect(gear.pieces.length).toBeGreaterThan(20);
    let seed = 7;
    const random = (): number => (seed = (seed * 16807) % 2147483647) / 2147483647;
    for (let i = 0; i < 40; ++i) {
      const a = 2 * Math.PI * random(),
        r = 0.7 + 0.4 * random();
      const p: Vec2 = [r * Math.cos(a), r * Math.sin(a)];
      const q = projectToCurve(gear, p);
      const d = Math.hypot(q[0] - p[0], q[1] - p[1]);
      // Never farther than the dense reference (its samples are 1e-4 apart at most).
      expect(d).toBeLessThanOrEqual(bruteForce(gear, p) + 1e-12);
    }
  });

  it('puts a point of a chord onto the arc through its ends (the snap the core asks for)', () => {
    const out = projectPointsToCurves(
      [gear],
      Int32Array.from([0, 0]),
      Float64Array.from([0.999 * Math.cos(0.17), 0.999 * Math.sin(0.17), 0.799 * Math.cos(0.45), 0.799 * Math.sin(0.45)]),
    );
    // The outer arc (radius 1) spans 0.105 to 0.236 rad, the inner (0.8) 0.34 to 0.52:
    // the feet are on the radius through each point.
    const expected = [
      [Math.cos(0.17), Math.sin(0.17)],
      [0.8 * Math.cos(0.45), 0.8 * Math.sin(0.45)],
    ];
    for (let i = 0; i < 2; ++i) {
      expect(Math.hypot(out[2 * i]! - expected[i]![0]!, out[2 * i + 1]! - expected[i]![1]!)).toBeLessThan(1e-9);
    }
  });
});
