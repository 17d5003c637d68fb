// The background triangulation is finer only in the narrow gaps between loops of a
// domain (web/lib/triangulation/background_size.ts, TriangulationOptions.gradeNarrowGaps):
// 1.5 times the gap's width there, not below diagonal / 400, graded back to the
// background size at slope 0.3. It replaces a default background size lowered to 1.5
// gaps everywhere (the aerofoil: 25,800 vertices instead of about 6,000).
import { readFileSync } from 'node:fs';
import { describe, expect, it } from 'vitest';

import { loopGapSites, narrowestLoopGap } from '../../web/lib/analysis/loop_gap.js';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';
import type { Geometry } from '../../web/lib/geometry/types.js';
import { defaultBackgroundSize } from '../../web/lib/mesher.js';
import { BackgroundSizeField, GAP_GRADING, GAP_RESOLUTION } from '../../web/lib/triangulation/background_size.js';
import { normalisationOf } from '../../web/lib/triangulation/normalise.js';
import { LENGTH_CAP } from '../../web/lib/triangulation/refine.js';
import { GAP_FLOOR, triangulate } from '../../web/lib/triangulation/triangulate.js';
import type { Triangulation } from '../../web/lib/triangulation/types.js';
import { box, boxIds } from './geometry_helpers.js';

/** A unit square with a 0.4 x 0.4 - gap hole whose bottom side is `gap` above the square's. */
function squareWithHole(gap: number): Geometry {
  return parseGeometry({
    curves: [...box('o', 0, 0, 1, 1), ...box('h', 0.3, gap, 0.7, 0.4)],
    domains: [{ id: 'plate', loops: [boxIds('o'), boxIds('h')] }],
  });
}

/** Lengths of the boundary chords of the curve named `id`. */
function chordLengths(g: Geometry, t: Triangulation, id: string): number[] {
  const curve = g.curves.findIndex((c) => c.id === id);
  const p = t.positions;
  const out: number[] = [];
  for (let e = 0; e < t.constrainedEdgeCurve.length; e++) {
    if (t.constrainedEdgeCurve[e] !== curve) continue;
    const a = t.constrainedEdges[2 * e]!;
    const b = t.constrainedEdges[2 * e + 1]!;
    out.push(Math.hypot(p[2 * a]! - p[2 * b]!, p[2 * a + 1]! - p[2 * b + 1]!));
  }
  return out;
}

describe('the background size field of narrow gaps', () => {
  it('asks for 1.5 gaps at a gap, grows at slope 0.3 away from it, never above h nor below the floor', () => {
    const g = squareWithHole(0.005);
    const norm = normalisationOf(g);
    const h = (g.diagonal / 100) * norm.scale;
    const site = { width: 0.005, at: [0.5, 0.0025] as [number, number], domain: 0 };
    const field = new BackgroundSizeField(h, [site], norm, 0);
    const [x, y] = [(0.5 - norm.cx) * norm.scale, (0.0025 - norm.cy) * norm.scale];
    const atSite = GAP_RESOLUTION * 0.005 * norm.scale;
    expect(field.graded).toBe(true);
    expect(field.at(x, y)).toBeCloseTo(atSite, 15);
    expect(field.minSize).toBeCloseTo(atSite, 15);
    expect(field.at(x + 0.01, y)).toBeCloseTo(atSite + GAP_GRADING * 0.01, 15);
    expect(field.at(x + 0.2, y)).toBe(h);
    // A floor above the site's own size wins.
    expect(new BackgroundSizeField(h, [site], norm, 0.9 * h).at(x, y)).toBeCloseTo(0.9 * h, 15);
    // No site finer than h: nothing graded.
    const wide = new BackgroundSizeField(h, [{ ...site, width: 1 }], norm, 0);
    expect(wide.graded).toBe(false);
    expect(wide.at(x, y)).toBe(h);
  });

  it('finds the sites along the whole gap, on both loops', () => {
    const g = squareWithHole(0.005);
    const sites = loopGapSites(g, g.diagonal / 150);
    // The hole's bottom side (0.3 to 0.7) faces the square's bottom side 0.005 below it.
    const onHole = sites.filter((s) => Math.abs(s.at[1] - 0.0025) < 1e-9);
    expect(onHole.length).toBeGreaterThan(20);
    expect(Math.min(...onHole.map((s) => s.at[0]))).toBeLessThan(0.31);
    expect(Math.max(...onHole.map((s) => s.at[0]))).toBeGreaterThan(0.69);
    for (const s of sites) expect(s.width).toBeLessThan(g.diagonal / 150);
    expect(Math.min(...sites.map((s) => s.width))).toBeCloseTo(narrowestLoopGap(g, g.diagonal / 150)!.width, 15);
  });
});

describe('a background graded at a narrow gap', () => {
  const g = squareWithHole(0.005);
  const size = defaultBackgroundSize(g);
  const graded = triangulate(g, { size });
  const uniform = triangulate(g, { size, gradeNarrowGaps: false });
  const fine = triangulate(g, { size: 1.5 * 0.005 });

  it('samples the sides of the gap at 1.5 gaps and the rest at the background size', () => {
    expect(size).toBeCloseTo(g.diagonal / 100, 12);
    expect(graded.quality.finestSize).toBeCloseTo(1.5 * 0.005, 12);
    expect(uniform.quality.finestSize).toBe(size);
    // The hole's bottom side lies in the gap: its chords within the graded size there
    // (1.5 gaps at the middle of the gap, 0.3 x half the gap more at its sides).
    const inGap = chordLengths(g, graded, 'hb');
    expect(Math.max(...inGap)).toBeLessThan(1.5 * 0.005 + GAP_GRADING * 0.005);
    // Its top side, 0.4 away: at the background size, as without grading.
    const far = chordLengths(g, graded, 'ht');
    expect(Math.min(...far)).toBeGreaterThan(0.8 * size);
  });

  it('has no triangle longer than 1.9 times the size asked at its centroid', () => {
    const norm = normalisationOf(g);
    const h = size * norm.scale;
    const field = new BackgroundSizeField(h, loopGapSites(g, size / GAP_RESOLUTION), norm, Math.min(h, GAP_FLOOR));
    const p = graded.positions;
    const t = graded.triangles;
    let worst = 0;
    for (let i = 0; i < t.length / 3; i++) {
      const v = [t[3 * i]!, t[3 * i + 1]!, t[3 * i + 2]!];
      let longest = 0;
      for (let k = 0; k < 3; k++) {
        const a = v[k]!;
        const b = v[(k + 1) % 3]!;
        longest = Math.max(longest, Math.hypot(p[2 * a]! - p[2 * b]!, p[2 * a + 1]! - p[2 * b + 1]!));
      }
      const cx = (p[2 * v[0]!]! + p[2 * v[1]!]! + p[2 * v[2]!]!) / 3;
      const cy = (p[2 * v[0]! + 1]! + p[2 * v[1]! + 1]! + p[2 * v[2]! + 1]!) / 3;
      worst = Math.max(worst, longest / (field.at((cx - norm.cx) * norm.scale, (cy - norm.cy) * norm.scale) / norm.scale));
    }
    expect(worst).toBeLessThanOrEqual(LENGTH_CAP);
    // The gap's own triangles are near the cap: the refinement stopped at it, not far below.
    expect(worst).toBeGreaterThan(1.3);
  });

  it('leaves a shape without a narrow gap exactly as without grading', () => {
    const wide = squareWithHole(0.2);
    const a = triangulate(wide, { size });
    const b = triangulate(wide, { size, gradeNarrowGaps: false });
    expect(a.quality.finestSize).toBe(size);
    expect(Array.from(a.positions)).toEqual(Array.from(b.positions));
    expect(Array.from(a.triangles)).toEqual(Array.from(b.triangles));
  });

  it('keeps the 30-degree bound and costs a fraction of a uniform background at the gap size', () => {
    expect(graded.quality.minAngleDeg).toBeGreaterThanOrEqual(29.99);
    expect(graded.quality.obtuseOppositeConstrained).toBe(0);
    expect(graded.quality.vertices).toBeLessThan(0.4 * fine.quality.vertices);
    expect(graded.quality.vertices).toBeLessThan(1.1 * uniform.quality.vertices);
  });

  it('grades a gap narrower than diagonal / 1,000 down to diagonal / 400 only', () => {
    const tight = squareWithHole(0.0005);
    const t = triangulate(tight, { size: defaultBackgroundSize(tight) });
    expect(t.quality.finestSize).toBeCloseTo(tight.diagonal / 400, 12);
    expect(t.quality.minAngleDeg).toBeGreaterThanOrEqual(29.99);
  });
});

describe('gaps the grading must not miss', () => {
  it('a mirror-symmetric input whose hole straddles the axis: graded at the gaps of the whole input', async () => {
    // The hole joins the outer boundary in the half domain's one loop, where no gap
    // between two loops is left: the sites come from the whole input.
    const { createMesher } = await import('../../web/lib/index.js');
    const mesher = await createMesher();
    const g = squareWithHole(0.004);
    const r = mesher.mesh(g);
    expect(r.report.symmetry?.copies).toBe(2);
    expect(r.report.triangulation!.finestSize).toBeCloseTo(1.5 * 0.004, 12);
    expect(r.report.quad.inverted).toBe(0);
    // Its half alone has no gap between two loops: uniform at the background size.
    const { fundamentalDomain } = await import('../../web/lib/geometry/fundamental_domain.js');
    const { findMirrorAxes } = await import('../../web/lib/geometry/mirror_symmetry.js');
    const axes = findMirrorAxes(g);
    expect(axes).toHaveLength(1);
    const half = fundamentalDomain(g, axes);
    expect(half.geometry.domains[0]!.loops).toHaveLength(1);
    expect(triangulate(half.geometry, { size: r.options.backgroundSize }).quality.finestSize).toBe(r.options.backgroundSize);
  }, 600_000);
});

describe('the three-element aerofoil', () => {
  const g = parseGeometry(JSON.parse(readFileSync(new URL('../../examples/aerofoil_3element.json', import.meta.url), 'utf8')));
  it('is fine in its slots only: 1.5 times the narrowest slot there, far fewer vertices than a uniform background at that size', () => {
    const size = defaultBackgroundSize(g);
    const t = triangulate(g, { size });
    const slot = narrowestLoopGap(g, size / 1.5)!;
    expect(slot.width).toBeGreaterThan(0.02);
    expect(slot.width).toBeLessThan(0.025);
    expect(t.quality.finestSize).toBeCloseTo(1.5 * slot.width, 9);
    // A uniform background at 1.5 slots (the former default) had 25,828 vertices.
    expect(t.quality.vertices).toBeLessThan(9000);
    expect(t.quality.minAngleDeg).toBeGreaterThanOrEqual(29.99);
  });
});
