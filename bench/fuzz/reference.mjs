// An independent reading of a geometry JSON (CONTRACT.md section 1), written for the
// fuzz harness only: every curve densely sampled by its own code (lines, polylines,
// centripetal Catmull-Rom splines, arcs, SVG paths), loops chained end to end, and
// from that the reference figures the classifier compares the mesher's output with:
// area per domain, boundary length, local curvature radii, boundary segments.
// It shares no code with web/lib, so a bug there cannot hide itself here.

const DEG = Math.PI / 180;
const SPLINE_SAMPLES = 256; // per spline segment
// Angular step of arc sampling: its chords are within r (1 - cos(step / 2)) = 1e-7 r of
// the arc. At 0.25 degrees a 1.32-radius svg arc's reference chords were 3.2e-6 off it,
// more than the on-curve tolerance of a run at h = 2.2e-3 (fuzz arcs_splines-s2-i8832:
// vertices exactly on the arc called "off the input curves").
const ARC_STEP = 0.05 * DEG;
// The generator's clearance test (geometryProblem) needs no such accuracy, and at 0.05
// degrees its sweep over every pair of close chords made generating 10,000 cases take
// longer than meshing them (the main process alone, about 0.4 s a case).
const GENERATOR_ARC_STEP = 0.25 * DEG;

const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);

// ---------------------------------------------------------------------------------
// Curves

function catmullRom(p0, p1, p2, p3, t) {
  // Barry-Goldman pyramid, centripetal knots (alpha = 1/2).
  const k = (a, b) => Math.max(Math.sqrt(dist(a, b)), 1e-300);
  const t0 = 0;
  const t1 = t0 + k(p0, p1);
  const t2 = t1 + k(p1, p2);
  const t3 = t2 + k(p2, p3);
  const u = t1 + (t2 - t1) * t;
  const lerp = (a, b, ta, tb) => [
    ((tb - u) / (tb - ta)) * a[0] + ((u - ta) / (tb - ta)) * b[0],
    ((tb - u) / (tb - ta)) * a[1] + ((u - ta) / (tb - ta)) * b[1],
  ];
  const a1 = lerp(p0, p1, t0, t1);
  const a2 = lerp(p1, p2, t1, t2);
  const a3 = lerp(p2, p3, t2, t3);
  const b1 = lerp(a1, a2, t0, t2);
  const b2 = lerp(a2, a3, t1, t3);
  return lerp(b1, b2, t1, t2);
}

function sampleSpline(points, tol) {
  const closed = dist(points[0], points[points.length - 1]) <= tol;
  const pts = points;
  const n = pts.length;
  const at = (i) => {
    if (closed) {
      const m = n - 1;
      return pts[((i % m) + m) % m];
    }
    if (i < 0) return [2 * pts[0][0] - pts[1][0], 2 * pts[0][1] - pts[1][1]];
    if (i >= n) return [2 * pts[n - 1][0] - pts[n - 2][0], 2 * pts[n - 1][1] - pts[n - 2][1]];
    return pts[i];
  };
  const out = [pts[0]];
  for (let i = 0; i + 1 < n; i++) {
    for (let s = 1; s < SPLINE_SAMPLES; s++) out.push(catmullRom(at(i - 1), at(i), at(i + 1), at(i + 2), s / SPLINE_SAMPLES));
    out.push(closed && i + 2 === n ? pts[0] : pts[i + 1]);
  }
  return { points: out, closed };
}

function sampleArc(center, radius, startDeg, endDeg, arcStep) {
  const sweep = (endDeg - startDeg) * DEG;
  const n = Math.max(8, Math.ceil(Math.abs(sweep) / arcStep));
  const out = [];
  for (let i = 0; i <= n; i++) {
    const a = startDeg * DEG + (sweep * i) / n;
    out.push([center[0] + radius * Math.cos(a), center[1] + radius * Math.sin(a)]);
  }
  const closed = Math.abs(Math.abs(endDeg - startDeg) - 360) < 1e-9;
  if (closed) out[out.length - 1] = out[0];
  return { points: out, closed };
}

/** SVG path (M L H V C Q A Z, absolute and relative) to dense points. Single subpath. */
function sampleSvg(d, arcStep = ARC_STEP) {
  const tokens = d.match(/[MLHVCQAZmlhvcqaz]|[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?/g) ?? [];
  let i = 0;
  let cmd = '';
  let cur = [0, 0];
  let start = [0, 0];
  const out = [];
  const num = () => Number(tokens[i++]);
  let closed = false;
  while (i < tokens.length) {
    if (/^[A-Za-z]$/.test(tokens[i])) cmd = tokens[i++];
    const rel = cmd === cmd.toLowerCase();
    const C = cmd.toUpperCase();
    const pt = () => {
      const x = num();
      const y = num();
      return rel ? [cur[0] + x, cur[1] + y] : [x, y];
    };
    if (C === 'Z') {
      if (dist(cur, start) > 0) out.push(start);
      cur = start;
      closed = true;
      cmd = '';
      continue;
    }
    if (C === 'M') {
      cur = pt();
      start = cur;
      out.push(cur);
      cmd = rel ? 'l' : 'L';
    } else if (C === 'L') {
      cur = pt();
      out.push(cur);
    } else if (C === 'H') {
      const x = num();
      cur = [rel ? cur[0] + x : x, cur[1]];
      out.push(cur);
    } else if (C === 'V') {
      const y = num();
      cur = [cur[0], rel ? cur[1] + y : y];
      out.push(cur);
    } else if (C === 'C' || C === 'Q') {
      const p0 = cur;
      const c1 = pt();
      const c2 = C === 'C' ? pt() : null;
      const p3 = pt();
      // Samples enough that the chords stay within 1e-7 of the curve's size of it, as
      // the arcs' do: a chord of parameter step 1/n is off by at most |B''| / (8 n^2),
      // |B''| <= 6 (C) or 2 (Q) times the largest second difference of the control
      // points. 256 fixed samples left a 6-unit cubic's chords 3e-5 off it, more than
      // the on-curve tolerance at h = 0.023 (fuzz arcs_splines-s7-i3864: vertices on
      // the curve called "off the input curves").
      const ctrl = C === 'C' ? [p0, c1, c2, p3] : [p0, c1, p3];
      let second = 0,
        size = 0;
      for (let i = 0; i + 2 < ctrl.length; i++)
        second = Math.max(
          second,
          Math.hypot(ctrl[i + 2][0] - 2 * ctrl[i + 1][0] + ctrl[i][0], ctrl[i + 2][1] - 2 * ctrl[i + 1][1] + ctrl[i][1]),
        );
      for (let i = 0; i + 1 < ctrl.length; i++) size += dist(ctrl[i], ctrl[i + 1]);
      const bound = (C === 'C' ? 6 : 2) * second;
      // The generator's coarser arc step (GENERATOR_ARC_STEP) asks for as much less here.
      const relative = 1e-7 * (arcStep / ARC_STEP) ** 2;
      const samples = Math.min(1 << 16, Math.max(256, Math.ceil(Math.sqrt(bound / (8 * relative * Math.max(size, 1e-300))))));
      for (let s = 1; s <= samples; s++) {
        const t = s / samples;
        const u = 1 - t;
        out.push(
          C === 'C'
            ? [0, 1].map((k) => u * u * u * p0[k] + 3 * u * u * t * c1[k] + 3 * u * t * t * c2[k] + t * t * t * p3[k])
            : [0, 1].map((k) => u * u * p0[k] + 2 * u * t * c1[k] + t * t * p3[k]),
        );
      }
      out[out.length - 1] = p3;
      cur = p3;
    } else if (C === 'A') {
      let rx = Math.abs(num());
      num(); // ry (circles only here)
      num(); // rotation
      const large = num() !== 0;
      const sweep = num() !== 0;
      const p1 = pt();
      const p0 = cur;
      const chord = dist(p0, p1);
      rx = Math.max(rx, chord / 2);
      const h = Math.sqrt(Math.max(rx * rx - (chord * chord) / 4, 0));
      const m = [(p0[0] + p1[0]) / 2, (p0[1] + p1[1]) / 2];
      const nx = -(p1[1] - p0[1]) / chord;
      const ny = (p1[0] - p0[0]) / chord;
      const sgn = large === sweep ? -1 : 1; // SVG F.6.5 (y axis as given, sweep = positive angle)
      const c = [m[0] + sgn * h * nx, m[1] + sgn * h * ny];
      const a0 = Math.atan2(p0[1] - c[1], p0[0] - c[0]);
      let da = Math.atan2(p1[1] - c[1], p1[0] - c[0]) - a0;
      if (sweep && da < 0) da += 2 * Math.PI;
      if (!sweep && da > 0) da -= 2 * Math.PI;
      const n = Math.max(8, Math.ceil(Math.abs(da) / arcStep));
      for (let s = 1; s <= n; s++) {
        const a = a0 + (da * s) / n;
        out.push([c[0] + rx * Math.cos(a), c[1] + rx * Math.sin(a)]);
      }
      out[out.length - 1] = p1;
      cur = p1;
    } else throw new Error(`reference: svg command ${cmd} not supported`);
  }
  return { points: out, closed: closed || dist(out[0], out[out.length - 1]) === 0 };
}

/** Dense points of one curve of the JSON. */
export function sampleCurve(c, tol, arcStep = ARC_STEP) {
  switch (c.type) {
    case 'line':
    case 'polyline':
      return { points: c.points, closed: dist(c.points[0], c.points[c.points.length - 1]) <= tol, curved: false };
    case 'spline':
      return { ...sampleSpline(c.points, tol), curved: true };
    case 'arc':
      return { ...sampleArc(c.center, c.radius, c.start_deg ?? 0, c.end_deg ?? 360, arcStep), curved: true };
    case 'svg': {
      const r = sampleSvg(c.d, arcStep);
      return { ...r, curved: /[CQAcqa]/.test(c.d) };
    }
    default:
      throw new Error(`reference: curve type ${c.type} not supported`);
  }
}

// ---------------------------------------------------------------------------------
// Loops and figures

export function signedArea(poly) {
  let a = 0;
  for (let i = 0, n = poly.length; i < n; i++) {
    const p = poly[i];
    const q = poly[(i + 1) % n];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return a / 2;
}

function polylineLength(pts) {
  let s = 0;
  for (let i = 0; i + 1 < pts.length; i++) s += dist(pts[i], pts[i + 1]);
  return s;
}

/**
 * Sum over the curve's chords of the area a background chord of length <= 2h can cut
 * off, bounded by the 20 degree turn limit: integral of min(0.0152 R, (2h)^2 / (8R)).
 * Uses the local radius of the dense sampling.
 */
export function chordAreaBound(pts, h, maxTurnRad) {
  let bound = 0;
  const sagTurn = 1 - Math.cos(maxTurnRad / 2);
  for (let i = 1; i + 1 < pts.length; i++) {
    const a = pts[i - 1];
    const b = pts[i];
    const c = pts[i + 1];
    const l1 = dist(a, b);
    const l2 = dist(b, c);
    if (!(l1 > 0 && l2 > 0)) continue;
    const cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
    const dot = (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]);
    const turn = Math.abs(Math.atan2(cross, dot));
    if (turn === 0) continue;
    const ds = (l1 + l2) / 2;
    const R = ds / turn;
    bound += ds * Math.min(sagTurn * R, (4 * h * h) / (8 * R), 2 * R);
  }
  return bound;
}

/**
 * Area a chord of length <= 2h can cut off at the inner vertices of a straight-piece
 * curve (polyline, svg path of lines) that turn by less than the corner angle: the
 * reader keeps such a vertex inside one smooth piece, so the samples need not hit it
 * (CONTRACT.md: it is not a corner). Per vertex at most h^2 sin(turn).
 */
export function kinkAreaBound(pts, h, cornerRad) {
  let bound = 0;
  for (let i = 1; i + 1 < pts.length; i++) {
    const a = pts[i - 1],
      b = pts[i],
      c = pts[i + 1];
    const cross = (b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]);
    const dot = (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]);
    const turn = Math.abs(Math.atan2(cross, dot));
    if (turn > 0 && turn <= cornerRad) bound += h * h * Math.sin(turn);
  }
  return bound;
}

/** Chain a loop's curves end to end; returns the closed polygon (last point != first). */
function chainLoop(ids, dense, tol, where) {
  const curves = ids.map((id) => {
    const d = dense.get(id);
    if (!d) throw new Error(`reference: ${where} lists unknown curve ${id}`);
    return d;
  });
  if (curves.length === 1) {
    const pts = curves[0].points;
    return pts.slice(0, pts.length - 1);
  }
  const out = [];
  // Orientation of the first curve: its end must meet the second curve.
  const first = curves[0].points;
  const second = curves[1].points;
  const touches = (p, pts) => dist(p, pts[0]) <= tol || dist(p, pts[pts.length - 1]) <= tol;
  let end;
  if (touches(first[first.length - 1], second)) {
    out.push(...first.slice(0, first.length - 1));
    end = first[first.length - 1];
  } else {
    const r = [...first].reverse();
    out.push(...r.slice(0, r.length - 1));
    end = r[r.length - 1];
  }
  for (let k = 1; k < curves.length; k++) {
    let pts = curves[k].points;
    if (dist(pts[0], end) > tol) pts = [...pts].reverse();
    if (dist(pts[0], end) > tol) throw new Error(`reference: ${where} does not chain at curve ${ids[k]}`);
    out.push(...pts.slice(0, pts.length - 1));
    end = pts[pts.length - 1];
  }
  return out;
}

/**
 * The reference figures of a geometry JSON: bbox, diagonal, per domain its loops
 * (closed polygons), area, outer+hole boundary length, and per curve its dense points
 * and which domains use it.
 */
export function referenceGeometry(json, arcStep = ARC_STEP) {
  let x0 = Infinity,
    y0 = Infinity,
    x1 = -Infinity,
    y1 = -Infinity;
  const dense = new Map();
  // Extent first (raw points) for the chaining tolerance.
  const raw = [];
  for (const c of json.curves) {
    if (c.points) raw.push(...c.points);
    if (c.center) raw.push([c.center[0] - c.radius, c.center[1] - c.radius], [c.center[0] + c.radius, c.center[1] + c.radius]);
  }
  for (const c of json.curves) {
    if (c.type === 'svg') raw.push(...sampleSvg(c.d, arcStep).points);
  }
  for (const [x, y] of raw) {
    x0 = Math.min(x0, x);
    y0 = Math.min(y0, y);
    x1 = Math.max(x1, x);
    y1 = Math.max(y1, y);
  }
  const extent = Math.hypot(x1 - x0, y1 - y0);
  const tol = 1e-7 * extent;
  for (const c of json.curves) dense.set(c.id, sampleCurve(c, tol, arcStep));
  x0 = Infinity;
  y0 = Infinity;
  x1 = -Infinity;
  y1 = -Infinity;
  for (const d of dense.values())
    for (const [x, y] of d.points) {
      x0 = Math.min(x0, x);
      y0 = Math.min(y0, y);
      x1 = Math.max(x1, x);
      y1 = Math.max(y1, y);
    }
  const uses = new Map();
  const domains = json.domains.map((d, di) => {
    const loops = d.loops.map((ids, li) => chainLoop(ids, dense, tol, `loop ${li + 1} of domain ${d.id}`));
    const areas = loops.map(signedArea);
    const area = Math.abs(areas[0]) - areas.slice(1).reduce((s, a) => s + Math.abs(a), 0);
    for (const ids of d.loops) for (const id of ids) uses.set(id, [...(uses.get(id) ?? []), di]);
    return { id: d.id, loops, area, curves: d.loops.flat() };
  });
  const curves = json.curves.map((c) => {
    const d = dense.get(c.id);
    return { id: c.id, points: d.points, curved: d.curved, length: polylineLength(d.points), uses: uses.get(c.id) ?? [] };
  });
  return { bbox: { min: [x0, y0], max: [x1, y1] }, diagonal: Math.hypot(x1 - x0, y1 - y0), domains, curves };
}

// ---------------------------------------------------------------------------------
// Simplicity (used by the generators to make only valid domains)

function segDistance(a, b, c, d) {
  const cross = (o, p, q) => (p[0] - o[0]) * (q[1] - o[1]) - (p[1] - o[1]) * (q[0] - o[0]);
  const d1 = cross(c, d, a),
    d2 = cross(c, d, b),
    d3 = cross(a, b, c),
    d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return 0;
  const ps = (p, s0, s1) => {
    const vx = s1[0] - s0[0],
      vy = s1[1] - s0[1];
    const l2 = vx * vx + vy * vy;
    const t = l2 > 0 ? Math.max(0, Math.min(1, ((p[0] - s0[0]) * vx + (p[1] - s0[1]) * vy) / l2)) : 0;
    return Math.hypot(p[0] - s0[0] - t * vx, p[1] - s0[1] - t * vy);
  };
  return Math.min(ps(a, c, d), ps(b, c, d), ps(c, a, b), ps(d, a, b));
}

export function pointInPolygon(p, poly) {
  let inside = false;
  for (let i = 0, j = poly.length - 1; i < poly.length; j = i++) {
    const a = poly[i],
      b = poly[j];
    if (a[1] > p[1] !== b[1] > p[1] && p[0] < ((b[0] - a[0]) * (p[1] - a[1])) / (b[1] - a[1]) + a[0]) inside = !inside;
  }
  return inside;
}

/**
 * Why a generated geometry is not a clean valid domain, or null: segments of the
 * used curves closer than `clearance` (other than at a shared end), a hole not inside
 * its outer loop, holes inside each other, a domain inside another.
 */
export function geometryProblem(json, clearance) {
  let ref;
  try {
    ref = referenceGeometry(json, GENERATOR_ARC_STEP);
  } catch (e) {
    return e.message;
  }
  const tol = 1e-9 * ref.diagonal;
  const segs = [];
  for (const c of ref.curves) {
    if (c.uses.length === 0) continue;
    let s = 0;
    const first = c.points[0],
      last = c.points[c.points.length - 1];
    for (let k = 0; k + 1 < c.points.length; k++) {
      const a = c.points[k],
        b = c.points[k + 1];
      const l = dist(a, b);
      if (l === 0) continue;
      segs.push({ a, b, curve: c, s0: s, s1: s + l, first, last, x0: Math.min(a[0], b[0]), x1: Math.max(a[0], b[0]) });
      s += l;
    }
  }
  segs.sort((s, t) => s.x0 - t.x0);
  const near = (p, q) => dist(p, q) <= tol;
  // Distance along the boundary between two segments (through a shared curve end).
  const along = (s, t) => {
    if (s.curve === t.curve) {
      const d = Math.max(0, Math.max(s.s0, t.s0) - Math.min(s.s1, t.s1));
      const L = s.curve.length;
      return near(s.first, s.last) ? Math.min(d, L - Math.max(s.s1, t.s1) + Math.min(s.s0, t.s0)) : d;
    }
    let best = Infinity;
    for (const [ps, ds] of [
      [s.first, s.s0],
      [s.last, s.curve.length - s.s1],
    ])
      for (const [pt, dt] of [
        [t.first, t.s0],
        [t.last, t.curve.length - t.s1],
      ])
        if (near(ps, pt)) best = Math.min(best, ds + dt);
    return best;
  };
  for (let i = 0; i < segs.length; i++) {
    const s = segs[i];
    for (let j = i + 1; j < segs.length && segs[j].x0 <= s.x1 + clearance; j++) {
      const t = segs[j];
      if (near(s.a, t.a) || near(s.a, t.b) || near(s.b, t.a) || near(s.b, t.b)) continue;
      const d = segDistance(s.a, s.b, t.a, t.b);
      if (d === 0 || (d < clearance && along(s, t) > 3 * clearance))
        return `curves ${s.curve.id} and ${t.curve.id} come closer than ${clearance.toExponential(2)}`;
    }
  }
  for (const d of ref.domains) {
    for (let h = 1; h < d.loops.length; h++) {
      if (!pointInPolygon(d.loops[h][0], d.loops[0])) return `hole ${h} of ${d.id} outside`;
      for (let g = 1; g < h; g++)
        if (pointInPolygon(d.loops[h][0], d.loops[g]) || pointInPolygon(d.loops[g][0], d.loops[h])) return `holes of ${d.id} nested`;
    }
    if (!(d.area > 0)) return `domain ${d.id} has area ${d.area}`;
  }
  const total = ref.domains.reduce((s, d) => s + d.area, 0);
  if (ref.domains.length > 1) {
    // Domains must tile without overlap: a point of each domain (inside its outer loop,
    // outside its holes) must lie in no other domain.
    for (const d of ref.domains)
      for (const e of ref.domains) {
        if (d === e) continue;
        const own = d.loops[0].find((p) => !e.loops.some((l) => l.some((q) => near(p, q))));
        if (own && pointInPolygon(own, e.loops[0]) && !e.loops.slice(1).some((l) => pointInPolygon(own, l)))
          return `domain ${d.id} overlaps ${e.id}`;
      }
  }
  if (!(total > 0)) return 'zero area';
  return null;
}
