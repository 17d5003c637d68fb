// Determinism (issue 8): the same input and options give byte-identical output files
// from run to run (two separate WebAssembly modules), and the native build and the
// WebAssembly build give the same singularities and block topology on the same
// triangulation (tools/layout_picture.cpp --summary is the native side).
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { describe, expect, it } from 'vitest';

import { Session } from '../../web/lib/core/session.js';
import {
  coreMeshInput,
  createMesher,
  parseGeometry,
  quadMeshSvg,
  resolveMeshOptions,
  triangulate,
  writeMsh,
  writeVtk,
} from '../../web/lib/index.js';
import { writeCoreMeshFile } from '../../web/lib/io/core_mesh_file.js';
import { resultJson } from '../../web/lib/io/result_json.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const nativeTool = join(repo, 'build-native/crossquad_layout_picture');
const text = (name: string): string => readFileSync(join(repo, 'examples', `${name}.json`), 'utf8');

describe('determinism', () => {
  it.each(['plate_with_hole', 'two_domains_shared_curve', 'gear12'])(
    '%s: byte-identical outputs from two modules',
    async (name) => {
      const outputs = async (): Promise<string[]> => {
        const mesher = await createMesher();
        const r = mesher.mesh(text(name));
        const names = { domains: r.geometry.domains.map((d) => d.id), curves: r.geometry.curves.map((c) => c.id) };
        const json = resultJson(r) as { report?: { timingsMs?: unknown } };
        // Timings are the one thing allowed to differ.
        if (json.report) json.report.timingsMs = undefined;
        return [JSON.stringify(json), writeMsh(r.quads, names), writeVtk(r.quads), quadMeshSvg(r.quads), r.layoutSvg];
      };
      const [a, b] = [await outputs(), await outputs()];
      expect(a.length).toBe(5);
      for (let k = 0; k < a.length; ++k) expect(a[k] === b[k], `output ${k} differs`).toBe(true);
    },
    600_000,
  );

  it.each(['disk', 'plate_with_hole', 'symmetric_holes', 'two_domains_shared_curve', 'rect_two_quarter_circles_sym'])(
    '%s: native and WebAssembly builds give the same singularities and blocks',
    async (name) => {
      expect(existsSync(nativeTool), `${nativeTool} is built by npm run build`).toBe(true);
      const geometry = parseGeometry(text(name));
      const options = resolveMeshOptions(geometry, {});
      const input = coreMeshInput(geometry, triangulate(geometry, { size: options.backgroundSize }));
      const file = join(mkdtempSync(join(tmpdir(), 'crossquad-det-')), `${name}.cqmesh`);
      writeFileSync(file, writeCoreMeshFile(input));
      const native = JSON.parse(
        execFileSync(nativeTool, [file, `${file}.svg`, '--summary'], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] }),
      ) as {
        singularities: [number, number, number][];
        blocks: [number, number][][];
      };
      const mesher = await createMesher();
      const session = new Session(mesher.module, input);
      try {
        session.solveField();
        const s = session.findSingularities();
        const layout = session.buildLayout();
        const tol = 1e-9 * geometry.diagonal;
        expect(s.singularities.length).toBe(native.singularities.length);
        for (const [x, y, valence] of native.singularities) {
          const match = s.singularities.find((w) => Math.hypot(w.x - x, w.y - y) < tol);
          expect(match, `native singularity at (${x}, ${y}) not in the WebAssembly result`).toBeDefined();
          expect(match!.valence).toBe(valence);
        }
        expect(layout.blocks.length).toBe(native.blocks.length);
        const corners = layout.blocks.map((b) => b.corners.map((c) => [layout.nodes[c]!.x, layout.nodes[c]!.y] as const));
        for (const nb of native.blocks) {
          const match = corners.find(
            (wb) => wb.length === nb.length && nb.every(([x, y]) => wb.some(([u, v]) => Math.hypot(u - x, v - y) < tol)),
          );
          expect(match, `native block ${JSON.stringify(nb)} not in the WebAssembly layout`).toBeDefined();
        }
      } finally {
        session.dispose();
      }
    },
    600_000,
  );
});
