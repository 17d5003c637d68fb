// Legacy VTK unstructured grid (opens in ParaView), with cell data `domain`, `block`
// and `scaledJacobian`; and a reader for the same subset, used by tests.
import type { QuadMeshData } from '../quad_mesh.js';
import type { SecondOrderMesh } from './second_order.js';

const VTK_QUAD = 9;
const VTK_BIQUADRATIC_QUAD = 28;

/** With `second` (second_order.ts), 9-node VTK_BIQUADRATIC_QUAD cells. */
export function writeVtk(mesh: QuadMeshData, title = 'crossquad', second?: SecondOrderMesh): string {
  const positions = second ? second.positions : mesh.positions;
  const n = positions.length / 2;
  const q = mesh.quads.length / 4;
  const per = second ? 9 : 4;
  const cells = second ? second.quads : mesh.quads;
  const out: string[] = ['# vtk DataFile Version 3.0', title.replace(/\n/g, ' '), 'ASCII', 'DATASET UNSTRUCTURED_GRID'];
  out.push(`POINTS ${n} double`);
  for (let v = 0; v < n; ++v) out.push(`${positions[2 * v]} ${positions[2 * v + 1]} 0`);
  out.push(`CELLS ${q} ${(per + 1) * q}`);
  for (let k = 0; k < q; ++k) out.push(`${per} ${Array.from(cells.subarray(per * k, per * k + per)).join(' ')}`);
  out.push(`CELL_TYPES ${q}`);
  for (let k = 0; k < q; ++k) out.push(String(second ? VTK_BIQUADRATIC_QUAD : VTK_QUAD));
  out.push(`CELL_DATA ${q}`);
  out.push('SCALARS domain int 1', 'LOOKUP_TABLE default', ...Array.from(mesh.quadDomain, String));
  out.push('SCALARS block int 1', 'LOOKUP_TABLE default', ...Array.from(mesh.quadBlock, String));
  out.push('SCALARS scaledJacobian double 1', 'LOOKUP_TABLE default', ...Array.from(mesh.scaledJacobian, String));
  return out.join('\n') + '\n';
}

export interface VtkMesh {
  positions: Float64Array;
  /** The corners of every cell, 4 each. */
  quads: Uint32Array;
  /** Of a file of 9-node cells: all 9 nodes of each (corners, mid-sides, centre). */
  quads9?: Uint32Array;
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
  const nine: number[] = [];
  for (let k = 0; k < q; ++k) {
    const per = Number(tokens[i++]);
    if (per !== 4 && per !== 9) throw new VtkFormatError(`cell ${k} is not a quad of 4 or 9 nodes`);
    for (let j = 0; j < per; ++j) {
      const v = Number(tokens[i++]);
      if (j < 4) quads[4 * k + j] = v;
      if (per === 9) nine.push(v);
    }
  }
  expect('CELL_TYPES');
  i++;
  for (let k = 0; k < q; ++k) {
    const type = Number(tokens[i++]);
    if (type !== VTK_QUAD && type !== VTK_BIQUADRATIC_QUAD)
      throw new VtkFormatError(`cell ${k} has a type other than VTK_QUAD or VTK_BIQUADRATIC_QUAD`);
  }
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
  return { positions, quads, ...(nine.length ? { quads9: Uint32Array.from(nine) } : {}), cellData };
}
