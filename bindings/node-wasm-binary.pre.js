// Node's global fetch() cannot load file: URLs, so hand the loader the bytes of the
// .wasm next to the .mjs. Browsers and workers skip this. `_scriptDir` is the .mjs's
// import.meta.url (import.meta itself must not appear in a pre-js: the 3.1.6
// minifier crashes on it). See ../shared/TOOLCHAIN.md P5, P6.
if (typeof process == 'object' && process.versions && process.versions.node && !Module['wasmBinary'] && !Module['instantiateWasm']) {
  Module['wasmBinary'] = process.getBuiltinModule('fs').readFileSync(new URL('crossquad.wasm', _scriptDir));
}
