// A pinch (loops of a domain sharing a vertex, web/lib/geometry/pinch.ts) is no narrow
// gap between the loops (web/lib/analysis/loop_gap.ts): the distance between them goes
// to zero at the shared vertex by construction. The gap is measured away from it, so
// a hole whose apex touches the outer boundary keeps the background at diagonal / 100
// everywhere (not graded to the floor, diagonal / 400, which made such inputs slow),
// while a narrow gap elsewhere between the same loops is still found and the
// background made finer there (TriangulationOptions.gradeNarrowGaps).
import { beforeAll, describe, expect, it } from 'vitest';

import { narrowestLoopGap } from '../../web/lib/analysis/loop_gap.js';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';
import { createMesher, type Mesher } from '../../web/lib/index.js';
import { defaultBackgroundSize } from '../../web/lib/mesher.js';
import { triangulate } from '../../web/lib/triangulation/triangulate.js';
import type { Geometry } from '../../web/lib/geometry/types.js';
import type { P } from './geometry_helpers.js';

const polyline = (id: string, points: P[]) => ({ id, type: 'polyline', points });

/** A 4 x 4 square whose bottom edge has a vertex at (2, 0) (as in reader_pinch.test.ts). */
const SQUARE = polyline('square', [
  [0, 0],
  [2, 0],
  [4, 0],
  [4, 4],
  [0, 4],
  [0, 0],
]);
/** A triangular hole with its apex on (2, 0) and the given two other corners. */
const apexInput = (b: P, c: P) => ({
  curves: [SQUARE, polyline('triangle', [[2, 0], b, c, [2, 0]])],
  domains: [{ id: 'plate', loops: [['square'], ['triangle']] }],
});
/** The finest size the default background triangulation asks for anywhere. */
const finestBackground = (g: Geometry): number => triangulate(g, { size: defaultBackgroundSize(g) }).quality.finestSize;

/** The input of reader_pinch.test.ts: the triangle (2, 0), (3, 2), (1, 2). */
const apex = () => apexInput([3, 2], [1, 2]);

describe('the loop gap at a pinch', () => {
  it('the square with a triangular hole touching it at one vertex: the loops share it, no gap', () => {
    const g = parseGeometry(apex());
    expect(g.domains).toHaveLength(1);
    expect(g.domains[0]!.loops).toHaveLength(2);
    const plain = g.diagonal / 100;
    expect(narrowestLoopGap(g, plain / 1.5)).toBeUndefined();
    expect(finestBackground(g)).toBeCloseTo(plain, 12);
  });

  it('the same whichever way the loops run', () => {
    const reversedSquare = polyline('square', [
      [0, 0],
      [0, 4],
      [4, 4],
      [4, 0],
      [2, 0],
      [0, 0],
    ]);
    const g = parseGeometry({
      curves: [
        reversedSquare,
        polyline('triangle', [
          [2, 0],
          [1, 2],
          [3, 2],
          [2, 0],
        ]),
      ],
      domains: [{ id: 'plate', loops: [['square'], ['triangle']] }],
    });
    expect(finestBackground(g)).toBeCloseTo(g.diagonal / 100, 12);
  });

  it('a narrow gap away from the shared vertex is still found', () => {
    // The triangle's top side runs 0.03 below the square's top side (the reach is diagonal / 150 = 0.0377).
    const g = parseGeometry(apexInput([3, 3.97], [1, 3.97]));
    const gap = narrowestLoopGap(g, g.diagonal / 150);
    expect(gap).toBeDefined();
    expect(gap!.width).toBeCloseTo(0.03, 9);
    expect(gap!.at[1]).toBeCloseTo(3.985, 9);
    expect(finestBackground(g)).toBeCloseTo(1.5 * 0.03, 9);
  });

  it('a pinch with a narrow wedge is a finite gap, measured where the wedge leaves the pinch', () => {
    // The triangle leaves (2, 0) at 7.6 degrees to the bottom edge: a sliver, as the
    // side of a sharp corner; its width near the pinch is about 2 reach sin(7.6 deg).
    const g = parseGeometry(apexInput([3.5, 0.2], [3, 1]));
    const reach = g.diagonal / 150;
    const gap = narrowestLoopGap(g, reach);
    expect(gap).toBeDefined();
    const sin = 0.2 / Math.hypot(1.5, 0.2);
    expect(gap!.width).toBeGreaterThan(0.9 * 2 * reach * sin);
    expect(gap!.width).toBeLessThan(reach);
    expect(finestBackground(g)).toBeGreaterThan(g.diagonal / 400);
  });

  it('loops that do not share the vertex still measure the full gap (touching by a vertex on an edge is refused by the reader)', () => {
    // A hole whose apex stops 0.001 above the bottom edge: a narrow gap of 0.001.
    const g = parseGeometry({
      curves: [
        SQUARE,
        polyline('triangle', [
          [2, 0.001],
          [3, 2],
          [1, 2],
          [2, 0.001],
        ]),
      ],
      domains: [{ id: 'plate', loops: [['square'], ['triangle']] }],
    });
    const gap = narrowestLoopGap(g, g.diagonal / 150);
    expect(gap!.width).toBeCloseTo(0.001, 12);
    expect(finestBackground(g)).toBeCloseTo(g.diagonal / 400, 12);
  });
});

describe('the pinched square meshes at the normal background size', () => {
  let mesher: Mesher;
  beforeAll(async () => {
    mesher = await createMesher();
  }, 600_000); // a hook's timeout is 10 s unless given: only a true hang

  it('valid quads covering the square less the triangle, on a background of diagonal / 100', () => {
    const r = mesher.mesh(apex());
    const diagonal = r.geometry.diagonal;
    expect(r.options.backgroundSize).toBeCloseTo(diagonal / 100, 12);
    // About 10,000 triangles; at diagonal / 400 it was 16 times as many (160,000).
    expect(r.triangulation.quality.triangles).toBeLessThan(20_000);
    const p = r.quads.positions;
    const q = r.quads.quads;
    expect(q.length / 4).toBeGreaterThan(10);
    let total = 0;
    let min = Infinity;
    for (let i = 0; i < q.length / 4; i++) {
      let a = 0;
      for (let k = 0; k < 4; k++) {
        const u = q[4 * i + k]!;
        const v = q[4 * i + ((k + 1) % 4)]!;
        a += p[2 * u]! * p[2 * v + 1]! - p[2 * v]! * p[2 * u + 1]!;
      }
      min = Math.min(min, a / 2);
      total += a / 2;
    }
    expect(min, 'every quad counter-clockwise, not degenerate').toBeGreaterThan(0);
    expect(Math.abs(total - 14) / 14).toBeLessThan(1e-6);
    let sj = Infinity;
    for (const s of r.quads.scaledJacobian) sj = Math.min(sj, s);
    expect(sj, 'min scaled Jacobian').toBeGreaterThan(0);
  });
});
