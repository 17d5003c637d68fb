// One fuzz worker (a child process of run.mjs): loads the library from dist/ once,
// then meshes each case it is sent and classifies the outcome. A case that kills this
// process (a wasm trap gone wrong, out of memory) is classified by the parent as a
// crash; one that never answers, as a hang.
import { checkResult } from './classify.mjs';

const lib = await import(new URL('../../dist/lib/index.js', import.meta.url).href);
const mesher = await lib.createMesher();

function classifyError(e) {
  const message = e instanceof Error ? e.message : String(e);
  const named = e instanceof Error ? `${e.name}: ${message}` : `thrown ${typeof e}: ${message}`;
  if (!message || !message.trim()) return { outcome: 'crash', message: `an error without a message (${named})` };
  if (lib.isInputError(e)) return { outcome: 'input-error', message: `${e.name}${e.kind ? `[${e.kind}]` : ''}: ${message}` };
  if (e instanceof lib.InternalError) return { outcome: 'internal-error', message };
  // Anything else escaping the library (TypeError, RangeError, RuntimeError from a wasm
  // trap) is an uncaught failure: the library promises typed errors.
  const where =
    e instanceof Error && e.stack
      ? e.stack
          .split('\n')
          .slice(1, 3)
          .map((s) => s.trim())
          .join(' | ')
      : '';
  return { outcome: 'crash', message: `uncaught ${named}${where ? ` (${where})` : ''}` };
}

function runCase(msg) {
  const started = performance.now();
  let result;
  try {
    result = mesher.mesh(msg.geometry, msg.options ?? {});
  } catch (e) {
    return { ...classifyError(e), ms: performance.now() - started };
  }
  const ms = performance.now() - started;
  const check = checkResult(msg.geometry, result);
  const quadsChecked = check.stages.quads === 'ok';
  let outcome;
  if (check.failures.length === 0) outcome = quadsChecked ? 'valid' : 'valid-so-far';
  else outcome = check.flagged ? 'flagged' : 'invalid';
  return {
    outcome,
    message: check.failures.slice(0, 4).join('; '),
    stages: check.stages,
    warnings: check.warnings,
    retried: result.report.retries?.length ?? 0,
    ms,
    stats: {
      triangles: result.triangulation?.triangles.length / 3,
      blocks: result.layout?.blocks?.length,
      quads: result.quads ? result.quads.quads.length / 4 : undefined,
    },
  };
}

process.on('message', (msg) => {
  if (msg.type !== 'case') return;
  const r = runCase(msg);
  process.send({ type: 'result', id: msg.id, ...r }, () => {
    // After an uncaught failure the module may be in a bad state: start afresh.
    if (r.outcome === 'crash') process.exit(3);
  });
});
process.send({ type: 'ready' });
