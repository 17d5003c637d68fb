// Raw JSON (CONTRACT.md section 1) to typed records, checking only shapes and
// numbers: wrong types are 'syntax', NaN/Infinity 'non-finite'. Every message names
// the field (and the curve or domain) so nothing later meets a malformed value.

import { GeometryError, type CurveGrading, type Vec2 } from './types.js';
import { parseSvgPath, type SvgPath } from './svg_path.js';

/** Inputs past these sizes are refused before any work ('too-large'). */
export const MAX_INPUT_CHARS = 50 * 1024 * 1024;
export const MAX_POINTS = 4_000_000;
/** The largest `"segments"` a curve may ask for. */
export const MAX_CURVE_SEGMENTS = 100_000;

interface RawCurveBase {
  readonly id: string;
  readonly size: number | undefined;
  /** `"segments"`: the exact number of mesh edges along the whole curve. */
  readonly segments: number | undefined;
  /** `"grading"`: r, or {bump: r}. */
  readonly grading: CurveGrading | undefined;
}
export type RawCurve = RawCurveBase &
  (
    | { readonly type: 'line' | 'polyline' | 'spline'; readonly points: readonly Vec2[] }
    | {
        readonly type: 'arc';
        readonly center: Vec2;
        readonly radius: number;
        readonly startDeg: number;
        readonly endDeg: number;
      }
    | { readonly type: 'svg'; readonly path: SvgPath }
  );

export interface RawDomain {
  readonly id: string;
  readonly loops: readonly (readonly string[])[];
  readonly size: number | undefined;
}

export interface RawGeometry {
  readonly name: string;
  readonly curves: readonly RawCurve[];
  readonly domains: readonly RawDomain[];
  /** `"sizeField"`, its curves still by id. */
  readonly sizeField: RawSizeField | undefined;
  /** `"boundaryLayers"`, their curves still by id (empty when absent). */
  readonly boundaryLayers: readonly RawBoundaryLayer[];
  /** The JSON object itself (boundary layers rebuild the domain less the layers from it). */
  readonly root: Record<string, unknown>;
}

export interface RawBoundaryLayer {
  readonly curves: readonly string[];
  readonly firstHeight: number;
  readonly growth: number;
  readonly layers: number;
}

/** At most this many layers in one boundary layer. */
export const MAX_BOUNDARY_LAYERS = 100;
/** Growth ratios between neighbouring layers from 1 to this. */
export const MAX_BOUNDARY_LAYER_GROWTH = 3;

export interface RawSizeField {
  readonly curves: readonly string[];
  readonly sizeMin: number;
  readonly sizeMax: number;
  readonly distMin: number;
  readonly distMax: number;
  readonly transitions?: boolean;
}

/**
 * `"sizeField": {"type": "distance", "curves": [ids], "sizeMin", "sizeMax", "distMin", "distMax"}` (Gmsh's
 * Distance + Threshold), and `"transitions": true` to let blocks end fine sheets in 3-to-1 transitions.
 */
function readSizeField(v: unknown): RawSizeField | undefined {
  if (v === undefined) return undefined;
  const at = '"sizeField"';
  if (!isRecord(v)) throw syntax(`${at} must be an object, got ${describe(v)}`);
  if (v['type'] !== 'distance') throw syntax(`${at}: "type" must be "distance", got ${describe(v['type'])}`);
  const curves = v['curves'];
  if (!Array.isArray(curves) || curves.length === 0 || curves.some((c) => typeof c !== 'string'))
    throw syntax(`${at}: "curves" must be a non-empty array of curve ids, got ${describe(curves)}`);
  const [sizeMin, sizeMax, distMin, distMax] = (['sizeMin', 'sizeMax', 'distMin', 'distMax'] as const).map((k) =>
    finiteNumber(v[k], `${at}: "${k}"`),
  ) as [number, number, number, number];
  if (!(sizeMin > 0 && sizeMax >= sizeMin)) throw syntax(`${at}: needs 0 < "sizeMin" <= "sizeMax", got ${sizeMin} and ${sizeMax}`);
  if (!(distMin >= 0 && distMax > distMin)) throw syntax(`${at}: needs 0 <= "distMin" < "distMax", got ${distMin} and ${distMax}`);
  const transitions = v['transitions'];
  if (transitions !== undefined && typeof transitions !== 'boolean')
    throw syntax(`${at}: "transitions" must be true or false, got ${describe(transitions)}`);
  return { curves: curves as string[], sizeMin, sizeMax, distMin, distMax, ...(transitions === undefined ? {} : { transitions }) };
}

/** `"boundaryLayers": [{"curves": [ids], "firstHeight": h, "growth": g, "layers": n}]`. */
function readBoundaryLayers(v: unknown): RawBoundaryLayer[] {
  if (v === undefined) return [];
  if (!Array.isArray(v)) throw syntax(`"boundaryLayers" must be an array, got ${describe(v)}`);
  return v.map((b, i): RawBoundaryLayer => {
    const at = `"boundaryLayers"[${i}]`;
    if (!isRecord(b)) throw syntax(`${at} must be an object, got ${describe(b)}`);
    const curves = b['curves'];
    if (!Array.isArray(curves) || curves.length === 0 || curves.some((c) => typeof c !== 'string'))
      throw syntax(`${at}: "curves" must be a non-empty array of curve ids, got ${describe(curves)}`);
    const firstHeight = finiteNumber(b['firstHeight'], `${at}: "firstHeight"`);
    if (!(firstHeight > 0)) throw syntax(`${at}: "firstHeight" must be positive, got ${firstHeight}`);
    const growth = finiteNumber(b['growth'], `${at}: "growth"`);
    if (!(growth >= 1 && growth <= MAX_BOUNDARY_LAYER_GROWTH))
      throw syntax(`${at}: "growth" must be from 1 to ${MAX_BOUNDARY_LAYER_GROWTH}, got ${growth}`);
    const layers = finiteNumber(b['layers'], `${at}: "layers"`);
    if (!Number.isInteger(layers) || layers < 1 || layers > MAX_BOUNDARY_LAYERS)
      throw syntax(`${at}: "layers" must be a whole number from 1 to ${MAX_BOUNDARY_LAYERS}, got ${layers}`);
    return { curves: curves as string[], firstHeight, growth, layers };
  });
}

const syntax = (msg: string): GeometryError => new GeometryError('syntax', msg);

function isRecord(v: unknown): v is Record<string, unknown> {
  return typeof v === 'object' && v !== null && !Array.isArray(v);
}

function finiteNumber(v: unknown, where: string): number {
  if (typeof v !== 'number') throw syntax(`${where} must be a number, got ${describe(v)}`);
  if (!Number.isFinite(v)) throw new GeometryError('non-finite', `${where} is ${String(v)}; it must be finite`);
  return v;
}

function describe(v: unknown): string {
  if (v === null) return 'null';
  if (Array.isArray(v)) return 'an array';
  if (typeof v === 'string') return `the string ${JSON.stringify(v.length > 40 ? v.slice(0, 40) + '...' : v)}`;
  return typeof v === 'object' ? 'an object' : `${typeof v} ${String(v)}`;
}

function point(v: unknown, where: string): Vec2 {
  if (!Array.isArray(v) || v.length !== 2) throw syntax(`${where} must be a point [x, y], got ${describe(v)}`);
  return [finiteNumber(v[0], `${where}[0]`), finiteNumber(v[1], `${where}[1]`)];
}

function optionalSize(v: unknown, where: string): number | undefined {
  if (v === undefined) return undefined;
  const s = finiteNumber(v, where);
  if (!(s > 0)) throw syntax(`${where} must be positive, got ${s}`);
  return s;
}

function optionalSegments(v: unknown, where: string): number | undefined {
  if (v === undefined) return undefined;
  const n = finiteNumber(v, where);
  if (!Number.isInteger(n) || n < 1 || n > MAX_CURVE_SEGMENTS)
    throw syntax(`${where} must be a whole number from 1 to ${MAX_CURVE_SEGMENTS}, got ${n}`);
  return n;
}

/** The ratios a grading may ask for: beyond them one segment is 100 times the next. */
export const GRADING_RANGE = [0.01, 100] as const;

function optionalGrading(v: unknown, where: string): CurveGrading | undefined {
  if (v === undefined) return undefined;
  const bump = isRecord(v);
  if (bump && Object.keys(v).some((k) => k !== 'bump')) throw syntax(`${where} must be a number or {"bump": number}, got ${describe(v)}`);
  const r = finiteNumber(bump ? v['bump'] : v, bump ? `${where}.bump` : where);
  if (!(r >= GRADING_RANGE[0] && r <= GRADING_RANGE[1]))
    throw syntax(`${where} must be a ratio from ${GRADING_RANGE[0]} to ${GRADING_RANGE[1]}, got ${r}`);
  return { ratio: r, bump };
}

function readCurve(v: unknown, i: number, pointBudget: { left: number }): RawCurve {
  if (!isRecord(v)) throw syntax(`curves[${i}] must be an object, got ${describe(v)}`);
  const id = v['id'];
  if (typeof id !== 'string' || id.length === 0) {
    throw syntax(`curves[${i}].id must be a non-empty string, got ${describe(id)}`);
  }
  const at = `curve "${id}"`;
  const size = optionalSize(v['size'], `${at}: "size"`);
  const segments = optionalSegments(v['segments'], `${at}: "segments"`);
  const grading = optionalGrading(v['grading'], `${at}: "grading"`);
  const type = v['type'];
  switch (type) {
    case 'line':
    case 'polyline':
    case 'spline': {
      const pts = v['points'];
      if (!Array.isArray(pts)) throw syntax(`${at}: "points" must be an array of [x, y], got ${describe(pts)}`);
      pointBudget.left -= pts.length;
      if (pointBudget.left < 0) throw new GeometryError('too-large', `${at}: more than ${MAX_POINTS} points in total`);
      return { id, size, segments, grading, type, points: pts.map((p, k) => point(p, `${at}: points[${k}]`)) };
    }
    case 'arc': {
      const center = point(v['center'], `${at}: "center"`);
      const radius = finiteNumber(v['radius'], `${at}: "radius"`);
      const startDeg = finiteNumber(v['start_deg'] ?? 0, `${at}: "start_deg"`);
      const endDeg = finiteNumber(v['end_deg'] ?? 360, `${at}: "end_deg"`);
      return { id, size, segments, grading, type, center, radius, startDeg, endDeg };
    }
    case 'svg': {
      const d = v['d'];
      if (typeof d !== 'string') throw syntax(`${at}: "d" must be an SVG path string, got ${describe(d)}`);
      if (d.length > MAX_INPUT_CHARS) throw new GeometryError('too-large', `${at}: "d" is longer than 50 MB`);
      return { id, size, segments, grading, type, path: parseSvgPath(d, id) };
    }
    default:
      throw syntax(`${at}: "type" must be one of line, polyline, spline, arc, svg; got ${describe(type)}`);
  }
}

function readDomain(v: unknown, i: number): RawDomain {
  if (!isRecord(v)) throw syntax(`domains[${i}] must be an object, got ${describe(v)}`);
  const id = v['id'] ?? `domain${i + 1}`;
  if (typeof id !== 'string' || id.length === 0) {
    throw syntax(`domains[${i}].id must be a non-empty string, got ${describe(id)}`);
  }
  const at = `domain "${id}"`;
  const loops = v['loops'];
  if (!Array.isArray(loops)) throw syntax(`${at}: "loops" must be an array of curve id lists, got ${describe(loops)}`);
  if (loops.length === 0) throw new GeometryError('empty', `${at} has no loops`);
  const out = loops.map((loop, k) => {
    if (!Array.isArray(loop)) throw syntax(`${at}: loop ${k + 1} must be an array of curve ids, got ${describe(loop)}`);
    if (loop.length === 0) throw new GeometryError('empty', `loop ${k + 1} of ${at} is empty`);
    return loop.map((c, j) => {
      if (typeof c !== 'string') throw syntax(`${at}: loop ${k + 1} entry ${j + 1} must be a curve id string, got ${describe(c)}`);
      return c;
    });
  });
  return { id, loops: out, size: optionalSize(v['size'], `${at}: "size"`) };
}

/** Parse (if a string) and shape-check the input. */
export function readInput(json: unknown): RawGeometry {
  let root = json;
  if (typeof json === 'string') {
    if (json.length > MAX_INPUT_CHARS) {
      throw new GeometryError('too-large', `input is ${(json.length / 1048576).toFixed(1)} MB; the limit is 50 MB`);
    }
    if (json.trim() === '') throw new GeometryError('empty', 'the input is empty');
    try {
      root = JSON.parse(json);
    } catch (e) {
      throw syntax(`input is not valid JSON: ${e instanceof Error ? e.message : String(e)}`);
    }
  }
  if (!isRecord(root)) throw syntax(`the geometry must be a JSON object, got ${describe(root)}`);
  const name = root['name'] ?? 'geometry';
  if (typeof name !== 'string') throw syntax(`"name" must be a string, got ${describe(name)}`);
  const curves = root['curves'];
  const domains = root['domains'];
  if (curves === undefined) throw syntax('field "curves" is missing');
  if (!Array.isArray(curves)) throw syntax(`field "curves" must be an array, got ${describe(curves)}`);
  if (domains === undefined) throw syntax('field "domains" is missing');
  if (!Array.isArray(domains)) throw syntax(`field "domains" must be an array, got ${describe(domains)}`);
  if (curves.length === 0) throw new GeometryError('empty', 'the geometry has no curves');
  if (domains.length === 0) throw new GeometryError('empty', 'the geometry has no domains');
  const budget = { left: MAX_POINTS };
  return {
    name,
    curves: curves.map((c, i) => readCurve(c, i, budget)),
    domains: domains.map(readDomain),
    sizeField: readSizeField(root['sizeField']),
    boundaryLayers: readBoundaryLayers(root['boundaryLayers']),
    root,
  };
}
