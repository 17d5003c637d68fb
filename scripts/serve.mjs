// `npm start`: serve the demo page on localhost with Vite and print its URL.
import { createServer } from 'vite';

const port = Number(process.env.PORT ?? 5173);
const server = await createServer({
  configFile: new URL('../web/demo/vite.config.ts', import.meta.url).pathname,
  server: { host: '127.0.0.1', port, strictPort: false },
});
await server.listen();
const url = server.resolvedUrls?.local[0] ?? `http://127.0.0.1:${port}/`;
console.log(`crossquad demo: ${url}  (default example: plate_with_hole; Ctrl-C to stop)`);
