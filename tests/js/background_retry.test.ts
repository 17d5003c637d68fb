// Retrying a failed run on other background triangulations (web/lib/background_retry.ts):
// the ladder, which errors are retried, and the report of a retried run and of one
// where every attempt failed.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { beforeAll, describe, expect, it, vi } from 'vitest';

import {
  BACKGROUND_RETRY_FACTORS,
  backgroundSizeLadder,
  isRetriable,
  resolveRetries,
  retryFits,
  RETRY_TRIANGLE_BUDGET,
} from '../../web/lib/background_retry.js';
import { createMesher, GeometryError, InputError, InternalError, type Mesher } from '../../web/lib/index.js';
import { defaultBackgroundSize } from '../../web/lib/mesher.js';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';
import { PipelineRun } from '../../web/lib/pipeline_run.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const text = (path: string): string => readFileSync(join(repo, path), 'utf8');

describe('the background size ladder', () => {
  it('starts with the requested size and follows the factors', () => {
    const sizes = backgroundSizeLadder(0.1, 3, 0);
    expect(sizes).toEqual([
      0.1,
      0.1 * BACKGROUND_RETRY_FACTORS[0]!,
      0.1 * BACKGROUND_RETRY_FACTORS[1]!,
      0.1 * BACKGROUND_RETRY_FACTORS[2]!,
    ]);
    expect(backgroundSizeLadder(0.1, 0, 0)).toEqual([0.1]);
    expect(backgroundSizeLadder(0.1, 100, 0)).toHaveLength(BACKGROUND_RETRY_FACTORS.length + 1);
  });

  it('leaves out sizes below the floor', () => {
    const sizes = backgroundSizeLadder(0.1, BACKGROUND_RETRY_FACTORS.length, 0.09);
    expect(sizes[0]).toBe(0.1);
    for (const s of sizes) expect(s).toBeGreaterThanOrEqual(0.09);
    expect(sizes.length).toBe(1 + BACKGROUND_RETRY_FACTORS.filter((k) => k >= 0.9).length);
  });

  it('has distinct factors, none equal to 1', () => {
    expect(new Set(BACKGROUND_RETRY_FACTORS).size).toBe(BACKGROUND_RETRY_FACTORS.length);
    for (const k of BACKGROUND_RETRY_FACTORS) expect(Math.abs(k - 1)).toBeGreaterThan(0.01);
  });

  it('keeps the retries of a large run within a budget of background triangles', () => {
    // A small run: the whole ladder fits (about 18 times the first attempt's triangles).
    let spent = 0;
    for (const k of BACKGROUND_RETRY_FACTORS) spent = retryFits(1, 15_000, k, spent) ?? Number.NaN;
    expect(spent).toBeGreaterThan(15 * 15_000);
    expect(spent).toBeLessThanOrEqual(RETRY_TRIANGLE_BUDGET);
    // A large one: some retries are skipped, the total never passes the budget.
    spent = 0;
    let skipped = 0;
    for (const k of BACKGROUND_RETRY_FACTORS) {
      const next = retryFits(1, 130_000, k, spent);
      if (next === undefined) ++skipped;
      else spent = next;
    }
    expect(skipped).toBeGreaterThan(0);
    expect(spent).toBeLessThanOrEqual(RETRY_TRIANGLE_BUDGET);
    expect(retryFits(1, 130_000, 0.85, 0)).toBeCloseTo(130_000 / 0.85 ** 2, 6);
  });

  it('checks the retries option', () => {
    expect(resolveRetries(undefined)).toBe(BACKGROUND_RETRY_FACTORS.length);
    expect(resolveRetries(2)).toBe(2);
    for (const bad of [-1, 1.5, Number.NaN]) expect(() => resolveRetries(bad)).toThrow(/retries must be a non-negative integer/);
  });

  it('retries internal failures only', () => {
    expect(isRetriable(new InternalError('quad mesh: face refused'))).toBe(true);
    expect(isRetriable(new Error('cross field: NaN'))).toBe(true);
    expect(isRetriable(new InputError('option size'))).toBe(false);
    expect(isRetriable(new GeometryError('syntax', 'bad'))).toBe(false);
    expect(isRetriable(new WebAssembly.RuntimeError('unreachable'))).toBe(false);
    const trapped = new InternalError('unreachable');
    trapped.retriable = false;
    expect(isRetriable(trapped)).toBe(false);
  });
});

describe('retried runs', () => {
  let mesher: Mesher;
  beforeAll(async () => {
    mesher = await createMesher();
  }, 600_000); // a hook's timeout is 10 s unless given: only a true hang

  it('a layout refused at the default size is meshed at the next sizes, and reported', () => {
    // Fuzz arcs_splines-s1-i1461: at the default background size the cover check
    // refuses the quads (0.9 % of the area missing). (random_simple-s2-i1324 was this
    // case until session 11 made the layout graph planar; arcs_splines-s1-i1038 until a
    // curved edge balanced far below its count got its count back; star-s7-i153 until
    // faces of 5 corners got block patterns; the aerofoil example until the layout
    // merged the twin lines of its slat's singularity pair.)
    const input = text('tests/regressions/retried/arcs_splines-s1-i1461.json');
    const first = defaultBackgroundSize(parseGeometry(input));
    const ladder = backgroundSizeLadder(first, BACKGROUND_RETRY_FACTORS.length, 0);
    let refused: unknown;
    try {
      mesher.mesh(input, { retries: 0 });
    } catch (e) {
      refused = e;
    }
    expect(refused).toBeInstanceOf(InternalError);
    expect((refused as InternalError).stage).toBe('quads');
    expect((refused as InternalError).message).toMatch(/^quad mesh: /);
    expect((refused as InternalError).partialReport?.retries).toEqual([]);

    const r = mesher.mesh(input);
    const n = r.report.retries.length;
    expect(n).toBeGreaterThan(0);
    r.report.retries.forEach((a, i) => expect(a.backgroundSize).toBeCloseTo(ladder[i]!, 12));
    expect(r.report.retries[0]!.error).toBe((refused as InternalError).message);
    expect(r.options.backgroundSize).toBeCloseTo(ladder[n]!, 12);
    expect(r.report.options.backgroundSize).toBe(r.options.backgroundSize);
    expect(r.report.warnings[0]).toMatch(new RegExp(`^meshed with background size .* after ${n} failed attempt`));
    expect(r.report.quad.triangles).toBe(0);
    expect(r.report.quad.inverted).toBe(0);
    expect(r.report.quad.conforming).toBe(true);
  });

  it("a run that fails at every size throws the first attempt's error and lists the others", () => {
    // No input of the corpus or of the fuzz families is known to fail at every size
    // (short_edges-s1-i4732, this test's input until session 9, meshes at the first
    // attempt since a curved edge balanced far below its count gets its count back),
    // so the quad stage is made to fail: the real triangulation, field and layout run,
    // the retry loop and its report are what is tested.
    // An input without a mirror axis: a symmetric one is also tried whole at each size.
    const input = text('examples/rect_two_quarter_circles_asym_13.json');
    const meshBlocks = vi.spyOn(PipelineRun.prototype, 'meshBlocks').mockImplementation(function (this: PipelineRun) {
      throw new Error(`quad mesh: refused on purpose at background size ${this.options.backgroundSize}`);
    });
    let error: unknown;
    let calls = 0;
    try {
      mesher.mesh(input);
    } catch (e) {
      error = e;
    } finally {
      calls = meshBlocks.mock.calls.length;
      meshBlocks.mockRestore();
    }
    expect(calls).toBe(1 + BACKGROUND_RETRY_FACTORS.length);
    expect(error).toBeInstanceOf(InternalError);
    const e = error as InternalError;
    const first = defaultBackgroundSize(parseGeometry(input));
    expect(e.message).toMatch(
      new RegExp(`^quad mesh: refused on purpose at background size ${first} \\(also failed on 12 other background size\\(s\\): `),
    );
    expect(e.stage).toBe('quads');
    expect(e.partialReport?.retries).toHaveLength(12);
    expect(e.partialReport?.error?.message).toBe(e.message);
    // The partial results are the first attempt's (the requested background size).
    expect(e.partialReport?.options.backgroundSize).toBe(first);
    expect(e.partialReport?.layout?.blocks).toBeGreaterThan(0);
    // And a real run afterwards is not affected.
    expect(mesher.mesh(input).report.quad.inverted).toBe(0);
  });

  it('a curved layout edge balanced far below its count gets its count back at the first attempt', () => {
    // Fuzz arcs_splines-s7-i39: an arc of 29.2 target segments was balanced to 5
    // (0.5% of the area lost, flagged by the harness), then refused and retried; now
    // the edge gets at least its target count and the counts are solved again.
    const input = text('tests/regressions/arcs_splines-s7-i39.json');
    const r = mesher.mesh(input, { retries: 0 });
    expect(r.report.retries).toEqual([]);
    expect(r.report.warnings.some((w) => /gets 5 segment\(s\) for 29\.2.*it gets at least its target count/.test(w))).toBe(true);
    expect(r.report.quad.inverted).toBe(0);
    expect(r.report.quad.conforming).toBe(true);
  });

  it('input errors are not retried', () => {
    expect(() => mesher.mesh(text('examples/disk.json'), { size: -1 })).toThrow(InputError);
    expect(() => mesher.mesh(text('examples/disk.json'), { retries: -2 })).toThrow(/retries/);
  });
});
