// The page <-> worker protocol of createWorkerMesher(): errors keep their class, kind
// and message across postMessage, and the step-through replays a bounded set of iterations.
import { describe, expect, test } from 'vitest';

import { InputError, InternalError } from '../../web/lib/errors.js';
import { GeometryError } from '../../web/lib/geometry/types.js';
import { deserializeError, serializeError, transferablesOf } from '../../web/lib/worker/protocol.js';
import { snapshotIterations } from '../../web/lib/worker/snapshot_plan.js';

describe('worker errors survive structured cloning', () => {
  const roundTrip = (e: unknown): Error => deserializeError(structuredClone(serializeError(e)));

  test('GeometryError keeps kind and message', () => {
    const back = roundTrip(new GeometryError('open-loop', 'loop 1 of domain "d" is open'));
    expect(back).toBeInstanceOf(GeometryError);
    expect((back as GeometryError).kind).toBe('open-loop');
    expect(back.message).toBe('loop 1 of domain "d" is open');
  });

  test('InputError and InternalError keep class and partial report', () => {
    const input = new InputError('option size must be positive');
    const internal = new InternalError('quad mesh: defect');
    internal.partialReport = { warnings: ['w'] } as unknown as InternalError['partialReport'];
    expect(roundTrip(input)).toBeInstanceOf(InputError);
    const back = roundTrip(internal);
    expect(back).toBeInstanceOf(InternalError);
    expect((back as InternalError).partialReport).toEqual({ warnings: ['w'] });
  });

  test('other errors keep name and message; non-errors become Error', () => {
    const back = roundTrip(new RangeError('bad'));
    expect(back.name).toBe('RangeError');
    expect(back.message).toBe('bad');
    expect(roundTrip('text').message).toBe('text');
  });
});

describe('snapshotIterations', () => {
  test('every iteration while there are few', () => {
    expect(snapshotIterations(5, 40)).toEqual([0, 1, 2, 3, 4, 5]);
    expect(snapshotIterations(0, 40)).toEqual([0]);
  });

  test('bounded, sorted, first and last, cheap to replay', () => {
    for (const total of [41, 100, 477, 5000]) {
      const picks = snapshotIterations(total, 40);
      expect(picks.length).toBeLessThanOrEqual(40);
      expect(picks[0]).toBe(0);
      expect(picks[picks.length - 1]).toBe(total);
      expect([...picks].sort((a, b) => a - b)).toEqual(picks);
      expect(new Set(picks).size).toBe(picks.length);
      // Each snapshot re-runs k iterations: for long solves the replay stays a small multiple of one solve.
      const cost = picks.reduce((s, k) => s + k, 0);
      expect(cost).toBeLessThan(12 * total + 40 * 40);
    }
  });
});

test('transferablesOf collects each whole buffer once', () => {
  const a = new Float64Array(4);
  const b = new Uint32Array(3);
  const view = new Float64Array(a.buffer, 8, 1);
  const list = transferablesOf({ a, nested: [b, { again: a }], view, n: 1 });
  expect(list).toHaveLength(2);
  expect(list).toContain(a.buffer);
  expect(list).toContain(b.buffer);
});
