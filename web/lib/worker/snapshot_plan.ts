// Which normalisation iterations the step-through mode replays (see mesher.worker.ts).

/**
 * The iterations at which the step-through mode shows the field: every one while
 * there are few, then geometrically spaced, so replaying them costs a small multiple
 * of one full solve (each snapshot is a fresh solve stopped after k iterations).
 */
export function snapshotIterations(total: number, maxSnapshots: number): number[] {
  maxSnapshots = Math.max(2, Math.floor(maxSnapshots));
  if (total + 1 <= maxSnapshots) return Array.from({ length: total + 1 }, (_, k) => k);
  const picked = new Set<number>([0, total]);
  const dense = Math.max(1, Math.floor(maxSnapshots / 3));
  for (let k = 0; k <= dense; ++k) picked.add(k);
  const rest = maxSnapshots - picked.size;
  const ratio = Math.pow(total / dense, 1 / Math.max(1, rest + 1));
  let k = dense;
  while (picked.size < maxSnapshots && k < total) {
    k = Math.max(k + 1, Math.round(k * ratio));
    picked.add(Math.min(total, k));
  }
  return [...picked].sort((a, b) => a - b);
}
