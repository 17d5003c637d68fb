// The core reports failures as {ok: false, errorKind, error} (bindings/embind.cpp);
// turn them into the library's typed errors.
import type { CoreResult } from '../../../build-wasm/crossquad.mjs';
import { InputError, InternalError } from '../errors.js';

export function unwrapCoreResult<T>(result: CoreResult<T>, stage: string): T {
  if (result.ok) return result;
  // Core messages usually name their stage already ("quad mesh: ...").
  const message = result.error.startsWith(`${stage}:`) ? result.error : `${stage}: ${result.error}`;
  throw result.errorKind === 'input' ? new InputError(message) : new InternalError(message);
}
