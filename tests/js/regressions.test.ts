// Every failing input the fuzz harness ever found, once fixed, stays here
// (tests/regressions/*.json, geometry JSON with a "fuzz" note of where it came from).
// Each is replayed through the fuzz runner's classifier and must be a valid mesh at
// the first attempt (--retries 0: a fix of the core must not hide behind a retry).
// tests/regressions/retried/*.json failed at the first attempt when found and must be
// valid meshes with the mesher's default retries (background_retry.ts); one that
// starts to mesh at the first attempt may move up.
//
// No wall-clock bound decides an outcome: on a loaded machine a case that takes seconds
// alone may take minutes (holes-s1-i8966 was once called a hang after 60 s on a fresh
// clone on 2 busy cores). The runner's per-case bound is there only to catch a true
// hang, and the bound on the whole replay only to stop a runner that hangs itself.
import { readdirSync } from 'node:fs';
import { join } from 'node:path';

import { beforeAll, describe, expect, it } from 'vitest';

import { describeCases, repo, runFuzz, type FuzzSummary } from './fuzz_helpers.js';

const jsonIn = (dir: string): string[] =>
  readdirSync(dir)
    .filter((f) => f.endsWith('.json'))
    .sort();

/** Per case: no answer after this long is a hang, never a slow case (seconds). */
const HANG_SECONDS = 600;
/** The whole replay: every case at its hang bound, one after the other, and one more (ms). */
const replayBoundMs = (cases: number): number => (cases + 1) * HANG_SECONDS * 1000;

for (const [title, dir, retries] of [
  ['fuzz regressions (first attempt)', join(repo, 'tests/regressions'), ['--retries', '0']],
  ['fuzz regressions (with retries)', join(repo, 'tests/regressions/retried'), []],
] as const) {
  const files = jsonIn(dir);
  describe(title, () => {
    let summary: FuzzSummary;
    beforeAll(
      async () => {
        const args = ['--timeout', String(HANG_SECONDS), ...retries, '--replay', ...files.map((f) => join(dir, f))];
        ({ summary } = await runFuzz(args, replayBoundMs(files.length)));
      },
      replayBoundMs(files.length) + 60_000,
    );

    it('has regression inputs', () => expect(files.length).toBeGreaterThan(0));

    it.each(files)('%s meshes and passes every check', (file) => {
      const c = summary.cases.find((x) => x.id === file.replace(/\.json$/, ''));
      expect(c, `no result for ${file}`).toBeDefined();
      expect(['valid', 'valid-so-far'], describeCases([c!])).toContain(c!.outcome);
    });
  });
}
