// The constraint chords: consecutive samples of every used curve, as flat arrays.
import type { Boundary } from './sample_curves.js';

export interface ChordSet {
  count: number;
  a: Int32Array;
  b: Int32Array;
  curve: Int32Array;
  /** Position k of the chord on its curve (samples k, k+1). */
  pos: Int32Array;
  t0: Float64Array;
  t1: Float64Array;
}

export function buildChords(boundary: Boundary): ChordSet {
  let count = 0;
  for (const c of boundary.curves) if (c) count += c.samples.length - 1;
  const a = new Int32Array(count);
  const b = new Int32Array(count);
  const curve = new Int32Array(count);
  const pos = new Int32Array(count);
  const t0 = new Float64Array(count);
  const t1 = new Float64Array(count);
  let i = 0;
  for (const c of boundary.curves) {
    if (!c) continue;
    const s = c.samples;
    for (let k = 0; k + 1 < s.length; k++, i++) {
      a[i] = s[k]!.id;
      b[i] = s[k + 1]!.id;
      curve[i] = c.curve;
      pos[i] = k;
      t0[i] = s[k]!.t;
      t1[i] = s[k + 1]!.t;
    }
  }
  return { count, a, b, curve, pos, t0, t1 };
}
