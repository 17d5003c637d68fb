import { defineConfig } from 'vitest/config';

export default defineConfig({
  test: {
    include: ['tests/js/**/*.test.ts'],
    // Every report a test produces is validated against docs/report.schema.json.
    setupFiles: ['tests/js/setup/report_validation.ts'],
    // Only a true hang: a loaded 2-core machine may take minutes on a test that takes
    // seconds alone, and a test's timeout must never be what decides its outcome.
    testTimeout: 600_000,
    hookTimeout: 600_000,
  },
});
