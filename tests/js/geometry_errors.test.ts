// One test per GeometryError kind: the kind is right and the message names the
// curve, loop or domain at fault. Also: weird JSON never crashes with a TypeError.

import { describe, it, expect } from 'vitest';
import { parseGeometry } from '../../web/lib/geometry/parse_geometry.js';
import { GeometryError } from '../../web/lib/geometry/types.js';
import { box, boxIds, circle, expectGeometryError, line } from './geometry_helpers.js';

const square = box('', 0, 0, 4, 4);
const plate = (holes: object[], loops: string[][]) => ({
  curves: [...square, ...holes],
  domains: [{ id: 'plate', loops: [boxIds(''), ...loops] }],
});

describe('geometry errors', () => {
  it('syntax: not JSON', () => {
    expectGeometryError('{"curves": [', 'syntax', 'not valid JSON');
  });

  it('syntax: a field of the wrong type is named', () => {
    expectGeometryError({ curves: 5, domains: [] }, 'syntax', '"curves"');
    expectGeometryError(
      {
        curves: [
          {
            id: 'x',
            type: 'line',
            points: [
              [0, 0],
              [1, 'a'],
            ],
          },
        ],
        domains: [{ id: 'd', loops: [['x']] }],
      },
      'syntax',
      'curve "x"',
      'points[1][1]',
    );
    expectGeometryError(
      { curves: [{ id: 'k', type: 'bezier', points: [] }], domains: [{ id: 'd', loops: [['k']] }] },
      'syntax',
      'curve "k"',
      '"type"',
    );
    expectGeometryError({ curves: [line('a', [0, 0], [1, 0])], domains: [{ id: 'd', loops: 'a' }] }, 'syntax', 'domain "d"', '"loops"');
    expectGeometryError(
      { curves: [{ ...line('a', [0, 0], [1, 0]), size: -1 }], domains: [{ id: 'd', loops: [['a']] }] },
      'syntax',
      'curve "a"',
      '"size"',
    );
  });

  it('never throws anything but GeometryError on odd values', () => {
    const odd: unknown[] = [
      null,
      0,
      'null',
      '[]',
      [],
      {},
      { curves: null },
      { curves: [null], domains: [] },
      { curves: [{}], domains: [{}] },
      { curves: [{ id: 'a', type: 'arc' }], domains: [] },
      { curves: [{ id: 'a', type: 'svg', d: 7 }], domains: [] },
      { curves: [line('a', [0, 0], [1, 0])], domains: [{ id: 'd', loops: [[3]] }] },
      { curves: [line('a', [0, 0], [1, 0])], domains: [null] },
      { curves: [{ id: 'a', type: 'polyline', points: [[0, 0, 0]] }], domains: [] },
      { name: 3, curves: [], domains: [] },
    ];
    for (const v of odd) expect(() => parseGeometry(v)).toThrow(GeometryError);
  });

  it('empty: no curves, no domains, an empty loop', () => {
    expectGeometryError({ curves: [], domains: [] }, 'empty', 'no curves');
    expectGeometryError('  \n', 'empty', 'input is empty');
    expectGeometryError({ curves: square, domains: [] }, 'empty', 'no domains');
    expectGeometryError({ curves: square, domains: [{ id: 'hollow', loops: [] }] }, 'empty', 'domain "hollow"');
    expectGeometryError({ curves: square, domains: [{ id: 'd', loops: [boxIds(''), []] }] }, 'empty', 'loop 2 of domain "d"');
  });

  it('duplicate-id: two curves, or two domains, with one id', () => {
    expectGeometryError(
      { curves: [...square, line('t', [0, 0], [3, 3])], domains: [{ id: 'd', loops: [boxIds('')] }] },
      'duplicate-id',
      'curve id "t"',
    );
    expectGeometryError(
      {
        curves: square,
        domains: [
          { id: 'd', loops: [boxIds('')] },
          { id: 'd', loops: [boxIds('')] },
        ],
      },
      'duplicate-id',
      'domain id "d"',
    );
  });

  it('unknown-id: a loop lists a curve that does not exist', () => {
    expectGeometryError(plate([], [['ghost']]), 'unknown-id', '"ghost"', 'loop 2 of domain "plate"');
  });

  it('non-finite: NaN or Infinity anywhere', () => {
    expectGeometryError({ curves: [line('nan', [0, 0], [NaN, 1])], domains: [{ id: 'd', loops: [['nan']] }] }, 'non-finite', 'curve "nan"');
    expectGeometryError(
      '{"curves":[{"id":"big","type":"arc","center":[0,0],"radius":1e999}],"domains":[{"id":"d","loops":[["big"]]}]}',
      'non-finite',
      'curve "big"',
      'radius',
    );
    expectGeometryError(
      { curves: [{ id: 'inf', type: 'svg', d: 'M0 0 L 1e400 0' }], domains: [{ id: 'd', loops: [['inf']] }] },
      'non-finite',
      'svg curve "inf"',
    );
  });

  it('zero-length: a curve whose ends coincide', () => {
    expectGeometryError(plate([line('dot', [1, 1], [1, 1])], [['dot']]), 'zero-length', 'curve "dot"');
    expectGeometryError(
      plate(
        [
          {
            id: 'pts',
            type: 'polyline',
            points: [
              [1, 1],
              [1, 1],
              [1, 1],
            ],
          },
        ],
        [['pts']],
      ),
      'zero-length',
      'curve "pts"',
    );
    expectGeometryError(plate([{ id: 'none', type: 'svg', d: 'M 1 1 L 1 1' }], [['none']]), 'zero-length', 'svg curve "none"');
  });

  it('too-few-points: polyline and spline without enough distinct points', () => {
    expectGeometryError(
      plate(
        [
          {
            id: 'spl',
            type: 'spline',
            points: [
              [1, 1],
              [2, 2],
            ],
          },
        ],
        [['spl']],
      ),
      'too-few-points',
      'curve "spl"',
    );
    expectGeometryError(
      plate(
        [
          {
            id: 'ring',
            type: 'polyline',
            points: [
              [1, 1],
              [2, 2],
              [2, 2],
              [1, 1],
            ],
          },
        ],
        [['ring']],
      ),
      'too-few-points',
      'curve "ring"',
    );
    expectGeometryError(plate([{ id: 'one', type: 'polyline', points: [[1, 1]] }], [['one']]), 'too-few-points', 'curve "one"');
  });

  it('bad-arc: radius <= 0, zero sweep, more than a full turn', () => {
    expectGeometryError(plate([{ ...circle('r0', [2, 2], 0) }], [['r0']]), 'bad-arc', 'arc "r0"', 'radius');
    expectGeometryError(plate([{ ...circle('neg', [2, 2], -1) }], [['neg']]), 'bad-arc', 'arc "neg"');
    expectGeometryError(
      plate([{ id: 'flat', type: 'arc', center: [2, 2], radius: 1, start_deg: 45, end_deg: 45 }], [['flat']]),
      'bad-arc',
      'arc "flat"',
      'zero sweep',
    );
    expectGeometryError(
      plate([{ id: 'wind', type: 'arc', center: [2, 2], radius: 1, start_deg: 0, end_deg: 720 }], [['wind']]),
      'bad-arc',
      'arc "wind"',
    );
  });

  it('bad-svg: unknown command, missing numbers, not starting with M', () => {
    const svg = (d: string) => plate([{ id: 'path', type: 'svg', d }], [['path']]);
    expectGeometryError(svg('M 1 1 X 2 2'), 'bad-svg', 'svg curve "path"', '"X"');
    expectGeometryError(svg('M 1 1 L 2'), 'bad-svg', 'svg curve "path"', 'number');
    expectGeometryError(svg('L 1 1 2 2'), 'bad-svg', 'svg curve "path"', 'start with M');
    expectGeometryError(svg('M1 1 A 1 1 0 2 1 2 2'), 'bad-svg', 'svg curve "path"', 'flag');
    expectGeometryError(svg(''), 'bad-svg', 'svg curve "path"');
  });

  it('open-loop: names the loop, the domain and the two curves that do not meet', () => {
    const curves = [
      line('bottom', [0, 0], [2, 0]),
      line('right', [2, 0], [2, 2]),
      line('top', [2, 2], [0, 2]),
      line('left', [0, 3], [0, 0]),
    ];
    const e = expectGeometryError(
      { curves, domains: [{ id: 'plate', loops: [['bottom', 'right', 'top', 'left']] }] },
      'open-loop',
      'loop 1 of domain "plate"',
      'curve "top"',
      'curve "left"',
    );
    expect(e.message).toContain('(0, 2)');
    expectGeometryError(plate([line('stick', [1, 1], [2, 2])], [['stick']]), 'open-loop', 'loop 2 of domain "plate"', '"stick"');
    expectGeometryError(plate([circle('c', [2, 2], 1), line('x', [3, 2], [3.5, 2])], [['c', 'x']]), 'open-loop', '"c"', 'on its own');
  });

  it('loop-twice: a loop, or a curve, listed twice in a domain', () => {
    expectGeometryError(plate([circle('h', [2, 2], 1)], [['h'], ['h']]), 'loop-twice', 'domain "plate"', '"h"', 'loops 2 and 3');
    expectGeometryError(
      { curves: square, domains: [{ id: 'sq', loops: [['b', 'r', 't', 'l', 'b']] }] },
      'loop-twice',
      'domain "sq"',
      '"b"',
    );
  });

  it('curve-used-thrice: three domains list one curve', () => {
    const d = (id: string) => ({ id, loops: [['c']] });
    expectGeometryError(
      { curves: [circle('c', [0, 0], 1)], domains: [d('a'), d('b'), d('third')] },
      'curve-used-thrice',
      'curve "c"',
      '"third"',
    );
  });

  it('self-intersection: a bow-tie loop, a curve crossing itself, a loop folding back', () => {
    const bow = [line('a', [0, 0], [2, 2]), line('b', [2, 2], [2, 0]), line('c', [2, 0], [0, 2]), line('d', [0, 2], [0, 0])];
    expectGeometryError(
      { curves: bow, domains: [{ id: 'bow', loops: [['a', 'b', 'c', 'd']] }] },
      'self-intersection',
      'loop 1 of domain "bow"',
      '"a"',
      '"c"',
    );
    expectGeometryError(
      {
        curves: [
          {
            id: 'eight',
            type: 'polyline',
            points: [
              [0, 0],
              [2, 2],
              [2, 0],
              [0, 2],
              [0, 0],
            ],
          },
        ],
        domains: [{ id: 'd', loops: [['eight']] }],
      },
      'self-intersection',
      'curve "eight"',
    );
    const spike = [line('a', [0, 0], [2, 0]), line('b', [2, 0], [1, 0]), line('c', [1, 0], [1, 1]), line('d', [1, 1], [0, 0])];
    expectGeometryError(
      { curves: spike, domains: [{ id: 'spike', loops: [['a', 'b', 'c', 'd']] }] },
      'self-intersection',
      'domain "spike"',
    );
    const pinch = [
      line('a', [0, 0], [1, 0]),
      line('b', [1, 0], [1, 1]),
      line('c', [1, 1], [2, 1]),
      line('d', [2, 1], [2, 2]),
      line('e', [2, 2], [1, 2]),
      line('f', [1, 2], [1, 1]),
      line('g', [1, 1], [0, 1]),
      line('h', [0, 1], [0, 0]),
    ];
    expectGeometryError(
      { curves: pinch, domains: [{ id: 'pinch', loops: [['a', 'b', 'c', 'd', 'e', 'f', 'g', 'h']] }] },
      'self-intersection',
      'loop 1 of domain "pinch"',
      'twice',
      '(1, 1)',
    );
  });

  it('hole-outside: a hole outside its domain, crossing or touching the outer boundary', () => {
    expectGeometryError(plate([circle('far', [10, 10], 1)], [['far']]), 'hole-outside', 'loop 2 of domain "plate"');
    expectGeometryError(plate([circle('cross', [4, 2], 1)], [['cross']]), 'hole-outside', 'loop 2 of domain "plate"', '"cross"');
    // a square hole whose corner lies on the outer boundary
    const touching = [line('h1', [2, 0], [3, 1]), line('h2', [3, 1], [2, 2]), line('h3', [2, 2], [1, 1]), line('h4', [1, 1], [2, 0])];
    expectGeometryError(plate(touching, [['h1', 'h2', 'h3', 'h4']]), 'hole-outside', 'loop 2 of domain "plate"', 'touches');
    const tangent = [line('g1', [1, 1], [3, 1]), line('g2', [3, 1], [3, 4]), line('g3', [3, 4], [1, 4]), line('g4', [1, 4], [1, 1])];
    expectGeometryError(plate(tangent, [['g1', 'g2', 'g3', 'g4']]), 'hole-outside', 'domain "plate"');
    // a circle tangent to the outer boundary: its chords never reach the line, the exact curve does
    expectGeometryError(plate([circle('kiss', [2, 1.3], 1.3)], [['kiss']]), 'hole-outside', 'domain "plate"', '"kiss"', '"b"');
    // but a hole a hair's breadth away (1e-4) is valid
    expect(() => parseGeometry(plate([circle('near', [2, 1.3001], 1.3)], [['near']]))).not.toThrow();
  });

  it('holes-overlap: crossing holes, nested holes, touching holes', () => {
    expectGeometryError(
      plate([circle('h1', [1.5, 2], 1), circle('h2', [2.5, 2], 1)], [['h1'], ['h2']]),
      'holes-overlap',
      'domain "plate"',
      '"h1"',
      '"h2"',
    );
    expectGeometryError(
      plate([circle('big', [2, 2], 1.5), circle('small', [2, 2], 0.5)], [['big'], ['small']]),
      'holes-overlap',
      'holes 2 and 3 of domain "plate"',
    );
    expectGeometryError(
      plate([circle('p', [1.5, 2], 0.5), circle('q', [2.5, 2], 0.5)], [['p'], ['q']]),
      'holes-overlap',
      'domain "plate"',
      '"p"',
      '"q"',
    );
    expectGeometryError(
      plate([circle('p', [1.5, 2], 0.5), circle('q', [1.5 + Math.cos(0.3), 2 + Math.sin(0.3)], 0.5)], [['p'], ['q']]),
      'holes-overlap',
      'domain "plate"',
      '"p"',
      '"q"',
    );
  });

  it('overlapping-domains: crossing, nested and identical domains', () => {
    const a = box('a', 0, 0, 2, 2);
    const b = box('b', 1, 1, 3, 3);
    expectGeometryError(
      {
        curves: [...a, ...b],
        domains: [
          { id: 'A', loops: [boxIds('a')] },
          { id: 'B', loops: [boxIds('b')] },
        ],
      },
      'overlapping-domains',
      '"A"',
      '"B"',
    );
    const inner = box('i', 0.5, 0.5, 1, 1);
    expectGeometryError(
      {
        curves: [...a, ...inner],
        domains: [
          { id: 'outer', loops: [boxIds('a')] },
          { id: 'inner', loops: [boxIds('i')] },
        ],
      },
      'overlapping-domains',
      '"inner"',
      '"outer"',
    );
    expectGeometryError(
      {
        curves: a,
        domains: [
          { id: 'one', loops: [boxIds('a')] },
          { id: 'two', loops: [boxIds('a')] },
        ],
      },
      'overlapping-domains',
      '"one"',
      '"two"',
    );
    expectGeometryError(
      {
        curves: [circle('c', [0, 0], 1), circle('k', [0, 0], 2)],
        domains: [
          { id: 'ring', loops: [['k'], ['c']] },
          { id: 'big', loops: [['k']] },
        ],
      },
      'overlapping-domains',
      '"big"',
    );
  });

  it('too-large: input over 50 MB is refused before parsing', () => {
    const huge = '{"curves": [' + ' '.repeat(50 * 1024 * 1024) + ']}';
    expectGeometryError(huge, 'too-large', '50 MB');
  });

  it('the option cornerAngleDeg is checked', () => {
    expect(() => parseGeometry({ curves: square, domains: [{ id: 'd', loops: [boxIds('')] }] }, { cornerAngleDeg: -5 })).toThrow(
      /cornerAngleDeg/,
    );
  });
});
