// A user installs the package, not the build folder (STYLE.md): pack it, install the
// tarball into an empty project, import it by name from plain Node and mesh a shape.
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { describe, expect, it } from 'vitest';

const repo = fileURLToPath(new URL('../..', import.meta.url));

describe('the npm package', () => {
  it('ships the library, its types, the CLI and the .wasm', () => {
    const [pack] = JSON.parse(
      execFileSync('npm', ['pack', '--dry-run', '--json', '--ignore-scripts'], { cwd: repo, encoding: 'utf8' }),
    ) as [{ files: { path: string }[] }];
    const files = pack.files.map((f) => f.path);
    for (const f of [
      'dist/lib/index.js',
      'dist/lib/index.d.ts',
      'dist/viewer/index.js',
      'dist/viewer/index.d.ts',
      'dist/cli/main.js',
      'dist/bin/crossquad.mjs',
      'bin/crossquad.mjs',
      'build-wasm/crossquad.mjs',
      'build-wasm/crossquad.wasm',
      'build-wasm/crossquad.d.mts',
      'README.md',
    ])
      expect(files).toContain(f);
    expect(files.some((f) => f.startsWith('src/') || f.startsWith('tests/'))).toBe(false);
  });

  it('installs from its tarball and meshes a square when imported by name', () => {
    const dir = mkdtempSync(join(tmpdir(), 'crossquad-pkg-'));
    const tarball = execFileSync('npm', ['pack', '--ignore-scripts', '--pack-destination', dir], { cwd: repo, encoding: 'utf8' })
      .trim()
      .split('\n')
      .pop()!;
    writeFileSync(join(dir, 'package.json'), JSON.stringify({ name: 'user-app', version: '1.0.0', type: 'module', private: true }));
    execFileSync('npm', ['install', '--prefer-offline', '--no-audit', '--no-fund', '--loglevel=error', join(dir, tarball)], {
      cwd: dir,
      encoding: 'utf8',
    });
    writeFileSync(
      join(dir, 'app.mjs'),
      `import { createMesher } from 'crossquad';
const mesher = await createMesher();
const square = ${readFileSync(join(repo, 'examples/unit_square.json'), 'utf8')};
const r = mesher.mesh(square);
console.log(JSON.stringify({ triangles: r.report.triangulation.triangles, blocks: r.report.layout.blocks }));`,
    );
    const out = JSON.parse(execFileSync(process.execPath, ['app.mjs'], { cwd: dir, encoding: 'utf8' })) as {
      triangles: number;
      blocks: number;
    };
    expect(out.triangles).toBeGreaterThan(1000);
    expect(out.blocks).toBe(1);
    // The installed command line: one bundled module that loads the .wasm beside its glue.
    writeFileSync(join(dir, 'square.json'), readFileSync(join(repo, 'examples/unit_square.json'), 'utf8'));
    const report = JSON.parse(
      execFileSync(process.execPath, [join(dir, 'node_modules/crossquad/bin/crossquad.mjs'), 'mesh', 'square.json', '--report', '-'], {
        cwd: dir,
        encoding: 'utf8',
      }),
    ) as { layout: { blocks: number } };
    expect(report.layout.blocks).toBe(1);
  }, 600_000);
});
