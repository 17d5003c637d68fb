// A seeded sample of the fuzz harness (issue 8): every family, rotated and mirrored
// copies, coarse sizes so it stays quick. Asserts the hard targets: no crash, no
// hang, no invalid mesh returned as valid, and every case that is not a valid mesh is
// an error with a message. The full run is `npm run fuzz -- --count 10000`.
import { describe, expect, it } from 'vitest';

import { describeCases, runFuzz, type FuzzSummary } from './fuzz_helpers.js';

const COUNT = Number(process.env.CROSSQUAD_FUZZ_COUNT ?? 180);
const SEED = Number(process.env.CROSSQUAD_FUZZ_SEED ?? 20260613);

describe('fuzz sample', () => {
  let summary: FuzzSummary;

  it(`meshes ${COUNT} random domains (seed ${SEED}) without crash, hang or silent invalid mesh`, async () => {
    ({ summary } = await runFuzz(['--count', String(COUNT), '--seed', String(SEED), '--coarse', '--timeout', '40'], 900_000));
    expect(summary.count).toBe(COUNT);
    const bad = summary.cases.filter((c) => c.outcome === 'crash' || c.outcome === 'hang' || c.outcome === 'invalid');
    expect(describeCases(bad), 'crash, hang or invalid mesh returned as valid (replay files listed)').toBe('');
  }, 900_000);

  it('every case that is not a valid mesh is an error that says what went wrong', () => {
    expect(summary, 'the sample did not run').toBeDefined();
    const silent = summary.cases.filter((c) => c.outcome !== 'valid' && c.outcome !== 'valid-so-far' && !(c.message && c.message.trim().length > 10));
    expect(describeCases(silent)).toBe('');
  });

  it('covers every family with rotated and mirrored copies', () => {
    expect(summary, 'the sample did not run').toBeDefined();
    const families = new Set(summary.cases.map((c) => c.family));
    for (const f of ['star', 'random_simple', 'holes', 'arcs_splines', 'multi_domain', 'thin', 'corners', 'short_edges', 'scale']) expect(families).toContain(f);
    const variants = new Set(summary.cases.map((c) => c.variant.split(':')[0]));
    for (const v of ['identity', 'rotated', 'mirrored', 'rotated+mirrored']) expect(variants).toContain(v);
  });
});
