// crossquad: block-structured all-quad meshing of 2D domains (Kowalski, Ledoux,
// Frey), in the browser and in Node. The package's main export.
export { createMesher, Mesher, resolveMeshOptions, coreMeshInput, PipelineRun } from './mesher.js';
export type { MeshOptions, MeshResult, MeshMode, ResolvedMeshOptions } from './mesher.js';
export { parseGeometry } from './geometry/parse_geometry.js';
export type * from './geometry/types.js';
export { GeometryError } from './geometry/types.js';
export { triangulate } from './triangulation/triangulate.js';
export type * from './triangulation/types.js';
export { findMirrorAxes } from './geometry/mirror_symmetry.js';
export type { MirrorAxis, MirrorSearchOptions } from './geometry/mirror_symmetry.js';
export { fundamentalDomain } from './geometry/fundamental_domain.js';
export type { FundamentalDomain } from './geometry/fundamental_domain.js';
export { findGeometricCorners } from './analysis/corners.js';
export type { GeometricCorner } from './analysis/corners.js';
export { irregularMinimum, quadsAtCorner } from './analysis/irregular_minimum.js';
export { checkQualityFloor, quadFloors, QUALITY_FLOOR, SHARP_CORNER_DEG } from './analysis/quality_floor.js';
export type { QualityFloorCheck } from './analysis/quality_floor.js';
export { InputError, InternalError, isInputError } from './errors.js';
export type * from './report.js';
export { triangulationSvg } from './io/svg.js';
export type { LoadModuleOptions } from './core/load_module.js';
export type { CoreField, CoreLayout, CoreQuadMesh, CoreSingularities, FieldIterationInfo, FieldSolveOptions } from './core/session.js';
export { writeMsh, readMsh } from './io/msh.js';
export { writeVtk, readVtk } from './io/vtk.js';
export { quadMeshSvg } from './io/svg.js';
export type { QuadMeshData } from './quad_mesh.js';
export { createWorkerMesher, WorkerMesher } from './worker/worker_mesher.js';
export type { WorkerMesherOptions, WorkerRunOptions, FieldSnapshotOptions, FieldSnapshot, FieldSnapshots } from './worker/worker_mesher.js';
