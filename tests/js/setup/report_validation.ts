// Every report a test produces is checked against the JSON Schema of the report
// (docs/report.schema.json, generated from web/lib/report.ts by
// scripts/report_schema.mjs): Mesher.mesh is wrapped for every test file (vitest's
// setupFiles), its report validated on success and its partial report on failure.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { Ajv, type ValidateFunction } from 'ajv';

import { Mesher } from '../../../web/lib/mesher.js';

const schemaPath = fileURLToPath(new URL('../../../docs/report.schema.json', import.meta.url));
let validator: ValidateFunction | undefined;

/** Throws, naming every mismatch, when `report` does not follow docs/report.schema.json. */
export function assertReportMatchesSchema(report: unknown, what = 'report'): void {
  validator ??= new Ajv({ allErrors: true, strict: true }).compile(JSON.parse(readFileSync(schemaPath, 'utf8')));
  if (!validator(report))
    throw new Error(
      `${what} does not match docs/report.schema.json: ${validator.errors!.map((e) => `${e.instancePath || '/'} ${e.message}${e.params ? ` ${JSON.stringify(e.params)}` : ''}`).join('; ')}`,
    );
}

/** Marks the wrapped method, so that a test can see the check is in place. */
export const validatedMark = Symbol.for('crossquad.reportValidated');
/** Reports checked so far in this test file. */
export const validatedReports = { count: 0 };

type MeshMethod = Mesher['mesh'] & { [validatedMark]?: true };
const original: MeshMethod = Mesher.prototype.mesh;
if (!original[validatedMark]) {
  const wrapped: MeshMethod = function (this: Mesher, ...args: Parameters<Mesher['mesh']>) {
    let result: ReturnType<Mesher['mesh']>;
    try {
      result = original.apply(this, args);
    } catch (error) {
      const partial = (error as { partialReport?: unknown }).partialReport;
      if (partial !== undefined) {
        assertReportMatchesSchema(partial, 'the partial report of a failed run');
        ++validatedReports.count;
      }
      throw error;
    }
    assertReportMatchesSchema(result.report);
    ++validatedReports.count;
    return result;
  };
  wrapped[validatedMark] = true;
  Mesher.prototype.mesh = wrapped;
}
