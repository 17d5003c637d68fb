// Issue 19 item 5: the data crossing the WebAssembly boundary is described once, in
// bindings/crossquad.d.mts. The C++ side (bindings/embind.cpp) builds plain objects;
// here every object the core returns, on a mirror-symmetric input (the unfolded mesh
// comes back too) and on two domains, has exactly the keys its declared type has, each
// of its declared kind (typed arrays of the declared constructor), recursively.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

import { beforeAll, describe, expect, it } from 'vitest';

import { coreMeshInput, createMesher, parseGeometry, triangulate, type Mesher } from '../../web/lib/index.js';
import { DeclaredShapes } from './declared_shape.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const shapes = new DeclaredShapes(`${repo}bindings/crossquad.d.mts`);

let mesher: Mesher;
beforeAll(async () => {
  mesher = await createMesher();
});

describe('the objects the core returns have exactly their declared keys', () => {
  for (const example of ['plate_with_hole', 'two_domains_shared_curve'])
    it(`${example}: every stage's result`, () => {
      const run = mesher.start(readFileSync(`${repo}examples/${example}.json`, 'utf8'));
      try {
        run.triangulate();
        const infos: unknown[] = [];
        run.solveField({}, (info) => void infos.push(info));
        run.findSingularities();
        run.partition();
        const svg = run.layoutSvg();
        run.meshBlocks();
        expect(shapes.problems(run.coreSummary, shapes.type('CoreMeshSummary'))).toEqual([]);
        const unfolded = (run as unknown as { session: { mesh?: unknown } }).session.mesh;
        if (example === 'plate_with_hole') {
          expect(run.mirrorAxes.length, 'meshed on its quarter').toBe(2);
          expect(shapes.problems(unfolded, shapes.type('CoreMeshInput'))).toEqual([]);
        } else expect(unfolded).toBeUndefined();
        expect(infos.length).toBeGreaterThan(0);
        for (const info of infos) expect(shapes.problems(info, shapes.type('FieldIterationInfo'))).toEqual([]);
        expect(shapes.problems(run.field, shapes.successOf('CoreSession', 'solveField'))).toEqual([]);
        expect(shapes.problems(run.singularities, shapes.successOf('CoreSession', 'findSingularities'))).toEqual([]);
        expect(shapes.problems(run.layout, shapes.successOf('CoreSession', 'buildLayout'))).toEqual([]);
        const nested = { ...run.layout!, nodes: [{ ...run.layout!.nodes[0]!, extra: 1 }] };
        expect(shapes.problems(nested, shapes.successOf('CoreSession', 'buildLayout'))).toEqual([
          '$.nodes[0].extra: not declared in CoreLayoutNode',
        ]);
        expect(typeof svg).toBe('string');
        expect(shapes.problems(run.quads, shapes.successOf('CoreSession', 'meshBlocks'))).toEqual([]);
      } finally {
        run.dispose();
      }
    });

  it('analyzeTriangulation, its failure, and a session load', () => {
    const geometry = parseGeometry(readFileSync(`${repo}examples/l_shape.json`, 'utf8'));
    const input = coreMeshInput(geometry, triangulate(geometry, { size: 0.1 }));
    expect(shapes.problems(input, shapes.type('CoreMeshInput'))).toEqual([]);
    const checked = mesher.module.analyzeTriangulation(input);
    expect(shapes.problems(checked, shapes.successOf('CrossquadModule', 'analyzeTriangulation'))).toEqual([]);
    const bad = { ...input, triangles: new Uint32Array([0, 0, 0]) };
    const failure = mesher.module.analyzeTriangulation(bad);
    expect(failure.ok).toBe(false);
    expect(shapes.problems(failure, shapes.type('CoreFailure'))).toEqual([]);
    const session = new mesher.module.CoreSession();
    try {
      expect(shapes.problems(session.load(input), shapes.successOf('CoreSession', 'load'))).toEqual([]);
    } finally {
      session.delete();
    }
  });

  it('the check itself finds an undeclared key, a missing one and a typed array of the wrong kind', () => {
    const summary = mesher.module.analyzeTriangulation(
      coreMeshInput(parseGeometry(readFileSync(`${repo}examples/unit_square.json`, 'utf8')), {
        ...triangulate(parseGeometry(readFileSync(`${repo}examples/unit_square.json`, 'utf8')), { size: 0.25 }),
      }),
    );
    if (!summary.ok) return expect.fail(summary.error);
    const type = shapes.type('CoreMeshSummary');
    expect(shapes.problems(summary.summary, type)).toEqual([]);
    expect(shapes.problems({ ...summary.summary, extra: 1 }, type)).toEqual(['$.extra: not declared in CoreMeshSummary']);
    const { vertices: _dropped, ...missing } = summary.summary;
    expect(shapes.problems(missing, type)).toEqual(['$.vertices: missing']);
    expect(shapes.problems({ ...summary.summary, loopsPerDomain: new Float64Array(1) }, type)).toEqual([
      '$.loopsPerDomain: Float64Array, declared Int32Array',
    ]);
    expect(shapes.problems({ ...summary.summary, minAngleDeg: '45' }, type)).toEqual(['$.minAngleDeg: string "45", declared number']);
  });
});
