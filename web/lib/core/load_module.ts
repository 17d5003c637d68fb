// Loads the WebAssembly core once per call. In Node the module's pre-js reads the
// .wasm next to the .mjs; in a browser or worker the loader fetches it from the URL
// the bundler gives (or from `wasmUrl` when the app serves it elsewhere).
import createCrossquadModule, { type CrossquadModule } from '../../../build-wasm/crossquad.mjs';

export interface LoadModuleOptions {
  /** Where the .wasm file is served (browser), if not next to crossquad.mjs. */
  wasmUrl?: string | URL;
  /** The .wasm bytes, when the application already has them. */
  wasmBinary?: ArrayBuffer | Uint8Array;
}

export type { CrossquadModule };

export async function loadCrossquadModule(options: LoadModuleOptions = {}): Promise<CrossquadModule> {
  const { wasmUrl, wasmBinary } = options;
  return createCrossquadModule({
    ...(wasmBinary ? { wasmBinary } : {}),
    ...(wasmUrl ? { locateFile: (path: string) => (path.endsWith('.wasm') ? String(wasmUrl) : path) } : {}),
  });
}
