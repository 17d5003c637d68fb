#!/usr/bin/env bash
# Every test: native (GoogleTest via CTest), TypeScript type check, Vitest (library,
# CLI and the .wasm in Node), and the browser test (Playwright + Debian's Chromium).
set -euo pipefail
cd "$(dirname "$0")/.."
say() { printf '\ntest: %s\n' "$*" >&2; }

say "native tests (ctest)"
ctest --test-dir build-native --output-on-failure -j2

say "native tests under AddressSanitizer + UBSan (build-asan/)"
if [ ! -f build-asan/CMakeCache.txt ]; then
  cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCROSSQUAD_SANITIZE=ON >/dev/null
fi
cmake --build build-asan -j"$(nproc 2>/dev/null || echo 2)" -- --no-print-directory | grep -v '^\[' || true
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest --test-dir build-asan --output-on-failure -j2

say "type check (tsc)"
npx tsc -p tsconfig.json --noEmit

say "Vitest"
npx vitest run

say "browser tests (Chromium)"
node tests/e2e/run.mjs
