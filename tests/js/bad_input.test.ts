// Bad input (issue 8, item 3): one test per kind of invalid geometry of
// ../shared/CONTRACT.md section 1, plus duplicate ids, a loop listed twice, a curve in
// three domains, overlapping holes, a hole touching the outer boundary, non-finite
// numbers, empty input and a 100 MB input. Each goes through the public library
// (a typed error whose kind and message name the fault) and through the CLI (exit 2,
// the message on stderr, nothing on stdout).
//
// No wall-clock bound decides an outcome (a loaded machine may take minutes on what
// takes a second alone): "refused at once" is checked on the work done before the
// refusal (the input is never parsed, the points never read, the file never read).
import { spawn } from 'node:child_process';
import { mkdtempSync, rmSync, statSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { afterAll, beforeAll, describe, expect, it, vi } from 'vitest';

import { createMesher, GeometryError, isInputError, parseGeometry, type GeometryErrorKind, type Mesher } from '../../web/lib/index.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const cli = join(repo, 'bin/crossquad.mjs');
/** Only a true hang: no answer after this long (ms), never a slow run. */
const HANG_MS = 600_000;

type P = [number, number];
const line = (id: string, a: P, b: P) => ({ id, type: 'line', points: [a, b] });
const circle = (id: string, c: P, r: number) => ({ id, type: 'arc', center: c, radius: r, start_deg: 0, end_deg: 360 });
function box(prefix: string, x0: number, y0: number, x1: number, y1: number) {
  return [
    line(`${prefix}b`, [x0, y0], [x1, y0]),
    line(`${prefix}r`, [x1, y0], [x1, y1]),
    line(`${prefix}t`, [x1, y1], [x0, y1]),
    line(`${prefix}l`, [x0, y1], [x0, y0]),
  ];
}
const ids = (prefix: string) => [`${prefix}b`, `${prefix}r`, `${prefix}t`, `${prefix}l`];
/** A 4 x 4 plate with extra curves and hole loops. */
const plate = (extra: object[], holes: string[][]) => ({
  curves: [...box('', 0, 0, 4, 4), ...extra],
  domains: [{ id: 'plate', loops: [ids(''), ...holes] }],
});

interface BadCase {
  name: string;
  /** The geometry: an object (serialised for the CLI) or the exact text. */
  input: object | string;
  kind: GeometryErrorKind;
  /** Strings the message must contain (the curve / loop / domain at fault). */
  names: string[];
  /** What the CLI must say when the text differs from the object (NaN has no JSON). */
  cliNames?: string[];
}

const CASES: BadCase[] = [
  // CONTRACT.md section 1, in its order.
  { name: 'unknown id', input: plate([], [['ghost']]), kind: 'unknown-id', names: ['"ghost"', 'loop 2 of domain "plate"'] },
  {
    name: 'open loop',
    input: {
      curves: [line('bottom', [0, 0], [2, 0]), line('right', [2, 0], [2, 2]), line('top', [2, 2], [0, 2]), line('left', [0, 3], [0, 0])],
      domains: [{ id: 'sq', loops: [['bottom', 'right', 'top', 'left']] }],
    },
    kind: 'open-loop',
    names: ['loop 1 of domain "sq"', '"top"', '"left"'],
  },
  {
    name: 'self-intersection (bow tie)',
    input: {
      curves: [line('a', [0, 0], [2, 2]), line('b', [2, 2], [2, 0]), line('c', [2, 0], [0, 2]), line('d', [0, 2], [0, 0])],
      domains: [{ id: 'bow', loops: [['a', 'b', 'c', 'd']] }],
    },
    kind: 'self-intersection',
    names: ['domain "bow"', '"a"', '"c"'],
  },
  {
    name: 'hole outside its domain',
    input: plate([circle('far', [10, 10], 1)], [['far']]),
    kind: 'hole-outside',
    names: ['loop 2 of domain "plate"'],
  },
  {
    name: 'overlapping domains',
    input: {
      curves: [...box('a', 0, 0, 2, 2), ...box('b', 1, 1, 3, 3)],
      domains: [
        { id: 'A', loops: [ids('a')] },
        { id: 'B', loops: [ids('b')] },
      ],
    },
    kind: 'overlapping-domains',
    names: ['"A"', '"B"'],
  },
  {
    name: 'NaN',
    input: {
      curves: [line('nan', [0, 0], [NaN, 1]), line('n2', [NaN, 1], [0, 1]), line('n3', [0, 1], [0, 0])],
      domains: [{ id: 'd', loops: [['nan', 'n2', 'n3']] }],
    },
    kind: 'non-finite',
    names: ['curve "nan"'],
    // JSON has no NaN: the file carries the literal, which is not JSON.
    cliNames: ['not valid JSON'],
  },
  { name: 'zero-length curve', input: plate([line('dot', [1, 1], [1, 1])], [['dot']]), kind: 'zero-length', names: ['curve "dot"'] },
  {
    name: 'fewer than 3 distinct points',
    input: plate(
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
    kind: 'too-few-points',
    names: ['curve "ring"'],
  },
  // Issue 8, item 3.
  {
    name: 'duplicate curve ids',
    input: { curves: [...box('', 0, 0, 4, 4), line('t', [0, 0], [3, 3])], domains: [{ id: 'd', loops: [ids('')] }] },
    kind: 'duplicate-id',
    names: ['curve id "t"'],
  },
  {
    name: 'a loop listed twice',
    input: plate([circle('h', [2, 2], 1)], [['h'], ['h']]),
    kind: 'loop-twice',
    names: ['domain "plate"', '"h"'],
  },
  {
    name: 'a curve used by three domains',
    input: {
      curves: [circle('c', [0, 0], 1)],
      domains: [
        { id: 'a', loops: [['c']] },
        { id: 'b', loops: [['c']] },
        { id: 'third', loops: [['c']] },
      ],
    },
    kind: 'curve-used-thrice',
    names: ['curve "c"', '"third"'],
  },
  {
    name: 'overlapping holes',
    input: plate([circle('h1', [1.5, 2], 1), circle('h2', [2.5, 2], 1)], [['h1'], ['h2']]),
    kind: 'holes-overlap',
    names: ['domain "plate"', '"h1"', '"h2"'],
  },
  {
    name: 'a hole touching the outer boundary',
    input: plate(
      [line('h1', [2, 0], [3, 1]), line('h2', [3, 1], [2, 2]), line('h3', [2, 2], [1, 1]), line('h4', [1, 1], [2, 0])],
      [['h1', 'h2', 'h3', 'h4']],
    ),
    kind: 'hole-outside',
    names: ['loop 2 of domain "plate"', 'touches'],
  },
  {
    name: 'non-finite numbers (1e999 = Infinity)',
    input: '{"curves":[{"id":"big","type":"arc","center":[0,0],"radius":1e999}],"domains":[{"id":"d","loops":[["big"]]}]}',
    kind: 'non-finite',
    names: ['curve "big"', 'radius'],
  },
  {
    name: 'non-finite numbers (Infinity in an object)',
    input: plate([circle('inf', [2, Infinity], 1)], [['inf']]),
    kind: 'non-finite',
    names: ['curve "inf"'],
    cliNames: ['curve "inf"'], // JSON.stringify writes null: a wrong type, still named
  },
  { name: 'empty input', input: '', kind: 'empty', names: ['empty'] },
  { name: 'empty geometry', input: { curves: [], domains: [] }, kind: 'empty', names: ['no curves'] },
];

let mesher: Mesher;
let dir: string;
beforeAll(async () => {
  mesher = await createMesher();
  dir = mkdtempSync(join(tmpdir(), 'crossquad-bad-input-'));
}, HANG_MS);
afterAll(() => rmSync(dir, { recursive: true, force: true }), HANG_MS);

function thrown(f: () => unknown): unknown {
  try {
    f();
  } catch (e) {
    return e;
  }
  return undefined;
}

function runCli(args: string[]): Promise<{ status: number | null; stdout: string; stderr: string }> {
  return new Promise((resolve) => {
    const child = spawn(process.execPath, [cli, ...args], { cwd: repo });
    let stdout = '';
    let stderr = '';
    child.stdout.on('data', (d) => (stdout += d));
    child.stderr.on('data', (d) => (stderr += d));
    const timer = setTimeout(() => child.kill('SIGKILL'), HANG_MS); // a hang guard only
    child.on('close', (status) => {
      clearTimeout(timer);
      resolve({ status, stdout, stderr });
    });
  });
}

const text = (input: object | string): string =>
  typeof input === 'string'
    ? input
    : JSON.stringify(input, (_k, v) => (typeof v === 'number' && Number.isNaN(v) ? '__NaN__' : v)).replace(/"__NaN__"/g, 'NaN');

describe('bad input through the library', () => {
  it.each(CASES)('$name: a GeometryError naming the fault', ({ input, kind, names }) => {
    const e = thrown(() => mesher.mesh(input));
    expect(e, 'mesh() must throw').toBeInstanceOf(GeometryError);
    expect(isInputError(e)).toBe(true);
    const err = e as GeometryError;
    expect(err.kind, err.message).toBe(kind);
    for (const n of names) expect(err.message).toContain(n);
    // parseGeometry alone gives the same error.
    expect((thrown(() => parseGeometry(input)) as GeometryError).message).toBe(err.message);
  });

  it('a 100 MB input string is refused at once', () => {
    const huge = '{"name": "huge", "curves": [' + ' '.repeat(100 * 1024 * 1024) + ']}';
    // "At once": refused on its length, before it is parsed.
    const parse = vi.spyOn(JSON, 'parse');
    let e: GeometryError;
    try {
      e = thrown(() => mesher.mesh(huge)) as GeometryError;
      expect(parse.mock.calls.filter(([t]) => typeof t === 'string' && t.length >= huge.length).length, 'the 100 MB text was parsed').toBe(
        0,
      );
    } finally {
      parse.mockRestore();
    }
    expect(e).toBeInstanceOf(GeometryError);
    expect(e.kind).toBe('too-large');
    expect(e.message).toMatch(/MB/);
  });

  it('a 100 MB geometry already parsed (millions of points) is refused without freezing', () => {
    const n = 5_000_000; // about 100 MB as JSON text
    const points: [number, number][] = new Array(n);
    for (let i = 0; i < n; i++) {
      const a = (2 * Math.PI * i) / n;
      points[i] = [Math.cos(a), Math.sin(a)];
    }
    points[n - 1] = points[0]!;
    // "Without freezing": refused on the number of points, before they are read (a
    // check that read them, or a mesh of them, would touch millions).
    let read = 0;
    const counted = new Proxy(points, {
      get(target, key, receiver) {
        if (typeof key === 'string' && /^\d+$/.test(key)) ++read;
        return Reflect.get(target, key, receiver) as unknown;
      },
    });
    const e = thrown(() =>
      mesher.mesh({ curves: [{ id: 'ring', type: 'polyline', points: counted }], domains: [{ id: 'd', loops: [['ring']] }] }),
    ) as GeometryError;
    expect(e).toBeInstanceOf(GeometryError);
    expect(e.kind).toBe('too-large');
    expect(e.message).toContain('curve "ring"');
    expect(read, 'points read before the refusal').toBeLessThan(1000);
  });

  it('the mesher still works after every bad input', () => {
    const r = mesher.mesh({ curves: box('', 0, 0, 1, 1), domains: [{ id: 'sq', loops: [ids('')] }] }, { backgroundSize: 0.1 });
    expect(r.triangulation.triangles.length).toBeGreaterThan(0);
  });
});

describe('bad input through the CLI', () => {
  it.each(CASES)('$name: exit 2, the fault on stderr', async ({ name, input, names, cliNames }) => {
    const file = join(dir, `${name.replace(/\W+/g, '_')}.json`);
    writeFileSync(file, text(input));
    const r = await runCli(['mesh', file, '--report', '-']);
    expect(r.status, r.stderr).toBe(2);
    expect(r.stdout).toBe('');
    expect(r.stderr).toMatch(/^crossquad: bad input: /);
    for (const n of cliNames ?? names) expect(r.stderr).toContain(n);
  });

  it('a 100 MB file: exit 2 at once, naming the limit', async () => {
    const file = join(dir, 'huge.json');
    writeFileSync(file, '{"name": "huge", "curves": [' + ' '.repeat(100 * 1024 * 1024) + ']}');
    const r = await runCli(['mesh', file, '--report', '-']);
    expect(r.status, r.stderr).toBe(2);
    expect(r.stdout).toBe('');
    expect(r.stderr).toMatch(/huge\.json/);
    expect(r.stderr).toMatch(/limit/);
    // "At once": refused on the size of the file (the message gives it in bytes), not
    // after reading or parsing it.
    expect(r.stderr).toContain(String(statSync(file).size));
    rmSync(file);
  });

  it('a missing file: exit 2, naming it', async () => {
    const r = await runCli(['mesh', join(dir, 'nope.json')]);
    expect(r.status, r.stderr).toBe(2);
    expect(r.stderr).toContain('nope.json');
  });
});
