// Writes the background triangulation of a geometry as a crossquad-mesh file
// (src/io/mesh_input_file.hpp), so native tests and benchmarks run on exactly what
// the front end makes:  node scripts/dump_mesh.mjs GEOMETRY.json [--background-size H] > out.cqmesh
import { readFileSync } from 'node:fs';

import { parseGeometry } from '../dist/lib/geometry/parse_geometry.js';
import { writeCoreMeshFile } from '../dist/lib/io/core_mesh_file.js';
import { coreMeshInput, resolveMeshOptions } from '../dist/lib/mesher.js';
import { triangulate } from '../dist/lib/triangulation/triangulate.js';

const [file, ...rest] = process.argv.slice(2);
if (!file) {
  console.error('usage: node scripts/dump_mesh.mjs GEOMETRY.json [--background-size H] [--size H]');
  process.exit(2);
}
const options = {};
for (let i = 0; i < rest.length; i += 2) {
  if (rest[i] === '--background-size') options.backgroundSize = Number(rest[i + 1]);
  else if (rest[i] === '--size') options.size = Number(rest[i + 1]);
  else {
    console.error(`unknown option ${rest[i]}`);
    process.exit(2);
  }
}
const geometry = parseGeometry(readFileSync(file, 'utf8'));
const resolved = resolveMeshOptions(geometry, options);
const t = triangulate(geometry, { size: resolved.backgroundSize });
process.stdout.write(writeCoreMeshFile(coreMeshInput(geometry, t)));
