// report.quad.irregularMinimum (web/lib/analysis/irregular_minimum.ts): the Poincare-Hopf
// minimum of irregular interior vertices, against counts made by hand.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { beforeAll, describe, expect, it } from 'vitest';

import { createMesher, findGeometricCorners, irregularMinimum, poincareHopfTerm, quadsAtCorner, type Mesher } from '../../web/lib/index.js';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const example = (name: string): string => readFileSync(join(repo, 'examples', name), 'utf8');
const minimumOf = (name: string): number => {
  const g = parseGeometry(example(name));
  return irregularMinimum(g, findGeometricCorners(g));
};

describe('the Poincare-Hopf minimum of irregular vertices', () => {
  it('keeps the sign per domain: #valence 3 - #valence 5 of the disk is +4, of the plate with a hole -4', () => {
    for (const [name, s] of [
      ['disk.json', 4],
      ['plate_with_hole.json', -4],
      ['triangle.json', 1],
    ] as const) {
      const g = parseGeometry(example(name));
      expect(poincareHopfTerm(g, findGeometricCorners(g), 0), name).toBe(s);
    }
  });

  it('gives a corner round(angle / 90 degrees) quads, at least one', () => {
    expect(quadsAtCorner(90)).toBe(1);
    expect(quadsAtCorner(30)).toBe(1);
    expect(quadsAtCorner(180)).toBe(2);
    expect(quadsAtCorner(270)).toBe(3);
    expect(quadsAtCorner(330)).toBe(4);
  });

  // By hand: S = 4 (2 - loops) - sum over corners of (2 - quads at the corner).
  it.each([
    ['unit_square.json', 0], // 4 - 4 x (2 - 1)
    ['disk.json', 4], // 4, no corner
    ['triangle.json', 1], // 4 - 3 x (2 - 1)
    ['plate_with_hole.json', 4], // |0 - 4 x (2 - 1)|: one hole, four right corners
    ['rect_two_quarter_circles_sym.json', 2], // |4 - 6 x (2 - 1)|: six corners of 90 degrees, the quarter circles' ends too
    ['two_domains_shared_curve.json', 0], // per domain 4 - 4 x (2 - 1): four corners of 74 to 106 degrees each
  ])('%s: %i', (name, count) => {
    expect(minimumOf(name)).toBe(count);
  });

  describe('in the report', () => {
    let mesher: Mesher;
    beforeAll(async () => {
      mesher = await createMesher();
    }, 600_000);

    it('is the minimum of the run, beside irregularInterior', () => {
      const r = mesher.mesh(example('disk.json'));
      expect(r.report.quad.irregularMinimum).toBe(4);
      expect(r.report.quad.irregularInterior).toBeGreaterThanOrEqual(r.report.quad.irregularMinimum);
    });
  });
});
