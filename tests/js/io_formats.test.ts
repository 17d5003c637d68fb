// The .msh and .vtk writers: re-read every written file and check counts and
// connectivity; Gmsh itself reads the .msh when it is installed.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';

import { describe, expect, it } from 'vitest';

import { MSH_TYPES, mshElements, readMsh, writeMsh } from '../../web/lib/io/msh.js';
import { readVtk, writeVtk } from '../../web/lib/io/vtk.js';
import type { QuadMeshData } from '../../web/lib/quad_mesh.js';

/** A 3 x 2 grid of unit quads; columns 0-1 domain 0, column 2 domain 1; boundary curves 0..3, interface curve 4. */
function gridQuads(): QuadMeshData {
  const nx = 3,
    ny = 2;
  const id = (i: number, j: number): number => j * (nx + 1) + i;
  const positions: number[] = [];
  for (let j = 0; j <= ny; ++j) for (let i = 0; i <= nx; ++i) positions.push(i, j);
  const quads: number[] = [],
    domain: number[] = [],
    block: number[] = [];
  for (let j = 0; j < ny; ++j)
    for (let i = 0; i < nx; ++i) {
      quads.push(id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
      domain.push(i < 2 ? 0 : 1);
      block.push(i < 2 ? 0 : 1);
    }
  const edges: number[] = [],
    curves: number[] = [];
  for (let i = 0; i < nx; ++i) (edges.push(id(i, 0), id(i + 1, 0), id(i, ny), id(i + 1, ny)), curves.push(0, 2));
  for (let j = 0; j < ny; ++j) (edges.push(id(nx, j), id(nx, j + 1), id(0, j), id(0, j + 1), id(2, j), id(2, j + 1)), curves.push(1, 3, 4));
  return {
    positions: new Float64Array(positions),
    quads: new Uint32Array(quads),
    quadDomain: new Int32Array(domain),
    quadBlock: new Int32Array(block),
    scaledJacobian: new Float64Array(6).fill(1),
    curveEdges: new Uint32Array(edges),
    curveEdgeCurve: new Int32Array(curves),
  };
}

const names = { domains: ['left', 'right'], curves: ['bottom', 'east', 'top', 'west', 'interface'] };

describe('MSH 4.1', () => {
  it('round-trips nodes, quads, lines and physical groups', () => {
    const mesh = gridQuads();
    const back = readMsh(writeMsh(mesh, names));
    expect(back.positions).toEqual(mesh.positions);
    // Quads are written grouped by domain: compare as sets of vertex quadruples.
    const quadSet = (q: Uint32Array): string[] =>
      Array.from({ length: q.length / 4 }, (_, k) => q.subarray(4 * k, 4 * k + 4).join(',')).sort();
    expect(quadSet(mshElements(back, MSH_TYPES.QUAD4))).toEqual(quadSet(mesh.quads));
    expect(mshElements(back, MSH_TYPES.LINE2).length).toBe(mesh.curveEdges.length);
    expect(back.physicalNames.map((p) => `${p.dim}:${p.name}`).sort()).toEqual(
      ['1:bottom', '1:east', '1:interface', '1:top', '1:west', '2:left', '2:right'].sort(),
    );
    const rightQuads = back.blocks.filter((b) => b.dim === 2 && back.entityPhysicals.get(`2:${b.entity}`)?.[0] === 2);
    expect(rightQuads.reduce((s, b) => s + b.nodes.length / 4, 0)).toBe(2);
  });

  it('rejects files it cannot read with a named error', () => {
    expect(() => readMsh('$Nodes\n1 1 1 1\n$EndNodes\n')).toThrow(/MeshFormat/);
    expect(() => readMsh('$MeshFormat\n2.2 0 8\n$EndMeshFormat\n')).toThrow(/4\.x/);
  });

  const gmsh = spawnSync('gmsh', ['--version'], { encoding: 'utf8' });
  const hasGmsh = gmsh.status === 0;
  if (!hasGmsh) console.log('gmsh is not installed (Debian package gmsh): skipping the test that Gmsh reads our .msh');
  it.skipIf(!hasGmsh)('is read by Gmsh itself', () => {
    const dir = mkdtempSync(join(tmpdir(), 'crossquad-msh-'));
    writeFileSync(join(dir, 'in.msh'), writeMsh(gridQuads(), names));
    const r = spawnSync('gmsh', [join(dir, 'in.msh'), '-0', '-format', 'msh41', '-o', join(dir, 'out.msh')], { encoding: 'utf8' });
    expect(r.status, r.stderr + r.stdout).toBe(0);
    expect(r.stdout + r.stderr).not.toMatch(/Error/);
    const back = readMsh(readFileSync(join(dir, 'out.msh'), 'utf8'));
    expect(mshElements(back, MSH_TYPES.QUAD4).length / 4).toBe(6);
    expect(back.positions.length / 2).toBe(12);
  });
});

describe('legacy VTK', () => {
  it('round-trips points, quads and the three cell fields', () => {
    const mesh = gridQuads();
    mesh.scaledJacobian[3] = 0.5;
    const back = readVtk(writeVtk(mesh));
    expect(back.positions).toEqual(mesh.positions);
    expect(back.quads).toEqual(mesh.quads);
    expect(Array.from(back.cellData.get('domain')!)).toEqual(Array.from(mesh.quadDomain));
    expect(Array.from(back.cellData.get('block')!)).toEqual(Array.from(mesh.quadBlock));
    expect(back.cellData.get('scaledJacobian')![3]).toBe(0.5);
  });
});
