// Legacy VTK unstructured grid (opens in ParaView), with cell data `domain`, `block`
// and `scaledJacobian`; and a reader for the same subset, used by tests.
import type { QuadMeshData } from '../quad_mesh.js';

const VTK_QUAD = 9;

export function writeVtk(mesh: QuadMeshData, title = 'crossquad'): string {
  const n = mesh.positions.length / 2;
  const q = mesh.quads.length / 4;
  const out: string[] = ['# vtk DataFile Version 3.0', title.replace(/\n/g, ' '), 'ASCII', 'DATASET UNSTRUCTURED_GRID'];
  out.push(`POINTS ${n} double`);
  for (let v = 0; v < n; ++v) out.push(`${mesh.positions[2 * v]} ${mesh.positions[2 * v + 1]} 0`);
  out.push(`CELLS ${q} ${5 * q}`);
  for (let k = 0; k < q; ++k) out.push(`4 ${mesh.quads[4 * k]} ${mesh.quads[4 * k + 1]} ${mesh.quads[4 * k + 2]} ${mesh.quads[4 * k + 3]}`);
  out.push(`CELL_TYPES ${q}`);
  for (let k = 0; k < q; ++k) out.push(String(VTK_QUAD));
  out.push(`CELL_DATA ${q}`);
  out.push('SCALARS domain int 1', 'LOOKUP_TABLE default', ...Array.from(mesh.quadDomain, String));
  out.push('SCALARS block int 1', 'LOOKUP_TABLE default', ...Array.from(mesh.quadBlock, String));
  out.push('SCALARS scaledJacobian double 1', 'LOOKUP_TABLE default', ...Array.from(mesh.scaledJacobian, String));
  return out.join('\n') + '\n';
}

export interface VtkMesh {
  positions: Float64Array;
  quads: Uint32Array;
  cellData: Map<string, Float64Array>;
}

export class VtkFormatError extends Error {
  constructor(message: string) {
    super(`vtk: ${message}`);
    this.name = 'VtkFormatError';
  }
}

export function readVtk(text: string): VtkMesh {
  const tokens = text.split(/\s+/).filter((t) => t.length > 0);
  let i = 0;
  const expect = (word: string): void => {
    const i0 = tokens.indexOf(word, i);
    if (i0 < 0) throw new VtkFormatError(`no ${word} section`);
    i = i0 + 1;
  };
  expect('UNSTRUCTURED_GRID');
  expect('POINTS');
  const n = Number(tokens[i++]);
  i++; // type
  const positions = new Float64Array(2 * n);
  for (let v = 0; v < n; ++v) {
    positions[2 * v] = Number(tokens[i++]);
    positions[2 * v + 1] = Number(tokens[i++]);
    i++;
  }
  expect('CELLS');
  const q = Number(tokens[i++]);
  i++;
  const quads = new Uint32Array(4 * q);
  for (let k = 0; k < q; ++k) {
    if (Number(tokens[i++]) !== 4) throw new VtkFormatError(`cell ${k} is not a quad`);
    for (let j = 0; j < 4; ++j) quads[4 * k + j] = Number(tokens[i++]);
  }
  expect('CELL_TYPES');
  i++;
  for (let k = 0; k < q; ++k) if (Number(tokens[i++]) !== VTK_QUAD) throw new VtkFormatError(`cell ${k} has a type other than VTK_QUAD`);
  const cellData = new Map<string, Float64Array>();
  while (i < tokens.length) {
    if (tokens[i] !== 'SCALARS') {
      ++i;
      continue;
    }
    const name = tokens[i + 1]!;
    i += 4; // SCALARS name type components
    if (tokens[i] === 'LOOKUP_TABLE') i += 2;
    const values = new Float64Array(q);
    for (let k = 0; k < q; ++k) values[k] = Number(tokens[i++]);
    cellData.set(name, values);
  }
  return { positions, quads, cellData };
}
