// Rotated and mirrored copies of the examples, through the fuzz harness's transform
// of its structured shapes (bench/fuzz/shapes.mjs): the example JSON is read into that
// structure first. Shared by the symmetry tests (not a test file itself).
import { readFileSync } from 'node:fs';

import { parseGeometry, parseSvgPath, type Geometry, type Vec2 } from '../../web/lib/geometry/index.js';
// @ts-expect-error plain ESM of the fuzz harness, no declarations
import { transformShape, shapeToJson } from '../../bench/fuzz/shapes.mjs';
// @ts-expect-error plain ESM of the fuzz harness, no declarations
import { Rng } from '../../bench/fuzz/prng.mjs';

type Json = Record<string, unknown>;
export const raw = (name: string): Json =>
  JSON.parse(readFileSync(new URL(`../../examples/${name}.json`, import.meta.url), 'utf8')) as Json;

export interface Transform {
  rot: number;
  mirror: boolean;
  scale: number;
  offset: Vec2;
}

/** An example's raw JSON as the fuzz harness's structured shape (curves with kind, svg as segments). */
function toShape(json: Json): Json {
  const curves = (json.curves as Json[]).map((c) => {
    switch (c.type) {
      case 'arc':
        return { id: c.id, kind: 'arc', center: c.center, radius: c.radius, start: c.start_deg, end: c.end_deg };
      case 'svg': {
        const path = parseSvgPath(c.d as string, c.id as string);
        const segs: Json[] = [{ c: 'M', p: path.segments[0]!.from }];
        for (const s of path.segments) {
          if (s.kind === 'L') segs.push({ c: 'L', p: s.to });
          else if (s.kind === 'C') segs.push({ c: 'C', p1: s.c1, p2: s.c2, p: s.to });
          else if (s.kind === 'Q') segs.push({ c: 'Q', p1: s.c, p: s.to });
          else if (s.rx === s.ry) segs.push({ c: 'A', r: s.rx, large: s.largeArc, sweep: s.sweep, p: s.to });
          else throw new Error('elliptic arcs are not in the examples');
        }
        if (path.closedByZ) segs.push({ c: 'Z' });
        return { id: c.id, kind: 'svg', segs };
      }
      default:
        return { id: c.id, kind: c.type, points: c.points };
    }
  });
  const domains = (json.domains as Json[]).map((d) => ({ id: d.id, loops: d.loops }));
  return { name: json.name, curves, domains };
}

/** The example transformed, as raw geometry JSON (curve order, loop starts and directions shuffled, seeded). */
export function transformedJson(name: string, t: Transform, seed = 5): unknown {
  const shape = transformShape(toShape(raw(name)), t) as Json;
  return shapeToJson(new Rng(seed), shape);
}

/** The example transformed and parsed. */
export function transformed(name: string, t: Transform, seed = 5): Geometry {
  return parseGeometry(transformedJson(name, t, seed));
}
