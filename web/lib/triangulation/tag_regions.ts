// Step 6 of TRIANGULATION.md: flood fill over unconstrained half-edges; a region touching
// the hull is exterior; every other region takes the domain whose loops contain the
// centroid of its largest triangle (even-odd over the domain's chords); untagged regions
// are dropped.
import type { Geometry } from '../geometry/types.js';
import type { CDT } from './constrained_delaunay.js';
import type { ChordSet } from './chords.js';

/** Per domain, the chords of the curves of its loops. */
export function domainChords(geometry: Geometry, chords: ChordSet): Int32Array[] {
  const nd = geometry.domains.length;
  const curveDomains: number[][] = geometry.curves.map(() => []);
  for (const d of geometry.domains) for (const l of d.loops) for (const lc of l.curves) curveDomains[lc.curve]!.push(d.index);
  const lists: number[][] = Array.from({ length: nd }, () => []);
  for (let c = 0; c < chords.count; c++) for (const d of curveDomains[chords.curve[c]!]!) lists[d]!.push(c);
  return lists.map((l) => Int32Array.from(l));
}

function insideDomain(px: number, py: number, xy: Float64Array, chords: ChordSet, list: Int32Array): boolean {
  let inside = false;
  for (let k = 0; k < list.length; k++) {
    const c = list[k]!;
    const a = chords.a[c]!;
    const b = chords.b[c]!;
    const ax = xy[2 * a]!;
    const ay = xy[2 * a + 1]!;
    const bx = xy[2 * b]!;
    const by = xy[2 * b + 1]!;
    if (ay > py !== by > py) {
      const x = ax + ((py - ay) / (by - ay)) * (bx - ax);
      if (x > px) inside = !inside;
    }
  }
  return inside;
}

/** Domain index per triangle, -1 for dropped triangles. */
export function tagRegions(cdt: CDT, chords: ChordSet, perDomain: Int32Array[]): Int32Array {
  const { triangles, halfedges, edgeChord, coords } = cdt;
  const nt = triangles.length / 3;
  const region = new Int32Array(nt).fill(-1);
  const stack = new Int32Array(nt);
  const regionTags: number[] = [];
  for (let seed = 0; seed < nt; seed++) {
    if (region[seed] !== -1) continue;
    const r = regionTags.length;
    let top = 0;
    stack[top++] = seed;
    region[seed] = r;
    let exterior = false;
    let best = -1;
    let bestArea = -1;
    while (top > 0) {
      const t = stack[--top]!;
      const i0 = triangles[3 * t]!;
      const i1 = triangles[3 * t + 1]!;
      const i2 = triangles[3 * t + 2]!;
      const area = Math.abs(
        (coords[2 * i1]! - coords[2 * i0]!) * (coords[2 * i2 + 1]! - coords[2 * i0 + 1]!) -
          (coords[2 * i1 + 1]! - coords[2 * i0 + 1]!) * (coords[2 * i2]! - coords[2 * i0]!),
      );
      if (area > bestArea) {
        bestArea = area;
        best = t;
      }
      for (let k = 0; k < 3; k++) {
        const e = 3 * t + k;
        if (edgeChord[e] !== -1) continue;
        const tw = halfedges[e]!;
        if (tw < 0) {
          exterior = true;
          continue;
        }
        const u = (tw / 3) | 0;
        if (region[u] === -1) {
          region[u] = r;
          stack[top++] = u;
        }
      }
    }
    let tag = -1;
    if (!exterior && best >= 0) {
      let cx = 0;
      let cy = 0;
      for (let k = 0; k < 3; k++) {
        const v = triangles[3 * best + k]!;
        cx += coords[2 * v]! / 3;
        cy += coords[2 * v + 1]! / 3;
      }
      for (let d = 0; d < perDomain.length; d++) {
        if (insideDomain(cx, cy, coords, chords, perDomain[d]!)) {
          tag = d;
          break;
        }
      }
    }
    regionTags.push(tag);
  }
  const out = new Int32Array(nt);
  for (let t = 0; t < nt; t++) out[t] = regionTags[region[t]!]!;
  return out;
}
