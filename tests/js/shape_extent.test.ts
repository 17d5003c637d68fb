// The demo's default sizes for its wall control come from the shape's diagonal: an
// icon given only by svg paths must get its own scale, not the fallback of 1.
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

import type { GeometryJson } from '../../web/demo/document.js';
import { shapeDiagonal } from '../../web/demo/shape_extent.js';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';

const load = (path: string): GeometryJson => JSON.parse(readFileSync(new URL(`../../${path}`, import.meta.url), 'utf8')) as GeometryJson;

describe('the shape diagonal behind the demo controls’ defaults', () => {
  it('an svg-only icon: the parsed geometry’s diagonal', () => {
    const icon = load('bench/corpus/icons/android.json');
    expect(icon.curves.every((c) => c.type === 'svg')).toBe(true);
    const d = shapeDiagonal(icon);
    expect(d).toBeCloseTo(parseGeometry(icon).diagonal, 12);
    expect(Math.abs(d - 1)).toBeGreaterThan(0.05);
  });

  it('arcs and lines: the parsed diagonal; a sketch that does not parse: its listed points', () => {
    const plate = load('examples/plate_with_hole.json');
    expect(shapeDiagonal(plate)).toBeCloseTo(parseGeometry(plate).diagonal, 12);
    const open: GeometryJson = {
      name: 'unfinished',
      curves: [
        {
          id: 'a',
          type: 'line',
          points: [
            [0, 0],
            [3, 4],
          ],
        },
      ],
      domains: [{ id: 'd', loops: [['a']] }],
    };
    expect(() => parseGeometry(open)).toThrow();
    expect(shapeDiagonal(open)).toBeCloseTo(5, 12);
  });
});
