// The WebAssembly bridge: a triangulation crosses as typed arrays, the C++ mesh
// check comes back, and bad data gives a typed error while the module stays usable.
import { describe, expect, it } from 'vitest';

import { loadCrossquadModule } from '../../web/lib/core/load_module.js';
import { unwrapCoreResult } from '../../web/lib/core/unwrap.js';
import { InputError } from '../../web/lib/errors.js';
import type { CoreMeshInput } from '../../build-wasm/crossquad.mjs';

/** An n x n grid of unit squares split into triangles, one domain, boundary curves 0..3. */
function gridMesh(n: number): CoreMeshInput {
  const id = (i: number, j: number): number => j * (n + 1) + i;
  const positions: number[] = [];
  for (let j = 0; j <= n; ++j) for (let i = 0; i <= n; ++i) positions.push(i, j);
  const triangles: number[] = [];
  for (let j = 0; j < n; ++j)
    for (let i = 0; i < n; ++i) triangles.push(id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j), id(i + 1, j + 1), id(i, j + 1));
  const edges: number[] = [];
  const curves: number[] = [];
  for (let i = 0; i < n; ++i) {
    edges.push(id(i, 0), id(i + 1, 0), id(n, i), id(n, i + 1), id(i, n), id(i + 1, n), id(0, i), id(0, i + 1));
    curves.push(0, 1, 2, 3);
  }
  return {
    positions: new Float64Array(positions),
    triangles: new Uint32Array(triangles),
    triangleDomain: new Int32Array(2 * n * n),
    constrainedEdges: new Uint32Array(edges),
    constrainedEdgeCurve: new Int32Array(curves),
    tangentVertex: new Uint32Array(),
    tangentCurve: new Int32Array(),
    tangentDirection: new Float64Array(),
    cornerVertices: new Uint32Array([id(0, 0), id(n, 0), id(n, n), id(0, n)]),
    domainCount: 1,
    curveCount: 4,
  };
}

describe('WebAssembly core bridge', async () => {
  const module = await loadCrossquadModule();

  it('checks a grid and returns its figures from C++', () => {
    const summary = unwrapCoreResult(module.analyzeTriangulation(gridMesh(10)), 'grid').summary;
    expect(summary.vertices).toBe(121);
    expect(summary.triangles).toBe(200);
    expect(summary.edges).toBe(320);
    expect(summary.constrainedEdges).toBe(40);
    expect(summary.minAngleDeg).toBeCloseTo(45, 10);
    expect(Array.from(summary.loopsPerDomain)).toEqual([1]);
    expect(summary.areaPerDomain[0]).toBeCloseTo(100, 10);
  });

  it('reports a clockwise triangle as an input error and stays usable', () => {
    const bad = gridMesh(3);
    bad.triangles[1] = bad.triangles[2]!;
    bad.triangles[2] = 1;
    const result = module.analyzeTriangulation(bad);
    expect(result.ok).toBe(false);
    expect(() => unwrapCoreResult(result, 'grid')).toThrow(InputError);
    expect(() => unwrapCoreResult(result, 'grid')).toThrow(/triangle 0 .* non-positive area/);
    // The module still works after the failure.
    expect(unwrapCoreResult(module.analyzeTriangulation(gridMesh(2)), 'grid').summary.triangles).toBe(8);
  });

  it('names an untagged boundary edge', () => {
    const bad = gridMesh(2);
    bad.constrainedEdges = bad.constrainedEdges.slice(0, -2);
    bad.constrainedEdgeCurve = bad.constrainedEdgeCurve.slice(0, -1);
    expect(() => unwrapCoreResult(module.analyzeTriangulation(bad), 'grid')).toThrow(/boundary edge .* not tagged/);
  });

  it('handles a large mesh in one call (heap growth) and copies results out', () => {
    const summary = unwrapCoreResult(module.analyzeTriangulation(gridMesh(300)), 'grid').summary;
    expect(summary.triangles).toBe(180000);
    expect(summary.areaPerDomain).toBeInstanceOf(Float64Array);
    expect(summary.areaPerDomain[0]).toBeCloseTo(90000, 6);
  });
});
