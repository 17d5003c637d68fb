// A plain text file of a TriangleMeshInput, so that the native build (tests,
// benchmarks) runs on exactly the triangulation the front end made in Node or a
// browser. Written by web/lib/io/core_mesh_file.ts. Format, whitespace separated:
//   crossquad-mesh 1
//   domainCount curveCount
//   positions N  x0 y0 x1 y1 ...            (N = 2n numbers)
//   triangles N  ...                         (N = 3m)
//   triangleDomain N ...
//   constrainedEdges N ...
//   constrainedEdgeCurve N ...
//   tangentVertex N ...
//   tangentCurve N ...
//   tangentDirection N ...
//   cornerVertices N ...
#pragma once

#include <iosfwd>
#include <string>

#include "mesh/triangle_mesh.hpp"

namespace crossquad {

/// Throws std::invalid_argument naming the field at fault.
TriangleMeshInput readMeshInput(std::istream& in);
TriangleMeshInput readMeshInputFile(const std::string& path);
void writeMeshInput(std::ostream& out, const TriangleMeshInput& input);

}  // namespace crossquad
