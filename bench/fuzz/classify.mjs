// The fuzz classifier: checks a MeshResult against the geometry JSON it came from,
// independently of the mesher's own checks and report (figures from reference.mjs,
// geometry computed here). Each stage present in the result is checked:
//   triangulation  indices, CCW, conforming (edge use), free / interface edges are
//                  constrained, their vertices on the input curves, area per domain,
//                  boundary length, report counts
//   field          finite, unit norm
//   singularities  finite, inside the triangle (and domain) they name
//   layout         every block closed, CCW, 4-sided (3 when flagged), blocks tile each
//                  domain (area), every layout edge used by the right number of blocks
//   quads          all-quad, CCW, scaled Jacobian > 0 (computed here, compared with
//                  the reported one), conforming, boundary edges on the input curves
//                  and covering its length, area per domain
// A case is "valid" when the quads are present and pass, "valid (stages so far)"
// when every present stage passes but the quad stage does not exist yet.

import { chordAreaBound, kinkAreaBound, referenceGeometry } from './reference.mjs';

const TURN_LIMIT = (20 * Math.PI) / 180;
/** The default cornerAngleDeg (CONTRACT.md section 1). */
const CORNER_ANGLE = (30 * Math.PI) / 180;

export const STAGES = ['triangulation', 'field', 'singularities', 'layout', 'quads'];

/** Uniform grid over segments for point-to-curve distances. */
class SegmentGrid {
  constructor(segments, cell) {
    this.cell = cell;
    this.map = new Map();
    this.segments = segments;
    segments.forEach((s, i) => {
      const [ax, ay, bx, by] = s;
      const i0 = Math.floor(Math.min(ax, bx) / cell),
        i1 = Math.floor(Math.max(ax, bx) / cell);
      const j0 = Math.floor(Math.min(ay, by) / cell),
        j1 = Math.floor(Math.max(ay, by) / cell);
      for (let x = i0; x <= i1; x++)
        for (let y = j0; y <= j1; y++) {
          const k = `${x},${y}`;
          const list = this.map.get(k);
          if (list) list.push(i);
          else this.map.set(k, [i]);
        }
    });
  }
  /** Distance from (px, py) to the nearest segment, searched up to `ring` cells away. */
  distance(px, py, ring = 1) {
    const ci = Math.floor(px / this.cell),
      cj = Math.floor(py / this.cell);
    let best = Infinity;
    for (let x = ci - ring; x <= ci + ring; x++)
      for (let y = cj - ring; y <= cj + ring; y++) {
        const list = this.map.get(`${x},${y}`);
        if (!list) continue;
        for (const i of list) {
          const [ax, ay, bx, by] = this.segments[i];
          const vx = bx - ax,
            vy = by - ay;
          const l2 = vx * vx + vy * vy;
          const t = l2 > 0 ? Math.max(0, Math.min(1, ((px - ax) * vx + (py - ay) * vy) / l2)) : 0;
          best = Math.min(best, Math.hypot(px - ax - t * vx, py - ay - t * vy));
        }
      }
    return best;
  }
}

function curveSegments(ref, filter = () => true) {
  const segs = [];
  for (const c of ref.curves) {
    if (c.uses.length === 0 || !filter(c)) continue;
    for (let k = 0; k + 1 < c.points.length; k++) segs.push([c.points[k][0], c.points[k][1], c.points[k + 1][0], c.points[k + 1][1]]);
  }
  return segs;
}

const isFiniteArray = (a) => {
  for (let i = 0; i < a.length; i++) if (!Number.isFinite(a[i])) return false;
  return true;
};

/** Shared figures of the reference geometry used by several stages. */
function context(geometryJson, result) {
  const ref = referenceGeometry(geometryJson);
  const diag = ref.diagonal;
  const grid = new SegmentGrid(curveSegments(ref), diag / 64);
  const boundaryLength = ref.curves.filter((c) => c.uses.length === 1).reduce((s, c) => s + c.length, 0);
  const domainCurves = ref.domains.map((d) => d.curves.map((id) => ref.curves.find((c) => c.id === id)));
  const mode = result.options?.mode ?? 'joint';
  return { ref, diag, grid, boundaryLength, domainCurves, mode };
}

/** Allowed area difference of domain d when its curves are cut by chords of length <= 2h. */
function areaTolerance(ctx, d, h, relative) {
  let tol = relative * ctx.ref.domains[d].area + 1e-9 * ctx.diag * ctx.diag;
  for (const c of ctx.domainCurves[d])
    tol += c.curved ? 1.5 * chordAreaBound(c.points, h, TURN_LIMIT) : kinkAreaBound(c.points, h, CORNER_ANGLE);
  return tol;
}

// ---------------------------------------------------------------------------------

function checkTriangulation(ctx, result, fail) {
  const t = result.triangulation;
  const D = ctx.ref.domains.length;
  const P = t.positions,
    T = t.triangles,
    TD = t.triangleDomain;
  const n = P.length / 2,
    m = T.length / 3;
  if (P.length % 2 || T.length % 3 || !isFiniteArray(P)) return fail('triangulation: malformed or non-finite arrays');
  if (TD.length !== m) return fail('triangulation: triangleDomain length differs from the triangle count');
  if (m === 0) return fail('triangulation: no triangles');
  const area = new Float64Array(D);
  let bad = 0,
    firstBad = -1;
  for (let k = 0; k < m; k++) {
    const a = T[3 * k],
      b = T[3 * k + 1],
      c = T[3 * k + 2];
    if (a >= n || b >= n || c >= n) return fail(`triangulation: triangle ${k} has an index out of range`);
    if (!(TD[k] >= 0 && TD[k] < D)) return fail(`triangulation: triangle ${k} has domain ${TD[k]}`);
    const A = ((P[2 * b] - P[2 * a]) * (P[2 * c + 1] - P[2 * a + 1]) - (P[2 * b + 1] - P[2 * a + 1]) * (P[2 * c] - P[2 * a])) / 2;
    if (!(A > 0)) {
      bad++;
      if (firstBad < 0) firstBad = k;
    }
    area[TD[k]] += A;
  }
  if (bad) fail(`triangulation: ${bad} triangles not counter-clockwise (first: ${firstBad})`);
  // Edge use.
  const constrained = new Set();
  const CE = t.constrainedEdges;
  const key = (a, b) => (a < b ? a * n + b : b * n + a);
  for (let e = 0; e + 1 < CE.length; e += 2) constrained.add(key(CE[e], CE[e + 1]));
  const use = new Map();
  for (let k = 0; k < m; k++)
    for (let j = 0; j < 3; j++) {
      const a = T[3 * k + j],
        b = T[3 * k + ((j + 1) % 3)];
      const kk = key(a, b);
      const u = use.get(kk);
      if (!u) use.set(kk, { count: 1, a, tri: k });
      else {
        u.count++;
        if (u.a === a) u.sameDirection = true;
        u.other = k;
      }
    }
  let freeLength = 0,
    nonManifold = 0,
    flipped = 0,
    freeUnconstrained = 0,
    interfaceUnconstrained = 0;
  const freeVertices = new Set();
  for (const [kk, u] of use) {
    const a = Math.floor(kk / n),
      b = kk % n;
    if (u.count > 2) nonManifold++;
    else if (u.count === 2) {
      if (u.sameDirection) flipped++;
      if (TD[u.tri] !== TD[u.other] && !constrained.has(kk)) interfaceUnconstrained++;
    } else {
      freeLength += Math.hypot(P[2 * a] - P[2 * b], P[2 * a + 1] - P[2 * b + 1]);
      if (!constrained.has(kk)) freeUnconstrained++;
      freeVertices.add(a).add(b);
    }
  }
  if (nonManifold) fail(`triangulation: ${nonManifold} edges shared by more than two triangles`);
  if (flipped) fail(`triangulation: ${flipped} edges with inconsistent orientation`);
  if (freeUnconstrained) fail(`triangulation: ${freeUnconstrained} boundary edges that are not constrained edges`);
  if (interfaceUnconstrained) fail(`triangulation: ${interfaceUnconstrained} domain-to-domain edges that are not constrained edges`);
  // Constrained vertices on the input curves.
  const h = result.options.backgroundSize;
  const onCurve = 1e-6 * ctx.diag + 1e-3 * h;
  let off = 0,
    worst = 0;
  const seen = new Set();
  for (let e = 0; e < CE.length; e++) {
    const v = CE[e];
    if (seen.has(v)) continue;
    seen.add(v);
    const d = ctx.grid.distance(P[2 * v], P[2 * v + 1], 2);
    if (!(d <= onCurve)) {
      off++;
      worst = Math.max(worst, d);
    }
  }
  if (off)
    fail(`triangulation: ${off} boundary vertices off the input curves (worst ${worst.toExponential(2)}, h = ${h.toExponential(2)})`);
  // Area per domain and boundary length.
  for (let d = 0; d < D; d++) {
    const want = ctx.ref.domains[d].area;
    const tol = areaTolerance(ctx, d, h, 1e-7);
    if (!(Math.abs(area[d] - want) <= tol))
      fail(
        `triangulation: domain ${ctx.ref.domains[d].id} area ${area[d].toPrecision(8)}, geometry ${want.toPrecision(8)} (tolerance ${tol.toExponential(2)})`,
      );
  }
  if (ctx.mode === 'joint') {
    const L = ctx.boundaryLength;
    if (!(freeLength <= L * (1 + 1e-7) && freeLength >= L * (1 - 0.006) - 1e-9 * ctx.diag))
      fail(`triangulation: boundary length ${freeLength.toPrecision(8)}, geometry ${L.toPrecision(8)}`);
  }
  const r = result.report?.triangulation;
  if (r && (r.triangles !== m || r.vertices !== n)) fail(`report: triangulation counts ${r.vertices}/${r.triangles}, arrays ${n}/${m}`);
}

function checkField(ctx, result, fail) {
  const f = result.field.field;
  const n = result.triangulation.positions.length / 2;
  if (f.length !== 2 * n) return fail(`field: ${f.length / 2} vectors for ${n} vertices`);
  if (!isFiniteArray(f)) return fail('field: non-finite values');
  let dev = 0;
  for (let i = 0; i < n; i++) dev = Math.max(dev, Math.abs(Math.hypot(f[2 * i], f[2 * i + 1]) - 1));
  if (dev > 1e-6) fail(`field: not unit (max | |u| - 1 | = ${dev.toExponential(2)})`);
}

function checkSingularities(ctx, result, fail) {
  const s = result.singularities;
  const t = result.triangulation;
  const P = t.positions,
    T = t.triangles;
  let v3 = 0,
    v5 = 0;
  for (const q of s.singularities) {
    if (!Number.isFinite(q.x) || !Number.isFinite(q.y)) return fail('singularities: non-finite position');
    if (q.valence === 3) v3++;
    else if (q.valence === 5) v5++;
    const k = q.triangle;
    if (!(k >= 0 && k < T.length / 3)) {
      fail(`singularities: triangle ${k} out of range`);
      continue;
    }
    if (t.triangleDomain[k] !== q.domain)
      fail(`singularities: at (${q.x}, ${q.y}) says domain ${q.domain}, its triangle is in ${t.triangleDomain[k]}`);
    const [a, b, c] = [T[3 * k], T[3 * k + 1], T[3 * k + 2]];
    const bary = (i, j) => (P[2 * j] - P[2 * i]) * (q.y - P[2 * i + 1]) - (P[2 * j + 1] - P[2 * i + 1]) * (q.x - P[2 * i]);
    const A = bary(a, b) + bary(b, c) + bary(c, a);
    const eps = -1e-6 * Math.abs(A);
    if (bary(a, b) < eps || bary(b, c) < eps || bary(c, a) < eps) fail(`singularities: (${q.x}, ${q.y}) lies outside its triangle ${k}`);
  }
  if (v3 !== s.valence3 || v5 !== s.valence5) fail(`singularities: counts ${s.valence3}/${s.valence5}, list ${v3}/${v5}`);
}

function checkLayout(ctx, result, fail) {
  const L = result.layout;
  const D = ctx.ref.domains.length;
  const nodes = L.nodes,
    E = L.edgeFrom.length;
  if (!L.blocks || L.blocks.length === 0) return fail('layout: no blocks');
  const edgePts = (e) => {
    const out = [];
    for (let i = L.edgePointOffsets[e]; i < L.edgePointOffsets[e + 1]; i++) out.push([L.edgePoints[2 * i], L.edgePoints[2 * i + 1]]);
    return out;
  };
  if (!isFiniteArray(L.edgePoints)) return fail('layout: non-finite edge points');
  const area = new Float64Array(D);
  const edgeUse = new Int32Array(E);
  let notFour = 0,
    negative = 0,
    open = 0;
  const gap = 1e-6 * ctx.diag;
  for (const b of L.blocks) {
    const k = b.corners.length;
    // Blocks of 2 to 6 corners are meshed by their patterns (src/quad/block_pattern.hpp).
    if (!(k >= 2 && k <= 6)) notFour++;
    if (b.sides.length !== k) {
      fail(`layout: a block with ${k} corners has ${b.sides.length} sides`);
      continue;
    }
    const poly = [];
    for (const side of b.sides)
      side.edges.forEach((e, j) => {
        edgeUse[e]++;
        const pts = edgePts(e);
        if (side.reversed[j]) pts.reverse();
        if (poly.length && Math.hypot(poly[poly.length - 1][0] - pts[0][0], poly[poly.length - 1][1] - pts[0][1]) > gap) open++;
        poly.push(...pts);
      });
    if (poly.length && Math.hypot(poly[poly.length - 1][0] - poly[0][0], poly[poly.length - 1][1] - poly[0][1]) > gap) open++;
    let A = 0;
    for (let i = 0; i < poly.length; i++) {
      const p = poly[i],
        q = poly[(i + 1) % poly.length];
      A += (p[0] * q[1] - q[0] * p[1]) / 2;
    }
    if (!(A > 0)) negative++;
    if (b.domain >= 0 && b.domain < D) area[b.domain] += A;
    else fail(`layout: block in domain ${b.domain}`);
    for (const c of b.corners) if (!(c >= 0 && c < nodes.length)) fail('layout: block corner out of range');
  }
  const unrepaired = (L.defects ?? []).filter((d) => !d.repaired).length;
  if (notFour) fail(`layout: ${notFour} blocks with fewer than 2 or more than 6 corners (no pattern meshes them)`);
  if (open) fail(`layout: ${open} gaps between consecutive block-side edges`);
  if (negative) fail(`layout: ${negative} blocks of non-positive area (clockwise or degenerate)`);
  const curveUses = ctx.ref.curves.map((c) => c.uses.length);
  let wrongUse = 0;
  for (let e = 0; e < E; e++) {
    const c = L.edgeCurve[e];
    const want = c < 0 ? 2 : ctx.mode === 'joint' ? curveUses[c] : 1 * curveUses[c];
    if (edgeUse[e] !== want) wrongUse++;
  }
  if (wrongUse) fail(`layout: ${wrongUse} of ${E} layout edges used by the wrong number of blocks`);
  for (let d = 0; d < D; d++) {
    const want = ctx.ref.domains[d].area;
    const tol = areaTolerance(ctx, d, result.options.backgroundSize, 1e-6);
    if (!(Math.abs(area[d] - want) <= tol))
      fail(`layout: blocks of domain ${ctx.ref.domains[d].id} cover ${area[d].toPrecision(8)}, geometry ${want.toPrecision(8)}`);
  }
  return unrepaired;
}

/** Quad checks (QuadMeshData of web/lib/quad_mesh.ts). */
function checkQuads(ctx, result, fail) {
  const q = result.quads;
  const P = q.positions,
    Q = q.quads;
  const n = P.length / 2,
    m = Q.length / 4;
  const D = ctx.ref.domains.length;
  if (P.length % 2 || Q.length % 4 || !isFiniteArray(P)) return fail('quads: malformed or non-finite arrays');
  if (m === 0) return fail('quads: no quads');
  if (q.quadDomain.length !== m) return fail('quads: quadDomain length differs from the quad count');
  const area = new Float64Array(D);
  let inverted = 0,
    degenerate = 0,
    sjMismatch = 0,
    minSj = Infinity;
  for (let k = 0; k < m; k++) {
    const v = [Q[4 * k], Q[4 * k + 1], Q[4 * k + 2], Q[4 * k + 3]];
    if (v.some((i) => i >= n)) return fail(`quads: quad ${k} has an index out of range`);
    if (new Set(v).size !== 4) degenerate++;
    let sj = Infinity,
      A = 0;
    for (let c = 0; c < 4; c++) {
      const o = v[c],
        nx = v[(c + 1) % 4],
        pv = v[(c + 3) % 4];
      const e1x = P[2 * nx] - P[2 * o],
        e1y = P[2 * nx + 1] - P[2 * o + 1];
      const e2x = P[2 * pv] - P[2 * o],
        e2y = P[2 * pv + 1] - P[2 * o + 1];
      sj = Math.min(sj, (e1x * e2y - e1y * e2x) / (Math.hypot(e1x, e1y) * Math.hypot(e2x, e2y)));
      A += (P[2 * o] * P[2 * nx + 1] - P[2 * nx] * P[2 * o + 1]) / 2;
    }
    if (!(sj > 0)) inverted++;
    minSj = Math.min(minSj, sj);
    if (q.scaledJacobian && !(Math.abs(q.scaledJacobian[k] - sj) <= 1e-6)) sjMismatch++;
    const d = q.quadDomain[k];
    if (d >= 0 && d < D) area[d] += A;
    else return fail(`quads: quad ${k} in domain ${d}`);
  }
  if (degenerate) fail(`quads: ${degenerate} quads with a repeated vertex`);
  if (inverted) fail(`quads: ${inverted} quads with scaled Jacobian <= 0 (min ${minSj.toFixed(4)})`);
  if (sjMismatch) fail(`quads: reported scaledJacobian differs from the computed one on ${sjMismatch} quads`);
  // Conformity.
  const key = (a, b) => (a < b ? a * n + b : b * n + a);
  const use = new Map();
  for (let k = 0; k < m; k++)
    for (let c = 0; c < 4; c++) {
      const a = Q[4 * k + c],
        b = Q[4 * k + ((c + 1) % 4)];
      const kk = key(a, b);
      const u = use.get(kk);
      if (!u) use.set(kk, { count: 1, a, quad: k });
      else {
        u.count++;
        if (u.a === a) u.same = true;
        u.other = k;
      }
    }
  let nonManifold = 0,
    flipped = 0,
    free = 0,
    freeLength = 0,
    off = 0,
    worst = 0,
    interfaceOpen = 0;
  const h = result.options.size;
  const onCurve = 1e-6 * ctx.diag + 1e-3 * h;
  for (const [kk, u] of use) {
    if (u.count > 2) nonManifold++;
    else if (u.count === 2 && u.same) flipped++;
    else if (u.count === 1) {
      free++;
      const a = Math.floor(kk / n),
        b = kk % n;
      freeLength += Math.hypot(P[2 * a] - P[2 * b], P[2 * a + 1] - P[2 * b + 1]);
      for (const v of [a, b]) {
        const d = ctx.grid.distance(P[2 * v], P[2 * v + 1], 2);
        if (!(d <= onCurve)) {
          off++;
          worst = Math.max(worst, d);
        }
      }
    }
  }
  if (nonManifold) fail(`quads: ${nonManifold} edges shared by more than two quads (not conforming)`);
  if (flipped) fail(`quads: ${flipped} edges with inconsistent orientation`);
  if (off)
    fail(
      `quads: ${off / 2} boundary edge ends off the input curves (worst ${worst.toExponential(2)}): a hole in the mesh or a hanging node`,
    );
  if (ctx.mode === 'joint') {
    const L = ctx.boundaryLength;
    // Quad boundary edges are chords of length about h: allow the chord deficit.
    if (!(freeLength <= L * (1 + 1e-7) && freeLength >= L * 0.98 - 1e-9 * ctx.diag))
      fail(
        `quads: boundary length ${freeLength.toPrecision(8)}, geometry ${L.toPrecision(8)} (interfaces not shared, or the boundary not covered)`,
      );
    void interfaceOpen;
  }
  for (let d = 0; d < D; d++) {
    const want = ctx.ref.domains[d].area;
    const tol = areaTolerance(ctx, d, h, 1e-6);
    if (!(Math.abs(area[d] - want) <= tol))
      fail(
        `quads: domain ${ctx.ref.domains[d].id} area ${area[d].toPrecision(8)}, geometry ${want.toPrecision(8)} (tolerance ${tol.toExponential(2)})`,
      );
  }
  const r = result.report?.quad;
  if (r && typeof r.inverted === 'number' && r.inverted !== inverted) fail(`report: quad.inverted ${r.inverted}, counted ${inverted}`);
}

/**
 * Check every present stage. Returns { stages: {name: 'ok'|'failed'|'absent'},
 * failures: string[], flagged: boolean (the result itself reports a defect or warning) }.
 */
export function checkResult(geometryJson, result) {
  const failures = [];
  const stages = {};
  let ctx;
  try {
    ctx = context(geometryJson, result);
  } catch (e) {
    return { stages, failures: [`classifier: cannot read the geometry: ${e.message}`], flagged: false };
  }
  let unrepaired = 0;
  const run = {
    triangulation: checkTriangulation,
    field: checkField,
    singularities: checkSingularities,
    layout: checkLayout,
    quads: checkQuads,
  };
  for (const name of STAGES) {
    if (result[name] === undefined || result[name] === null) {
      stages[name] = 'absent';
      continue;
    }
    const before = failures.length;
    try {
      const r = run[name](ctx, result, (msg) => void failures.push(msg));
      if (name === 'layout' && typeof r === 'number') unrepaired = r;
    } catch (e) {
      failures.push(`${name}: the checker failed on this result: ${e.message}`);
    }
    stages[name] = failures.length > before ? 'failed' : 'ok';
  }
  const warnings = result.report?.warnings ?? [];
  // Not silent: every failing stage is one the result itself reports trouble in (an
  // unrepaired defect, or a warning of that stage that is not marked repaired).
  const failing = new Set(failures.map((f) => f.split(':')[0]));
  const reports = (stage) =>
    (stage === 'layout' && unrepaired > 0) || warnings.some((w) => w.startsWith(`${stage}:`) && !/\(repaired\)\s*$/.test(w));
  const flagged = failing.size > 0 && [...failing].every(reports);
  return { stages, failures, flagged, warnings: warnings.length, unrepaired };
}
