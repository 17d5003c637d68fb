import { readFileSync, readdirSync } from 'node:fs';
import { describe, expect, it } from 'vitest';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';
import { triangulate } from '../../web/lib/triangulation/triangulate.js';
import { checkTriangulation } from './triangulation_checks.js';

const dir = new URL('../../examples/', import.meta.url);
const files = readdirSync(dir)
  .filter((f) => f.endsWith('.json'))
  .sort();
const mod = { parseGeometry };

describe('triangulate on examples/*.json', () => {
  it('finds the examples', () => expect(files.length).toBeGreaterThanOrEqual(10));
  for (const file of files) {
    it(file, () => {
      const g = mod.parseGeometry(JSON.parse(readFileSync(new URL(file, dir), 'utf8')));
      const h = g.diagonal / 50;
      const tr = triangulate(g, { size: h });
      const polygonal = g.curves.every((c) => c.type === 'line' || c.type === 'polyline');
      checkTriangulation(tr, g, { h, uniform: false, areaRelTol: polygonal ? 1e-9 : 1e-6, minAngleDeg: 28 });
      expect(tr.quality.minEdgeOverH).toBeGreaterThan(0);
      // determinism
      const again = triangulate(g, { size: h });
      expect(Array.from(again.triangles)).toEqual(Array.from(tr.triangles));
      // scale / offset invariance
      if (!g.curves.some((c) => c.type === 'svg')) {
        for (const [s, ox] of [
          [1e-6, 0],
          [1e6, 0],
          [1, 1e6],
        ] as const) {
          const json = JSON.parse(readFileSync(new URL(file, dir), 'utf8')) as unknown;
          const scaled = mod.parseGeometry(transformJson(json, s, ox));
          const t2 = triangulate(scaled, { size: h * s });
          if (ox === 0 || tr.quality.refinementRounds <= 2) {
            // pure scaling is exact (points are snapped in normalised coordinates)
            expect(t2.quality.triangles, `${file} x${s} +${ox}`).toBe(tr.quality.triangles);
          } else {
            // an offset of 1e6 changes the parsed curves themselves at ~1e-10; many rounds of
            // batched Ruppert amplify that, so only the size of the mesh is stable
            expect(Math.abs(t2.quality.triangles - tr.quality.triangles), `${file} +${ox}`).toBeLessThan(0.05 * tr.quality.triangles);
            expect(t2.quality.minAngleDeg).toBeGreaterThanOrEqual(28);
          }
        }
      }
    });
  }
});

/** Scale/offset every coordinate pair in the JSON ("points", "center", "radius", svg paths skipped). */
function transformJson(j: unknown, s: number, o: number): unknown {
  const walk = (v: unknown, key: string): unknown => {
    if (Array.isArray(v)) {
      if (v.length === 2 && typeof v[0] === 'number' && typeof v[1] === 'number') return [v[0] * s + o, v[1] * s + o];
      return v.map((x) => walk(x, key));
    }
    if (v && typeof v === 'object') {
      const out: Record<string, unknown> = {};
      for (const [k, x] of Object.entries(v as Record<string, unknown>)) {
        if (typeof x === 'number' && (k === 'radius' || k === 'size' || k === 'r')) out[k] = x * s;
        else out[k] = walk(x, k);
      }
      return out;
    }
    return v;
  };
  return walk(j, '');
}
