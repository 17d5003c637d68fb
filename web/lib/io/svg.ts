// A picture of a stage as SVG text: y up (the SVG is flipped), stroke widths in
// screen units so lines stay crisp at any geometry scale.
import type { Triangulation } from '../triangulation/types.js';

/** Colours per domain, cycled. */
export const DOMAIN_COLOURS = ['#cfe2f3', '#f4cccc', '#d9ead3', '#fff2cc', '#d9d2e9', '#fce5cd', '#d0e0e3', '#ead1dc'];

interface Frame {
  minX: number;
  minY: number;
  width: number;
  height: number;
}

function frameOf(positions: Float64Array): Frame {
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (let i = 0; i < positions.length; i += 2) {
    minX = Math.min(minX, positions[i]!);
    maxX = Math.max(maxX, positions[i]!);
    minY = Math.min(minY, positions[i + 1]!);
    maxY = Math.max(maxY, positions[i + 1]!);
  }
  const pad = 0.02 * Math.max(maxX - minX, maxY - minY);
  return { minX: minX - pad, minY: minY - pad, width: maxX - minX + 2 * pad, height: maxY - minY + 2 * pad };
}

function num(v: number): string {
  return Number(v.toPrecision(7)).toString();
}

/** The background triangulation, filled by domain, constrained edges in black. */
export function triangulationSvg(t: Triangulation, pixelWidth = 1000): string {
  const f = frameOf(t.positions);
  const pixelHeight = Math.round((pixelWidth * f.height) / f.width);
  const p = t.positions;
  const parts: string[] = [];
  parts.push(
    `<svg xmlns="http://www.w3.org/2000/svg" width="${pixelWidth}" height="${pixelHeight}" ` +
      `viewBox="${num(f.minX)} ${num(-f.minY - f.height)} ${num(f.width)} ${num(f.height)}">`,
  );
  parts.push('<g transform="scale(1,-1)" stroke-linejoin="round">');
  const byDomain = new Map<number, string[]>();
  for (let i = 0; i < t.triangleDomain.length; ++i) {
    const d = t.triangleDomain[i]!;
    const a = t.triangles[3 * i]!, b = t.triangles[3 * i + 1]!, c = t.triangles[3 * i + 2]!;
    const path = `M${num(p[2 * a]!)} ${num(p[2 * a + 1]!)}L${num(p[2 * b]!)} ${num(p[2 * b + 1]!)}L${num(p[2 * c]!)} ${num(p[2 * c + 1]!)}Z`;
    if (!byDomain.has(d)) byDomain.set(d, []);
    byDomain.get(d)!.push(path);
  }
  for (const [d, paths] of byDomain) {
    parts.push(
      `<path fill="${DOMAIN_COLOURS[d % DOMAIN_COLOURS.length]}" stroke="#888" stroke-width="0.5" ` +
        `vector-effect="non-scaling-stroke" d="${paths.join('')}"/>`,
    );
  }
  const edges: string[] = [];
  for (let i = 0; i < t.constrainedEdgeCurve.length; ++i) {
    const a = t.constrainedEdges[2 * i]!, b = t.constrainedEdges[2 * i + 1]!;
    edges.push(`M${num(p[2 * a]!)} ${num(p[2 * a + 1]!)}L${num(p[2 * b]!)} ${num(p[2 * b + 1]!)}`);
  }
  parts.push(`<path fill="none" stroke="#000" stroke-width="1.5" vector-effect="non-scaling-stroke" d="${edges.join('')}"/>`);
  parts.push('</g></svg>');
  return parts.join('\n');
}
