// `crossquad mesh GEOMETRY.json [--size H] [--background-size HB] [--mode joint|separate]
//                [--no-symmetry] [--retries N] [--order 1|2] [--size-field JSON] [--boundary-layers JSON] [--out FILE.{msh,vtk,svg,json,p3d}]... [--report FILE|-]`
// (../shared/CONTRACT.md section 2). Exit 0 success, 2 bad input, 1 internal failure;
// messages on stderr; with `--report -` stdout holds the report and nothing else.
import { readFileSync, writeFileSync, statSync } from 'node:fs';
import { extname } from 'node:path';

import { InternalError, isInputError, type PartialResults } from '../lib/errors.js';
import { resultJson } from '../lib/io/result_json.js';
import { writeMsh } from '../lib/io/msh.js';
import { meshGrids, plot3dNeighbours, writePlot3d } from '../lib/io/plot3d.js';
import { secondOrderMesh } from '../lib/io/second_order.js';
import { quadMeshSvg, triangulationSvg } from '../lib/io/svg.js';
import { writeVtk } from '../lib/io/vtk.js';
import { createMesher, type MeshMode, type MeshOptions, type MeshResult } from '../lib/mesher.js';

const USAGE = `usage: crossquad mesh GEOMETRY.json [--size H] [--background-size HB] [--mode joint|separate]
                      [--no-symmetry] [--retries N] [--order 1|2] [--size-field JSON] [--boundary-layers JSON] [--out FILE.{msh,vtk,svg,json,p3d}]... [--report FILE|-]`;

/** Geometry files larger than this are refused before reading (bytes). */
const MAX_INPUT_BYTES = 50 * 1024 * 1024;

class UsageError extends Error {}

interface CliArguments {
  geometryPath: string;
  options: MeshOptions;
  outputs: string[];
  report: string | undefined;
  /** 2: 9-node quads (and 3-node lines) in the .msh and .vtk outputs. */
  order: 1 | 2;
  /** --size-field and --boundary-layers: the geometry's "sizeField" and "boundaryLayers", as JSON (replacing the file's). */
  overrides: Record<string, unknown>;
}

function parseNumber(flag: string, text: string | undefined): number {
  if (text === undefined) throw new UsageError(`${flag} needs a value`);
  const value = Number(text);
  if (!Number.isFinite(value) || value <= 0) throw new UsageError(`${flag} must be a positive number, got "${text}"`);
  return value;
}

export function parseArguments(argv: readonly string[]): CliArguments {
  const [command, ...rest] = argv;
  if (command !== 'mesh') throw new UsageError(command === undefined ? 'no command given' : `unknown command "${command}"`);
  const options: MeshOptions = {};
  const outputs: string[] = [];
  let report: string | undefined;
  let order: 1 | 2 = 1;
  const overrides: Record<string, unknown> = {};
  let geometryPath: string | undefined;
  for (let i = 0; i < rest.length; ++i) {
    const arg = rest[i]!;
    const value = (): string | undefined => rest[++i];
    switch (arg) {
      case '--size':
        options.size = parseNumber(arg, value());
        break;
      case '--background-size':
        options.backgroundSize = parseNumber(arg, value());
        break;
      case '--retries': {
        const text = value();
        const n = Number(text);
        if (text === undefined || !Number.isInteger(n) || n < 0)
          throw new UsageError(`--retries must be a non-negative integer, got "${text ?? ''}"`);
        options.retries = n;
        break;
      }
      case '--order': {
        const text = value();
        if (text !== '1' && text !== '2') throw new UsageError(`--order must be 1 or 2, got "${text ?? ''}"`);
        order = Number(text) as 1 | 2;
        break;
      }
      case '--size-field':
      case '--boundary-layers': {
        const field = arg === '--size-field' ? 'sizeField' : 'boundaryLayers';
        const like = arg === '--size-field' ? 'a JSON object' : 'a JSON array';
        const text = value();
        if (text === undefined) throw new UsageError(`${arg} needs ${like} (the geometry's "${field}")`);
        try {
          overrides[field] = JSON.parse(text);
        } catch {
          throw new UsageError(`${arg} must be ${like} like the geometry's "${field}", got "${text}"`);
        }
        break;
      }
      case '--no-symmetry':
        options.symmetry = false;
        break;
      case '--mode': {
        const mode = value();
        if (mode !== 'joint' && mode !== 'separate') throw new UsageError(`--mode must be joint or separate, got "${mode ?? ''}"`);
        options.mode = mode as MeshMode;
        break;
      }
      case '--out': {
        const file = value();
        if (file === undefined) throw new UsageError('--out needs a file name');
        if (!['.msh', '.vtk', '.svg', '.json', '.p3d'].includes(extname(file).toLowerCase()))
          throw new UsageError(`--out ${file}: the extension must be .msh, .vtk, .svg, .json or .p3d`);
        outputs.push(file);
        break;
      }
      case '--report': {
        report = value();
        if (report === undefined) throw new UsageError('--report needs a file name or -');
        break;
      }
      default:
        if (arg.startsWith('-')) throw new UsageError(`unknown option ${arg}`);
        if (geometryPath !== undefined) throw new UsageError(`only one geometry file, got "${geometryPath}" and "${arg}"`);
        geometryPath = arg;
    }
  }
  if (geometryPath === undefined) throw new UsageError('no geometry file given');
  // A mesh unfolded from a mirror half has no block grids of its own: .p3d meshes whole.
  if (outputs.some((f) => extname(f).toLowerCase() === '.p3d')) options.symmetry = false;
  return { geometryPath, options, outputs, report, order, overrides };
}

function readGeometry(path: string): string {
  let size: number;
  try {
    const stat = statSync(path);
    if (!stat.isFile()) throw new UsageError(`geometry file "${path}" is not a file`);
    size = stat.size;
  } catch (error) {
    if (error instanceof UsageError) throw error;
    throw new UsageError(`cannot read geometry file "${path}"`);
  }
  if (size > MAX_INPUT_BYTES) throw new UsageError(`geometry file "${path}" is ${size} bytes, more than the limit of ${MAX_INPUT_BYTES}`);
  return readFileSync(path, 'utf8');
}

function writeOutput(file: string, result: MeshResult, order: 1 | 2): void {
  const ext = extname(file).toLowerCase();
  const lower = file.toLowerCase();
  const names = { domains: result.geometry.domains.map((d) => d.id), curves: result.geometry.curves.map((c) => c.id) };
  if (ext === '.json') writeFileSync(file, JSON.stringify(resultJson(result)));
  else if (lower.endsWith('.triangulation.svg')) writeFileSync(file, triangulationSvg(result.triangulation));
  else if (lower.endsWith('.layout.svg')) writeFileSync(file, result.layoutSvg);
  else if (ext === '.svg') writeFileSync(file, quadMeshSvg(result.quads));
  else if (ext === '.p3d') {
    const grids = meshGrids(result);
    writeFileSync(file, writePlot3d(result.quads.positions, grids));
    writeFileSync(`${file}.json`, JSON.stringify(plot3dNeighbours(grids)));
  } else {
    const second = order === 2 ? secondOrderMesh(result.quads, result.geometry.curves) : undefined;
    if (ext === '.msh') writeFileSync(file, writeMsh(result.quads, names, second));
    else writeFileSync(file, writeVtk(result.quads, `crossquad ${result.geometry.name}`, second));
  }
}

/** The geometry text with fields replaced (the reader checks both the JSON and the fields). */
function withFields(text: string, overrides: Record<string, unknown>): unknown {
  if (Object.keys(overrides).length === 0) return text;
  let geometry: unknown;
  try {
    geometry = JSON.parse(text);
  } catch {
    return text; // the reader names the syntax error
  }
  return typeof geometry === 'object' && geometry !== null ? { ...geometry, ...overrides } : text;
}

export async function main(argv: readonly string[]): Promise<number> {
  let reportTarget: string | undefined;
  let outputs: readonly string[] = [];
  try {
    const args = parseArguments(argv);
    reportTarget = args.report;
    outputs = args.outputs;
    const text = readGeometry(args.geometryPath);
    const mesher = await createMesher();
    const result = mesher.mesh(withFields(text, args.overrides), args.options);
    for (const file of args.outputs) writeOutput(file, result, args.order);
    if (args.report !== undefined) {
      const json = JSON.stringify(result.report, null, 2) + '\n';
      if (args.report === '-') process.stdout.write(json);
      else writeFileSync(args.report, json);
    }
    for (const warning of result.report.warnings) process.stderr.write(`crossquad: warning: ${warning}\n`);
    return 0;
  } catch (error) {
    const message = error instanceof Error ? error.message : String(error);
    // A failed run still reports the stages that ran (with an `error` section).
    const partial = (error as { partialReport?: unknown } | undefined)?.partialReport;
    if (partial !== undefined && reportTarget !== undefined) {
      const json = JSON.stringify(partial, null, 2) + '\n';
      if (reportTarget === '-') process.stdout.write(json);
      else writeFileSync(reportTarget, json);
    }
    // The pictures of the stages that ran still help: a `.layout.svg` shows the faulty face.
    const partialResults = (error as { partialResults?: PartialResults } | undefined)?.partialResults;
    for (const file of outputs) {
      if (file.toLowerCase().endsWith('.layout.svg') && partialResults?.layoutSvg !== undefined) {
        writeFileSync(file, partialResults.layoutSvg);
        process.stderr.write(`crossquad: wrote the layout of the failed run to ${file}\n`);
      }
    }
    if (error instanceof UsageError) {
      process.stderr.write(`crossquad: ${message}\n${USAGE}\n`);
      return 2;
    }
    if (isInputError(error)) {
      process.stderr.write(`crossquad: bad input: ${message}\n`);
      return 2;
    }
    // An InternalError carries the core's own message; anything else is a bug here, so show its stack.
    const detail = error instanceof InternalError || !(error instanceof Error) ? message : (error.stack ?? message);
    process.stderr.write(`crossquad: internal error: ${detail}\n`);
    return 1;
  }
}
