// The geometry being edited, always kept as geometry JSON (CONTRACT.md section 1):
// presets, pasted files and sketches are the same kind of thing. The editor changes
// it through the functions here: move a vertex, add a drawn loop (a hole when it is
// drawn inside a domain, else a new domain), fill a hole with a new domain (an
// interface), rename or delete. SVG paths are turned into svg curves.
import { parseSvgPath } from '../lib/geometry/svg_path.js';
import type { SvgSegment } from '../lib/geometry/svg_path.js';

export type XY = [number, number];

export interface RawCurveJson {
  id: string;
  type: string;
  points?: XY[];
  center?: XY;
  radius?: number;
  start_deg?: number;
  end_deg?: number;
  d?: string;
  size?: number;
  [key: string]: unknown;
}

export interface RawDomainJson {
  id: string;
  loops: string[][];
  size?: number;
  [key: string]: unknown;
}

export interface GeometryJson {
  name: string;
  curves: RawCurveJson[];
  domains: RawDomainJson[];
  [key: string]: unknown;
}

export class DocumentError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'InputError';
  }
}

export function emptyGeometry(name = 'sketch'): GeometryJson {
  return { name, curves: [], domains: [] };
}

/** A deep copy that is plain JSON (what the worker gets). */
export function cloneGeometry(g: GeometryJson): GeometryJson {
  return JSON.parse(JSON.stringify(g)) as GeometryJson;
}

/** Checks the outer shape enough for the editor to work on it (the library checks the rest). */
export function asGeometryJson(value: unknown): GeometryJson {
  if (typeof value !== 'object' || value === null || Array.isArray(value))
    throw new DocumentError('geometry JSON must be an object with "curves" and "domains"');
  const g = value as Partial<GeometryJson>;
  if (!Array.isArray(g.curves) || !Array.isArray(g.domains)) throw new DocumentError('geometry JSON needs "curves" and "domains" arrays');
  return { ...(g as GeometryJson), name: typeof g.name === 'string' ? g.name : 'loaded' };
}

function freshId(taken: Iterable<string>, stem: string): string {
  const used = new Set(taken);
  for (let i = 1; ; ++i) if (!used.has(`${stem}${i}`)) return `${stem}${i}`;
}

// ---- vertex handles ----

/** A draggable point: every (curve, point index) at the same place, or an arc's centre. */
export interface Handle {
  x: number;
  y: number;
  refs: { curve: number; point: number | 'center' }[];
}

/** The draggable points of the line, polyline and spline curves, and arc centres; coincident points form one handle. */
export function handlesOf(g: GeometryJson): Handle[] {
  const handles: Handle[] = [];
  const byKey = new Map<string, Handle>();
  const add = (x: number, y: number, ref: Handle['refs'][number]): void => {
    if (!Number.isFinite(x) || !Number.isFinite(y)) return;
    const key = `${x.toPrecision(12)},${y.toPrecision(12)}`;
    let h = byKey.get(key);
    if (!h) {
      h = { x, y, refs: [] };
      byKey.set(key, h);
      handles.push(h);
    }
    h.refs.push(ref);
  };
  g.curves.forEach((c, i) => {
    if ((c.type === 'line' || c.type === 'polyline' || c.type === 'spline') && Array.isArray(c.points))
      c.points.forEach((p, k) => add(p[0], p[1], { curve: i, point: k }));
    else if (c.type === 'arc' && Array.isArray(c.center)) add(c.center[0], c.center[1], { curve: i, point: 'center' });
  });
  return handles;
}

/** Moves every point of a handle (in place) to (x, y). */
export function moveHandle(g: GeometryJson, handle: Handle, x: number, y: number): void {
  for (const ref of handle.refs) {
    const c = g.curves[ref.curve];
    if (!c) continue;
    if (ref.point === 'center') c.center = [x, y];
    else if (c.points?.[ref.point]) c.points[ref.point] = [x, y];
  }
  handle.x = x;
  handle.y = y;
}

/** Polylines that show the editable curves (what is drawn while a vertex is dragged). */
export function outlineOf(g: GeometryJson): XY[][] {
  const out: XY[][] = [];
  for (const c of g.curves) {
    if (Array.isArray(c.points) && c.points.length >= 2) out.push(c.points.map((p) => [p[0], p[1]]));
    else if (c.type === 'arc' && c.center && typeof c.radius === 'number') {
      const a0 = ((c.start_deg ?? 0) * Math.PI) / 180,
        a1 = ((c.end_deg ?? 360) * Math.PI) / 180;
      const steps = Math.max(8, Math.ceil((Math.abs(a1 - a0) / (2 * Math.PI)) * 96));
      const pts: XY[] = [];
      for (let i = 0; i <= steps; ++i) {
        const a = a0 + ((a1 - a0) * i) / steps;
        pts.push([c.center[0] + c.radius * Math.cos(a), c.center[1] + c.radius * Math.sin(a)]);
      }
      out.push(pts);
    }
  }
  return out;
}

// ---- loops and domains ----

/** Adds a drawn polygon as a closed polyline: a hole of `insideDomain` if given, else a new domain. Returns the curve id. */
export function addLoop(g: GeometryJson, points: readonly XY[], insideDomain: string | undefined): string {
  if (points.length < 3) throw new DocumentError('a loop needs at least 3 points');
  const id = freshId(
    g.curves.map((c) => c.id),
    'loop',
  );
  const closed = [...points.map((p): XY => [p[0], p[1]]), [points[0]![0], points[0]![1]] as XY];
  g.curves.push({ id, type: 'polyline', points: closed });
  const host = insideDomain === undefined ? undefined : g.domains.find((d) => d.id === insideDomain);
  if (host) host.loops.push([id]);
  else
    g.domains.push({
      id: freshId(
        g.domains.map((d) => d.id),
        'domain',
      ),
      loops: [[id]],
    });
  return id;
}

export interface LoopRow {
  domain: string;
  loopIndex: number;
  curves: string[];
  role: 'outer' | 'hole';
  /** For a hole: the domain that fills it (an interface), if any. For an outer loop: the domain it is a hole of. */
  partner: string | undefined;
}

const loopKey = (curves: readonly string[]): string => [...curves].sort().join('\u0000');

/** Every loop of every domain, with what it is to its domain and its partner across an interface. */
export function loopRows(g: GeometryJson): LoopRow[] {
  const outerOf = new Map<string, string>();
  const holeOf = new Map<string, string>();
  for (const d of g.domains) d.loops.forEach((loop, i) => (i === 0 ? outerOf : holeOf).set(loopKey(loop), d.id));
  const rows: LoopRow[] = [];
  for (const d of g.domains)
    d.loops.forEach((loop, i) => {
      const key = loopKey(loop);
      rows.push({
        domain: d.id,
        loopIndex: i,
        curves: loop,
        role: i === 0 ? 'outer' : 'hole',
        partner: i === 0 ? holeOf.get(key) : outerOf.get(key),
      });
    });
  return rows;
}

/** Assigns a new domain to a hole: the hole's curves become an interface between the two domains. */
export function fillHole(g: GeometryJson, domain: string, loopIndex: number, newDomain?: string): string {
  const d = g.domains.find((x) => x.id === domain);
  const loop = d?.loops[loopIndex];
  if (!d || !loop || loopIndex === 0) throw new DocumentError(`domain "${domain}" has no hole ${loopIndex}`);
  const id =
    newDomain ??
    freshId(
      g.domains.map((x) => x.id),
      'domain',
    );
  if (g.domains.some((x) => x.id === id)) throw new DocumentError(`there is already a domain "${id}"`);
  g.domains.push({ id, loops: [[...loop]] });
  return id;
}

export function renameDomain(g: GeometryJson, from: string, to: string): void {
  const name = to.trim();
  if (!name) throw new DocumentError('a domain name cannot be empty');
  if (name === from) return;
  if (g.domains.some((d) => d.id === name)) throw new DocumentError(`there is already a domain "${name}"`);
  const d = g.domains.find((x) => x.id === from);
  if (d) d.id = name;
}

/** Removes a loop from its domain; removing an outer loop removes the domain. Curves no loop uses are dropped. */
export function deleteLoop(g: GeometryJson, domain: string, loopIndex: number): void {
  const d = g.domains.find((x) => x.id === domain);
  if (!d) return;
  if (loopIndex === 0) {
    // The domain goes; a domain that has this loop as a hole keeps it (it stays a boundary there).
    g.domains = g.domains.filter((x) => x !== d);
  } else {
    const key = loopKey(d.loops[loopIndex] ?? []);
    d.loops.splice(loopIndex, 1);
    // A domain that filled this hole would now overlap: remove it too.
    g.domains = g.domains.filter((x) => loopKey(x.loops[0] ?? []) !== key);
  }
  const used = new Set(g.domains.flatMap((x) => x.loops.flat()));
  g.curves = g.curves.filter((c) => used.has(c.id));
}

// ---- SVG ----

const fmt = (v: number): string => String(Number(v.toPrecision(12)));

function absoluteD(segments: readonly SvgSegment[], closed: boolean, flip: boolean): string {
  const P = (p: readonly [number, number]): string => `${fmt(p[0])} ${fmt(flip ? -p[1] : p[1])}`;
  if (segments.length === 0) return '';
  const parts = [`M ${P(segments[0]!.from)}`];
  for (const s of segments) {
    if (s.kind === 'L') parts.push(`L ${P(s.to)}`);
    else if (s.kind === 'C') parts.push(`C ${P(s.c1)} ${P(s.c2)} ${P(s.to)}`);
    else if (s.kind === 'Q') parts.push(`Q ${P(s.c)} ${P(s.to)}`);
    else
      parts.push(
        `A ${fmt(s.rx)} ${fmt(s.ry)} ${fmt(flip ? -s.phiDeg : s.phiDeg)} ${s.largeArc ? 1 : 0} ${(flip ? !s.sweep : s.sweep) ? 1 : 0} ${P(s.to)}`,
      );
  }
  if (closed) parts.push('Z');
  return parts.join(' ');
}

/** Splits a path "d" into subpaths with absolute coordinates (a relative "m" continues from the previous subpath). */
export function svgSubpaths(d: string, flipY: boolean): { d: string; bboxArea: number }[] {
  const starts: number[] = [];
  for (let i = 0; i < d.length; ++i) if (d[i] === 'M' || d[i] === 'm') starts.push(i);
  if (starts.length === 0 || d.slice(0, starts[0]).trim() !== '') throw new DocumentError('an SVG path must start with M');
  const out: { d: string; bboxArea: number }[] = [];
  let pen: [number, number] = [0, 0];
  starts.forEach((start, k) => {
    let text = d.slice(start, starts[k + 1] ?? d.length);
    if (text[0] === 'm' && k > 0) {
      // Make the relative moveto absolute; the pairs after it stay relative line-tos.
      const m = /^m[\s,]*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)[\s,]*([+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?)/.exec(text);
      if (!m) throw new DocumentError(`SVG subpath ${k + 1}: "m" needs two numbers`);
      const rest = text.slice(m[0].length);
      text = `M ${fmt(pen[0] + Number(m[1]))} ${fmt(pen[1] + Number(m[2]))}${/^[\s,]*[-+.\d]/.test(rest) ? ' l' : ''}${rest}`;
    }
    const path = parseSvgPath(text, `subpath${k + 1}`);
    const segs = path.segments;
    if (segs.length === 0) return;
    const first = segs[0]!.from;
    pen = path.closedByZ ? [first[0], first[1]] : [segs[segs.length - 1]!.to[0], segs[segs.length - 1]!.to[1]];
    let minX = Infinity,
      minY = Infinity,
      maxX = -Infinity,
      maxY = -Infinity;
    for (const s of segs)
      for (const p of [s.from, s.to]) {
        minX = Math.min(minX, p[0]);
        maxX = Math.max(maxX, p[0]);
        minY = Math.min(minY, p[1]);
        maxY = Math.max(maxY, p[1]);
      }
    out.push({ d: absoluteD(segs, true, flipY), bboxArea: (maxX - minX) * (maxY - minY) });
  });
  return out;
}

/** One domain from an SVG path (or all `d` attributes of an SVG file): the largest subpath is the outer loop, the others holes. */
export function geometryFromSvg(text: string, flipY: boolean, name = 'svg'): GeometryJson {
  const ds = /<svg[\s>]/i.test(text)
    ? [...text.matchAll(/\sd\s*=\s*("([^"]*)"|'([^']*)')/g)].map((m) => m[2] ?? m[3] ?? '')
    : [text.trim()];
  if (ds.length === 0) throw new DocumentError('no <path d="..."> found in the SVG');
  const subpaths = ds.flatMap((d) => svgSubpaths(d.trim(), flipY));
  if (subpaths.length === 0) throw new DocumentError('the SVG path draws nothing');
  const order = subpaths.map((_, i) => i).sort((a, b) => subpaths[b]!.bboxArea - subpaths[a]!.bboxArea);
  const curves: RawCurveJson[] = order.map((i, k) => ({ id: k === 0 ? 'outline' : `hole${k}`, type: 'svg', d: subpaths[i]!.d }));
  return { name, curves, domains: [{ id: 'shape', loops: curves.map((c) => [c.id]) }] };
}

/** Pasted or loaded text: geometry JSON, an SVG file or an SVG path "d". */
export function geometryFromText(text: string, flipSvgY: boolean, name = 'pasted'): GeometryJson {
  const t = text.trim();
  if (t.startsWith('{')) {
    let value: unknown;
    try {
      value = JSON.parse(t);
    } catch (error) {
      throw new DocumentError(`not valid JSON: ${error instanceof Error ? error.message : String(error)}`);
    }
    return asGeometryJson(value);
  }
  if (/^(<\?xml|<svg)/i.test(t) || /^[Mm]/.test(t)) return geometryFromSvg(t, flipSvgY, name);
  throw new DocumentError('paste geometry JSON ({"curves": ..., "domains": ...}), an SVG file or an SVG path starting with M');
}
