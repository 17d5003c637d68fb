import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

const root = fileURLToPath(new URL('.', import.meta.url));
const repo = fileURLToPath(new URL('../..', import.meta.url));

// The demo imports the library from web/lib and the .wasm from build-wasm/, both
// outside this folder; `base: './'` makes the built files work from any static server.
export default defineConfig({
  root,
  base: './',
  server: { fs: { allow: [repo] } },
  worker: { format: 'es' },
  // three.js alone is ~560 KB minified (TOOLCHAIN.md 6): one chunk is fine for a demo.
  build: {
    target: 'es2022',
    outDir: 'dist',
    emptyOutDir: true,
    chunkSizeWarningLimit: 1200,
    // The demo page, the walkthrough (learn.html) and the <crossquad-view> element's one-script-tag entry, the
    // latter under a fixed name (a course page's <script src> cannot follow a hash).
    rollupOptions: {
      input: { main: `${root}index.html`, learn: `${root}learn.html`, 'crossquad-view': `${root}crossquad-view.ts` },
      output: { entryFileNames: (chunk) => (chunk.name === 'crossquad-view' ? 'crossquad-view.js' : 'assets/[name]-[hash].js') },
    },
  },
});
