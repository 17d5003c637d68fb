// Runs the fuzz runner (bench/fuzz/run.mjs) as a user runs it and returns its JSON
// summary. The runner meshes every case in a child process with a time bound, so a
// crash or hang of one case cannot take the test run with it.
import { spawn } from 'node:child_process';
import { mkdtempSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const repo = fileURLToPath(new URL('../..', import.meta.url));

export type Outcome = 'valid' | 'valid-so-far' | 'input-error' | 'internal-error' | 'crash' | 'hang' | 'invalid' | 'flagged';

export interface FuzzCase {
  id: string;
  family: string;
  variant: string;
  outcome: Outcome;
  message: string;
  ms: number;
  file?: string;
  stages?: Record<string, 'ok' | 'failed' | 'absent'>;
}

export interface FuzzSummary {
  count: number;
  seconds: number;
  totals: Record<Outcome, number>;
  cases: FuzzCase[];
}

export function runFuzz(args: string[], timeoutMs: number): Promise<{ summary: FuzzSummary; stderr: string }> {
  const out = mkdtempSync(join(tmpdir(), 'crossquad-fuzz-'));
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [join(repo, 'bench/fuzz/run.mjs'), ...args, '--out', out, '--json', '-', '--quiet'], {
      cwd: repo,
    });
    let stdout = '';
    let stderr = '';
    child.stdout.on('data', (d) => (stdout += d));
    child.stderr.on('data', (d) => (stderr += d));
    const timer = setTimeout(() => child.kill('SIGKILL'), timeoutMs);
    child.on('close', (status) => {
      clearTimeout(timer);
      try {
        resolve({ summary: JSON.parse(stdout) as FuzzSummary, stderr });
      } catch {
        reject(new Error(`fuzz runner failed (exit ${status}): ${stderr.slice(-2000)}`));
      }
    });
  });
}

/** One line per case, for assertion messages. */
export const describeCases = (cases: FuzzCase[]): string =>
  cases.map((c) => `${c.outcome} ${c.id}${c.file ? ` (${c.file})` : ''}: ${c.message.slice(0, 300)}`).join('\n');
