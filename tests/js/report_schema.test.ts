// Issue 19 item 5: the report is specified by a JSON Schema (docs/report.schema.json),
// generated from web/lib/report.ts, and every report the tests produce is validated
// against it (tests/js/setup/report_validation.ts wraps Mesher.mesh for every file).
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { beforeAll, describe, expect, it } from 'vitest';

import { createMesher, type Mesher } from '../../web/lib/index.js';
import { assertReportMatchesSchema, validatedMark, validatedReports } from './setup/report_validation.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const square = readFileSync(`${repo}examples/unit_square.json`, 'utf8');

let mesher: Mesher;
beforeAll(async () => {
  mesher = await createMesher();
});

describe('the JSON Schema of the report', () => {
  it('is what web/lib/report.ts gives (scripts/report_schema.mjs)', async () => {
    const { reportSchemaText } = await import('../../scripts/report_schema.mjs');
    const committed = readFileSync(`${repo}docs/report.schema.json`, 'utf8');
    expect(committed, 'run node scripts/report_schema.mjs').toBe(reportSchemaText());
  });

  it('is checked on every report: Mesher.mesh is wrapped, and a run is counted', () => {
    expect((mesher.mesh as unknown as Record<symbol, unknown>)[validatedMark]).toBe(true);
    const before = validatedReports.count;
    mesher.mesh(square);
    expect(validatedReports.count).toBe(before + 1);
  });

  it('refuses a report with a key it does not declare, a missing key or a wrong type', () => {
    const { report } = mesher.mesh(square);
    expect(() => assertReportMatchesSchema(report)).not.toThrow();
    const extra = structuredClone(report) as unknown as Record<string, Record<string, unknown>>;
    extra.quad!.quadz = 1;
    expect(() => assertReportMatchesSchema(extra)).toThrow(/\/quad must NOT have additional properties.*quadz/);
    const missing = structuredClone(report) as unknown as Record<string, unknown>;
    delete missing.options;
    expect(() => assertReportMatchesSchema(missing)).toThrow(/must have required property 'options'/);
    const wrong = structuredClone(report) as unknown as Record<string, Record<string, unknown>>;
    wrong.options!.mode = 'both';
    expect(() => assertReportMatchesSchema(wrong)).toThrow(/\/options\/mode must be equal to one of the allowed values/);
  });

  it('holds for the partial report of a run that fails in a stage', () => {
    const before = validatedReports.count;
    // Refused at the first background size (tests/js/cli.test.ts), and not retried.
    const refused = readFileSync(`${repo}tests/regressions/retried/arcs_splines-s1-i1461.json`, 'utf8');
    let partial: unknown;
    try {
      mesher.mesh(refused, { retries: 0 });
    } catch (error) {
      partial = (error as { partialReport?: unknown }).partialReport;
    }
    if (partial === undefined) return expect.fail('the run did not fail with a partial report');
    expect(validatedReports.count).toBe(before + 1);
    assertReportMatchesSchema(partial);
  });
});
