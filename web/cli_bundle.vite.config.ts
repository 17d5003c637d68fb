import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const repo = fileURLToPath(new URL('..', import.meta.url));

// The command line as one file (dist/bin/crossquad.mjs, what bin/crossquad.mjs runs):
// the compiled CLI and library (dist/cli, dist/lib) and their npm dependencies in one
// module. A command runs once: Node's loader resolving, reading and linking about 85
// ES modules one by one took about 40 ms of each cold process (bench/latency.mjs).
// The WebAssembly glue stays a file of its own (it finds the .wasm next to itself).
export default defineConfig({
  root: repo,
  logLevel: 'warn',
  ssr: { noExternal: true, target: 'node' },
  build: {
    ssr: `${repo}dist/cli/main.js`,
    outDir: `${repo}dist/bin`,
    emptyOutDir: true,
    target: 'node20',
    minify: false,
    sourcemap: false,
    rollupOptions: {
      external: [/build-wasm\/crossquad\.mjs$/],
      output: { format: 'es', entryFileNames: 'crossquad.mjs' },
    },
  },
});
