// The background triangulation T_h: TRIANGULATION.md steps 0-8.
import type { Geometry } from '../geometry/types.js';
import type { Triangulation, TriangulationOptions, TriangulationQuality } from './types.js';
import { normalisationOf } from './normalise.js';
import { PointStore } from './points.js';
import { applySplits, sampleCurves, splitParameter } from './sample_curves.js';
import { resolveChordCrossings } from './chord_crossings.js';
import { buildChords, type ChordSet } from './chords.js';
import { addGradedLattice } from './hex_lattice.js';
import { buildCDT, type CDT } from './constrained_delaunay.js';
import { domainChords, tagRegions } from './tag_regions.js';
import { LENGTH_CAP, cornerSharpness, findRefinementWork, isSharpAnywhere, type RefineContext } from './refine.js';
import { computeQuality } from './quality.js';
import { boundaryTangents } from './tangents.js';
import { TriangulationError } from './errors.js';
import { BackgroundSizeField, GAP_RESOLUTION } from './background_size.js';
import { loopGapSites } from '../analysis/loop_gap.js';

export { TriangulationError } from './errors.js';
export type { TriangulationErrorKind } from './errors.js';

/** Refuse sizes that would make more interior points than this. */
export const MAX_POINTS = 10_000_000;
/** The finest size a narrow gap asks for, in units of the bbox diagonal. */
export const GAP_FLOOR = 1 / 400;

function checkOptions(options: TriangulationOptions): Required<Omit<TriangulationOptions, 'gapSites'>> {
  const size = options.size;
  if (typeof size !== 'number' || !Number.isFinite(size) || size <= 0) {
    throw new TriangulationError('options', `size must be a positive finite number, got ${String(size)}`);
  }
  const maxTurnDeg = options.maxTurnDeg ?? 20;
  if (!Number.isFinite(maxTurnDeg) || maxTurnDeg <= 0.5 || maxTurnDeg > 90) {
    throw new TriangulationError('options', `maxTurnDeg must be in (0.5, 90], got ${maxTurnDeg}`);
  }
  const minAngleDeg = options.minAngleDeg ?? 30;
  if (!Number.isFinite(minAngleDeg) || minAngleDeg < 0 || minAngleDeg > 33) {
    throw new TriangulationError('options', `minAngleDeg must be in [0, 33], got ${minAngleDeg}`);
  }
  const maxRefinementRounds = options.maxRefinementRounds ?? 80;
  if (!Number.isInteger(maxRefinementRounds) || maxRefinementRounds < 0 || maxRefinementRounds > 1000) {
    throw new TriangulationError('options', `maxRefinementRounds must be an integer in [0, 1000], got ${maxRefinementRounds}`);
  }
  const latticeRotation = options.latticeRotation ?? 0.38;
  if (!Number.isFinite(latticeRotation)) throw new TriangulationError('options', 'latticeRotation must be finite');
  const gradeNarrowGaps = options.gradeNarrowGaps ?? true;
  if (typeof gradeNarrowGaps !== 'boolean') throw new TriangulationError('options', 'gradeNarrowGaps must be true or false');
  return { size, maxTurnDeg, minAngleDeg, maxRefinementRounds, latticeRotation, gradeNarrowGaps };
}

export function triangulate(geometry: Geometry, options: TriangulationOptions): Triangulation {
  const opts = checkOptions(options);
  if (geometry.domains.length === 0) throw new TriangulationError('empty', `geometry '${geometry.name}' has no domains`);
  const norm = normalisationOf(geometry);
  if (!Number.isFinite(norm.scale) || norm.scale <= 0 || !Number.isFinite(norm.cx) || !Number.isFinite(norm.cy)) {
    throw new TriangulationError('degenerate', `geometry '${geometry.name}' has a degenerate bounding box`);
  }
  const h = opts.size * norm.scale;
  if (h < 1e-6) {
    throw new TriangulationError('too-large', `size ${opts.size} is below 1e-6 of the bbox diagonal: too many triangles`);
  }
  const nd = geometry.domains.length;
  // Finer than h in the gaps between loops narrower than h / 1.5 (background_size.ts),
  // never below diagonal / 400 there (the floor of the uniform rule this replaces; the
  // diagonal of the geometry triangulated, a half domain's on the mirror path). An
  // explicit size at or below that floor is uniform.
  const sizeField = opts.gradeNarrowGaps
    ? new BackgroundSizeField(h, options.gapSites ?? loopGapSites(geometry, opts.size / GAP_RESOLUTION), norm, Math.min(h, GAP_FLOOR))
    : undefined;
  const points = new PointStore(4096);
  const boundary = sampleCurves(geometry, norm, points, { h, maxTurn: (opts.maxTurnDeg * Math.PI) / 180, sizeField });
  if (points.n < 3) throw new TriangulationError('empty', `geometry '${geometry.name}' has no curve in any loop`);
  if (points.n > MAX_POINTS) {
    throw new TriangulationError('too-large', `the boundary needs ${points.n} samples, more than ${MAX_POINTS}`);
  }
  resolveChordCrossings(boundary, geometry, norm, points, h);
  let chords: ChordSet = buildChords(boundary);
  addGradedLattice(points, chords, boundary.curveUses, { h, rotation: opts.latticeRotation, maxPoints: MAX_POINTS }, sizeField);

  const names = (c: number): string => `curve '${geometry.curves[chords.curve[c]!]!.id}'`;
  const lengthCap = new Float64Array(nd);
  for (const d of geometry.domains) {
    const hd = d.size !== undefined && d.size > 0 ? Math.min(h, d.size * norm.scale) : h;
    lengthCap[d.index] = LENGTH_CAP * hd;
  }
  const ctx: RefineContext = {
    h,
    lengthCap,
    ratioBound: opts.minAngleDeg > 0 ? 1 / (2 * Math.sin((opts.minAngleDeg * Math.PI) / 180)) : Infinity,
    cornerCount: boundary.cornerCount,
    nDomains: nd,
    sharp: new Uint8Array(0),
    minLength: 1e-7,
    sizeField,
  };

  let cdt: CDT;
  let triDomain: Int32Array;
  let rounds = 0;
  for (let round = 0; ; round++) {
    cdt = buildCDT(points, chords, names);
    triDomain = tagRegions(cdt, chords, domainChords(geometry, chords));
    if (round === 0) ctx.sharp = cornerSharpness(cdt, triDomain, boundary.cornerCount, nd);
    if (round >= opts.maxRefinementRounds) break;
    const work = findRefinementWork(cdt, triDomain, chords, points.boundary, ctx);
    if (work.chordSplits.length === 0 && work.newPoints.length === 0) break;
    rounds++;
    for (let i = 0; i < work.newPoints.length; i += 2) points.add(work.newPoints[i]!, work.newPoints[i + 1]!, false);
    if (work.chordSplits.length > 0) {
      const splits = new Map<number, { k: number; t: number }[]>();
      for (const c of work.chordSplits) {
        const ci = chords.curve[c]!;
        const t = splitParameter(
          boundary.curves[ci]!,
          chords.t0[c]!,
          chords.t1[c]!,
          isSharpAnywhere(ctx, chords.a[c]!),
          isSharpAnywhere(ctx, chords.b[c]!),
          geometry.curves[ci]!,
        );
        let list = splits.get(ci);
        if (!list) splits.set(ci, (list = []));
        list.push({ k: chords.pos[c]!, t });
      }
      applySplits(boundary, geometry, norm, points, splits);
      resolveChordCrossings(boundary, geometry, norm, points, h);
      chords = buildChords(boundary);
    }
    if (points.n > MAX_POINTS) throw new TriangulationError('too-large', `refinement exceeded ${MAX_POINTS} points`);
  }
  return assemble(
    geometry,
    norm,
    boundary,
    points,
    chords,
    cdt,
    triDomain,
    h,
    rounds,
    opts.size,
    sizeField?.graded ? sizeField.minSize / norm.scale : opts.size,
  );
}

function assemble(
  geometry: Geometry,
  norm: ReturnType<typeof normalisationOf>,
  boundary: ReturnType<typeof sampleCurves>,
  points: PointStore,
  chords: ChordSet,
  cdt: CDT,
  triDomain: Int32Array,
  h: number,
  rounds: number,
  size: number,
  finestSize: number,
): Triangulation {
  const { triangles: tri, coords, edgeChord } = cdt;
  const ntAll = tri.length / 3;
  const np = cdt.nPoints;
  const used = new Uint8Array(np + 4);
  let nt = 0;
  for (let t = 0; t < ntAll; t++) {
    if (triDomain[t]! < 0) continue;
    nt++;
    used[tri[3 * t]!] = 1;
    used[tri[3 * t + 1]!] = 1;
    used[tri[3 * t + 2]!] = 1;
  }
  const map = new Int32Array(np).fill(-1);
  let nv = 0;
  for (let i = 0; i < np; i++) if (used[i]) map[i] = nv++;
  for (let i = np; i < np + 4; i++) {
    if (used[i]) throw new TriangulationError('internal', 'a frame point ended up inside a domain');
  }
  for (let c = 0; c < chords.count; c++) {
    if (map[chords.a[c]!]! < 0 || map[chords.b[c]!]! < 0) {
      throw new TriangulationError('internal', `boundary chord ${c} of curve '${geometry.curves[chords.curve[c]!]!.id}' bounds no domain`);
    }
  }
  const positions = new Float64Array(2 * nv);
  const xyN = new Float64Array(2 * nv);
  for (let i = 0; i < np; i++) {
    const j = map[i]!;
    if (j < 0) continue;
    xyN[2 * j] = coords[2 * i]!;
    xyN[2 * j + 1] = coords[2 * i + 1]!;
    const ex = points.exact[2 * i]!;
    if (Number.isNaN(ex)) {
      positions[2 * j] = coords[2 * i]! / norm.scale + norm.cx;
      positions[2 * j + 1] = coords[2 * i + 1]! / norm.scale + norm.cy;
    } else {
      // boundary samples: the exact curve point (the normalised copy is snapped)
      positions[2 * j] = ex;
      positions[2 * j + 1] = points.exact[2 * i + 1]!;
    }
  }
  const triangles = new Uint32Array(3 * nt);
  const triangleDomain = new Int32Array(nt);
  const constrained = new Uint8Array(3 * nt);
  let m = 0;
  for (let t = 0; t < ntAll; t++) {
    const d = triDomain[t]!;
    if (d < 0) continue;
    const a = map[tri[3 * t]!]!;
    const b = map[tri[3 * t + 1]!]!;
    const c = map[tri[3 * t + 2]!]!;
    const area =
      (xyN[2 * b]! - xyN[2 * a]!) * (xyN[2 * c + 1]! - xyN[2 * a + 1]!) - (xyN[2 * b + 1]! - xyN[2 * a + 1]!) * (xyN[2 * c]! - xyN[2 * a]!);
    if (area > 0) {
      triangles[3 * m] = a;
      triangles[3 * m + 1] = b;
      triangles[3 * m + 2] = c;
      constrained[3 * m] = edgeChord[3 * t]! >= 0 ? 1 : 0;
      constrained[3 * m + 1] = edgeChord[3 * t + 1]! >= 0 ? 1 : 0;
      constrained[3 * m + 2] = edgeChord[3 * t + 2]! >= 0 ? 1 : 0;
    } else {
      // Delaunator's order is clockwise with y up (P1): reverse.
      triangles[3 * m] = a;
      triangles[3 * m + 1] = c;
      triangles[3 * m + 2] = b;
      constrained[3 * m] = edgeChord[3 * t + 2]! >= 0 ? 1 : 0;
      constrained[3 * m + 1] = edgeChord[3 * t + 1]! >= 0 ? 1 : 0;
      constrained[3 * m + 2] = edgeChord[3 * t]! >= 0 ? 1 : 0;
    }
    triangleDomain[m] = d;
    m++;
  }
  const constrainedEdges = new Uint32Array(2 * chords.count);
  const constrainedEdgeCurve = new Int32Array(chords.count);
  for (let c = 0; c < chords.count; c++) {
    constrainedEdges[2 * c] = map[chords.a[c]!]!;
    constrainedEdges[2 * c + 1] = map[chords.b[c]!]!;
    constrainedEdgeCurve[c] = chords.curve[c]!;
  }
  const corners: number[] = [];
  for (let i = 0; i < boundary.cornerCount; i++) if (map[i]! >= 0) corners.push(map[i]!);
  corners.sort((a, b) => a - b);
  let boundaryVertices = 0;
  for (let i = 0; i < np; i++) if (map[i]! >= 0 && points.boundary[i]) boundaryVertices++;
  const tg = boundaryTangents(geometry, boundary, map);
  const q = computeQuality(xyN, triangles, constrained, h);
  const quality: TriangulationQuality = {
    vertices: nv,
    triangles: nt,
    ...q,
    boundaryVertices,
    constrainedEdges: chords.count,
    refinementRounds: rounds,
    size,
    finestSize,
  };
  return {
    positions,
    triangles,
    triangleDomain,
    constrainedEdges,
    constrainedEdgeCurve,
    tangentVertex: tg.vertex,
    tangentCurve: tg.curve,
    tangentDirection: tg.direction,
    tangentPiece: tg.piece,
    cornerVertices: Uint32Array.from(corners),
    quality,
  };
}
