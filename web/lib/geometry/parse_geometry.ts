// The geometry reader's entry point: raw JSON in, validated Geometry out
// (CONTRACT.md section 1). Steps: shape-check the JSON, build every curve's exact
// pieces, merge curve ends into vertices, resolve and chain each domain's loops, split
// loops at pinches (pinch.ts), then check the loops geometrically. Every fault is a
// GeometryError naming it. Every length tolerance is relative to the input's extent
// (the diagonal of its defining points), every other one is an angle: the same shape
// at any scale reads the same.

import {
  GeometryError,
  type BoundingBox,
  type Curve,
  type Domain,
  type Geometry,
  type GeometryOptions,
  type GeometryVertex,
  type Loop,
  type PinchMode,
  type Vec2,
} from './types.js';
import { buildCurve, rawExtent } from './build_curve.js';
import { chainLoop, loopSignedArea, type ChainCurve } from './chain_loops.js';
import type { CurveShape } from './curve_shape.js';
import { denseCurvePoints, DENSE_LENGTH_FRACTION } from './dense_sampling.js';
import { readInput, type RawDomain, type RawGeometry } from './read_input.js';
import { validateGeometry } from './validate.js';
import { mergeEndpoints } from './vertices.js';
import { resolvePinches, type ReaderCurve } from './pinch.js';
import { checkSegmentParity } from './segment_parity.js';
import { fmt } from './vec.js';

/** Relative tolerance: points closer than this x the extent are one point. */
export const RELATIVE_TOLERANCE = 1e-9;
/**
 * A segment of a polyline or an svg path shorter than this x the extent is noise of
 * the drawing, not a feature: it is merged into its neighbours (its inner end moves
 * onto its other end). Icon sets round their coordinates to a grid (simple-icons: 3
 * decimals in a 24-unit box, steps of 3e-5 to 4e-5 x the extent) and leave steps of one grid
 * unit where a path closes or two strokes join; coastlines repeat a point nearly.
 * Such a step is two input corners a hair apart, two orders of magnitude below any
 * mesh size, and the block that has to fit them gets a quad of scaled Jacobian
 * near 0 (corpus whatsapp 0.06, kubernetes 0.04, ubuntu, the Americas). Ten times
 * below the shortest deliberate feature of the fuzz families (short_edges, 1e-3 x the
 * extent).
 */
export const SMALL_FEATURE_RELATIVE = 1e-4;
/** Closer than this x the extent counts as touching in the crossing checks. */
const RELATIVE_TOUCH = 1e-8;

const PINCH_MODES: readonly PinchMode[] = ['split', 'split-all', 'refuse'];

function pinchMode(options: GeometryOptions | undefined): PinchMode {
  const mode = options?.pinches ?? 'split';
  if (!PINCH_MODES.includes(mode)) {
    throw new GeometryError(
      'syntax',
      `option pinches must be one of ${PINCH_MODES.map((m) => `"${m}"`).join(', ')}, got ${JSON.stringify(mode)}`,
    );
  }
  return mode;
}

function cornerAngle(options: GeometryOptions | undefined): number {
  const deg = options?.cornerAngleDeg ?? 30;
  if (typeof deg !== 'number' || !Number.isFinite(deg) || deg < 0 || deg > 180) {
    throw new GeometryError('syntax', `option cornerAngleDeg must be a number in [0, 180], got ${String(deg)}`);
  }
  return (deg * Math.PI) / 180;
}

function checkUniqueIds(raw: RawGeometry): void {
  const seen = new Set<string>();
  for (const c of raw.curves) {
    if (seen.has(c.id)) throw new GeometryError('duplicate-id', `curve id "${c.id}" is used by more than one curve`);
    seen.add(c.id);
  }
  const domains = new Set<string>();
  for (const d of raw.domains) {
    if (domains.has(d.id)) throw new GeometryError('duplicate-id', `domain id "${d.id}" is used by more than one domain`);
    domains.add(d.id);
  }
}

/** Curve indices of each loop; unknown ids, curves repeated in a domain, curves in 3+ domains. */
function resolveLoops(domains: readonly RawDomain[], indexOf: ReadonlyMap<string, number>): number[][][] {
  const domainsOfCurve = new Map<number, string[]>();
  return domains.map((d) => {
    const where = new Map<number, number>();
    return d.loops.map((loop, li) => {
      const ids = loop.map((id) => {
        const ci = indexOf.get(id);
        if (ci === undefined) throw new GeometryError('unknown-id', `loop ${li + 1} of domain "${d.id}" lists unknown curve "${id}"`);
        const prev = where.get(ci);
        if (prev !== undefined) {
          const what = prev === li ? `twice in loop ${li + 1}` : `in loops ${prev + 1} and ${li + 1}`;
          throw new GeometryError('loop-twice', `domain "${d.id}" lists curve "${id}" ${what}`);
        }
        where.set(ci, li);
        const ds = domainsOfCurve.get(ci) ?? [];
        ds.push(d.id);
        domainsOfCurve.set(ci, ds);
        if (ds.length > 2) {
          throw new GeometryError(
            'curve-used-thrice',
            `curve "${id}" is used by three domains ("${ds.join('", "')}"); an interface joins exactly two`,
          );
        }
        return ci;
      });
      return ids;
    });
  });
}

/** The bounding box of point lists (the dense samples of curves). */
export function boundingBox(points: readonly (readonly Vec2[])[]): BoundingBox {
  let x0 = Infinity;
  let y0 = Infinity;
  let x1 = -Infinity;
  let y1 = -Infinity;
  for (const pts of points) {
    for (const [x, y] of pts) {
      x0 = Math.min(x0, x);
      y0 = Math.min(y0, y);
      x1 = Math.max(x1, x);
      y1 = Math.max(y1, y);
    }
  }
  return { min: [x0, y0], max: [x1, y1] };
}

const curveLength = (s: CurveShape): number => s.pieces.reduce((sum, p) => sum + p.length, 0);

/**
 * Parse and validate a geometry (CONTRACT.md section 1): a JSON string or an already
 * parsed value. Throws GeometryError for any fault in the input, never anything else.
 */
export function parseGeometry(json: unknown, options?: GeometryOptions): Geometry {
  const cornerRad = cornerAngle(options);
  const mode = pinchMode(options);
  const raw = readInput(json);
  checkUniqueIds(raw);
  const extent = rawExtent(raw.curves);
  const tol = RELATIVE_TOLERANCE * extent;
  const featureTol = SMALL_FEATURE_RELATIVE * extent;
  const shapes = raw.curves.map((c) => buildCurve(c, { tol, cornerRad, featureTol }));
  shapes.forEach((s, i) => {
    const len = curveLength(s);
    if (!(len > tol)) throw new GeometryError('zero-length', `curve "${raw.curves[i]!.id}" has zero length (${fmt(len)})`);
  });
  const table = mergeEndpoints(
    shapes.map((s) => ({ start: s.pieces[0]!.start, end: s.pieces[s.pieces.length - 1]!.end, closed: s.closed })),
    tol,
  );
  const chainCurves: ChainCurve[] = shapes.map((s, i) => ({
    id: raw.curves[i]!.id,
    closed: s.closed,
    startVertex: table.startVertex[i]!,
    endVertex: table.endVertex[i]!,
    areaTerm: s.pieces.reduce((sum, p) => sum + p.areaTerm, 0),
  }));
  const indexOf = new Map(raw.curves.map((c, i) => [c.id, i] as const));
  const loopIds = resolveLoops(raw.domains, indexOf);
  const chained = loopIds.map((loops, di) =>
    loops.map((ids, li) =>
      chainLoop({ curves: chainCurves, vertexPoints: table.points, loopName: `loop ${li + 1} of domain "${raw.domains[di]!.id}"` }, ids),
    ),
  );
  const maxLen = DENSE_LENGTH_FRACTION * extent;
  const pinched = resolvePinches({
    curves: shapes.map((s, i): ReaderCurve => ({
      id: raw.curves[i]!.id,
      type: s.type,
      closed: s.closed,
      pieces: s.pieces,
      startVertex: table.startVertex[i]!,
      endVertex: table.endVertex[i]!,
      size: raw.curves[i]!.size,
      segments: raw.curves[i]!.segments,
      grading: raw.curves[i]!.grading,
      sourceId: raw.curves[i]!.id,
    })),
    vertexPoints: table.points,
    domains: raw.domains.map((d, di) => ({ id: d.id, size: d.size, loops: chained[di]! })),
    tol,
    cornerRad,
    maxChord: maxLen,
    mode,
  });
  const readerCurves = pinched.curves;
  const vertexPoints = pinched.vertexPoints;
  const areaCurves: ChainCurve[] = readerCurves.map((c) => ({ ...c, areaTerm: c.pieces.reduce((sum, p) => sum + p.areaTerm, 0) }));
  const curveDense = readerCurves.map((c) => denseCurvePoints(c.pieces, maxLen));
  const curvePoints = curveDense.map((pts) => pts.map((d) => d.p));
  validateGeometry({
    curves: readerCurves,
    curvePoints,
    curveDense,
    vertexPoints,
    domains: pinched.domains.map((d) => ({ id: d.id, loops: d.loops })),
    eps: RELATIVE_TOUCH * extent,
    pinchVertices: pinched.pinchVertices,
  });

  const curves: Curve[] = readerCurves.map((c, i) => ({
    id: c.id,
    index: i,
    type: c.type,
    closed: c.closed,
    pieces: c.pieces,
    length: c.pieces.reduce((sum, p) => sum + p.length, 0),
    startVertex: c.startVertex,
    endVertex: c.endVertex,
    size: c.size,
    segments: c.segments,
    grading: c.grading,
  }));
  const users: number[][] = vertexPoints.map(() => []);
  curves.forEach((c, i) => {
    users[c.startVertex]!.push(i);
    if (c.endVertex !== c.startVertex) users[c.endVertex]!.push(i);
  });
  const vertices: GeometryVertex[] = vertexPoints.map((point, index) => ({ index, point, curves: users[index]! }));
  const domains: Domain[] = pinched.domains.map((d, index) => ({
    id: d.id,
    index,
    size: d.size,
    loops: d.loops.map((lcs, indexInDomain): Loop => ({ curves: lcs, signedArea: loopSignedArea(areaCurves, lcs), indexInDomain })),
  }));
  checkSegmentParity(curves, domains);
  const bbox = boundingBox(curvePoints);
  const diagonal = Math.hypot(bbox.max[0] - bbox.min[0], bbox.max[1] - bbox.min[1]);
  const sizeField = raw.sizeField && {
    ...raw.sizeField,
    curves: raw.sizeField.curves
      .map((id) => {
        const parts = readerCurves.flatMap((c, i) => (c.sourceId === id ? [i] : []));
        if (parts.length === 0) throw new GeometryError('unknown-id', `"sizeField": curve "${id}" is not defined`);
        return parts;
      })
      .flat(),
  };
  const partsOf = (id: string, where: string): number[] => {
    const parts = readerCurves.flatMap((c, i) => (c.sourceId === id ? [i] : []));
    if (parts.length === 0) throw new GeometryError('unknown-id', `${where}: curve "${id}" is not defined`);
    return parts;
  };
  const boundaryLayers = raw.boundaryLayers.map((b, i) => ({
    ...b,
    curves: b.curves.flatMap((id) => partsOf(id, `"boundaryLayers"[${i}]`)),
  }));
  const layered = boundaryLayers.length > 0 ? { boundaryLayers, input: raw.root } : {};
  return { name: raw.name, curves, vertices, domains, bbox, diagonal, ...(sizeField ? { sizeField } : {}), ...layered };
}
