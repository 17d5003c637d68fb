// @ts-check
// Quality of a 2D quad (or quad-dominant) mesh exactly as ../shared/CONTRACT.md
// section 3 defines it, in plain JavaScript so that the bench scripts measure
// crossquad's mesh and Gmsh's mesh with the SAME code (not with either tool's own
// figures):
//   scaled Jacobian of a quad: min over its 4 corners of cross(e1, e2) / (|e1| |e2|),
//     e1 = p[k+1] - p[k], e2 = p[k-1] - p[k] (counter-clockwise order; a clockwise
//     quad is reoriented first, since Gmsh writes some surfaces clockwise);
//   minAngleDeg of a quad: its smallest corner angle;
//   min / mean / p5 (5th percentile, linear interpolation at rank 0.05 (n - 1));
//   inverted: quads with a corner of scaled Jacobian <= 0 after the reorientation;
//   irregularInterior: vertices off the mesh boundary (edges used by one element)
//     whose valence (number of mesh edges, triangles included) is not 4.

/** @param {number[]} values */
export function stats(values) {
  if (values.length === 0) return { min: NaN, mean: NaN, p5: NaN };
  const s = Float64Array.from(values).sort();
  const r = 0.05 * (s.length - 1);
  const lo = Math.floor(r),
    hi = Math.min(s.length - 1, lo + 1);
  let sum = 0;
  for (const v of s) sum += v;
  return { min: s[0], mean: sum / s.length, p5: s[lo] + (r - lo) * (s[hi] - s[lo]) };
}

/**
 * @param {ArrayLike<number>} p positions, x y interleaved
 * @param {number[]} v four vertex indices
 */
function cornerFigures(p, v) {
  let sj = Infinity,
    angle = Infinity;
  for (let k = 0; k < 4; ++k) {
    const a = v[k],
      n = v[(k + 1) % 4],
      pr = v[(k + 3) % 4];
    const e1x = p[2 * n] - p[2 * a],
      e1y = p[2 * n + 1] - p[2 * a + 1];
    const e2x = p[2 * pr] - p[2 * a],
      e2y = p[2 * pr + 1] - p[2 * a + 1];
    const l = Math.hypot(e1x, e1y) * Math.hypot(e2x, e2y);
    const cross = e1x * e2y - e1y * e2x,
      dot = e1x * e2x + e1y * e2y;
    sj = Math.min(sj, l > 0 ? cross / l : 0);
    angle = Math.min(angle, (Math.atan2(Math.abs(cross), dot) * 180) / Math.PI);
  }
  return { sj, angle };
}

/**
 * @param {ArrayLike<number>} positions x y interleaved
 * @param {ArrayLike<number>} quads 4 indices per quad
 * @param {ArrayLike<number>} [triangles] 3 indices per triangle
 */
export function measureMesh(positions, quads, triangles = []) {
  const sj = [],
    angle = [];
  let inverted = 0;
  /** @type {Map<number, number>} */
  const edgeUses = new Map();
  const nv = positions.length / 2;
  const ekey = (/** @type {number} */ a, /** @type {number} */ b) => (a < b ? a * nv + b : b * nv + a);
  /** @param {number[]} v */
  const addEdges = (v) => {
    for (let k = 0; k < v.length; ++k) {
      const key = ekey(v[k], v[(k + 1) % v.length]);
      edgeUses.set(key, (edgeUses.get(key) ?? 0) + 1);
    }
  };
  for (let q = 0; q < quads.length / 4; ++q) {
    let v = [quads[4 * q], quads[4 * q + 1], quads[4 * q + 2], quads[4 * q + 3]];
    let area = 0;
    for (let k = 0; k < 4; ++k) {
      const a = v[k],
        b = v[(k + 1) % 4];
      area += positions[2 * a] * positions[2 * b + 1] - positions[2 * b] * positions[2 * a + 1];
    }
    if (area < 0) v = [v[0], v[3], v[2], v[1]];
    const f = cornerFigures(positions, v);
    sj.push(f.sj);
    angle.push(f.angle);
    if (f.sj <= 0) ++inverted;
    addEdges(v);
  }
  for (let t = 0; t < triangles.length / 3; ++t) addEdges([triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]]);
  const valence = new Int32Array(nv);
  const boundary = new Uint8Array(nv);
  const used = new Uint8Array(nv);
  for (const [key, uses] of edgeUses) {
    const a = Math.floor(key / nv),
      b = key % nv;
    ++valence[a];
    ++valence[b];
    used[a] = used[b] = 1;
    if (uses === 1) boundary[a] = boundary[b] = 1;
  }
  let irregularInterior = 0,
    vertices = 0;
  for (let v = 0; v < nv; ++v) {
    if (!used[v]) continue;
    ++vertices;
    if (!boundary[v] && valence[v] !== 4) ++irregularInterior;
  }
  return {
    quads: quads.length / 4,
    triangles: triangles.length / 3,
    vertices,
    irregularInterior,
    inverted,
    minAngleDeg: stats(angle),
    scaledJacobian: stats(sj),
    /** per-quad values, for histograms */
    perQuad: { scaledJacobian: sj, minAngleDeg: angle },
  };
}
