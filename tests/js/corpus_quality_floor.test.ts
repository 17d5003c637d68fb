// Issue 17 item 7: corpus shapes that were below the quality floor before session 13
// and are above it since (the worst-quad repair, quad/worst_quad_repair.hpp, and the
// separatrices into sharp tips dropped, layout/prepare_separatrices.hpp). Each was
// measured below it on main at e88d3fe: reddit 0.19, volkswagen 0.19, bitcoin 0.20,
// india 0.23, kubernetes 0.24, evernote 0.25, nodedotjs 0.29, soundcloud 0.21; medium
// 0.13 with 13 quads below, its two 23-degree tips each reached by a separatrix.
// Since session 17: tumblr (0.177 beside the hair where its path closes, dropped by
// the reader, geometry/svg_path.ts dropHairSpikes). Since session 18: the Americas
// (0.262 at Cape Cod, whose 36-degree tip the layout had taken back as a kink of a
// side, layout/layout_graph_corners.cpp isSharpTip).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { beforeAll, describe, expect, it } from 'vitest';

import { checkQualityFloor, createMesher, type Mesher } from '../../web/lib/index.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const corpus = (file: string): unknown => JSON.parse(readFileSync(join(repo, 'bench/corpus', file), 'utf8'));

let mesher: Mesher;
beforeAll(async () => {
  mesher = await createMesher();
});

describe('corpus shapes once below the quality floor', () => {
  const lifted = [
    'icons/reddit.json',
    'icons/volkswagen.json',
    'icons/bitcoin.json',
    'coastlines/country_india.json',
    'icons/kubernetes.json',
    'icons/evernote.json',
    'icons/nodedotjs.json',
    'icons/soundcloud.json',
    'icons/tumblr.json',
  ];
  for (const file of lifted)
    it(`${file}: no quad below the floor`, () => {
      const r = mesher.mesh(corpus(file));
      expect(r.report.quad!.inverted).toBe(0);
      expect(r.report.quad!.conforming).toBe(true);
      const floor = checkQualityFloor(r.quads, r.corners);
      expect(floor.below, JSON.stringify(floor.worst)).toBe(0);
      expect(r.report.quad!.scaledJacobian.min).toBeGreaterThan(0.3);
    });

  it("coastlines/land_americas.json: Cape Cod's 36-degree tip stays a block corner, one quad", () => {
    const r = mesher.mesh(corpus('coastlines/land_americas.json'));
    expect(r.report.quad!.inverted).toBe(0);
    const floor = checkQualityFloor(r.quads, r.corners);
    expect(floor.below, JSON.stringify(floor.worst)).toBe(0);
    // No convex corner sharper than 60 degrees among those taken back as kinks.
    for (const d of r.layout.defects.filter((d) => d.kind === 'weak-corners'))
      for (const m of d.what.matchAll(/had a corner \((\d+) deg\)/g)) expect(Number(m[1]), d.what).toBeGreaterThanOrEqual(60);
    // The tip of the spit, a vertex of the input: one quad there.
    const tip = [3.510617, 3.816342];
    const p = r.quads.positions;
    let v = -1;
    for (let i = 0; i < p.length / 2; ++i) if (Math.hypot(p[2 * i]! - tip[0]!, p[2 * i + 1]! - tip[1]!) < 1e-9) v = i;
    expect(v).toBeGreaterThanOrEqual(0);
    expect(r.quads.quads.filter((q) => q === v).length).toBe(1);
  });

  it('icons/medium.json: the lines into its two sharp tips are dropped, and its worst quad is better', () => {
    const r = mesher.mesh(corpus('icons/medium.json'));
    expect(r.report.layout!.defectsByKind['line-into-sharp-tip']).toBe(2);
    expect(r.report.quad!.inverted).toBe(0);
    expect(r.report.quad!.scaledJacobian.min).toBeGreaterThan(0.18);
    expect(checkQualityFloor(r.quads, r.corners).below).toBeLessThanOrEqual(2);
  });
});

// The quality refinement (Mesher.mesh, refineForQuality): javascript's "S" has a serif
// notch 0.003 deep (a 25-degree tip beside a 335-degree crack) at a background size of
// 0.014, where its first mesh has two quads below the floor (0.164).
describe('a mesh below the quality floor is meshed again on a finer background', () => {
  it('icons/javascript.json: the finer mesh is kept, and no quad is below the floor', () => {
    const r = mesher.mesh(corpus('icons/javascript.json'));
    const q = r.report.qualityRefinement!;
    expect(q.below).toBeGreaterThan(0);
    expect(q.worst!.scaledJacobian).toBeLessThan(0.3);
    expect(q.kept).toBe('finer');
    expect(q.finerBackgroundSize).toBeCloseTo(q.backgroundSize / 2, 12);
    expect(r.options.backgroundSize).toBeCloseTo(q.finerBackgroundSize, 12);
    expect(checkQualityFloor(r.quads, r.corners).below).toBe(0);
    expect(r.report.retries).toEqual([]);
    expect(r.report.warnings[0]).toMatch(/^meshed again on a background of size 0\.00707 \(half the first\)/);
  });
  it('is not done with an explicit background size, nor with retries: 0', () => {
    for (const options of [{ backgroundSize: Math.SQRT2 / 100 }, { retries: 0 }]) {
      const r = mesher.mesh(corpus('icons/javascript.json'), options);
      expect(r.report.qualityRefinement).toBeUndefined();
      expect(checkQualityFloor(r.quads, r.corners).below).toBeGreaterThan(0);
    }
  });
});
