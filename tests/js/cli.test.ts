// The command line of ../shared/CONTRACT.md section 2, run as a user runs it: the
// compiled CLI (dist/) on every example, with its exit codes and report.
import { execFileSync, spawnSync } from 'node:child_process';
import { mkdtempSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

import { describe, expect, it } from 'vitest';

import { assertReportMatchesSchema } from './setup/report_validation.js';

const repo = fileURLToPath(new URL('../..', import.meta.url));
const cli = join(repo, 'bin/crossquad.mjs');
const examples = readdirSync(join(repo, 'examples'))
  .filter((f) => f.endsWith('.json'))
  .sort();

/**
 * A fuzz input whose block layout the partition stage cannot complete at the default
 * background size (a face with 5 corners it has to refuse): the default run meshes
 * after a retry on another background size (background_retry.ts) and says so; with
 * --retries 0 it fails with exit 1 and still prints the report of the stages before.
 * Every example meshes at the first attempt.
 */
// Fuzz arcs_splines-s1-i1461: at the default background size the quad stage's cover
// check refuses the mesh (its quads cover 0.9 % less than the domain); another size
// meshes. (random_simple-s2-i1324 was this input until session 11 made the layout
// graph planar; arcs_splines-s1-i1038 until a curved edge balanced far below its
// count got its count back; star-s7-i153 until faces of 5 corners got block patterns.)
const FIRST_ATTEMPT_REFUSED = 'tests/regressions/retried/arcs_splines-s1-i1461.json';

function run(args: string[]): { status: number; stdout: string; stderr: string } {
  const r = spawnSync(process.execPath, [cli, ...args], { cwd: repo, encoding: 'utf8', timeout: 600_000 });
  return { status: r.status ?? -1, stdout: r.stdout, stderr: r.stderr };
}

describe('crossquad mesh', () => {
  it('retries a layout refused at the first attempt and reports it; --retries 0 fails with exit 1', () => {
    const r = run(['mesh', FIRST_ATTEMPT_REFUSED, '--report', '-']);
    expect(r.status, r.stderr).toBe(0);
    const report = JSON.parse(r.stdout);
    assertReportMatchesSchema(report, 'the report of a retried run');
    expect(report.quad.inverted).toBe(0);
    expect(report.quad.conforming).toBe(true);
    expect(report.retries.length).toBeGreaterThan(0);
    expect(report.retries[0].stage).toBe('quads');
    expect(report.retries[0].error).toMatch(/^quad mesh: /);
    expect(report.warnings[0]).toMatch(/^meshed with background size .* after \d+ failed attempt/);
    expect(r.stderr).toMatch(/warning: meshed with background size/);
    const first = run(['mesh', FIRST_ATTEMPT_REFUSED, '--retries', '0', '--report', '-']);
    expect(first.status).toBe(1);
    const refused = JSON.parse(first.stdout);
    assertReportMatchesSchema(refused, 'the report of a failed run');
    expect(refused.error.message).toMatch(/^quad mesh: /);
    expect(refused.error.message).not.toMatch(/also failed/);
    expect(refused.retries).toEqual([]);
    expect(first.stderr).toMatch(/internal error: quad mesh: /);
  });

  it('--size-field takes the geometry\'s "sizeField" as JSON: finer at the hole, and a bad one exits 2 naming it', () => {
    const plain = JSON.parse(run(['mesh', 'examples/plate_with_hole.json', '--report', '-']).stdout);
    const field = '{"type": "distance", "curves": ["hole"], "sizeMin": 0.015, "sizeMax": 0.12, "distMin": 0.05, "distMax": 0.6}';
    const r = run(['mesh', 'examples/plate_with_hole.json', '--size-field', field, '--report', '-']);
    expect(r.status, r.stderr).toBe(0);
    const sized = JSON.parse(r.stdout);
    assertReportMatchesSchema(sized, 'the report of a run with a size field');
    expect(sized.quad.quads).toBeGreaterThan(1.5 * plain.quad.quads);
    expect(sized.options.symmetry).toBe(false);
    const notJson = run(['mesh', 'examples/plate_with_hole.json', '--size-field', '{type: distance']);
    expect(notJson.status).toBe(2);
    expect(notJson.stderr).toMatch(/--size-field must be a JSON object/);
    const unknown = run(['mesh', 'examples/plate_with_hole.json', '--size-field', field.replace('hole', 'rim')]);
    expect(unknown.status).toBe(2);
    expect(unknown.stderr).toMatch(/"sizeField": curve "rim" is not defined/);
  });

  it('has the paper cases as examples', () => {
    for (const name of [
      'unit_square',
      'disk',
      'l_shape',
      'rect_two_quarter_circles_sym',
      'rect_two_quarter_circles_asym_13',
      'rect_two_quarter_circles_asym_16',
      'plate_with_hole',
      'aerofoil_3element',
      'two_domains_shared_curve',
      'symmetric_holes',
    ])
      expect(examples).toContain(`${name}.json`);
  });

  it.each(examples)('prints a valid report for %s', (file) => {
    const r = run(['mesh', `examples/${file}`, '--report', '-']);
    const report = JSON.parse(r.stdout);
    expect(r.status, r.stderr).toBe(0);
    assertReportMatchesSchema(report, `the report of ${file}`);
    expect(report.quad.triangles).toBe(0);
    expect(report.quad.inverted).toBe(0);
    expect(report.quad.conforming).toBe(true);
    expect(report.retries, 'meshes at the first attempt').toEqual([]);
    const geometry = JSON.parse(readFileSync(join(repo, 'examples', file), 'utf8'));
    expect(report.input.domains).toBe(geometry.domains.length);
    expect(report.input.curves).toBe(geometry.curves.length);
    expect(report.options.mode).toBe('joint');
    const t = report.triangulation;
    expect(t.triangles).toBeGreaterThan(100);
    expect(t.vertices).toBeGreaterThan(50);
    expect(t.minAngleDeg).toBeGreaterThanOrEqual(20);
    expect(t.obtuseOppositeConstrained).toBe(0);
    expect(t.maxEdgeOverH).toBeLessThanOrEqual(2);
    expect(report.timingsMs.total).toBeGreaterThan(0);
  });

  it('honours --size and --background-size', () => {
    const coarse = JSON.parse(run(['mesh', 'examples/unit_square.json', '--background-size', '0.1', '--report', '-']).stdout);
    const fine = JSON.parse(
      run(['mesh', 'examples/unit_square.json', '--background-size', '0.05', '--size', '0.2', '--report', '-']).stdout,
    );
    expect(coarse.options.backgroundSize).toBe(0.1);
    expect(fine.options.size).toBe(0.2);
    // Halving h about quadruples the triangle count.
    expect(fine.triangulation.triangles / coarse.triangulation.triangles).toBeGreaterThan(3);
    expect(fine.triangulation.triangles / coarse.triangulation.triangles).toBeLessThan(5);
  });

  it('writes the report to a file and every output format', () => {
    const dir = mkdtempSync(join(tmpdir(), 'crossquad-cli-'));
    const outs = ['m.json', 'm.svg', 'm.layout.svg', 'm.triangulation.svg', 'm.msh', 'm.vtk'].map((f) => join(dir, f));
    const r = run(['mesh', 'examples/plate_with_hole.json', '--report', join(dir, 'r.json'), ...outs.flatMap((f) => ['--out', f])]);
    expect(r.status, r.stderr).toBe(0);
    expect(r.stdout).toBe('');
    const report = JSON.parse(readFileSync(join(dir, 'r.json'), 'utf8'));
    const out = JSON.parse(readFileSync(join(dir, 'm.json'), 'utf8'));
    expect(out.triangulation.triangles.length).toBe(3 * report.triangulation.triangles);
    expect(out.triangulation.positions.length).toBe(2 * report.triangulation.vertices);
    expect(out.quads.quads.length).toBe(4 * report.quad.quads);
    expect(out.layout.blocks.length).toBe(report.layout.blocks);
    expect(out.separatrices.length).toBe(report.layout.separatrices);
    expect(out.field.representationVectors.length).toBe(2 * report.triangulation.vertices);
    for (const f of ['m.svg', 'm.layout.svg', 'm.triangulation.svg']) {
      const svg = readFileSync(join(dir, f), 'utf8');
      expect(svg.startsWith('<svg'), f).toBe(true);
      expect(svg.match(/<path /g)!.length, f).toBeGreaterThanOrEqual(2);
    }
    expect(readFileSync(join(dir, 'm.msh'), 'utf8')).toMatch(/^\$MeshFormat\n4\.1 0 8/);
    expect(readFileSync(join(dir, 'm.vtk'), 'utf8')).toMatch(new RegExp(`CELLS ${report.quad.quads} ${5 * report.quad.quads}`));
  });

  it('exits 2 naming the fault for bad input', () => {
    const dir = mkdtempSync(join(tmpdir(), 'crossquad-cli-'));
    const bad = join(dir, 'bad.json');
    writeFileSync(
      bad,
      JSON.stringify({
        curves: [
          {
            id: 'a',
            type: 'line',
            points: [
              [0, 0],
              [1, 0],
            ],
          },
        ],
        domains: [{ id: 'd', loops: [['a', 'zzz']] }],
      }),
    );
    const r = run(['mesh', bad, '--report', '-']);
    expect(r.status).toBe(2);
    expect(r.stdout).toBe('');
    expect(r.stderr).toMatch(/zzz/);
    writeFileSync(bad, '{ not json');
    expect(run(['mesh', bad]).status).toBe(2);
  });

  it('exits 2 on bad command lines', () => {
    expect(run([]).status).toBe(2);
    expect(run(['mush', 'examples/disk.json']).status).toBe(2);
    expect(run(['mesh']).status).toBe(2);
    expect(run(['mesh', 'examples/does_not_exist.json']).stderr).toMatch(/does_not_exist/);
    expect(run(['mesh', 'examples/disk.json', '--size', '-1']).stderr).toMatch(/--size/);
    expect(run(['mesh', 'examples/disk.json', '--mode', 'both']).status).toBe(2);
    expect(run(['mesh', 'examples/disk.json', '--out', 'x.stl']).stderr).toMatch(/extension/);
    expect(run(['mesh', 'examples/disk.json', '--bogus']).stderr).toMatch(/--bogus/);
  });

  it('runs through npx like a user does', () => {
    const out = execFileSync('npx', ['--no-install', 'crossquad', 'mesh', 'examples/unit_square.json', '--report', '-'], {
      cwd: repo,
      encoding: 'utf8',
    });
    expect(JSON.parse(out).input.domains).toBe(1);
  });
});
