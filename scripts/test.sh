#!/usr/bin/env bash
# Every test: native (GoogleTest via CTest), TypeScript type check, Vitest (library,
# CLI and the .wasm in Node), and the browser test (Playwright + Debian's Chromium).
set -euo pipefail
cd "$(dirname "$0")/.."
say() { printf '\ntest: %s\n' "$*" >&2; }

say "native tests (ctest)"
ctest --test-dir build-native --output-on-failure -j2

say "type check (tsc)"
npx tsc -p tsconfig.json --noEmit

say "Vitest"
npx vitest run

say "browser tests (Chromium)"
node tests/e2e/run.mjs
