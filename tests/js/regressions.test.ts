// Every failing input the fuzz harness ever found, once fixed, stays here
// (tests/regressions/*.json, geometry JSON with a "fuzz" note of where it came from).
// Each is replayed through the fuzz runner's classifier and must be a valid mesh.
import { readdirSync } from 'node:fs';
import { join } from 'node:path';

import { beforeAll, describe, expect, it } from 'vitest';

import { describeCases, repo, runFuzz, type FuzzSummary } from './fuzz_helpers.js';

const dir = join(repo, 'tests/regressions');
const files = readdirSync(dir).filter((f) => f.endsWith('.json')).sort();

describe('fuzz regressions', () => {
  let summary: FuzzSummary;
  beforeAll(async () => {
    ({ summary } = await runFuzz(['--timeout', '60', '--replay', ...files.map((f) => join(dir, f))], 600_000));
  }, 600_000);

  it('has regression inputs', () => expect(files.length).toBeGreaterThan(0));

  it.each(files)('%s meshes and passes every check', (file) => {
    const c = summary.cases.find((x) => x.id === file.replace(/\.json$/, ''));
    expect(c, `no result for ${file}`).toBeDefined();
    expect(['valid', 'valid-so-far'], describeCases([c!])).toContain(c!.outcome);
  });
});
