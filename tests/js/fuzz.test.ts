// A seeded sample of the fuzz harness (issue 8): every family, rotated and mirrored
// copies, coarse sizes so it stays quick. Asserts the hard targets: no crash, no
// hang, no invalid mesh returned as valid, and every case that is not a valid mesh is
// an error with a message. The full run is `npm run fuzz -- --count 10000`.
//
// No wall-clock bound decides an outcome: the runner's per-case bound is there only to
// catch a true hang (a case that takes seconds alone may take minutes on a loaded
// machine), and the bound on the whole sample only to stop a runner that hangs itself
// (as in regressions.test.ts).
import { describe, expect, it } from 'vitest';

import { describeCases, runFuzz, type FuzzSummary } from './fuzz_helpers.js';

const COUNT = Number(process.env.CROSSQUAD_FUZZ_COUNT ?? 180);
const SEED = Number(process.env.CROSSQUAD_FUZZ_SEED ?? 20260613);

/** Per case: no answer after this long is a hang, never a slow case (seconds). */
const HANG_SECONDS = 600;
/** Node's timers hold at most 2^31 - 1 ms (about 24.8 days); a longer delay fires at once. */
const MAX_TIMER_MS = 2 ** 31 - 1;
/** The whole sample: every case at its hang bound, one after the other, and one more (ms). */
const sampleBoundMs = Math.min((COUNT + 1) * HANG_SECONDS * 1000, MAX_TIMER_MS - 60_000);

describe('fuzz sample', () => {
  let summary: FuzzSummary;

  it(
    `meshes ${COUNT} random domains (seed ${SEED}) without crash, hang or silent invalid mesh`,
    async () => {
      ({ summary } = await runFuzz(
        ['--count', String(COUNT), '--seed', String(SEED), '--coarse', '--timeout', String(HANG_SECONDS)],
        sampleBoundMs,
      ));
      expect(summary.count).toBe(COUNT);
      const bad = summary.cases.filter((c) => c.outcome === 'crash' || c.outcome === 'hang' || c.outcome === 'invalid');
      expect(describeCases(bad), 'crash, hang or invalid mesh returned as valid (replay files listed)').toBe('');
    },
    sampleBoundMs + 60_000,
  );

  it('every case that is not a valid mesh is an error that says what went wrong', () => {
    expect(summary, 'the sample did not run').toBeDefined();
    const silent = summary.cases.filter(
      (c) => c.outcome !== 'valid' && c.outcome !== 'valid-so-far' && !(c.message && c.message.trim().length > 10),
    );
    expect(describeCases(silent)).toBe('');
  });

  it('covers every family with rotated and mirrored copies', () => {
    expect(summary, 'the sample did not run').toBeDefined();
    const families = new Set(summary.cases.map((c) => c.family));
    for (const f of ['star', 'random_simple', 'holes', 'arcs_splines', 'multi_domain', 'thin', 'corners', 'short_edges', 'scale'])
      expect(families).toContain(f);
    const variants = new Set(summary.cases.map((c) => c.variant.split(':')[0]));
    for (const v of ['identity', 'rotated', 'mirrored', 'rotated+mirrored']) expect(variants).toContain(v);
  });
});
