// checkQualityFloor (web/lib/analysis/quality_floor.ts): the floor is 0.3, lowered to
// 0.9 sin(angle) for a quad at an input corner sharper than 17 degrees.
import { describe, expect, it } from 'vitest';

import { checkQualityFloor, quadFloors, QUALITY_FLOOR, type GeometricCorner, type QuadMeshData } from '../../web/lib/index.js';

/** Quads from corner lists (counter-clockwise), with their scaled Jacobians given. */
function quadMesh(points: [number, number][], quads: number[][], sj: number[]): QuadMeshData {
  return {
    positions: Float64Array.from(points.flat()),
    quads: Uint32Array.from(quads.flat()),
    quadDomain: new Int32Array(quads.length),
    quadBlock: new Int32Array(quads.length),
    scaledJacobian: Float64Array.from(sj),
    curveEdges: new Uint32Array(0),
    curveEdgeCurve: new Int32Array(0),
  };
}

const corner = (x: number, y: number, angleDeg: number): GeometricCorner => ({
  point: [x, y],
  domain: 0,
  angleDeg,
  concave: angleDeg > 180,
});

describe('the quality floor', () => {
  // Two quads side by side; vertex 0 at (0, 0), vertex 5 at (2, 1).
  const points: [number, number][] = [
    [0, 0],
    [1, 0],
    [2, 0],
    [0, 1],
    [1, 1],
    [2, 1],
  ];
  const quads = [
    [0, 1, 4, 3],
    [1, 2, 5, 4],
  ];

  it('counts a poor quad away from any corner and names it', () => {
    const check = checkQualityFloor(quadMesh(points, quads, [0.9, 0.2]), [corner(0, 0, 90)]);
    expect(check.below).toBe(1);
    expect(check.exempted).toBe(0);
    expect(check.worst?.quad).toBe(1);
    expect(check.worst?.floor).toBe(QUALITY_FLOOR);
    expect(check.worst?.at).toEqual([1.5, 0.5]);
  });

  it('lowers the floor to 0.9 sin(angle) at a corner sharper than 17 degrees, and only there', () => {
    const sharp = [corner(2, 1, 10)];
    const floors = quadFloors(quadMesh(points, quads, [0.9, 0.16]), sharp);
    expect(floors[0]).toBe(QUALITY_FLOOR);
    expect(floors[1]).toBeCloseTo(0.9 * Math.sin((10 * Math.PI) / 180), 12);
    expect(checkQualityFloor(quadMesh(points, quads, [0.9, 0.16]), sharp).below).toBe(0);
    // Below the sine's floor it still counts; a 20-degree corner exempts nothing.
    expect(checkQualityFloor(quadMesh(points, quads, [0.9, 0.1]), sharp).below).toBe(1);
    expect(checkQualityFloor(quadMesh(points, quads, [0.9, 0.16]), [corner(2, 1, 20)]).below).toBe(1);
  });

  it('counts a quad with a NaN scaled Jacobian as below the floor', () => {
    expect(checkQualityFloor(quadMesh(points, quads, [Number.NaN, 0.9]), []).below).toBe(1);
  });
});
