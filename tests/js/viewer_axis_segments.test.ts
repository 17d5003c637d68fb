// The mirror-axis layer of the demo: each axis clipped to the (widened) bounding box.
import { describe, expect, it } from 'vitest';

import { axisSegments } from '../../web/viewer/stage_data.js';

describe('axisSegments', () => {
  it('clips vertical, horizontal and slanted axes to the widened box, and drops one that misses it', () => {
    const s = axisSegments(
      [
        { point: [2, 1], direction: [0, 1] },
        { point: [2, 1], direction: [1, 0] },
        { point: [0, 0], direction: [Math.SQRT1_2, Math.SQRT1_2] },
        { point: [9, 9], direction: [0, 1] },
      ],
      [0, 0],
      [4, 2],
      0.5,
    );
    expect(s.length).toBe(12);
    expect(Array.from(s.slice(0, 4))).toEqual([2, -0.5, 2, 2.5]);
    expect(Array.from(s.slice(4, 8))).toEqual([-0.5, 1, 4.5, 1]);
    // y = x enters at (-0.5, -0.5) and leaves through the top at y = 2.5.
    const slanted = Array.from(s.slice(8, 12));
    [-0.5, -0.5, 2.5, 2.5].forEach((v, i) => expect(slanted[i]).toBeCloseTo(v, 12));
  });
});
