// Types of scripts/report_schema.mjs (for the tests that import it).
export declare const schemaFile: string;
/** The JSON Schema of the run report as text, generated from web/lib/report.ts. */
export declare function reportSchemaText(): string;
