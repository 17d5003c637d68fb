#!/usr/bin/env bash
# Builds everything: the native core and its tests (build-native/), the WebAssembly
# module (build-wasm/crossquad.{mjs,wasm}) and the TypeScript library and CLI (dist/).
# Incremental: a second run with nothing changed takes a few seconds.
set -euo pipefail
cd "$(dirname "$0")/.."
# emcc's optimiser needs Debian's acorn, which NodeSource's node does not search (TOOLCHAIN.md P1).
export NODE_PATH=/usr/share/nodejs
jobs=$(nproc 2>/dev/null || echo 2)

say() { printf 'build: %s\n' "$*" >&2; }

if [ ! -f build-native/CMakeCache.txt ]; then
  say "configuring native build (build-native/)"
  cmake -S . -B build-native -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
say "building native core and tests"
cmake --build build-native -j"$jobs" -- --no-print-directory | grep -v '^\[' || true
test -x build-native/crossquad_tests

if [ ! -f build-wasm/CMakeCache.txt ]; then
  say "configuring WebAssembly build (build-wasm/)"
  # Node 20 rejects emcmake's default emulator flag (TOOLCHAIN.md P2).
  emcmake cmake -S . -B build-wasm -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_CROSSCOMPILING_EMULATOR="/usr/bin/node;--no-experimental-fetch" >/dev/null
fi
say "building WebAssembly module"
cmake --build build-wasm -j"$jobs" -- --no-print-directory | grep -v '^\[' || true
test -f build-wasm/crossquad.wasm

say "compiling TypeScript library and CLI (dist/)"
npx tsc -p tsconfig.build.json
say "bundling the command line (dist/bin/crossquad.mjs)"
npx vite build --config web/cli_bundle.vite.config.ts
say "done"
