// The JSON Schema of the run report (docs/report.schema.json), generated from its one
// description, the TypeScript types of web/lib/report.ts: `node scripts/report_schema.mjs`
// writes it, `--check` exits 1 when the committed file is not what the types give
// (tests/js/report_schema.test.ts runs the same comparison).
import { readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { createGenerator } from 'ts-json-schema-generator';

const repo = fileURLToPath(new URL('..', import.meta.url));
export const schemaFile = `${repo}docs/report.schema.json`;

/** The schema of `Report` as text (2-space JSON, a final newline). */
export function reportSchemaText() {
  const schema = createGenerator({
    path: `${repo}web/lib/report.ts`,
    tsconfig: `${repo}tsconfig.json`,
    type: 'Report',
    additionalProperties: false,
    skipTypeCheck: true,
    expose: 'export',
    topRef: true,
    jsDoc: 'extended',
  }).createSchema('Report');
  schema.$id = 'https://github.com/crossquad/crossquad/docs/report.schema.json';
  schema.title = 'crossquad run report';
  schema.description =
    'The report of a crossquad run (CONTRACT.md section 3; docs/report.md): the sections of the stages that ran, options, timings, warnings and the retries.';
  return `${JSON.stringify(schema, null, 2)}\n`;
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const text = reportSchemaText();
  if (process.argv.includes('--check')) {
    const committed = readFileSync(schemaFile, 'utf8');
    if (committed !== text) {
      console.error(`${schemaFile} is not what web/lib/report.ts gives: run node scripts/report_schema.mjs`);
      process.exit(1);
    }
  } else writeFileSync(schemaFile, text);
}
