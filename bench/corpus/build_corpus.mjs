#!/usr/bin/env node
// Builds the real-world corpus (bench/corpus/<family>/<name>.json) from its sources:
//   glyphs      Liberation Sans Regular (Debian fonts-liberation2, read with opentype.js)
//   icons       simple-icons (npm, CC0): filled 24 x 24 single-"d" paths
//   coastlines  world-atlas countries-110m / land-110m (npm, Natural Earth), topojson-client
//   cfd         classic CFD geometries written here (cylinder in a channel, NACA sections, ...)
//
//   node bench/corpus/build_corpus.mjs [--family NAME] [--dry]
//
// Every contour becomes one closed curve (an "svg" path with absolute coordinates, or a
// closed polyline); contours are classified as outer boundaries or holes by nesting and
// the nonzero winding rule, and each outer boundary is one domain with its holes.
// Inputs whose contours cross or touch are dropped, except a few icons kept on purpose
// ("expect": "clear-error") that the mesher must refuse with a clear message.
// Deterministic: the same sources give the same files.
import { existsSync, mkdirSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const require = createRequire(import.meta.url);

const args = process.argv.slice(2);
const onlyFamily = args.includes('--family') ? args[args.indexOf('--family') + 1] : undefined;
const dry = args.includes('--dry');

// ---------------------------------------------------------------------------------
// Numbers and small geometry helpers

/** A coordinate for the JSON: 6 decimals, no trailing zeros. */
const num = (v) => {
  const r = Math.round(v * 1e6) / 1e6;
  return Object.is(r, -0) ? 0 : r;
};
const fmt = (v) => String(num(v));
const pt = (p) => [num(p[0]), num(p[1])];

function signedArea(poly) {
  let a = 0;
  for (let i = 0, n = poly.length; i < n; i++) {
    const p = poly[i], q = poly[(i + 1) % n];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return a / 2;
}

function bbox(polys) {
  let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity;
  for (const poly of polys)
    for (const [x, y] of poly) {
      x0 = Math.min(x0, x); y0 = Math.min(y0, y); x1 = Math.max(x1, x); y1 = Math.max(y1, y);
    }
  return { x0, y0, x1, y1, diag: Math.hypot(x1 - x0, y1 - y0) };
}

function pointInPolygon(p, poly) {
  let inside = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const a = poly[i], b = poly[j];
    if (a[1] > p[1] !== b[1] > p[1] && p[0] < ((b[0] - a[0]) * (p[1] - a[1])) / (b[1] - a[1]) + a[0]) inside = !inside;
  }
  return inside;
}

/** Drop consecutive duplicates (and a last point equal to the first). */
function dedupe(poly, eps = 0) {
  const out = [];
  for (const p of poly) {
    const q = out[out.length - 1];
    if (!q || Math.hypot(p[0] - q[0], p[1] - q[1]) > eps) out.push(p);
  }
  while (out.length > 1 && Math.hypot(out[0][0] - out[out.length - 1][0], out[0][1] - out[out.length - 1][1]) <= eps) out.pop();
  return out;
}

const orient = (a, b, c) => (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);

/** Do closed segments ab and cd meet (touching counts)? */
function segmentsMeet(a, b, c, d) {
  const d1 = orient(c, d, a), d2 = orient(c, d, b), d3 = orient(a, b, c), d4 = orient(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return true;
  const on = (p, q, r) => Math.min(p[0], q[0]) <= r[0] && r[0] <= Math.max(p[0], q[0]) && Math.min(p[1], q[1]) <= r[1] && r[1] <= Math.max(p[1], q[1]);
  if (d1 === 0 && on(c, d, a)) return true;
  if (d2 === 0 && on(c, d, b)) return true;
  if (d3 === 0 && on(a, b, c)) return true;
  if (d4 === 0 && on(a, b, d)) return true;
  return false;
}

function segPointDistance(a, b, p) {
  const vx = b[0] - a[0], vy = b[1] - a[1];
  const l2 = vx * vx + vy * vy;
  const t = l2 > 0 ? Math.max(0, Math.min(1, ((p[0] - a[0]) * vx + (p[1] - a[1]) * vy) / l2)) : 0;
  return Math.hypot(p[0] - a[0] - t * vx, p[1] - a[1] - t * vy);
}

/** Segments of closed polygons in a uniform grid, for crossing and proximity queries. */
function segmentIndex(polys, cell) {
  const segs = [];
  polys.forEach((poly, k) => {
    for (let i = 0; i < poly.length; i++) segs.push({ k, i, a: poly[i], b: poly[(i + 1) % poly.length], n: poly.length });
  });
  const grid = new Map();
  segs.forEach((s, si) => {
    const i0 = Math.floor(Math.min(s.a[0], s.b[0]) / cell), i1 = Math.floor(Math.max(s.a[0], s.b[0]) / cell);
    const j0 = Math.floor(Math.min(s.a[1], s.b[1]) / cell), j1 = Math.floor(Math.max(s.a[1], s.b[1]) / cell);
    for (let x = i0; x <= i1; x++)
      for (let y = j0; y <= j1; y++) {
        const key = `${x},${y}`;
        const l = grid.get(key);
        if (l) l.push(si); else grid.set(key, [si]);
      }
  });
  return { segs, grid };
}

/**
 * Crossing and touching among closed polygons: { self: [k...], pairs: [[k, l]...],
 * gap }: polygons that cross themselves, pairs that cross or come closer than
 * `touch`, and the smallest distance seen between two different polygons.
 */
function crossings(polys, touch) {
  const box = bbox(polys);
  const total = polys.reduce((s, p) => s + p.length, 0);
  const cell = Math.max(box.diag / Math.max(8, Math.sqrt(total)), touch * 4, 1e-12);
  const { segs, grid } = segmentIndex(polys, cell);
  const self = new Set(), pairs = new Set();
  let gap = Infinity;
  for (const list of grid.values()) {
    for (let x = 0; x < list.length; x++)
      for (let y = x + 1; y < list.length; y++) {
        const s = segs[list[x]], t = segs[list[y]];
        if (s.k === t.k) {
          const d = Math.abs(s.i - t.i);
          if (d === 1 || d === s.n - 1) continue; // neighbours share a vertex
          if (segmentsMeet(s.a, s.b, t.a, t.b)) self.add(s.k);
        } else {
          const key = s.k < t.k ? `${s.k},${t.k}` : `${t.k},${s.k}`;
          if (segmentsMeet(s.a, s.b, t.a, t.b)) { pairs.add(key); gap = 0; continue; }
          const d = Math.min(segPointDistance(s.a, s.b, t.a), segPointDistance(s.a, s.b, t.b), segPointDistance(t.a, t.b, s.a), segPointDistance(t.a, t.b, s.b));
          gap = Math.min(gap, d);
          if (d < touch) pairs.add(key);
        }
      }
  }
  return { self: [...self], pairs: [...pairs].map((k) => k.split(',').map(Number)), gap };
}

// ---------------------------------------------------------------------------------
// SVG paths: parse to absolute segments, transform, flatten, write back

/**
 * Parse an SVG path "d" into subpaths { start, segs, closed } with absolute
 * coordinates; S and T are expanded to C and Q, H and V to L. After Z the pen is back
 * at the subpath's start, so a relative command there is relative to that start.
 */
function parsePath(d) {
  let pos = 0;
  const subpaths = [];
  let cur = [0, 0], start = [0, 0], sub = null;
  let lastC = null, lastQ = null;
  const skip = () => { while (pos < d.length && /[\s,]/.test(d[pos])) pos++; };
  const atNumber = () => { skip(); return pos < d.length && /[-+.\d]/.test(d[pos]); };
  const NUM = /[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?/y;
  const number = () => {
    skip();
    NUM.lastIndex = pos;
    const m = NUM.exec(d);
    if (!m) throw new Error(`svg path: number expected at ${pos}: ${d.slice(pos, pos + 20)}`);
    pos += m[0].length;
    return Number(m[0]);
  };
  const flag = () => {
    skip();
    const c = d[pos];
    if (c !== '0' && c !== '1') throw new Error(`svg path: arc flag expected at ${pos}`);
    pos++;
    return c === '1';
  };
  const begin = () => {
    if (!sub) {
      sub = { start: cur, segs: [], closed: false };
      subpaths.push(sub);
    }
  };
  skip();
  while (pos < d.length) {
    const cmd = d[pos++];
    const C = cmd.toUpperCase();
    const rel = cmd !== C;
    if (!'MLHVCSQTAZ'.includes(C)) throw new Error(`svg path: unexpected "${cmd}" at ${pos - 1}`);
    if (C === 'Z') {
      if (sub) sub.closed = true;
      cur = start;
      sub = null;
      lastC = lastQ = null;
      skip();
      continue;
    }
    let first = true;
    do {
      const ox = rel ? cur[0] : 0, oy = rel ? cur[1] : 0;
      const P = () => { const x = number(), y = number(); return [x + ox, y + oy]; };
      let nextC = null, nextQ = null;
      if (C === 'M' && first) {
        cur = P();
        start = cur;
        sub = null;
      } else if (C === 'M' || C === 'L') {
        begin(); const to = P(); sub.segs.push({ k: 'L', to }); cur = to;
      } else if (C === 'H') {
        begin(); const to = [number() + ox, cur[1]]; sub.segs.push({ k: 'L', to }); cur = to;
      } else if (C === 'V') {
        begin(); const to = [cur[0], number() + oy]; sub.segs.push({ k: 'L', to }); cur = to;
      } else if (C === 'C') {
        begin(); const c1 = P(), c2 = P(), to = P(); sub.segs.push({ k: 'C', c1, c2, to }); cur = to; nextC = c2;
      } else if (C === 'S') {
        begin();
        const c1 = lastC ? [2 * cur[0] - lastC[0], 2 * cur[1] - lastC[1]] : cur;
        const c2 = P(), to = P(); sub.segs.push({ k: 'C', c1, c2, to }); cur = to; nextC = c2;
      } else if (C === 'Q') {
        begin(); const c = P(), to = P(); sub.segs.push({ k: 'Q', c, to }); cur = to; nextQ = c;
      } else if (C === 'T') {
        begin();
        const c = lastQ ? [2 * cur[0] - lastQ[0], 2 * cur[1] - lastQ[1]] : cur;
        const to = P(); sub.segs.push({ k: 'Q', c, to }); cur = to; nextQ = c;
      } else if (C === 'A') {
        begin();
        const rx = number(), ry = number(), phi = number(), large = flag(), sweep = flag();
        const to = P();
        sub.segs.push({ k: 'A', rx, ry, phi, large, sweep, to }); cur = to;
      }
      lastC = nextC; lastQ = nextQ;
      first = false;
    } while (atNumber());
    skip();
  }
  return subpaths.filter((s) => s.segs.length > 0);
}

/** Apply x' = a x + b, y' = c y + e (axis-aligned scale, flip when c < 0, shift). */
function transformSubpath(sp, a, b, c, e) {
  const T = (p) => [a * p[0] + b, c * p[1] + e];
  const flip = a * c < 0;
  return {
    start: T(sp.start),
    closed: sp.closed,
    segs: sp.segs.map((s) => {
      if (s.k === 'L') return { k: 'L', to: T(s.to) };
      if (s.k === 'Q') return { k: 'Q', c: T(s.c), to: T(s.to) };
      if (s.k === 'C') return { k: 'C', c1: T(s.c1), c2: T(s.c2), to: T(s.to) };
      return { k: 'A', rx: Math.abs(s.rx * a), ry: Math.abs(s.ry * c), phi: flip ? -s.phi : s.phi, large: s.large, sweep: flip ? !s.sweep : s.sweep, to: T(s.to) };
    }),
  };
}

function arcPoints(from, s, out) {
  let rx = Math.abs(s.rx), ry = Math.abs(s.ry);
  const p1 = from, p2 = s.to;
  if (rx === 0 || ry === 0) { out.push(p2); return; }
  const phi = (s.phi * Math.PI) / 180, cs = Math.cos(phi), sn = Math.sin(phi);
  const dx2 = (p1[0] - p2[0]) / 2, dy2 = (p1[1] - p2[1]) / 2;
  const x1p = cs * dx2 + sn * dy2, y1p = -sn * dx2 + cs * dy2;
  const lambda = (x1p * x1p) / (rx * rx) + (y1p * y1p) / (ry * ry);
  if (lambda > 1) { rx *= Math.sqrt(lambda); ry *= Math.sqrt(lambda); }
  const nume = rx * rx * ry * ry - rx * rx * y1p * y1p - ry * ry * x1p * x1p;
  const den = rx * rx * y1p * y1p + ry * ry * x1p * x1p;
  let coef = den > 0 ? Math.sqrt(Math.max(0, nume / den)) : 0;
  if (s.large === s.sweep) coef = -coef;
  const cxp = (coef * rx * y1p) / ry, cyp = (-coef * ry * x1p) / rx;
  const cx = cs * cxp - sn * cyp + (p1[0] + p2[0]) / 2, cy = sn * cxp + cs * cyp + (p1[1] + p2[1]) / 2;
  const ang = (ux, uy, vx, vy) => Math.atan2(ux * vy - uy * vx, ux * vx + uy * vy);
  const ux = (x1p - cxp) / rx, uy = (y1p - cyp) / ry;
  const t1 = ang(1, 0, ux, uy);
  let dt = ang(ux, uy, (-x1p - cxp) / rx, (-y1p - cyp) / ry);
  if (!s.sweep && dt > 0) dt -= 2 * Math.PI;
  if (s.sweep && dt < 0) dt += 2 * Math.PI;
  const n = Math.max(4, Math.ceil(Math.abs(dt) / (Math.PI / 24)));
  for (let i = 1; i <= n; i++) {
    const t = t1 + (dt * i) / n;
    const x = rx * Math.cos(t), y = ry * Math.sin(t);
    out.push(i === n ? p2 : [cx + cs * x - sn * y, cy + sn * x + cs * y]);
  }
}

/** A closed polygon through the subpath (curves sampled 16 times). */
function flatten(sp) {
  const out = [sp.start];
  let cur = sp.start;
  const N = 16;
  for (const s of sp.segs) {
    if (s.k === 'L') out.push(s.to);
    else if (s.k === 'Q')
      for (let i = 1; i <= N; i++) {
        const t = i / N, u = 1 - t;
        out.push([u * u * cur[0] + 2 * u * t * s.c[0] + t * t * s.to[0], u * u * cur[1] + 2 * u * t * s.c[1] + t * t * s.to[1]]);
      }
    else if (s.k === 'C')
      for (let i = 1; i <= N; i++) {
        const t = i / N, u = 1 - t;
        const w = [u * u * u, 3 * u * u * t, 3 * u * t * t, t * t * t];
        out.push([w[0] * cur[0] + w[1] * s.c1[0] + w[2] * s.c2[0] + w[3] * s.to[0], w[0] * cur[1] + w[1] * s.c1[1] + w[2] * s.c2[1] + w[3] * s.to[1]]);
      }
    else arcPoints(cur, s, out);
    cur = s.to;
  }
  return out;
}

/** The subpath as one absolute "d" string, closed by Z. */
function pathD(sp) {
  const P = (p) => `${fmt(p[0])} ${fmt(p[1])}`;
  const parts = [`M${P(sp.start)}`];
  for (const s of sp.segs) {
    if (s.k === 'L') parts.push(`L${P(s.to)}`);
    else if (s.k === 'Q') parts.push(`Q${P(s.c)} ${P(s.to)}`);
    else if (s.k === 'C') parts.push(`C${P(s.c1)} ${P(s.c2)} ${P(s.to)}`);
    else parts.push(`A${fmt(s.rx)} ${fmt(s.ry)} ${fmt(s.phi)} ${s.large ? 1 : 0} ${s.sweep ? 1 : 0} ${P(s.to)}`);
  }
  parts.push('Z');
  return parts.join(' ');
}

/** Drop segments that go nowhere once written with 6 decimals (repeated points). */
function cleanSubpath(sp) {
  const segs = [];
  let cur = pt(sp.start);
  for (const s of sp.segs) {
    const to = pt(s.to);
    const same = to[0] === cur[0] && to[1] === cur[1];
    if (same && (s.k === 'L' || s.k === 'A')) continue;
    if (same && s.k === 'Q' && pt(s.c)[0] === cur[0] && pt(s.c)[1] === cur[1]) continue;
    if (same && s.k === 'C') {
      const c1 = pt(s.c1), c2 = pt(s.c2);
      if (c1[0] === cur[0] && c1[1] === cur[1] && c2[0] === cur[0] && c2[1] === cur[1]) continue;
    }
    segs.push(s);
    cur = to;
  }
  return { ...sp, segs };
}

/**
 * Nesting of non-crossing closed contours under the nonzero rule: each contour is an
 * outer boundary (filled inside, empty outside), a hole (the reverse) or redundant
 * (same fill on both sides; dropped). Returns [{ outer, holes: [...] }] by index.
 */
function nestContours(polys, rule = 'nonzero') {
  const n = polys.length;
  const area = polys.map(signedArea);
  const sign = area.map((a) => (a > 0 ? 1 : -1));
  const containers = polys.map((p, i) => {
    const probe = p[0];
    const out = [];
    for (let j = 0; j < n; j++) if (j !== i && Math.abs(area[j]) > Math.abs(area[i]) && pointInPolygon(probe, polys[j])) out.push(j);
    return out;
  });
  const filled = (w, depth) => (rule === 'evenodd' ? depth % 2 === 1 : w !== 0);
  const role = polys.map((_, i) => {
    const wOut = containers[i].reduce((s, j) => s + sign[j], 0);
    const dOut = containers[i].length;
    const fin = filled(wOut + sign[i], dOut + 1), fout = filled(wOut, dOut);
    return fin && !fout ? 'outer' : !fin && fout ? 'hole' : 'redundant';
  });
  const groups = new Map();
  for (let i = 0; i < n; i++) if (role[i] === 'outer') groups.set(i, { outer: i, holes: [] });
  for (let i = 0; i < n; i++) {
    if (role[i] !== 'hole') continue;
    // The nearest container that is a boundary: must be an outer one.
    const parents = containers[i].filter((j) => role[j] !== 'redundant').sort((a, b) => Math.abs(area[a]) - Math.abs(area[b]));
    const p = parents[0];
    if (p === undefined || role[p] !== 'outer') return { error: `contour ${i} is a hole without an outer contour` };
    groups.get(p).holes.push(i);
  }
  return { groups: [...groups.values()], redundant: role.filter((r) => r === 'redundant').length };
}

/**
 * Geometry JSON from subpaths (already transformed): one svg curve per contour, one
 * domain per outer contour. `strict` false skips the crossing checks (kept error cases).
 */
function shapeFromSubpaths(name, subpaths, { prefix = 'c', strict = true, rule = 'nonzero' } = {}) {
  const sps = subpaths.map(cleanSubpath).filter((s) => s.segs.length > 0);
  // Relative commands leave the last point a rounding error away from the first.
  const polys = sps.map((s) => dedupe(flatten(s), 1e-9 * Math.max(1e-300, bbox([flatten(s)]).diag)));
  const keep = polys.map((p) => p.length >= 3 && Math.abs(signedArea(p)) > 0);
  const S = sps.filter((_, i) => keep[i]), P = polys.filter((_, i) => keep[i]);
  if (S.length === 0) return { skip: 'no contour with an area' };
  const box = bbox(P);
  const cross = crossings(P, 1e-5 * box.diag);
  if (strict && cross.self.length) return { skip: `contour ${cross.self[0]} crosses itself` };
  if (strict && cross.pairs.length) return { skip: `contours ${cross.pairs[0][0]} and ${cross.pairs[0][1]} cross or touch` };
  const nest = nestContours(P, rule);
  if (nest.error) return { skip: nest.error };
  const curves = [], domains = [];
  const cid = (i) => `${prefix}${i + 1}`;
  nest.groups.forEach((g, di) => {
    for (const i of [g.outer, ...g.holes]) curves.push({ id: cid(i), type: 'svg', d: pathD(S[i]) });
    domains.push({ id: nest.groups.length === 1 ? 'fill' : `part${di + 1}`, loops: [[cid(g.outer)], ...g.holes.map((h) => [cid(h)])] });
  });
  return { geometry: { name, curves, domains }, contours: S.length, holes: nest.groups.reduce((s, g) => s + g.holes.length, 0), crossing: cross.self.length + cross.pairs.length, redundant: nest.redundant, gap: cross.gap / box.diag };
}

// ---------------------------------------------------------------------------------
// Output

const written = {};
function outDir(family) {
  const dir = join(here, family);
  if (!dry) {
    if (existsSync(dir)) for (const f of readdirSync(dir)) if (f.endsWith('.json')) rmSync(join(dir, f));
    mkdirSync(dir, { recursive: true });
  }
  written[family] = [];
  return dir;
}
function write(family, file, geometry) {
  const path = join(here, family, `${file}.json`);
  if (!dry) writeFileSync(path, stringify(geometry) + '\n');
  written[family].push(file);
}
/** Compact JSON: one curve per line, points inline. */
function stringify(g) {
  const lines = ['{'];
  for (const k of Object.keys(g)) {
    if (k === 'curves' || k === 'domains') continue;
    lines.push(`  ${JSON.stringify(k)}: ${JSON.stringify(g[k])},`);
  }
  lines.push('  "curves": [');
  g.curves.forEach((c, i) => lines.push(`    ${JSON.stringify(c)}${i + 1 < g.curves.length ? ',' : ''}`));
  lines.push('  ],');
  lines.push('  "domains": [');
  g.domains.forEach((d, i) => lines.push(`    ${JSON.stringify(d)}${i + 1 < g.domains.length ? ',' : ''}`));
  lines.push('  ]');
  lines.push('}');
  return lines.join('\n');
}
/** The library's geometry reader (dist/, after npm run build), or null when it is not built. */
async function loadReader() {
  const url = new URL('../../dist/lib/index.js', import.meta.url);
  if (!existsSync(fileURLToPath(url))) {
    log('icons: dist/lib/index.js is not built: the reader check is skipped (npm run build first for the same corpus)');
    return null;
  }
  return import(url.href);
}

/** A dependency's package.json (read from node_modules: some packages do not export it). */
function packageJson(name) {
  let dir = here;
  for (;;) {
    const p = join(dir, 'node_modules', name, 'package.json');
    if (existsSync(p)) return JSON.parse(readFileSync(p, 'utf8'));
    const up = dirname(dir);
    if (up === dir) throw new Error(`${name} is not installed (npm install)`);
    dir = up;
  }
}
const log = (...a) => process.stderr.write(a.join(' ') + '\n');

// ---------------------------------------------------------------------------------
// 1. Glyphs of Liberation Sans

const GLYPHS =
  'ABCDEFGHIJKLMNOPQRSTUVWXYZ' + 'abcdefghijklmnopqrstuvwxyz' + '0123456789' + '&@%$#?!()[]{}+=:;*/\\<>^~|_§¶©®ß€£¥¢';

const GLYPH_NAMES = {
  '&': 'ampersand', '@': 'at', '%': 'percent', $: 'dollar', '#': 'numbersign', '?': 'question', '!': 'exclam',
  '(': 'parenleft', ')': 'parenright', '[': 'bracketleft', ']': 'bracketright', '{': 'braceleft', '}': 'braceright',
  '+': 'plus', '=': 'equal', ':': 'colon', ';': 'semicolon', '*': 'asterisk', '/': 'slash', '\\': 'backslash',
  '<': 'less', '>': 'greater', '^': 'asciicircum', '~': 'asciitilde', '|': 'bar', _: 'underscore', '§': 'section',
  '¶': 'paragraph', '©': 'copyright', '®': 'registered', ß: 'germandbls', '€': 'euro', '£': 'sterling', '¥': 'yen', '¢': 'cent',
};

function fontPath() {
  for (const p of [
    '/usr/share/fonts/truetype/liberation2/LiberationSans-Regular.ttf',
    '/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf',
  ])
    if (existsSync(p)) return p;
  throw new Error('Liberation Sans not found: apt-get install -y fonts-liberation2');
}

async function buildGlyphs() {
  const opentype = (await import('opentype.js')).default;
  const file = fontPath();
  const buf = readFileSync(file);
  const font = opentype.parse(buf.buffer.slice(buf.byteOffset, buf.byteOffset + buf.byteLength));
  const version = font.names.windows?.version?.en ?? font.names.macintosh?.version?.en ?? '?';
  outDir('glyphs');
  const skipped = [];
  for (const ch of GLYPHS) {
    const glyph = font.charToGlyph(ch);
    const cmds = glyph.path.commands;
    // Font units, y up: one subpath per contour (M ... Z).
    const subpaths = [];
    let sp = null;
    for (const c of cmds) {
      if (c.type === 'M') { sp = { start: [c.x, c.y], segs: [], closed: false }; subpaths.push(sp); }
      else if (c.type === 'L') sp.segs.push({ k: 'L', to: [c.x, c.y] });
      else if (c.type === 'Q') sp.segs.push({ k: 'Q', c: [c.x1, c.y1], to: [c.x, c.y] });
      else if (c.type === 'C') sp.segs.push({ k: 'C', c1: [c.x1, c.y1], c2: [c.x2, c.y2], to: [c.x, c.y] });
      else if (c.type === 'Z') sp.closed = true;
    }
    const s = 1 / font.unitsPerEm;
    const name = /[A-Za-z0-9]/.test(ch) ? (/[A-Z]/.test(ch) ? `upper_${ch}` : /[a-z]/.test(ch) ? `lower_${ch}` : `digit_${ch}`) : GLYPH_NAMES[ch] ?? `u${ch.codePointAt(0).toString(16)}`;
    const r = shapeFromSubpaths(`glyph_${name}`, subpaths.map((p) => transformSubpath(p, s, 0, s, 0)));
    if (r.skip) { skipped.push(`${ch}: ${r.skip}`); continue; }
    write('glyphs', name, {
      name: `glyph_${name}`,
      description: `Liberation Sans Regular ${version}, glyph "${ch}" (U+${ch.codePointAt(0).toString(16).toUpperCase().padStart(4, '0')}), ${r.contours} contour(s), ${r.holes} hole(s); font units / unitsPerEm (${font.unitsPerEm})`,
      source: file.includes('liberation2') ? 'Debian fonts-liberation2 (SIL Open Font License 1.1)' : 'Debian fonts-liberation (Liberation Fonts licence: GPLv2 with a font exception)',
      ...r.geometry,
    });
  }
  log(`glyphs: ${written.glyphs.length} written from ${file}${skipped.length ? `; skipped ${skipped.join('; ')}` : ''}`);
}

// ---------------------------------------------------------------------------------
// 2. Icons of simple-icons

/** Well-known, mostly simple icons; the ones whose subpaths cross or touch are dropped. */
const ICONS = [
  'github', 'apple', 'android', 'linux', 'debian', 'ubuntu', 'fedora', 'archlinux', 'gitlab', 'git', 'npm', 'nodedotjs', 'python',
  'rust', 'go', 'cplusplus', 'c', 'typescript', 'javascript', 'html5', 'css', 'docker', 'kubernetes', 'firefox', 'googlechrome',
  'opera', 'vivaldi', 'youtube', 'spotify', 'soundcloud', 'discord', 'telegram', 'whatsapp', 'signal', 'slack', 'reddit',
  'mastodon', 'tiktok', 'instagram', 'facebook', 'x', 'bluesky', 'threads', 'pinterest', 'tumblr', 'medium', 'dribbble',
  'behance', 'figma', 'sketch', 'airbnb', 'uber', 'lyft', 'paypal', 'visa', 'mastercard', 'stripe', 'bitcoin', 'ethereum',
  'dropbox', 'googledrive', 'icloud', 'mega', 'evernote', 'notion', 'trello', 'jira', 'confluence', 'atlassian', 'bitbucket',
  'stackoverflow', 'wikipedia', 'mozilla', 'gnu', 'raspberrypi', 'arduino', 'nvidia', 'intel', 'amd', 'arm', 'qualcomm',
  'tesla', 'bmw', 'audi', 'volkswagen', 'toyota', 'honda', 'ford', 'ferrari', 'lamborghini', 'porsche', 'mercedes', 'nasa',
  'spacex', 'redhat', 'suse', 'opensuse', 'freebsd', 'openbsd', 'netbsd', 'vim', 'neovim', 'gnuemacs', 'sublimetext',
  'jetbrains', 'intellijidea', 'eclipseide', 'xcode', 'vuedotjs', 'react', 'angular', 'svelte', 'nextdotjs', 'nuxt', 'vite',
  'webpack', 'babel', 'eslint', 'prettier', 'jest', 'vitest', 'deno', 'bun', 'yarn', 'pnpm', 'lua', 'ruby', 'php', 'perl',
  'haskell', 'elixir', 'erlang', 'clojure', 'scala', 'kotlin', 'swift', 'dart', 'flutter', 'julia', 'r', 'zig', 'nim',
  'ocaml', 'postgresql', 'mysql', 'sqlite', 'mongodb', 'redis', 'nginx', 'apache', 'cloudflare', 'digitalocean', 'heroku',
  'netlify', 'vercel', 'steam', 'playstation', 'nintendo', 'epicgames', 'unity', 'unrealengine', 'godotengine', 'blender',
  'inkscape', 'gimp', 'krita', 'obsstudio', 'vlcmediaplayer', 'audacity', 'musescore', 'wordpress', 'drupal', 'joomla',
  'ghost', 'hugo', 'jekyll', 'gatsby', 'rss', 'mail', 'gmail', 'protonmail', 'airplayaudio', 'bluetooth', 'wifi', 'usb',
  'cloudflareworkers', 'ikea', 'lego', 'starbucks', 'mcdonalds', 'nike', 'adidas', 'puma', 'shell', 'bp', 'fila', 'target',
];
/** Icons kept although their subpaths cross or touch: the mesher must refuse them clearly. */
const ICON_ERROR_CASES = 8;
const ICON_LIMIT = 60;
const MAX_COMMANDS = 400;

async function buildIcons() {
  const si = await import('simple-icons');
  const reader = await loadReader();
  const pkg = packageJson('simple-icons');
  const bySlug = new Map(Object.values(si).filter((x) => x && typeof x.path === 'string').map((x) => [x.slug, x]));
  outDir('icons');
  const skipped = [];
  let ok = 0, errors = 0;
  for (const slug of ICONS) {
    const icon = bySlug.get(slug);
    if (!icon) { skipped.push(`${slug}: not in simple-icons ${pkg.version}`); continue; }
    let subpaths;
    try {
      subpaths = parsePath(icon.path);
    } catch (e) { skipped.push(`${slug}: ${e.message}`); continue; }
    const commands = subpaths.reduce((s, p) => s + p.segs.length, 0);
    if (commands > MAX_COMMANDS) { skipped.push(`${slug}: ${commands} commands`); continue; }
    // 24 x 24, y down -> y up, about 1 unit.
    const t = subpaths.map((p) => transformSubpath(p, 1 / 24, 0, -1 / 24, 1));
    let r = shapeFromSubpaths(`icon_${slug}`, t);
    let expect;
    // The crossing test here samples each curve 16 times; the library's reader is finer
    // (it finds contours that touch within its tolerance): what it refuses is an error case too.
    if (!r.skip && reader) {
      try {
        reader.parseGeometry(r.geometry);
      } catch (e) {
        if (!reader.isInputError(e)) throw e;
        r = { skip: `the reader refuses it: ${e.message}`, crossing: true };
      }
    }
    if (r.skip) {
      if (errors >= ICON_ERROR_CASES || !/cross|reader/.test(r.skip)) { skipped.push(`${slug}: ${r.skip}`); continue; }
      // A kept error case: the contours as they are, nesting by containment.
      const loose = r.crossing ? shapeFromSubpaths(`icon_${slug}`, t) : shapeFromSubpaths(`icon_${slug}`, t, { strict: false });
      if (loose.skip) { skipped.push(`${slug}: ${r.skip}; ${loose.skip}`); continue; }
      expect = `clear-error (${r.skip})`;
      r = loose;
      errors++;
    } else {
      if (ok >= ICON_LIMIT) continue;
      ok++;
    }
    write('icons', slug, {
      name: `icon_${slug}`,
      description: `simple-icons ${pkg.version} "${icon.title}" (24 x 24 box, y flipped, scaled by 1/24): ${commands} path commands, ${r.contours} contour(s), ${r.holes} hole(s)${r.redundant ? `, ${r.redundant} redundant contour(s) dropped` : ''}`,
      source: `simple-icons ${pkg.version} (CC0-1.0); the brand itself is a trademark of its owner`,
      ...(expect ? { expect } : {}),
      ...r.geometry,
    });
  }
  log(`icons: ${ok} meshable + ${errors} kept error cases; skipped ${skipped.length}: ${skipped.join('; ')}`);
}

// ---------------------------------------------------------------------------------
// 3. Coastlines of world-atlas (Natural Earth 1:110m)

const COUNTRIES = [
  'Australia', 'Greenland', 'Madagascar', 'Iceland', 'United Kingdom', 'Ireland', 'Sri Lanka', 'Japan', 'New Zealand', 'Cuba',
  'Taiwan', 'France', 'Spain', 'Italy', 'Brazil', 'India', 'Chile', 'Norway', 'Mexico', 'China', 'Egypt', 'South Africa',
  'Turkey', 'Argentina', 'Germany', 'Poland', 'Vietnam', 'Peru', 'Kazakhstan', 'Philippines', 'Indonesia', 'Canada',
  'United States of America', 'Russia', 'Mongolia', 'Saudi Arabia', 'Iran', 'Sweden', 'Finland', 'Greece',
];
const LAND_COUNT = 20;
/** Names for the largest land polygons, by the centre of their box (lon, lat). */
const ISLANDS = [
  ['afro_eurasia', 40, 30], ['americas', -100, 10], ['australia', 134, -25], ['greenland', -42, 72], ['new_guinea', 141, -5.5],
  ['borneo', 114, 0.5], ['madagascar', 47, -19], ['baffin_island', -71, 68], ['sumatra', 101.5, -0.5], ['honshu', 138, 37],
  ['great_britain', -2.5, 54.5], ['victoria_island', -110, 71], ['ellesmere_island', -80, 79], ['sulawesi', 121, -2],
  ['south_island_nz', 170.5, -44], ['java', 110, -7.5], ['north_island_nz', 175.5, -39], ['newfoundland', -56, 49],
  ['cuba', -79.5, 21.5], ['luzon', 121, 16], ['iceland', -19, 65], ['mindanao', 125, 7.5], ['ireland', -8, 53.5],
  ['hokkaido', 143, 43.5], ['sakhalin', 143, 50], ['hispaniola', -71, 19], ['banks_island', -121, 73], ['sri_lanka', 80.7, 7.8],
  ['tasmania', 146.5, -42], ['devon_island', -88, 75.5], ['tierra_del_fuego', -68.5, -54], ['novaya_zemlya', 56, 74],
  ['southampton_island', -84, 64.5], ['spitsbergen', 17, 78.7], ['new_britain', 151, -5.5], ['taiwan', 121, 23.7],
  ['hainan', 109.7, 19.2], ['timor', 125.5, -9], ['vancouver_island', -125.5, 49.5], ['sicily', 14, 37.5],
];

/** Equirectangular projection scaled by cos(mean latitude), larger side 5 units, origin at the box corner. */
function project(ring) {
  const lat0 = ring.reduce((s, p) => s + p[1], 0) / ring.length;
  const k = Math.cos((lat0 * Math.PI) / 180);
  const xy = ring.map(([lon, lat]) => [lon * k, lat]);
  const b = bbox([xy]);
  const s = 5 / Math.max(b.x1 - b.x0, b.y1 - b.y0);
  return xy.map(([x, y]) => [(x - b.x0) * s, (y - b.y0) * s]);
}

function ringGeometry(name, ring, description) {
  const poly = dedupe(project(dedupe(ring)).map(pt));
  if (poly.length < 3) return { skip: 'fewer than 3 points' };
  const c = crossings([poly], 0);
  if (c.self.length) return { skip: 'the ring crosses itself' };
  return {
    geometry: {
      name,
      description: `${description}; ${poly.length} points, equirectangular x = lon cos(mean lat), larger side 5 units`,
      source: 'world-atlas 2.0.2 (ISC), Natural Earth 1:110m (public domain)',
      curves: [{ id: 'coast', type: 'polyline', points: [...poly, poly[0]] }],
      domains: [{ id: 'land', loops: [['coast']] }],
    },
    points: poly.length,
  };
}

async function buildCoastlines() {
  const topojson = await import('topojson-client');
  const countries = JSON.parse(readFileSync(require.resolve('world-atlas/countries-110m.json'), 'utf8'));
  const land = JSON.parse(readFileSync(require.resolve('world-atlas/land-110m.json'), 'utf8'));
  outDir('coastlines');
  const skipped = [];
  // The same island from countries-110m and land-110m (two topologies, slightly different
  // quantisation): the same box to 0.05 degrees.
  const seen = [];
  const sameRing = (ring) => { const b = bbox([ring]); return seen.some((c) => Math.max(Math.abs(c.x0 - b.x0), Math.abs(c.x1 - b.x1), Math.abs(c.y0 - b.y0), Math.abs(c.y1 - b.y1)) < 0.05); };
  const ringArea = (ring) => Math.abs(signedArea(ring.map(([lon, lat]) => [lon * Math.cos((lat * Math.PI) / 180), lat])));
  const polygonsOf = (geom) => (geom.type === 'Polygon' ? [geom.coordinates] : geom.type === 'MultiPolygon' ? geom.coordinates : []);
  const fc = topojson.feature(countries, countries.objects.countries);
  for (const name of COUNTRIES) {
    const f = fc.features.find((x) => x.properties.name === name);
    if (!f) { skipped.push(`${name}: not found`); continue; }
    const rings = polygonsOf(f.geometry).map((p) => p[0]).sort((a, b) => ringArea(b) - ringArea(a));
    const file = `country_${name.toLowerCase().replace(/[^a-z]+/g, '_')}`;
    const r = ringGeometry(file, rings[0], `${name}: the outer ring of its largest polygon (of ${rings.length})`);
    if (r.skip) { skipped.push(`${name}: ${r.skip}`); continue; }
    seen.push(bbox([rings[0]]));
    write('coastlines', file, r.geometry);
  }
  const lf = topojson.feature(land, land.objects.land);
  const rings = lf.features.flatMap((f) => polygonsOf(f.geometry).map((p) => p[0]))
    .filter((r) => Math.min(...r.map((p) => p[1])) > -60) // not Antarctica
    .sort((a, b) => ringArea(b) - ringArea(a));
  let n = 0;
  for (const ring of rings) {
    if (n >= LAND_COUNT) break;
    const b = bbox([ring]);
    const cx = (b.x0 + b.x1) / 2, cy = (b.y0 + b.y1) / 2;
    let best = null;
    for (const [nm, x, y] of ISLANDS) {
      const d = Math.hypot(x - cx, y - cy);
      if (d < 8 && (!best || d < best[1])) best = [nm, d];
    }
    const nm = best ? best[0] : `lon${Math.round(cx)}_lat${Math.round(cy)}`.replace(/-/g, 'm');
    if (sameRing(ring)) { skipped.push(`land ${nm}: same ring as a country`); continue; }
    const file = `land_${nm}`;
    if (written.coastlines.includes(file)) { skipped.push(`land ${nm}: name taken`); continue; }
    const r = ringGeometry(file, ring, `land polygon "${nm}" (land-110m, rank by area ${rings.indexOf(ring) + 1})`);
    if (r.skip) { skipped.push(`land ${nm}: ${r.skip}`); continue; }
    write('coastlines', file, r.geometry);
    n++;
  }
  log(`coastlines: ${written.coastlines.length} written; skipped ${skipped.join('; ')}`);
}

// ---------------------------------------------------------------------------------
// 4. CFD geometries

const line = (id, a, b) => ({ id, type: 'line', points: [pt(a), pt(b)] });
const circle = (id, c, r) => ({ id, type: 'arc', center: pt(c), radius: num(r), start_deg: 0, end_deg: 360 });
/** A closed chain of lines through the points (ids prefix_1..n). */
function lineLoop(prefix, pts) {
  const curves = pts.map((p, i) => line(`${prefix}_${i + 1}`, p, pts[(i + 1) % pts.length]));
  return { curves, loop: curves.map((c) => c.id) };
}
const box = (prefix, x0, y0, x1, y1, names = ['bottom', 'right', 'top', 'left']) => {
  const P = [[x0, y0], [x1, y0], [x1, y1], [x0, y1]];
  const curves = P.map((p, i) => line(`${prefix}${names[i]}`, p, P[(i + 1) % 4]));
  return { curves, loop: curves.map((c) => c.id) };
};

/** NACA 4-digit (m p tt) or 5-digit 230xx section, closed trailing edge: { upper, lower } from LE to TE. */
function naca(code, n = 60) {
  const t = Number(code.slice(-2)) / 100;
  let camber;
  if (code.length === 4) {
    const m = Number(code[0]) / 100, p = Number(code[1]) / 10;
    camber = (x) => {
      if (m === 0) return [0, 0];
      if (x < p) return [(m / (p * p)) * (2 * p * x - x * x), ((2 * m) / (p * p)) * (p - x)];
      return [(m / ((1 - p) * (1 - p))) * (1 - 2 * p + 2 * p * x - x * x), ((2 * m) / ((1 - p) * (1 - p))) * (p - x)];
    };
  } else if (code.startsWith('230')) {
    const r = 0.2025, k1 = 15.957;
    camber = (x) =>
      x < r ? [(k1 / 6) * (x ** 3 - 3 * r * x * x + r * r * (3 - r) * x), (k1 / 6) * (3 * x * x - 6 * r * x + r * r * (3 - r))] : [((k1 * r ** 3) / 6) * (1 - x), (-k1 * r ** 3) / 6];
  } else throw new Error(`NACA ${code}: only 4-digit and 230xx`);
  const yt = (x) => 5 * t * (0.2969 * Math.sqrt(x) - 0.126 * x - 0.3516 * x * x + 0.2843 * x ** 3 - 0.1036 * x ** 4);
  const upper = [], lower = [];
  for (let i = 0; i <= n; i++) {
    const x = (1 - Math.cos((Math.PI * i) / n)) / 2;
    const [yc, dy] = camber(x);
    const th = Math.atan(dy), h = yt(x);
    upper.push([x - h * Math.sin(th), yc + h * Math.cos(th)]);
    lower.push([x + h * Math.sin(th), yc - h * Math.cos(th)]);
  }
  upper[n] = lower[n] = [1, camber(1)[0]];
  return { upper, lower };
}

/** Transform section points: scale by chord, rotate nose-up by alpha (deg) about (px, 0), shift. */
function place(points, { chord = 1, alpha = 0, pivot = 0.25, dx = 0, dy = 0 } = {}) {
  const a = (-alpha * Math.PI) / 180, c = Math.cos(a), s = Math.sin(a);
  return points.map(([x, y]) => {
    const u = (x - pivot) * chord, v = y * chord;
    return [pivot * chord + c * u - s * v + dx, s * u + c * v + dy];
  });
}

/**
 * An aerofoil as two splines (like examples/aerofoil_3element.json): TE -> upper ->
 * LE -> lower surface to mid-chord, then mid-chord -> TE; sharp trailing edge.
 */
function aerofoil(prefix, code, opts) {
  const { upper, lower } = naca(code);
  const mid = Math.floor(lower.length / 2);
  const a = [...upper].reverse().concat(lower.slice(1, mid + 1));
  const b = lower.slice(mid);
  const A = place(a, opts).map(pt), B = place(b, opts).map(pt);
  B[B.length - 1] = A[0];
  const curves = [
    { id: `${prefix}_upper`, type: 'spline', points: A },
    { id: `${prefix}_lower`, type: 'spline', points: B },
  ];
  return { curves, loop: curves.map((c) => c.id) };
}

function geometry(name, description, parts, holes = [], extra = {}) {
  return {
    name,
    description,
    source: 'written by bench/corpus/build_corpus.mjs',
    ...extra,
    curves: [...parts.curves, ...holes.flatMap((h) => h.curves)],
    domains: [{ id: 'flow', loops: [parts.loop, ...holes.map((h) => h.loop)] }],
  };
}
const hole = (c) => ({ curves: [c], loop: [c.id] });

function buildCfd() {
  outDir('cfd');
  const W = (name, g) => write('cfd', name, g);
  // Cylinders
  W('dfg_cylinder', geometry('dfg_cylinder', 'DFG benchmark 2D-2 (Schaefer & Turek 1996): channel 2.2 x 0.41, cylinder r = 0.05 at (0.2, 0.2)', box('', 0, 0, 2.2, 0.41), [hole(circle('cylinder', [0.2, 0.2], 0.05))]));
  W('cylinder_channel_centred', geometry('cylinder_channel_centred', 'Cylinder D = 1 centred in a channel 20 x 4 (blockage 0.25), 5 D from the inlet', box('', -5, -2, 15, 2), [hole(circle('cylinder', [0, 0], 0.5))]));
  W('cylinder_freestream', geometry('cylinder_freestream', 'Cylinder D = 1 in a 30 x 20 far-field box', box('', -10, -10, 20, 10), [hole(circle('cylinder', [0, 0], 0.5))]));
  W('cylinders_tandem', geometry('cylinders_tandem', 'Two cylinders D = 1 in tandem, centre spacing 3 D, box 25 x 12', box('', -6, -6, 19, 6), [hole(circle('upstream', [0, 0], 0.5)), hole(circle('downstream', [3, 0], 0.5))]));
  W('cylinders_side_by_side', geometry('cylinders_side_by_side', 'Two cylinders D = 1 side by side, gap 0.5 D, box 25 x 14', box('', -6, -7, 19, 7), [hole(circle('upper', [0, 0.75], 0.5)), hole(circle('lower', [0, -0.75], 0.5))]));
  W('cylinder_near_wall', geometry('cylinder_near_wall', 'Cylinder D = 1 at gap ratio G/D = 0.3 above a wall, box 20 x 8', box('', -5, 0, 15, 8), [hole(circle('cylinder', [0, 0.8], 0.5))]));
  {
    const sq = lineLoop('square', [[-0.5, -0.5], [0.5, -0.5], [0.5, 0.5], [-0.5, 0.5]]);
    W('square_cylinder_channel', geometry('square_cylinder_channel', 'Square cylinder D = 1 in a channel 8 D high (Breuer et al. 2000), inlet 5 D upstream, 20 D downstream', box('', -5.5, -4, 20.5, 4), [sq]));
  }
  {
    const holes = [];
    for (let i = 0; i < 4; i++) for (let j = 0; j < 3 + (i % 2); j++) holes.push(hole(circle(`tube_${i + 1}_${j + 1}`, [1.5 + 1.5 * i, (i % 2 ? 0.75 : 1.5) + 1.5 * j], 0.5)));
    W('tube_bank_staggered', geometry('tube_bank_staggered', 'Staggered tube bank: 4 columns of tubes D = 1, pitch 1.5 D, in a 7.5 x 6 box', box('', 0, 0, 7.5, 6), holes));
  }
  W('eccentric_annulus', {
    name: 'eccentric_annulus',
    description: 'Eccentric annulus (journal bearing / Taylor-Couette): outer r = 1, inner r = 0.5, eccentricity 0.3',
    source: 'written by bench/corpus/build_corpus.mjs',
    curves: [circle('outer', [0, 0], 1), circle('inner', [0.3, 0], 0.5)],
    domains: [{ id: 'flow', loops: [['outer'], ['inner']] }],
  });
  // Aerofoils
  const far = () => box('farfield_', -2, -2, 3, 2);
  for (const code of ['0012', '2412', '4415', '23012'])
    for (const alpha of [0, 5, 10, 15])
      W(`naca${code}_a${alpha}`, geometry(`naca${code}_a${alpha}`, `NACA ${code}, chord 1, ${alpha} deg incidence about the quarter chord, closed sharp trailing edge (61 points per side, cosine spacing, two splines), far field 5 x 4`, far(), [aerofoil('aerofoil', code, { alpha })]));
  {
    const main = aerofoil('main', '2412', { alpha: 4 });
    const flap = aerofoil('flap', '4415', { chord: 0.3, alpha: 24, pivot: 0, dx: 0.97, dy: -0.075 });
    W('two_element_aerofoil', geometry('two_element_aerofoil', 'Two-element aerofoil: NACA 2412 main (chord 1, 4 deg) and a NACA 4415 flap (chord 0.3, 24 deg) under its trailing edge, far field 5.5 x 4', box('farfield_', -2, -2, 3.5, 2), [main, flap]));
  }
  {
    // Compressor cascade: NACA 6510 blades, stagger 30 deg, pitch 0.8, periodic-like box:
    // the lower boundary runs half a pitch below the blade's chord line, the upper is
    // the lower shifted by the pitch.
    const pitch = 0.8, stagger = 30;
    const blade = aerofoil('blade', '6510', { alpha: stagger, pivot: 0.5 });
    const [le, te] = place([[0, 0], [1, 0]], { alpha: stagger, pivot: 0.5 });
    const lower = [[-1, le[1] - pitch / 2], [le[0], le[1] - pitch / 2], [te[0], te[1] - pitch / 2], [2.5, te[1] - pitch / 2]];
    const upper = lower.map(([x, y]) => [x, y + pitch]);
    const curves = [
      { id: 'periodic_lower', type: 'polyline', points: lower.map(pt) },
      line('outlet', lower[3], upper[3]),
      { id: 'periodic_upper', type: 'polyline', points: [...upper].reverse().map(pt) },
      line('inlet', upper[0], lower[0]),
    ];
    W('cascade_blade', geometry('cascade_blade', `Compressor cascade passage: NACA 6510 blade (chord 1), stagger ${stagger} deg, pitch ${pitch}; periodic-like lower and upper boundaries (the upper is the lower shifted by the pitch)`, { curves, loop: curves.map((c) => c.id) }, [blade]));
  }
  // Channels
  {
    const P = [[-2, 0], [0, 0], [0, -1], [10, -1], [10, 1], [-2, 1]];
    const c = lineLoop('wall', P);
    W('backward_facing_step', geometry('backward_facing_step', 'Backward-facing step (expansion ratio 2): inlet channel height 1, 2 long; step height 1; 10 downstream', c));
  }
  {
    const P = [[-4, 0], [0, 0], [0, 0.5], [8, 0.5], [8, 2], [-4, 2]];
    W('forward_facing_step', geometry('forward_facing_step', 'Forward-facing step: channel height 2, step height 0.5 (a quarter), step 4 from the inlet', lineLoop('wall', P)));
  }
  {
    // GAMM channel: 10 % circular-arc bump on [1, 2] in a 3 x 1 channel.
    const h = 0.1, R = (0.25 + h * h) / (2 * h), cy = h - R;
    const a0 = (Math.atan2(0 - cy, 1 - 1.5) * 180) / Math.PI, a1 = (Math.atan2(0 - cy, 2 - 1.5) * 180) / Math.PI;
    const curves = [
      line('inlet_wall', [0, 0], [1, 0]),
      { id: 'bump', type: 'arc', center: pt([1.5, cy]), radius: num(R), start_deg: num(a1), end_deg: num(a0) },
      line('outlet_wall', [2, 0], [3, 0]),
      line('outlet', [3, 0], [3, 1]),
      line('top', [3, 1], [0, 1]),
      line('inlet', [0, 1], [0, 0]),
    ];
    W('channel_bump_gamm', geometry('channel_bump_gamm', 'GAMM channel: 3 x 1 channel with a 10 % circular-arc bump between x = 1 and 2', { curves, loop: curves.map((c) => c.id) }));
  }
  {
    // Smooth Gaussian bump (NASA TMR 2D bump style), spline lower wall.
    const pts = [];
    for (let i = 0; i <= 40; i++) { const x = -1.5 + (3 * i) / 40; pts.push([x, 0.2 * Math.exp(-((x / 0.4) ** 2))]); }
    const curves = [{ id: 'lower_wall', type: 'spline', points: pts.map(pt) }, line('outlet', [1.5, 0], [1.5, 1]), line('top', [1.5, 1], [-1.5, 1]), line('inlet', [-1.5, 1], [-1.5, 0])];
    curves[0].points[0] = [-1.5, 0]; curves[0].points[40] = [1.5, 0];
    W('channel_bump_gaussian', geometry('channel_bump_gaussian', 'Channel 3 x 1 with a smooth Gaussian bump of height 0.2 on the lower wall (spline)', { curves, loop: curves.map((c) => c.id) }));
  }
  {
    // Obi planar asymmetric diffuser: inlet height 1, one wall opening at 10 deg to height 4.7.
    const L = 3.7 / Math.tan((10 * Math.PI) / 180);
    const P = [[-5, 0], [0, 0], [L, -3.7], [L + 15, -3.7], [L + 15, 1], [-5, 1]];
    W('asymmetric_diffuser', geometry('asymmetric_diffuser', 'Planar asymmetric diffuser (Obi et al.): inlet height 1, lower wall opening at 10 deg to an outlet height 4.7', lineLoop('wall', P)));
  }
  {
    const P = [[-3, -0.5], [0, -0.5], [0, -1.5], [12, -1.5], [12, 1.5], [0, 1.5], [0, 0.5], [-3, 0.5]];
    W('sudden_expansion', geometry('sudden_expansion', 'Symmetric sudden expansion 1:3 (planar)', lineLoop('wall', P)));
  }
  {
    const P = [[0, 0], [6, 0], [6, 1], [3.5, 1], [3.5, 4], [2.5, 4], [2.5, 1], [0, 1]];
    W('t_junction', geometry('t_junction', 'T-junction: main channel 6 x 1 with a branch of width 1 and length 3', lineLoop('wall', P)));
  }
  {
    // 90-degree bend: inner radius 1, outer radius 2, straight legs 3 long.
    const curves = [
      line('inlet', [1, -3], [2, -3]),
      line('outer_leg_in', [2, -3], [2, 0]),
      { id: 'outer_bend', type: 'arc', center: [0, 0], radius: 2, start_deg: 0, end_deg: 90 },
      line('outer_leg_out', [0, 2], [-3, 2]),
      line('outlet', [-3, 2], [-3, 1]),
      line('inner_leg_out', [-3, 1], [0, 1]),
      { id: 'inner_bend', type: 'arc', center: [0, 0], radius: 1, start_deg: 0, end_deg: 90 },
      line('inner_leg_in', [1, 0], [1, -3]),
    ];
    W('pipe_bend_90', geometry('pipe_bend_90', '90-degree channel bend: width 1, inner radius 1, straight legs 3 long', { curves, loop: curves.map((c) => c.id) }));
  }
  {
    // Converging-diverging nozzle, area ratio throat/exit 1/2, spline walls.
    const wall = (x) => 1 - 0.5 * Math.sin((Math.PI * Math.min(x, 2)) / 4) ** 2 * (x <= 2 ? 1 : 0) - (x > 2 ? 0.5 - 0.5 * ((x - 2) / 3) : 0);
    const xs = Array.from({ length: 41 }, (_, i) => (5 * i) / 40);
    const upper = xs.map((x) => [x, wall(x)]), lower = xs.map((x) => [x, -wall(x)]);
    const curves = [
      { id: 'lower_wall', type: 'spline', points: lower.map(pt) },
      line('outlet', lower[40], upper[40]),
      { id: 'upper_wall', type: 'spline', points: [...upper].reverse().map(pt) },
      line('inlet', upper[0], lower[0]),
    ];
    W('nozzle_cd', geometry('nozzle_cd', 'Converging-diverging (de Laval) nozzle: inlet half-height 1, throat 0.5 at x = 2, exit 1 at x = 5 (spline walls)', { curves, loop: curves.map((c) => c.id) }));
  }
  {
    // 2D Ahmed-like bluff body over the ground: rounded front corners, square back.
    const Lb = 4, H = 1.2, r = 0.4, g = 0.2;
    const curves = [
      line('body_bottom', [r, g], [Lb, g]),
      line('body_back', [Lb, g], [Lb, g + H]),
      line('body_top', [Lb, g + H], [r, g + H]),
      { id: 'body_nose_top', type: 'arc', center: [r, g + H - r], radius: r, start_deg: 90, end_deg: 180 },
      line('body_front', [0, g + H - r], [0, g + r]),
      { id: 'body_nose_bottom', type: 'arc', center: [r, g + r], radius: r, start_deg: 180, end_deg: 270 },
    ];
    W('bluff_body_ground', geometry('bluff_body_ground', 'Ahmed-like 2D bluff body (length 4, height 1.2, nose radius 0.4) at ground clearance 0.2 in a 20 x 5 tunnel', box('', -5, 0, 15, 5), [{ curves, loop: curves.map((c) => c.id) }]));
  }
  W('lid_driven_cavity', geometry('lid_driven_cavity', 'Lid-driven cavity: unit square', box('', 0, 0, 1, 1, ['bottom', 'right', 'lid', 'left'])));
  {
    W('cavity_open_channel', geometry('cavity_open_channel', 'Open cavity under a channel: cavity 4 x 2 below a channel 12 x 1 (Rossiter-type)', lineLoop('wall', [[-4, 2], [0, 2], [0, 0], [4, 0], [4, 2], [8, 2], [8, 3], [-4, 3]])));
  }
  log(`cfd: ${written.cfd.length} written`);
}

// ---------------------------------------------------------------------------------

const FAMILY_BUILDERS = { glyphs: buildGlyphs, icons: buildIcons, coastlines: buildCoastlines, cfd: buildCfd };
for (const [fam, fn] of Object.entries(FAMILY_BUILDERS)) if (!onlyFamily || onlyFamily === fam) await fn();
const total = Object.values(written).reduce((s, l) => s + l.length, 0);
log(`total ${total}: ${Object.entries(written).map(([k, v]) => `${k} ${v.length}`).join(', ')}${dry ? ' (dry run: nothing written)' : ''}`);
