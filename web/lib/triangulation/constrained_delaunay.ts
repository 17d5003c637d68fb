// Steps 4-5 of TRIANGULATION.md: frame points, Delaunator, Constrainautor, and the check
// that every chord is an edge of the result.
import Delaunator from 'delaunator';
import Constrainautor from '@kninnug/constrainautor';
import type { PointStore } from './points.js';
import type { ChordSet } from './chords.js';
import { TriangulationError } from './errors.js';

export interface CDT {
  /** points then the 4 frame points, interleaved x, y (normalised) */
  coords: Float64Array;
  /** number of real points (the frame follows) */
  nPoints: number;
  /** Delaunator order: clockwise in y-up axes (P1). */
  triangles: Uint32Array;
  halfedges: Int32Array;
  /** chord index of each constrained half-edge, -1 for the others */
  edgeChord: Int32Array;
}

/** Frame of 4 points at bbox +- 0.5 x diagonal (P2). */
function withFrame(points: PointStore): Float64Array {
  const n = points.n;
  const coords = new Float64Array(2 * (n + 4));
  coords.set(points.xy.subarray(0, 2 * n));
  let x0 = Infinity;
  let y0 = Infinity;
  let x1 = -Infinity;
  let y1 = -Infinity;
  for (let i = 0; i < n; i++) {
    const x = coords[2 * i]!;
    const y = coords[2 * i + 1]!;
    if (x < x0) x0 = x;
    if (x > x1) x1 = x;
    if (y < y0) y0 = y;
    if (y > y1) y1 = y;
  }
  const m = 0.5 * Math.hypot(x1 - x0, y1 - y0);
  const f = [x0 - m, y0 - m, x1 + m, y0 - m, x1 + m, y1 + m, x0 - m, y1 + m];
  coords.set(f, 2 * n);
  return coords;
}

export function buildCDT(points: PointStore, chords: ChordSet, names: (chord: number) => string): CDT {
  const n = points.n;
  const coords = withFrame(points);
  const del = new Delaunator(coords);
  let con: Constrainautor;
  try {
    con = new Constrainautor(del);
  } catch (e) {
    throw new TriangulationError('internal', `constrained Delaunay triangulation failed: ${(e as Error).message}`);
  }
  for (let c = 0; c < chords.count; c++) {
    try {
      con.constrainOne(chords.a[c]!, chords.b[c]!);
    } catch (e) {
      const msg = (e as Error).message;
      throw new TriangulationError(
        'internal',
        `cannot insert the boundary chord ${c} of ${names(c)} into the triangulation (${msg}); ` +
          'the boundary probably has points closer than the merge tolerance or touches itself',
      );
    }
  }
  const triangles = del.triangles;
  const halfedges = del.halfedges;
  const edgeChord = new Int32Array(triangles.length).fill(-1);
  for (let c = 0; c < chords.count; c++) {
    const e = con.findEdge(chords.a[c]!, chords.b[c]!);
    if (!Number.isFinite(e)) {
      throw new TriangulationError('internal', `boundary chord ${c} of ${names(c)} is missing from the triangulation`);
    }
    const ee = e < 0 || Object.is(e, -0) ? -e : e;
    edgeChord[ee] = c;
    const tw = halfedges[ee]!;
    if (tw >= 0) edgeChord[tw] = c;
  }
  return { coords, nPoints: n, triangles, halfedges, edgeChord };
}
