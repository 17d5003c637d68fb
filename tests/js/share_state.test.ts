// Issue 19 item 2: a configuration in a link (web/lib/share_state.ts): what goes in
// comes out, a real geometry makes a short enough link, and a damaged link is refused
// with a message that says so.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { describe, expect, it } from 'vitest';

import { decodeShareState, encodeShareState } from '../../web/lib/index.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));

describe('shared links', () => {
  it('round-trips the geometry and the options, in URL-safe text', async () => {
    const geometry = JSON.parse(readFileSync(join(repo, 'examples/aerofoil_3element.json'), 'utf8')) as unknown;
    const options = { size: '0.05', mode: 'separate', method: 'paper-tangent', live: true, tolerance: 1e-7 };
    const text = await encodeShareState({ geometry, options });
    expect(text).toMatch(/^[A-Za-z0-9_-]+$/);
    // Deflated (measured: 5.5 kB of JSON, a 2.9 kB link); base64 alone would make it 4/3 longer.
    expect(text.length).toBeLessThan(0.7 * JSON.stringify(geometry).length);
    const back = await decodeShareState(text);
    expect(back.geometry).toEqual(geometry);
    expect(back.options).toEqual(options);
  });

  it('refuses a cut, a changed or a foreign state with a message', async () => {
    const text = await encodeShareState({ geometry: { curves: [], domains: [] }, options: {} });
    await expect(decodeShareState(text.slice(0, text.length - 4))).rejects.toThrow(/shared link/);
    await expect(decodeShareState('not base64!')).rejects.toThrow(/outside base64url/);
    await expect(decodeShareState('AAAA')).rejects.toThrow(/shared link/);
    const other = await encodeShareState({ geometry: 1 as unknown as object, options: {} });
    await expect(decodeShareState(other)).rejects.toThrow(/no geometry/);
  });
});
