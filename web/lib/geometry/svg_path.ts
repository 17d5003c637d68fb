// An `svg` curve: the "d" string of an SVG path with M/L/H/V/C/S/Q/T/A/Z, absolute and
// relative. Coordinates are taken as given (y up, like every other curve): flip them
// yourself if the path comes from a y-down drawing. Only one subpath is supported: a
// second M after drawing is an error (use one svg curve per loop piece instead).
// Parsing (this file's first half) needs no tolerance; building pieces does.

import { GeometryError, type Vec2 } from './types.js';
import type { CurveShape, BuildContext } from './curve_shape.js';
import { cubicPiece, quadraticPiece } from './bezier.js';
import { jointTurn, linePiece, makeParamPiece, splitAtCorners, type PieceImpl } from './piece.js';
import { dist } from './vec.js';

export type SvgSegment =
  | { readonly kind: 'L'; readonly from: Vec2; readonly to: Vec2 }
  | { readonly kind: 'C'; readonly from: Vec2; readonly c1: Vec2; readonly c2: Vec2; readonly to: Vec2 }
  | { readonly kind: 'Q'; readonly from: Vec2; readonly c: Vec2; readonly to: Vec2 }
  | {
      readonly kind: 'A';
      readonly from: Vec2;
      readonly rx: number;
      readonly ry: number;
      readonly phiDeg: number;
      readonly largeArc: boolean;
      readonly sweep: boolean;
      readonly to: Vec2;
    };

export interface SvgPath {
  readonly segments: readonly SvgSegment[];
  /** The path ended with Z/z. */
  readonly closedByZ: boolean;
}

const ARG_COUNT: Record<string, number> = { M: 2, L: 2, H: 1, V: 1, C: 6, S: 4, Q: 4, T: 2, A: 7, Z: 0 };
const NUMBER = /[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?/y;

/** Cursor over the path string; every failure names the curve and the character position. */
class Scanner {
  pos = 0;
  constructor(
    readonly d: string,
    readonly id: string,
  ) {}
  fail(what: string): never {
    throw new GeometryError('bad-svg', `svg curve "${this.id}": ${what} at character ${this.pos} of its "d"`);
  }
  skipSeparators(): void {
    while (this.pos < this.d.length && /[\s,]/.test(this.d[this.pos]!)) this.pos++;
  }
  atNumber(): boolean {
    this.skipSeparators();
    return this.pos < this.d.length && /[-+.\d]/.test(this.d[this.pos]!);
  }
  number(): number {
    this.skipSeparators();
    NUMBER.lastIndex = this.pos;
    const m = NUMBER.exec(this.d);
    if (m === null) this.fail('expected a number');
    this.pos += m[0].length;
    const v = Number(m[0]);
    if (!Number.isFinite(v)) {
      throw new GeometryError('non-finite', `svg curve "${this.id}": number "${m[0]}" is not finite`);
    }
    return v;
  }
  /** Arc flags may be written without separators ("a1 1 0 011 0"): one character each. */
  flag(): boolean {
    this.skipSeparators();
    const c = this.d[this.pos];
    if (c !== '0' && c !== '1') this.fail('expected an arc flag 0 or 1');
    this.pos++;
    return c === '1';
  }
}

/** State of the pen while parsing: current point, subpath start, last control point for S/T. */
interface Pen {
  cur: Vec2;
  start: Vec2;
  lastCubic: Vec2 | undefined;
  lastQuad: Vec2 | undefined;
}

const reflect = (ctrl: Vec2 | undefined, about: Vec2): Vec2 =>
  ctrl === undefined ? about : [2 * about[0] - ctrl[0], 2 * about[1] - ctrl[1]];

/** One command's arguments to a segment (or none for a move). Mutates the pen. */
function applyCommand(s: Scanner, cmd: string, pen: Pen, out: SvgSegment[]): void {
  const rel = cmd === cmd.toLowerCase();
  const C = cmd.toUpperCase();
  const from = pen.cur;
  const pt = (): Vec2 => {
    const x = s.number();
    const y = s.number();
    return rel ? [from[0] + x, from[1] + y] : [x, y];
  };
  let cubic: Vec2 | undefined;
  let quad: Vec2 | undefined;
  switch (C) {
    case 'M': {
      pen.cur = pt();
      pen.start = pen.cur;
      break;
    }
    case 'L':
    case 'H':
    case 'V': {
      let to: Vec2;
      if (C === 'L') to = pt();
      else if (C === 'H') to = [rel ? from[0] + s.number() : s.number(), from[1]];
      else to = [from[0], rel ? from[1] + s.number() : s.number()];
      out.push({ kind: 'L', from, to });
      pen.cur = to;
      break;
    }
    case 'C':
    case 'S': {
      const c1 = C === 'C' ? pt() : reflect(pen.lastCubic, from);
      const c2 = pt();
      const to = pt();
      out.push({ kind: 'C', from, c1, c2, to });
      pen.cur = to;
      cubic = c2;
      break;
    }
    case 'Q':
    case 'T': {
      const c = C === 'Q' ? pt() : reflect(pen.lastQuad, from);
      const to = pt();
      out.push({ kind: 'Q', from, c, to });
      pen.cur = to;
      quad = c;
      break;
    }
    case 'A': {
      const rx = s.number();
      const ry = s.number();
      const phiDeg = s.number();
      const largeArc = s.flag();
      const sweep = s.flag();
      const to = pt();
      out.push({ kind: 'A', from, rx, ry, phiDeg, largeArc, sweep, to });
      pen.cur = to;
      break;
    }
    default:
      s.fail(`unknown command "${cmd}"`);
  }
  pen.lastCubic = cubic;
  pen.lastQuad = quad;
}

export function parseSvgPath(d: string, id: string): SvgPath {
  const s = new Scanner(d, id);
  const segments: SvgSegment[] = [];
  const pen: Pen = { cur: [0, 0], start: [0, 0], lastCubic: undefined, lastQuad: undefined };
  let closedByZ = false;
  let moved = false;
  s.skipSeparators();
  while (s.pos < d.length) {
    const cmd = d[s.pos]!;
    const C = cmd.toUpperCase();
    if (!(C in ARG_COUNT)) s.fail(`unexpected "${cmd}"`);
    if (!moved && C !== 'M') s.fail('a path must start with M');
    if (closedByZ) s.fail(`"${cmd}" after Z: only one subpath is supported`);
    if (C === 'M' && segments.length > 0) {
      s.fail('a second subpath (M after drawing) is not supported; use one svg curve per subpath');
    }
    s.pos++;
    if (C === 'Z') {
      closedByZ = true;
      if (dist(pen.cur, pen.start) > 0) segments.push({ kind: 'L', from: pen.cur, to: pen.start });
      pen.cur = pen.start;
      s.skipSeparators();
      continue;
    }
    // A command repeats while numbers follow; after M the repeats are line-tos.
    let current = cmd;
    do {
      applyCommand(s, current, pen, segments);
      if (current === 'M') current = 'L';
      if (current === 'm') current = 'l';
    } while (s.atNumber());
    moved = true;
    s.skipSeparators();
  }
  if (!moved) s.fail('empty path');
  return { segments, closedByZ };
}

/** SVG elliptical arc (endpoint form) as an exact piece, via the centre parametrisation (SVG 1.1 F.6.5). */
function ellipticalArcPiece(seg: Extract<SvgSegment, { kind: 'A' }>): PieceImpl {
  const { from: p1, to: p2 } = seg;
  let rx = Math.abs(seg.rx);
  let ry = Math.abs(seg.ry);
  if (rx === 0 || ry === 0) return linePiece(p1, p2); // the spec says: a straight line
  const phi = (seg.phiDeg * Math.PI) / 180;
  const cs = Math.cos(phi);
  const sn = Math.sin(phi);
  const dx2 = (p1[0] - p2[0]) / 2;
  const dy2 = (p1[1] - p2[1]) / 2;
  const x1p = cs * dx2 + sn * dy2;
  const y1p = -sn * dx2 + cs * dy2;
  const lambda = (x1p * x1p) / (rx * rx) + (y1p * y1p) / (ry * ry);
  if (lambda > 1) {
    rx *= Math.sqrt(lambda);
    ry *= Math.sqrt(lambda);
  }
  const num = rx * rx * ry * ry - rx * rx * y1p * y1p - ry * ry * x1p * x1p;
  const den = rx * rx * y1p * y1p + ry * ry * x1p * x1p;
  let coef = Math.sqrt(Math.max(0, num / den));
  if (seg.largeArc === seg.sweep) coef = -coef;
  const cxp = (coef * rx * y1p) / ry;
  const cyp = (-coef * ry * x1p) / rx;
  const cx = cs * cxp - sn * cyp + (p1[0] + p2[0]) / 2;
  const cy = sn * cxp + cs * cyp + (p1[1] + p2[1]) / 2;
  const angle = (ux: number, uy: number, vx: number, vy: number): number => Math.atan2(ux * vy - uy * vx, ux * vx + uy * vy);
  const ux = (x1p - cxp) / rx;
  const uy = (y1p - cyp) / ry;
  const theta1 = angle(1, 0, ux, uy);
  let dtheta = angle(ux, uy, (-x1p - cxp) / rx, (-y1p - cyp) / ry);
  if (!seg.sweep && dtheta > 0) dtheta -= 2 * Math.PI;
  if (seg.sweep && dtheta < 0) dtheta += 2 * Math.PI;
  const rot = (x: number, y: number): Vec2 => [cs * x - sn * y, sn * x + cs * y];
  return makeParamPiece({
    pos(u) {
      const t = theta1 + u * dtheta;
      const r = rot(rx * Math.cos(t), ry * Math.sin(t));
      return [cx + r[0], cy + r[1]];
    },
    d1(u) {
      const t = theta1 + u * dtheta;
      return rot(-rx * Math.sin(t) * dtheta, ry * Math.cos(t) * dtheta);
    },
    d2(u) {
      const t = theta1 + u * dtheta;
      const k = dtheta * dtheta;
      return rot(-rx * Math.cos(t) * k, -ry * Math.sin(t) * k);
    },
  });
}

function segmentPiece(seg: SvgSegment): PieceImpl {
  switch (seg.kind) {
    case 'L':
      return linePiece(seg.from, seg.to);
    case 'C':
      return cubicPiece(seg.from, seg.c1, seg.c2, seg.to);
    case 'Q':
      return quadraticPiece(seg.from, seg.c, seg.to);
    case 'A':
      return ellipticalArcPiece(seg);
  }
}

const shifted = (p: Vec2, by: Vec2): Vec2 => [p[0] + by[0], p[1] + by[1]];

/**
 * The segment starting at `from` instead (a cubic's first control moves with it,
 * keeping its tangent; a quadratic's one control stays, shared by both ends).
 */
function withStart(seg: SvgSegment, from: Vec2): SvgSegment {
  if (seg.kind === 'C') return { ...seg, from, c1: shifted(seg.c1, [from[0] - seg.from[0], from[1] - seg.from[1]]) };
  return { ...seg, from };
}

/** The segment ending at `to` instead. */
function withEnd(seg: SvgSegment, to: Vec2): SvgSegment {
  if (seg.kind === 'C') return { ...seg, to, c2: shifted(seg.c2, [to[0] - seg.to[0], to[1] - seg.to[1]]) };
  return { ...seg, to };
}

/**
 * The segments without the runs of short ones (SMALL_FEATURE_RELATIVE in
 * parse_geometry.ts: a step of the drawing's grid). A run is at most `featureTol` from
 * its start to its end (a curve flattened into many short steps is thinned to steps
 * of that length, not cut off by one chord). The run goes and a neighbour closes the
 * gap: the next segment starts where the run started, or, when that would move an arc
 * by more than a few steps (followsClosely), the one before ends where the run ended;
 * when neither can, the run stays. The path's ends stay where they are. Kept as is when fewer than two segments would be left.
 */
export function mergeShortSvgSegments(segments: readonly SvgSegment[], featureTol: number): readonly SvgSegment[] {
  if (!(featureTol > 0)) return segments;
  const out: SvgSegment[] = [];
  let run: SvgSegment[] = []; // the short segments since the last kept one
  for (const seg of segments) {
    const runStart = run[0]?.from ?? seg.from;
    if (segmentPiece(seg).length <= featureTol && dist(runStart, seg.to) <= featureTol) {
      run.push(seg);
      continue;
    }
    if (run.length > 0) {
      const previous = out[out.length - 1];
      const moved = withStart(seg, runStart);
      if (followsClosely(seg, moved, dist(runStart, seg.from))) {
        out.push(moved);
      } else if (previous && followsClosely(previous, withEnd(previous, seg.from), dist(runStart, seg.from))) {
        out[out.length - 1] = withEnd(previous, seg.from);
        out.push(seg);
      } else {
        out.push(...run, seg);
      }
      run = [];
    } else {
      out.push(seg);
    }
  }
  if (run.length > 0) {
    const previous = out[out.length - 1];
    const end = run[run.length - 1]!.to;
    if (previous && followsClosely(previous, withEnd(previous, end), dist(previous.to, end))) {
      out[out.length - 1] = withEnd(previous, end);
    } else {
      out.push(...run);
    }
  }
  return out.length >= 2 ? out : segments;
}

/** A spike is a hair when its two sides meet at less than this (radians): 17 degrees, the quality floor's sharp corner. */
const HAIR_ANGLE = (17 * Math.PI) / 180;

/**
 * The segments without hairs: a line segment b from P to Q that turns back along the
 * segment a before it (a spike sharper than HAIR_ANGLE), ending at most `featureTol`
 * from a's line, after which the path goes on in a's direction. The spike is narrower
 * than the small-feature size all along, noise of the drawing as a grid step is (icon
 * tumblr: where its path closes it runs 4.6e-4 back along itself at 8.3e-5 from it;
 * the field cannot resolve a passage that narrow and the quads beside it fell below
 * the quality floor). a then ends at Q and b goes: the boundary moves by at most the
 * spike's width. Arcs before a hair are left alone (moving an arc's end moves its
 * centre). `closed`: the path's last segment is followed by its first.
 */
export function dropHairSpikes(segments: readonly SvgSegment[], featureTol: number, closed: boolean): readonly SvgSegment[] {
  if (!(featureTol > 0) || segments.length < 3) return segments;
  const out = [...segments];
  for (let i = 0; i + 1 < out.length && out.length >= 3;) {
    const a = out[i]!;
    const b = out[i + 1]!;
    const next = i + 2 < out.length ? out[i + 2] : closed ? out[0] : undefined;
    if (a.kind === 'A' || b.kind !== 'L' || !next || next === a) {
      i++;
      continue;
    }
    const [pa, pb, pn] = [segmentPiece(a), segmentPiece(b), segmentPiece(next)];
    const back = Math.PI - Math.abs(jointTurn(pa, pb)); // the angle between b and a run backwards
    const onward = Math.abs(jointTurn(pa, pn));
    const width = pb.length * Math.sin(back);
    if (back < HAIR_ANGLE && onward < HAIR_ANGLE && width <= featureTol && pb.length < pa.length && pb.length < pn.length) {
      out.splice(i, 2, withEnd(a, b.to));
      continue;
    }
    i++;
  }
  return out;
}

/**
 * Whether `moved` (the segment with an end moved by `step`) stays within 4 x step of
 * `seg` at its quarter points. Lines and Beziers do (their points move by at most the
 * step); an arc's centre moves by about sqrt(r x step) when its chord is nearly its
 * diameter, and that arc is left alone.
 */
function followsClosely(seg: SvgSegment, moved: SvgSegment, step: number): boolean {
  if (seg.kind !== 'A') return true;
  const a = segmentPiece(seg),
    b = segmentPiece(moved);
  return [0.25, 0.5, 0.75].every((u) => dist(a.evaluate(u).point, b.evaluate(u).point) <= 4 * step);
}

/**
 * Pieces of the path: segments shorter than the small-feature size are merged into
 * their neighbours (mergeShortSvgSegments), those shorter than tol dropped (a
 * repeated point, an arc to its own start), consecutive segments meeting with a turn
 * of at most the corner angle share a piece. Closed by Z or by ending on its start
 * point.
 */
export function buildSvg(id: string, path: SvgPath, ctx: BuildContext): CurveShape {
  const merged = mergeShortSvgSegments(path.segments, ctx.featureTol ?? 0);
  const ends = merged.length > 0 && dist(merged[0]!.from, merged[merged.length - 1]!.to) <= ctx.tol;
  const segments = dropHairSpikes(merged, ctx.featureTol ?? 0, path.closedByZ || ends);
  const parts = segments.map(segmentPiece).filter((p) => p.length > ctx.tol);
  if (parts.length === 0) {
    throw new GeometryError('zero-length', `svg curve "${id}" has zero length: its path draws nothing`);
  }
  const first = parts[0]!;
  const last = parts[parts.length - 1]!;
  const closed = path.closedByZ || dist(first.start, last.end) <= ctx.tol;
  return { type: 'svg', closed, pieces: splitAtCorners(parts, ctx.cornerRad) };
}
