#!/usr/bin/env node
// The command line of ../shared/CONTRACT.md section 2; the code is web/cli/main.ts,
// compiled by `npm run build` to dist/ and bundled into one module, dist/bin/crossquad.mjs
// (web/cli_bundle.vite.config.ts says why).
import v8 from 'node:v8';

// A command meshes once and exits. V8 starts WebAssembly functions in its baseline
// compiler (Liftoff) and recompiles the hot ones with its optimising compiler on
// background threads once they have run a budget of code; on a 2-core machine those
// compilations cost a one-shot run more than they gain (paired runs on a loaded
// machine: the paper's case at 8,700 quads 2.22 s against 1.40 s with this budget, the
// unit square 1.93 against 1.10, the aerofoil 5.22 against 4.82). A budget about 1,100
// times V8's default still optimises what runs for seconds. Set before the module is
// compiled (the first mesh loads it).
v8.setFlagsFromString('--wasm-tiering-budget=2000000000');

const { main } = await import('../dist/bin/crossquad.mjs');
process.exitCode = await main(process.argv.slice(2));
