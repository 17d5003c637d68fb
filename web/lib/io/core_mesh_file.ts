// The text form of the core's mesh input (src/io/mesh_input_file.hpp): lets the
// native build run on exactly the triangulation made here (benchmarks, bug reports).
import type { CoreMeshInput } from '../../../build-wasm/crossquad.mjs';

function section(name: string, data: ArrayLike<number>): string {
  const values: string[] = [];
  for (let i = 0; i < data.length; ++i) values.push(String(data[i]));
  return `${name} ${data.length}\n${values.join(' ')}\n`;
}

export function writeCoreMeshFile(m: CoreMeshInput): string {
  return (
    `crossquad-mesh 1\n${m.domainCount} ${m.curveCount}\n` +
    section('positions', m.positions) +
    section('triangles', m.triangles) +
    section('triangleDomain', m.triangleDomain) +
    section('constrainedEdges', m.constrainedEdges) +
    section('constrainedEdgeCurve', m.constrainedEdgeCurve) +
    section('tangentVertex', m.tangentVertex) +
    section('tangentCurve', m.tangentCurve) +
    section('tangentDirection', m.tangentDirection) +
    section('cornerVertices', m.cornerVertices)
  );
}
