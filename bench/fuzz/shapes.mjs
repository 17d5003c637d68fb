// The generators' structured geometry: curves as plain records (line, polyline,
// spline, arc, svg segments), whole-case transforms (rotate, mirror, scale, shift)
// applied to the structure, and serialisation to the geometry JSON of CONTRACT.md
// section 1 with random but seeded choices of representation.

const DEG = Math.PI / 180;

// ---------------------------------------------------------------------------------
// Building blocks

/** Structured curve records. Angles in degrees; arcs are counter-clockwise start -> end. */
export const line = (id, a, b) => ({ id, kind: 'line', points: [a, b] });
export const polyline = (id, points) => ({ id, kind: 'polyline', points });
export const spline = (id, points) => ({ id, kind: 'spline', points });
export const arc = (id, center, radius, start, end) => ({ id, kind: 'arc', center, radius, start, end });
export const circle = (id, center, radius, start = 0) => arc(id, center, radius, start, start + 360);
/** segs: {c:'M'|'L', p} | {c:'C', p1, p2, p} | {c:'Q', p1, p} | {c:'A', r, large, sweep, p} | {c:'Z'} */
export const svg = (id, segs) => ({ id, kind: 'svg', segs });

/** The arc from a to b bulging by `sagitta` to the left of a -> b (negative: right). */
export function bulgeArc(id, a, b, sagitta) {
  const c = Math.hypot(b[0] - a[0], b[1] - a[1]);
  const s = Math.abs(sagitta);
  const R = (c * c) / 4 / (2 * s) + s / 2;
  const m = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
  const n = [-(b[1] - a[1]) / c, (b[0] - a[0]) / c];
  const k = sagitta - Math.sign(sagitta) * R;
  const center = [m[0] + k * n[0], m[1] + k * n[1]];
  const ang = (p) => Math.atan2(p[1] - center[1], p[0] - center[0]) / DEG;
  // Bulging left of a -> b runs clockwise from a to b, so counter-clockwise from b to a.
  let [from, to] = sagitta > 0 ? [ang(b), ang(a)] : [ang(a), ang(b)];
  from = ((from % 360) + 360) % 360;
  to = ((to % 360) + 360) % 360;
  if (to <= from) to += 360;
  return arc(id, center, R, from, to);
}

// ---------------------------------------------------------------------------------
// Transforms: p -> offset + scale * R(rot) * (mirror ? diag(-1, 1) : I) * p

export function transformShape(shape, t) {
  const cs = Math.cos(t.rot * DEG);
  const sn = Math.sin(t.rot * DEG);
  const P = ([x, y]) => {
    const mx = t.mirror ? -x : x;
    return [t.offset[0] + t.scale * (cs * mx - sn * y), t.offset[1] + t.scale * (sn * mx + cs * y)];
  };
  const angle = (a) => (t.mirror ? 180 - a : a) + t.rot;
  const curves = shape.curves.map((c) => {
    switch (c.kind) {
      case 'line':
      case 'polyline':
      case 'spline':
        return { ...c, points: c.points.map(P) };
      case 'arc': {
        const [s, e] = t.mirror ? [angle(c.end), angle(c.start)] : [angle(c.start), angle(c.end)];
        const s0 = ((s % 360) + 360) % 360;
        return { ...c, center: P(c.center), radius: c.radius * t.scale, start: s0, end: s0 + (e - s) };
      }
      case 'svg':
        return {
          ...c,
          segs: c.segs.map((g) => {
            const out = { ...g };
            for (const k of ['p', 'p1', 'p2']) if (g[k]) out[k] = P(g[k]);
            if (g.c === 'A') {
              out.r = g.r * t.scale;
              if (t.mirror) out.sweep = !g.sweep;
            }
            return out;
          }),
        };
      default:
        throw new Error(`unknown curve kind ${c.kind}`);
    }
  });
  const options = {};
  for (const [k, v] of Object.entries(shape.options ?? {})) options[k] = v * t.scale;
  return { ...shape, curves, options };
}

// ---------------------------------------------------------------------------------
// Polygons as curves, in one of several representations

/**
 * The closed polygon `pts` (any orientation) as curves with ids prefix0..; returns
 * { curves, loop } where loop lists the ids in boundary order.
 * Representations: every edge a line; one closed polyline; 2-4 polyline chunks;
 * one closed svg path.
 */
export function polygonCurves(rng, pts, prefix, style = rng.pick(['lines', 'lines', 'polyline', 'chunks', 'svg'])) {
  const n = pts.length;
  if (style === 'polyline' || (style === 'chunks' && n < 6)) {
    const c = polyline(`${prefix}0`, [...pts, pts[0]]);
    return { curves: [c], loop: [c.id] };
  }
  if (style === 'svg') {
    const segs = [{ c: 'M', p: pts[0] }, ...pts.slice(1).map((p) => ({ c: 'L', p })), { c: 'Z' }];
    const c = svg(`${prefix}0`, segs);
    return { curves: [c], loop: [c.id] };
  }
  if (style === 'chunks') {
    const k = rng.int(2, Math.min(4, Math.floor(n / 2)));
    const cuts = new Set([0]);
    while (cuts.size < k) cuts.add(rng.int(1, n - 1));
    const sorted = [...cuts].sort((a, b) => a - b);
    const curves = sorted.map((from, i) => {
      const to = i + 1 < sorted.length ? sorted[i + 1] : n;
      const p = [];
      for (let j = from; j <= to; j++) p.push(pts[j % n]);
      return p.length === 2 ? line(`${prefix}${i}`, p[0], p[1]) : polyline(`${prefix}${i}`, p);
    });
    return { curves, loop: curves.map((c) => c.id) };
  }
  const curves = pts.map((p, i) => line(`${prefix}${i}`, p, pts[(i + 1) % n]));
  return { curves, loop: curves.map((c) => c.id) };
}

// ---------------------------------------------------------------------------------
// Serialisation

const fmtNum = (x) => (Object.is(x, -0) ? 0 : x);

function svgPath(rng, segs) {
  let cur = [0, 0];
  const parts = [];
  const relative = rng.chance(0.5);
  const xy = (p) => {
    const q = relative && parts.length > 0 ? [p[0] - cur[0], p[1] - cur[1]] : p;
    return `${fmtNum(q[0])} ${fmtNum(q[1])}`;
  };
  for (const g of segs) {
    const c = relative && parts.length > 0 ? g.c.toLowerCase() : g.c;
    if (g.c === 'Z') parts.push(rng.chance(0.5) ? 'Z' : 'z');
    else if (g.c === 'M' || g.c === 'L') parts.push(`${c} ${xy(g.p)}`);
    else if (g.c === 'C') parts.push(`${c} ${xy(g.p1)} ${xy(g.p2)} ${xy(g.p)}`);
    else if (g.c === 'Q') parts.push(`${c} ${xy(g.p1)} ${xy(g.p)}`);
    else if (g.c === 'A') parts.push(`${c} ${g.r} ${g.r} 0 ${g.large ? 1 : 0} ${g.sweep ? 1 : 0} ${xy(g.p)}`);
    if (g.p) cur = g.p;
  }
  return parts.join(' ');
}

function curveJson(rng, c) {
  switch (c.kind) {
    case 'line':
    case 'polyline':
    case 'spline': {
      // Any curve may run either way in a loop: reverse some.
      const pts = rng.chance(0.3) ? [...c.points].reverse() : c.points;
      return { id: c.id, type: c.kind, points: pts.map((p) => p.map(fmtNum)) };
    }
    case 'arc':
      return { id: c.id, type: 'arc', center: c.center.map(fmtNum), radius: c.radius, start_deg: c.start, end_deg: c.end };
    case 'svg':
      return { id: c.id, type: 'svg', d: svgPath(rng, c.segs) };
    default:
      throw new Error(`unknown curve kind ${c.kind}`);
  }
}

/**
 * Geometry JSON of a structured shape: curves in shuffled order, each loop started at
 * a random curve and run in a random direction.
 */
export function shapeToJson(rng, shape) {
  const curves = rng.shuffle(shape.curves.map((c) => curveJson(rng, c)));
  const domains = shape.domains.map((d) => ({
    id: d.id,
    loops: d.loops.map((ids) => {
      const k = rng.int(0, ids.length - 1);
      const rotated = [...ids.slice(k), ...ids.slice(0, k)];
      return rng.chance(0.5) ? rotated.reverse() : rotated;
    }),
  }));
  return { name: shape.name, curves, domains };
}
