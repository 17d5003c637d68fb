// Issue 20 item 5: `--order 2` writes 9-node quads (.msh QUAD9 with 3-node lines on the
// curves, .vtk VTK_BIQUADRATIC_QUAD), the mid-side nodes of boundary edges on the exact
// curves, read back by our readers and by Gmsh when it is installed.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { describe, expect, it } from 'vitest';

import { mshElements, MSH_TYPES, readMsh } from '../../web/lib/io/msh.js';
import { readVtk } from '../../web/lib/io/vtk.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const dir = mkdtempSync(join(tmpdir(), 'crossquad-order2-'));
const run = (args: string[]) => spawnSync(process.execPath, [join(repo, 'bin/crossquad.mjs'), ...args], { cwd: repo, encoding: 'utf8' });

describe('--order 2', () => {
  const msh = join(dir, 'disk2.msh'),
    vtk = join(dir, 'disk2.vtk');
  const r = run(['mesh', 'examples/disk.json', '--order', '2', '--out', msh, '--out', vtk, '--report', '-']);
  const report = JSON.parse(r.stdout);

  it('the disk (unit circle): every mid-side node of a boundary edge on the circle to 1e-9', () => {
    expect(r.status, r.stderr).toBe(0);
    const m = readMsh(readFileSync(msh, 'utf8'));
    const quads = mshElements(m, MSH_TYPES.QUAD9);
    expect(quads.length / 9).toBe(report.quad.quads);
    expect(mshElements(m, MSH_TYPES.QUAD4).length).toBe(0);
    const lines = mshElements(m, MSH_TYPES.LINE3);
    expect(lines.length / 3).toBeGreaterThan(20);
    for (let i = 0; i < lines.length; i += 3) {
      const mid = lines[i + 2]!;
      const radius = Math.hypot(m.positions[2 * mid]!, m.positions[2 * mid + 1]!);
      expect(Math.abs(radius - 1), `line ${i / 3}`).toBeLessThan(1e-9);
      // and between its two ends along the circle
      const a = lines[i]!,
        b = lines[i + 1]!;
      const angle = (v: number): number => Math.atan2(m.positions[2 * v + 1]!, m.positions[2 * v]!);
      const half = Math.abs(Math.atan2(Math.sin(angle(b) - angle(a)), Math.cos(angle(b) - angle(a)))) / 2;
      const toA = Math.abs(Math.atan2(Math.sin(angle(mid) - angle(a)), Math.cos(angle(mid) - angle(a))));
      expect(Math.abs(toA - half)).toBeLessThan(1e-6);
    }
  });

  it('interior mid-side nodes halve their straight edges; every quad keeps its corners counter-clockwise', () => {
    const m = readMsh(readFileSync(msh, 'utf8'));
    const quads = mshElements(m, MSH_TYPES.QUAD9);
    const lines = mshElements(m, MSH_TYPES.LINE3);
    const onCurve = new Set<number>();
    for (let i = 0; i < lines.length; i += 3) onCurve.add(lines[i + 2]!);
    const P = m.positions;
    for (let k = 0; k < quads.length; k += 9) {
      let area = 0;
      for (let j = 0; j < 4; ++j) {
        const a = quads[k + j]!,
          b = quads[k + ((j + 1) % 4)]!,
          mid = quads[k + 4 + j]!;
        area += P[2 * a]! * P[2 * b + 1]! - P[2 * b]! * P[2 * a + 1]!;
        if (onCurve.has(mid)) continue;
        expect(Math.hypot(P[2 * mid]! - (P[2 * a]! + P[2 * b]!) / 2, P[2 * mid + 1]! - (P[2 * a + 1]! + P[2 * b + 1]!) / 2)).toBeLessThan(
          1e-12,
        );
      }
      expect(area).toBeGreaterThan(0);
    }
  });

  it('the .vtk holds VTK_BIQUADRATIC_QUAD cells with the same nodes; Gmsh reads the .msh', () => {
    const v = readVtk(readFileSync(vtk, 'utf8'));
    expect(v.quads9?.length).toBe(9 * report.quad.quads);
    const m = readMsh(readFileSync(msh, 'utf8'));
    expect(Array.from(v.quads9!.subarray(0, 9))).toEqual(Array.from(mshElements(m, MSH_TYPES.QUAD9).subarray(0, 9), (x) => x));
    const gmsh = spawnSync('gmsh', ['-version'], { encoding: 'utf8' });
    if (gmsh.error || gmsh.status !== 0) return;
    const back = join(dir, 'disk2_gmsh.msh');
    const g = spawnSync('gmsh', [msh, '-0', '-format', 'msh41', '-o', back], { encoding: 'utf8' });
    expect(g.status, g.stdout + g.stderr).toBe(0);
    expect(mshElements(readMsh(readFileSync(back, 'utf8')), MSH_TYPES.QUAD9).length / 9).toBe(report.quad.quads);
  });

  it('refuses an order other than 1 or 2', () => {
    const bad = run(['mesh', 'examples/disk.json', '--order', '3', '--out', join(dir, 'x.msh')]);
    expect(bad.status).toBe(2);
    expect(bad.stderr).toMatch(/--order must be 1 or 2/);
  });
});
