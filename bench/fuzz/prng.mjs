// A small seeded PRNG (mulberry32) and the helpers the generators draw from. Every
// fuzz case is a pure function of (run seed, case index), so any case can be replayed.

/** 32-bit hash of a list of integers (for deriving per-case seeds). */
export function hashSeed(...parts) {
  let h = 0x9e3779b9 | 0;
  for (const p of parts) {
    h = Math.imul(h ^ (p | 0), 0x85ebca6b);
    h ^= h >>> 13;
    h = Math.imul(h, 0xc2b2ae35);
    h ^= h >>> 16;
  }
  return h >>> 0;
}

/** mulberry32: uniform floats in [0, 1) from a 32-bit seed. */
export function mulberry32(seed) {
  let a = seed >>> 0;
  return function next() {
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** A generator's view of the PRNG. */
export class Rng {
  constructor(seed) {
    this.next = mulberry32(seed);
  }
  /** Uniform in [a, b). */
  uniform(a = 0, b = 1) {
    return a + (b - a) * this.next();
  }
  /** Integer in [a, b] (inclusive). */
  int(a, b) {
    return a + Math.floor(this.next() * (b - a + 1));
  }
  chance(p) {
    return this.next() < p;
  }
  pick(list) {
    return list[Math.floor(this.next() * list.length)];
  }
  /** Fisher-Yates, in place; returns the array. */
  shuffle(list) {
    for (let i = list.length - 1; i > 0; i--) {
      const j = Math.floor(this.next() * (i + 1));
      [list[i], list[j]] = [list[j], list[i]];
    }
    return list;
  }
}
