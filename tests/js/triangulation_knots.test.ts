// A polyline vertex that turns less than the corner angle is not a corner, but the
// boundary still passes through it: it must be a vertex of the triangulation (else a
// chord cuts it off and the domain's area is wrong).
import { describe, expect, it } from 'vitest';

import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';
import { includeKnots } from '../../web/lib/triangulation/sample_curves.js';
import { triangulate } from '../../web/lib/triangulation/triangulate.js';

describe('knots of smooth pieces', () => {
  it('keeps every gently turning polyline vertex as a boundary sample', () => {
    // Bottom edge bends by 10 and 6 degrees at x = 0.37 and 0.71 (below the 30 degree corner angle).
    const bend = [
      [0, 0],
      [0.37, -0.0326],
      [0.71, -0.0326 + 0.34 * Math.tan((-4 * Math.PI) / 180)],
      [1, 0],
    ];
    const geometry = parseGeometry({
      curves: [
        { id: 'bottom', type: 'polyline', points: bend },
        {
          id: 'rest',
          type: 'polyline',
          points: [
            [1, 0],
            [1, 1],
            [0, 1],
            [0, 0],
          ],
        },
      ],
      domains: [{ id: 'd', loops: [['bottom', 'rest']] }],
    });
    const t = triangulate(geometry, { size: 0.07 });
    for (const [x, y] of bend) {
      let best = Infinity;
      for (let i = 0; i < t.positions.length; i += 2) best = Math.min(best, Math.hypot(t.positions[i]! - x!, t.positions[i + 1]! - y!));
      expect(best, `vertex (${x}, ${y})`).toBeLessThan(1e-12);
    }
    // The triangulated area equals the polygon's exactly (shoelace).
    const polygon = [...bend, [1, 1], [0, 1]];
    let exact = 0;
    for (let i = 0; i < polygon.length; ++i) {
      const [ax, ay] = polygon[i]!,
        [bx, by] = polygon[(i + 1) % polygon.length]!;
      exact += ax! * by! - bx! * ay!;
    }
    let area = 0;
    for (let k = 0; k < t.triangles.length; k += 3) {
      const [a, b, c] = [t.triangles[k]!, t.triangles[k + 1]!, t.triangles[k + 2]!];
      area +=
        (t.positions[2 * b]! - t.positions[2 * a]!) * (t.positions[2 * c + 1]! - t.positions[2 * a + 1]!) -
        (t.positions[2 * c]! - t.positions[2 * a]!) * (t.positions[2 * b + 1]! - t.positions[2 * a + 1]!);
    }
    expect(area / 2).toBeCloseTo(exact / 2, 12);
  });

  it('moves the nearest sample onto a knot or adds it', () => {
    expect(includeKnots([0.25, 0.5, 0.75], [0.49])).toEqual([0.25, 0.49, 0.75]);
    expect(includeKnots([0.25, 0.5, 0.75], [0.45])).toEqual([0.25, 0.45, 0.5, 0.75]);
    expect(includeKnots([0.25, 0.5, 0.75], [0.375])).toEqual([0.25, 0.375, 0.5, 0.75]);
    expect(includeKnots([], [0.3])).toEqual([0.3]);
    expect(includeKnots([0.5], [0.5])).toEqual([0.5]);
  });
});
