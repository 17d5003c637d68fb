// WebAssembly memory is freed after every run: the whole pipeline on the disk, 1000
// times in one module, leaves the heap where the first runs left it (a leak of even
// a few kB per run would grow it by pages: wasm memory grows and never shrinks).
import { readFileSync } from 'node:fs';

import { describe, expect, it } from 'vitest';

import { createMesher } from '../../web/lib/index.js';

const disk = JSON.parse(readFileSync(new URL('../../examples/disk.json', import.meta.url), 'utf8')) as unknown;

describe('memory', () => {
  it('does not grow the heap over 1000 runs of the disk', async () => {
    const mesher = await createMesher();
    const heapBytes = (): number => mesher.module.HEAP8.buffer.byteLength;
    // Coarse sizes keep the test quick; the allocation pattern is the same at any size.
    const options = { size: 0.15, backgroundSize: 0.1 };
    for (let i = 0; i < 10; ++i) mesher.mesh(disk, options);
    const warm = heapBytes();
    let quads = 0;
    for (let i = 0; i < 1000; ++i) quads = mesher.mesh(disk, options).report.quad.quads;
    expect(quads).toBeGreaterThan(50);
    expect(heapBytes()).toBe(warm);
  }, 600_000);

  it('frees the session after a failed run too', async () => {
    const mesher = await createMesher();
    const heapBytes = (): number => mesher.module.HEAP8.buffer.byteLength;
    const bad = { ...(disk as object), name: 'disk' };
    for (let i = 0; i < 5; ++i) mesher.mesh(bad, { size: 0.15, backgroundSize: 0.1 });
    const warm = heapBytes();
    for (let i = 0; i < 100; ++i) {
      // An unknown normalisation makes the core fail after the triangulation was loaded.
      expect(() => mesher.mesh(bad, { size: 0.15, backgroundSize: 0.1, field: { method: 'nope' as 'newton' } })).toThrow(/normalisation/);
    }
    expect(heapBytes()).toBe(warm);
  }, 600_000);
});

describe('run control', () => {
  it('reports every stage and stops when the signal is aborted', async () => {
    const mesher = await createMesher();
    const stages: string[] = [];
    mesher.mesh(
      disk,
      { size: 0.15, backgroundSize: 0.1 },
      { onProgress: (stage, done, total) => stages.push(`${stage} ${done}/${total}`) },
    );
    expect(stages).toEqual(['triangulate 1/5', 'field 2/5', 'singularities 3/5', 'separatrices 4/5', 'quads 5/5']);
    const heap = mesher.module.HEAP8.buffer.byteLength;
    const controller = new AbortController();
    const reason = new Error('user cancelled');
    expect(() =>
      mesher.mesh(
        disk,
        { size: 0.15, backgroundSize: 0.1 },
        { signal: controller.signal, onProgress: (stage) => stage === 'field' && controller.abort(reason) },
      ),
    ).toThrow(reason);
    // Aborted inside the field iterations too.
    const inField = new AbortController();
    expect(() =>
      mesher.mesh(
        disk,
        {
          size: 0.15,
          backgroundSize: 0.1,
          field: { method: 'paper-tangent' },
          onFieldIteration: (i) => void (i.iteration === 3 && inField.abort(reason)),
        },
        { signal: inField.signal },
      ),
    ).toThrow(reason);
    expect(mesher.module.HEAP8.buffer.byteLength).toBe(heap);
  });
});

describe('stage by stage', () => {
  it('runs every stage in turn and gives the separatrices on their own', async () => {
    const mesher = await createMesher();
    const run = mesher.start(JSON.parse(readFileSync(new URL('../../examples/l_shape.json', import.meta.url), 'utf8')));
    try {
      expect(run.triangulate().triangles.length).toBeGreaterThan(0);
      expect(run.solveField().converged).toBe(true);
      expect(run.findSingularities().concaveCorners.length).toBe(1);
      const lines = run.traceSeparatrices();
      // The L's concave corner starts two separatrices, each a polyline of at least two points.
      expect(lines.separatrices.length).toBe(2);
      expect(lines.offsets.length).toBe(3);
      expect(lines.offsets[1]! - lines.offsets[0]!).toBeGreaterThanOrEqual(2);
      expect(run.meshBlocks().quality.inverted).toBe(0);
      expect(run.layout!.blocks.length).toBe(3);
    } finally {
      run.dispose();
    }
  });
});
