// Runs the whole front end (parse, triangulate) and the core check in a worker.
import { createMesher } from '../../lib/index.js';
import plate from '../../../examples/plate_with_hole.json';

const ctx = self as unknown as Worker;
ctx.onmessage = async () => {
  try {
    const mesher = await createMesher();
    const result = mesher.mesh(plate);
    ctx.postMessage({ ok: true, triangles: result.coreSummary.triangles });
  } catch (error) {
    ctx.postMessage({ ok: false, error: error instanceof Error ? error.message : String(error) });
  }
};
