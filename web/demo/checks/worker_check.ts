// Browser check: the WebAssembly core loads and runs inside a module Web Worker.
const worker = new Worker(new URL('./worker_check.worker.ts', import.meta.url), { type: 'module' });
const status = document.querySelector('#status')!;
worker.onmessage = (e: MessageEvent<{ ok: boolean; triangles?: number; error?: string }>) => {
  status.textContent = JSON.stringify(e.data);
  (window as unknown as { workerResult: unknown }).workerResult = e.data;
};
worker.onerror = (e) => {
  (window as unknown as { workerResult: unknown }).workerResult = { ok: false, error: e.message };
};
worker.postMessage('run');
