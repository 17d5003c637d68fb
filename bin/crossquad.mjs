#!/usr/bin/env node
// The command line of ../shared/CONTRACT.md section 2; the code is web/cli/main.ts,
// compiled to dist/ by `npm run build`.
import v8 from 'node:v8';

// A command meshes once and exits. V8 starts WebAssembly functions in its baseline
// compiler (Liftoff) and recompiles the hot ones with its optimising compiler on
// background threads once they have run a budget of code; on a 2-core machine those
// compilations cost a one-shot run more than they gain (the paper's case at 8,700
// quads: 1.23 s against 0.85 s with this budget; the aerofoil 2.6 s against 2.3 s;
// bench/latency.mjs). A budget about 1,100 times V8's default still optimises what runs
// for seconds. Set before the module is compiled (the first mesh loads it).
v8.setFlagsFromString('--wasm-tiering-budget=2000000000');

const { main } = await import('../dist/cli/main.js');
process.exitCode = await main(process.argv.slice(2));
