// The fuzz families (issue 8, item 1). Each generator draws a structured shape from
// the seeded Rng (shapes.mjs); makeCase adds a transform (rotation, mirror, scale,
// shift: the rotated or mirrored copy of every family), serialises it, and checks with
// the independent reader (reference.mjs) that the result is a clean valid domain,
// drawing again if not. A case is a pure function of (seed, index).

import { hashSeed, Rng } from './prng.mjs';
import { arc, bulgeArc, circle, line, polygonCurves, polyline, shapeToJson, spline, svg, transformShape } from './shapes.mjs';
import { geometryProblem } from './reference.mjs';

const DEG = Math.PI / 180;
const TAU = 2 * Math.PI;

const polar = (c, r, a) => [c[0] + r * Math.cos(a), c[1] + r * Math.sin(a)];

/** One outer polygon as a whole shape with one domain. */
function polygonShape(rng, name, pts, extra = {}) {
  const { curves, loop } = polygonCurves(rng, pts, 'b');
  return { name, curves, domains: [{ id: 'd0', loops: [loop] }], ...extra };
}

function starPoints(rng, n, rMin = 0.3, rMax = 1) {
  const angles = [];
  for (let i = 0; i < n; i++) angles.push((TAU * (i + rng.uniform(0.1, 0.9))) / n);
  return angles.map((a) => polar([0, 0], rng.uniform(rMin, rMax), a));
}

// ---------------------------------------------------------------------------------

function star(rng) {
  const n = rng.int(5, 50);
  return { shape: polygonShape(rng, `star${n}`, starPoints(rng, n)), clearance: 0.003 };
}

/** Untangle random points by 2-opt moves until the polygon is simple. */
function twoOptPolygon(rng, n) {
  const pts = [];
  for (let i = 0; i < n; i++) pts.push([rng.uniform(0, 1), rng.uniform(0, 1)]);
  const cross = (o, a, b) => (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
  const crosses = (a, b, c, d) => cross(a, b, c) * cross(a, b, d) < 0 && cross(c, d, a) * cross(c, d, b) < 0;
  for (let pass = 0; pass < 10 * n * n; pass++) {
    let fixed = false;
    outer: for (let i = 0; i < n; i++)
      for (let j = i + 2; j < n; j++) {
        if (i === 0 && j === n - 1) continue;
        if (crosses(pts[i], pts[i + 1], pts[j], pts[(j + 1) % n])) {
          const seg = pts.slice(i + 1, j + 1).reverse();
          pts.splice(i + 1, seg.length, ...seg);
          fixed = true;
          break outer;
        }
      }
    if (!fixed) return pts;
  }
  return null;
}

/** A random polyomino (cells grown by a random walk) with no pinch and no hole: its boundary. */
function polyominoPolygon(rng, cells) {
  const key = (x, y) => `${x},${y}`;
  const set = new Set([key(0, 0)]);
  const list = [[0, 0]];
  let guard = 0;
  while (list.length < cells && guard++ < 50 * cells) {
    const [x, y] = rng.pick(list);
    const [dx, dy] = rng.pick([
      [1, 0],
      [-1, 0],
      [0, 1],
      [0, -1],
    ]);
    if (!set.has(key(x + dx, y + dy))) {
      set.add(key(x + dx, y + dy));
      list.push([x + dx, y + dy]);
    }
  }
  const has = (x, y) => set.has(key(x, y));
  // Diagonal pinches make the boundary touch itself: reject.
  for (const [x, y] of list)
    for (const [dx, dy] of [
      [1, 1],
      [1, -1],
      [-1, 1],
      [-1, -1],
    ])
      if (has(x + dx, y + dy) && !has(x + dx, y) && !has(x, y + dy)) return null;
  // Directed boundary edges (cells counter-clockwise), shared ones cancel.
  const next = new Map();
  for (const [x, y] of list) {
    const c = [
      [x, y],
      [x + 1, y],
      [x + 1, y + 1],
      [x, y + 1],
    ];
    for (let k = 0; k < 4; k++) {
      const a = c[k],
        b = c[(k + 1) % 4];
      if (!(k === 0 ? has(x, y - 1) : k === 1 ? has(x + 1, y) : k === 2 ? has(x, y + 1) : has(x - 1, y))) next.set(key(...a), b);
    }
  }
  const start = next.keys().next().value;
  const loop = [];
  let cur = start;
  do {
    const [x, y] = cur.split(',').map(Number);
    loop.push([x, y]);
    cur = key(...next.get(cur));
  } while (cur !== start && loop.length <= next.size);
  if (loop.length !== next.size) return null; // a hole: more than one boundary loop
  // Drop collinear vertices.
  const out = loop.filter((p, i) => {
    const a = loop[(i + loop.length - 1) % loop.length],
      b = loop[(i + 1) % loop.length];
    return (p[0] - a[0]) * (b[1] - p[1]) - (p[1] - a[1]) * (b[0] - p[0]) !== 0;
  });
  return out.map(([x, y]) => [x + rng.uniform(-0.2, 0.2), y + rng.uniform(-0.2, 0.2)]);
}

function randomSimple(rng) {
  if (rng.chance(0.5)) {
    const n = rng.int(5, 30);
    const pts = twoOptPolygon(rng, n);
    if (pts) return { shape: polygonShape(rng, `two_opt${n}`, pts), clearance: 0.004 };
  }
  const cells = rng.int(3, 30);
  const pts = polyominoPolygon(rng, cells);
  return pts ? { shape: polygonShape(rng, `polyomino${cells}`, pts), clearance: 0.004 } : null;
}

// ---------------------------------------------------------------------------------

function holeCurves(rng, id, c, r) {
  const kind = rng.pick(['circle', 'polygon', 'star', 'spline', 'svg']);
  if (kind === 'circle') return { curves: [circle(id, c, r, rng.uniform(0, 360))], loop: [id] };
  if (kind === 'svg') {
    const a = polar(c, r, rng.uniform(0, TAU));
    const b = [2 * c[0] - a[0], 2 * c[1] - a[1]];
    const sweep = rng.chance(0.5);
    return {
      curves: [svg(id, [{ c: 'M', p: a }, { c: 'A', r, large: false, sweep, p: b }, { c: 'A', r, large: false, sweep, p: a }, { c: 'Z' }])],
      loop: [id],
    };
  }
  if (kind === 'spline') {
    const n = rng.int(4, 9);
    const pts = [];
    for (let i = 0; i < n; i++) pts.push(polar(c, r * rng.uniform(0.75, 1), (TAU * i) / n));
    return { curves: [spline(id, [...pts, pts[0]])], loop: [id] };
  }
  const n = kind === 'polygon' ? rng.int(3, 8) : rng.int(5, 10);
  const a0 = rng.uniform(0, TAU);
  const pts = [];
  for (let i = 0; i < n; i++) pts.push(polar(c, kind === 'polygon' ? r : r * rng.uniform(0.4, 1), a0 + (TAU * i) / n));
  return polygonCurves(rng, pts, `${id}_`);
}

function distToPolygon(p, poly) {
  let best = Infinity;
  for (let i = 0; i < poly.length; i++) {
    const a = poly[i],
      b = poly[(i + 1) % poly.length];
    const vx = b[0] - a[0],
      vy = b[1] - a[1];
    const t = Math.max(0, Math.min(1, ((p[0] - a[0]) * vx + (p[1] - a[1]) * vy) / (vx * vx + vy * vy)));
    best = Math.min(best, Math.hypot(p[0] - a[0] - t * vx, p[1] - a[1] - t * vy));
  }
  return best;
}

function inside(p, poly) {
  let r = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const a = poly[i],
      b = poly[j];
    if (a[1] > p[1] !== b[1] > p[1] && p[0] < ((b[0] - a[0]) * (p[1] - a[1])) / (b[1] - a[1]) + a[0]) r = !r;
  }
  return r;
}

function withHoles(rng) {
  const kind = rng.pick(['rect', 'star', 'ellipse', 'circle']);
  let outerPts;
  let outer;
  if (kind === 'circle') {
    outer = { curves: [circle('b0', [0, 0], 1, rng.uniform(0, 360))], loop: ['b0'] };
    outerPts = Array.from({ length: 90 }, (_, i) => polar([0, 0], 1, (TAU * i) / 90));
  } else {
    if (kind === 'rect') {
      const w = rng.uniform(1, 3);
      outerPts = [
        [0, 0],
        [w, 0],
        [w, 1],
        [0, 1],
      ];
    } else if (kind === 'star') outerPts = starPoints(rng, rng.int(5, 12), 0.7, 1);
    else {
      const n = rng.int(12, 32);
      const ax = rng.uniform(1, 2);
      outerPts = Array.from({ length: n }, (_, i) => [ax * Math.cos((TAU * i) / n), Math.sin((TAU * i) / n)]);
    }
    outer = polygonCurves(rng, outerPts, 'b');
  }
  const xs = outerPts.map((p) => p[0]),
    ys = outerPts.map((p) => p[1]);
  const lo = [Math.min(...xs), Math.min(...ys)],
    hi = [Math.max(...xs), Math.max(...ys)];
  const size = Math.min(hi[0] - lo[0], hi[1] - lo[1]);
  const clear = 0.03 * size;
  const holes = [];
  const count = rng.int(1, 5);
  for (let tries = 0; holes.length < count && tries < 200; tries++) {
    const r = size * rng.uniform(0.04, count === 1 ? 0.3 : 0.15);
    const c = [rng.uniform(lo[0], hi[0]), rng.uniform(lo[1], hi[1])];
    if (!inside(c, outerPts) || distToPolygon(c, outerPts) < r + clear) continue;
    if (holes.some((h) => Math.hypot(h.c[0] - c[0], h.c[1] - c[1]) < h.r + r + clear)) continue;
    holes.push({ c, r });
  }
  const hs = holes.map((h, i) => holeCurves(rng, `h${i}`, h.c, h.r));
  return {
    shape: {
      name: `${kind}_with_${hs.length}_holes`,
      curves: [...outer.curves, ...hs.flatMap((h) => h.curves)],
      domains: [{ id: 'plate', loops: [outer.loop, ...hs.map((h) => h.loop)] }],
    },
    clearance: 0.005,
  };
}

// ---------------------------------------------------------------------------------

function arcsSplines(rng) {
  const curves = [];
  const loop = [];
  if (rng.chance(0.15)) {
    const n = rng.int(5, 12);
    const pts = starPoints(rng, n, 0.6, 1);
    curves.push(spline('s0', [...pts, pts[0]]));
    loop.push('s0');
  } else {
    const n = rng.int(3, 8);
    const pts = starPoints(rng, n, 0.6, 1);
    for (let i = 0; i < n; i++) {
      const a = pts[i],
        b = pts[(i + 1) % n];
      const id = `e${i}`;
      const len = Math.hypot(b[0] - a[0], b[1] - a[1]);
      const nrm = [-(b[1] - a[1]) / len, (b[0] - a[0]) / len];
      const at = (t, off) => [a[0] + t * (b[0] - a[0]) + off * nrm[0], a[1] + t * (b[1] - a[1]) + off * nrm[1]];
      const kind = rng.pick(['line', 'arc', 'arc', 'spline', 'spline', 'svgC', 'svgQ', 'svgA']);
      const bulge = len * rng.uniform(0.05, 0.3) * (rng.chance(0.7) ? -1 : 1); // mostly outward (right of a CCW loop)
      if (kind === 'line') curves.push(line(id, a, b));
      else if (kind === 'arc') curves.push(bulgeArc(id, a, b, bulge));
      else if (kind === 'spline') {
        const m = rng.int(1, 3);
        const inner = Array.from({ length: m }, (_, k) => at((k + 1) / (m + 1), len * rng.uniform(-0.15, 0.15)));
        curves.push(spline(id, [a, ...inner, b]));
      } else if (kind === 'svgC') {
        curves.push(
          svg(id, [
            { c: 'M', p: a },
            { c: 'C', p1: at(0.33, bulge), p2: at(0.66, rng.uniform(-0.2, 0.2) * len), p: b },
          ]),
        );
      } else if (kind === 'svgQ') {
        curves.push(
          svg(id, [
            { c: 'M', p: a },
            { c: 'Q', p1: at(0.5, bulge), p: b },
          ]),
        );
      } else {
        const s = Math.abs(bulge);
        const R = (len * len) / 4 / (2 * s) + s / 2;
        // SVG sweep=1 turns with increasing angle (counter-clockwise in y-up): bulges right of a -> b.
        curves.push(
          svg(id, [
            { c: 'M', p: a },
            { c: 'A', r: R, large: false, sweep: bulge < 0, p: b },
          ]),
        );
      }
      loop.push(id);
    }
  }
  const loops = [loop];
  if (rng.chance(0.3)) {
    const h = holeCurves(rng, 'hole', [rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1)], rng.uniform(0.1, 0.25));
    curves.push(...h.curves);
    loops.push(h.loop);
  }
  return { shape: { name: 'arcs_splines', curves, domains: [{ id: 'd0', loops }] }, clearance: 0.004 };
}

// ---------------------------------------------------------------------------------

function multiDomain(rng) {
  const W = rng.uniform(1, 3);
  const island = rng.chance(0.3);
  const k = rng.int(2, island ? 3 : 4); // strips
  const spacing = W / k;
  const curves = [];
  const cuts = [];
  const bottomX = [0],
    topX = [0];
  for (let i = 1; i < k; i++) {
    const xb = spacing * (i + rng.uniform(-0.25, 0.25));
    const xt = spacing * (i + rng.uniform(-0.25, 0.25));
    bottomX.push(xb);
    topX.push(xt);
    const m = rng.int(0, 4);
    const inner = Array.from({ length: m }, (_, j) => {
      const t = (j + 1) / (m + 1);
      return [xb + t * (xt - xb) + spacing * rng.uniform(-0.2, 0.2), t];
    });
    const pts = [[xb, 0], ...inner, [xt, 1]];
    const id = `cut${i}`;
    const kind = m === 0 ? 'line' : rng.pick(['polyline', 'polyline', 'spline']);
    curves.push(kind === 'line' ? line(id, pts[0], pts[1]) : kind === 'spline' ? spline(id, pts) : polyline(id, pts));
    cuts.push(id);
  }
  bottomX.push(W);
  topX.push(W);
  const arcTop = rng.chance(0.3);
  for (let i = 0; i < k; i++) {
    curves.push(line(`bot${i}`, [bottomX[i], 0], [bottomX[i + 1], 0]));
    const a = [topX[i + 1], 1],
      b = [topX[i], 1];
    curves.push(arcTop ? bulgeArc(`top${i}`, a, b, -(topX[i + 1] - topX[i]) * rng.uniform(0.05, 0.2)) : line(`top${i}`, a, b));
  }
  curves.push(line('left', [0, 1], [0, 0]), line('right', [W, 0], [W, 1]));
  const domains = [];
  for (let i = 0; i < k; i++) {
    domains.push({ id: `strip${i}`, loops: [[`bot${i}`, i + 1 < k ? cuts[i] : 'right', `top${i}`, i > 0 ? cuts[i - 1] : 'left']] });
  }
  if (island) {
    const s = rng.int(0, k - 1);
    const cx = (bottomX[s] + bottomX[s + 1] + topX[s] + topX[s + 1]) / 4;
    const h = holeCurves(rng, 'isl', [cx, 0.5], Math.min(0.2, spacing * 0.2));
    curves.push(...h.curves);
    domains[s].loops.push(h.loop);
    domains.push({ id: 'island', loops: [h.loop] });
  }
  return { shape: { name: `${domains.length}_domains`, curves, domains }, clearance: 0.004 };
}

// ---------------------------------------------------------------------------------

function thin(rng) {
  const h = 1;
  const w = h * rng.uniform(0.25, 1);
  const kind = rng.pick(['strip', 'channel', 'slot', 'layer']);
  const options = { size: h };
  if (kind === 'strip') {
    const L = h * rng.uniform(5, 30);
    return {
      shape: polygonShape(
        rng,
        `thin_strip_w${w.toFixed(2)}`,
        [
          [0, 0],
          [L, 0],
          [L, w],
          [0, w],
        ],
        { options },
      ),
      clearance: 0.2 * w,
    };
  }
  if (kind === 'channel') {
    const a = h * rng.uniform(4, 15),
      b = h * rng.uniform(4, 15);
    const pts = [
      [0, 0],
      [a, 0],
      [a, b],
      [a - w, b],
      [a - w, w],
      [0, w],
    ];
    return { shape: polygonShape(rng, `thin_channel_w${w.toFixed(2)}`, pts, { options }), clearance: 0.2 * w };
  }
  if (kind === 'slot') {
    const S = h * rng.uniform(6, 20);
    const r = h * rng.uniform(1, 4);
    const outer = polygonCurves(
      rng,
      [
        [0, 0],
        [S, 0],
        [S, S],
        [0, S],
      ],
      'b',
    );
    const hole = rng.chance(0.5)
      ? { curves: [circle('hole', [S - w - r, S / 2], r)], loop: ['hole'] }
      : polygonCurves(
          rng,
          [
            [S - w - 2 * r, S / 2 - r],
            [S - w, S / 2 - r],
            [S - w, S / 2 + r],
            [S - w - 2 * r, S / 2 + r],
          ],
          'hole',
        );
    return {
      shape: {
        name: `thin_slot_w${w.toFixed(2)}`,
        curves: [...outer.curves, ...hole.curves],
        domains: [{ id: 'plate', loops: [outer.loop, hole.loop] }],
        options,
      },
      clearance: 0.2 * w,
    };
  }
  // layer: a thin domain along the bottom of a thicker one, sharing an interface.
  const L = h * rng.uniform(5, 20),
    H = h * rng.uniform(3, 10);
  const curves = [
    line('bot', [0, 0], [L, 0]),
    line('r1', [L, 0], [L, w]),
    line('iface', [L, w], [0, w]),
    line('l1', [0, w], [0, 0]),
    line('r2', [L, w], [L, H]),
    line('top', [L, H], [0, H]),
    line('l2', [0, H], [0, w]),
  ];
  return {
    shape: {
      name: `thin_layer_w${w.toFixed(2)}`,
      curves,
      domains: [
        { id: 'layer', loops: [['bot', 'r1', 'iface', 'l1']] },
        { id: 'bulk', loops: [['iface', 'r2', 'top', 'l2']] },
      ],
      options,
    },
    clearance: 0.2 * w,
  };
}

// ---------------------------------------------------------------------------------

/** Offset d of the bend vertex so that (0,0) -> (a, -d) -> (1,0) turns by `turn` radians. */
function bendOffset(a, turn) {
  let lo = 0,
    hi = 10;
  for (let i = 0; i < 100; i++) {
    const d = (lo + hi) / 2;
    if (Math.atan(d / a) + Math.atan(d / (1 - a)) < turn) lo = d;
    else hi = d;
  }
  return (lo + hi) / 2;
}

function corners(rng) {
  const kind = rng.pick(['spike', 'wedge', 'flat', 'flat-reflex', 'notch']);
  if (kind === 'spike' || kind === 'wedge') {
    const alpha = rng.uniform(1, 5) * DEG;
    const L = rng.uniform(0.5, 2);
    if (kind === 'wedge') {
      const a = [L * Math.cos(alpha / 2), -L * Math.sin(alpha / 2)],
        b = [a[0], -a[1]];
      const curves = [line('s1', [0, 0], a), arc('rim', [0, 0], L, -alpha / 2 / DEG + 360, alpha / 2 / DEG + 360), line('s2', b, [0, 0])];
      if (rng.chance(0.5)) curves[1] = line('rim', a, b);
      return {
        shape: { name: `wedge_${(alpha / DEG).toFixed(2)}deg`, curves, domains: [{ id: 'd0', loops: [['s1', 'rim', 's2']] }] },
        clearance: 0.001,
        angle: alpha / DEG,
      };
    }
    const d = L * Math.tan(alpha / 2);
    const pts = [
      [0, 0],
      [1, 0],
      [1, 0.5 - d],
      [1 + L, 0.5],
      [1, 0.5 + d],
      [1, 1],
      [0, 1],
    ];
    return { shape: polygonShape(rng, `spike_${(alpha / DEG).toFixed(2)}deg`, pts), clearance: 0.001, angle: alpha / DEG };
  }
  if (kind === 'flat' || kind === 'flat-reflex') {
    const interior = rng.uniform(175, 179);
    const a = rng.uniform(0.3, 0.7);
    const d = bendOffset(a, (180 - interior) * DEG) * (kind === 'flat' ? 1 : -1);
    const pts = [
      [0, 0],
      [a, -d],
      [1, 0],
      [1, 1],
      [0, 1],
    ];
    const angle = kind === 'flat' ? interior : 360 - interior;
    return { shape: polygonShape(rng, `bend_${angle.toFixed(2)}deg`, pts), clearance: 0.002, angle };
  }
  const beta = rng.uniform(1, 5) * DEG;
  const c = rng.uniform(0.3, 0.7),
    D = rng.uniform(0.3, 0.8);
  const e = D * Math.tan(beta / 2);
  const pts = [
    [0, 0],
    [1, 0],
    [1, 1],
    [c + e, 1],
    [c, 1 - D],
    [c - e, 1],
    [0, 1],
  ];
  return { shape: polygonShape(rng, `notch_${(360 - beta / DEG).toFixed(2)}deg`, pts), clearance: 0.0005, angle: 360 - beta / DEG };
}

// ---------------------------------------------------------------------------------

function shortEdges(rng) {
  const n = rng.int(5, 20);
  let pts = starPoints(rng, n, 0.5, 1);
  const eps = 2 * 1e-3 * rng.uniform(0.8, 1.2); // the diagonal is about 2
  const count = rng.int(1, 3);
  const picked = new Set();
  while (picked.size < count) picked.add(rng.int(0, n - 1));
  const out = [];
  const kind = rng.pick(['chamfer', 'step', 'split']);
  pts.forEach((v, i) => {
    if (!picked.has(i)) return out.push(v);
    const a = pts[(i + n - 1) % n],
      b = pts[(i + 1) % n];
    const ua = [(a[0] - v[0]) / Math.hypot(a[0] - v[0], a[1] - v[1]), (a[1] - v[1]) / Math.hypot(a[0] - v[0], a[1] - v[1])];
    const ub = [(b[0] - v[0]) / Math.hypot(b[0] - v[0], b[1] - v[1]), (b[1] - v[1]) / Math.hypot(b[0] - v[0], b[1] - v[1])];
    if (kind === 'chamfer') {
      const half = Math.max(Math.sin(Math.acos(Math.max(-1, Math.min(1, ua[0] * ub[0] + ua[1] * ub[1]))) / 2), 0.05);
      const t = eps / (2 * half);
      out.push([v[0] + t * ua[0], v[1] + t * ua[1]], [v[0] + t * ub[0], v[1] + t * ub[1]]);
    } else if (kind === 'step') {
      // v, then a tiny step sideways (outwards) before going on to b.
      out.push(v, [v[0] + eps * ub[0] - eps * ub[1], v[1] + eps * ub[1] + eps * ub[0]]);
    } else out.push(v, [v[0] + eps * ub[0], v[1] + eps * ub[1]]); // collinear split
  });
  pts = out;
  return { shape: polygonShape(rng, `short_edges_${kind}`, pts), clearance: 0.2 * eps };
}

// ---------------------------------------------------------------------------------

export const BASE_FAMILIES = {
  star,
  random_simple: randomSimple,
  holes: withHoles,
  arcs_splines: arcsSplines,
  multi_domain: multiDomain,
  thin,
  corners,
  short_edges: shortEdges,
};
export const FAMILIES = [...Object.keys(BASE_FAMILIES), 'scale'];

const TRANSFORMS = ['identity', 'rotated', 'mirrored', 'rotated+mirrored'];

/** Case `index` of run `seed`: { id, family, base, transform, geometry, options, seed, index }. */
export function makeCase(seed, index, familyFilter) {
  const families = familyFilter && familyFilter.length > 0 ? familyFilter : FAMILIES;
  const family = families[index % families.length];
  const rng = new Rng(hashSeed(seed, index));
  for (let attempt = 0; attempt < 50; attempt++) {
    const base = family === 'scale' ? rng.pick(Object.keys(BASE_FAMILIES)) : family;
    const made = BASE_FAMILIES[base](rng);
    if (!made) continue;
    const variant = rng.pick(TRANSFORMS);
    const rot = variant.includes('rotated') ? rng.uniform(0, 360) : 0;
    const mirror = variant.includes('mirrored');
    const scale = family === 'scale' ? rng.pick([1e-6, 1e6]) * rng.uniform(0.5, 2) : Math.exp(rng.uniform(Math.log(0.2), Math.log(5)));
    const offset = [scale * rng.uniform(-3, 3), scale * rng.uniform(-3, 3)];
    const shape = transformShape(made.shape, { rot, mirror, scale, offset });
    const geometry = shapeToJson(rng, shape);
    const xs = geometry.curves.flatMap((c) => (c.points ?? []).map((p) => p[0]));
    const diag = made.clearance * scale * 2; // families are drawn at a diagonal of about 2 (thin: of h = 1)
    const clearance = base === 'thin' ? made.clearance * scale : diag;
    void xs;
    const problem = geometryProblem(geometry, clearance);
    if (problem) continue;
    const scaleName = family === 'scale' ? (scale < 1 ? ':1e-6' : ':1e6') : '';
    return {
      id: `${family}-s${seed}-i${index}`,
      family,
      base,
      variant: `${variant}${scaleName}`,
      seed,
      index,
      attempt,
      geometry: {
        ...geometry,
        name: `fuzz ${family}${family === 'scale' ? `(${base})` : ''} ${made.shape.name} ${variant}${scaleName} seed ${seed} case ${index}`,
      },
      options: shape.options ?? {},
    };
  }
  return {
    id: `${family}-s${seed}-i${index}`,
    family,
    base: family,
    variant: 'none',
    seed,
    index,
    geometry: null,
    options: {},
    generatorFailed: true,
  };
}
