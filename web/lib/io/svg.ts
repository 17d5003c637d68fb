// A picture of a stage as SVG text: y up (the SVG is flipped), stroke widths in
// screen units so lines stay crisp at any geometry scale.
import { DOMAIN_COLOURS, jacobianCss } from '../palette.js';
import type { Triangulation } from '../triangulation/types.js';

interface Frame {
  minX: number;
  minY: number;
  width: number;
  height: number;
}

function frameOf(positions: Float64Array): Frame {
  let minX = Infinity,
    minY = Infinity,
    maxX = -Infinity,
    maxY = -Infinity;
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
    const a = t.triangles[3 * i]!,
      b = t.triangles[3 * i + 1]!,
      c = t.triangles[3 * i + 2]!;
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
    const a = t.constrainedEdges[2 * i]!,
      b = t.constrainedEdges[2 * i + 1]!;
    edges.push(`M${num(p[2 * a]!)} ${num(p[2 * a + 1]!)}L${num(p[2 * b]!)} ${num(p[2 * b + 1]!)}`);
  }
  parts.push(`<path fill="none" stroke="#000" stroke-width="1.5" vector-effect="non-scaling-stroke" d="${edges.join('')}"/>`);
  parts.push('</g></svg>');
  return parts.join('\n');
}

/** Colour of a scaled Jacobian: the palette's map (palette.ts), shared with the viewer and the demo. */
export const qualityColour = jacobianCss;

export interface QuadSvgInput {
  positions: Float64Array;
  quads: Uint32Array;
  scaledJacobian: Float64Array;
  curveEdges: Uint32Array;
}

/** The quad mesh, each quad filled by its scaled Jacobian (with a legend), curves in black. */
export function quadMeshSvg(q: QuadSvgInput, pixelWidth = 1000): string {
  const f = frameOf(q.positions);
  const pixelHeight = Math.round((pixelWidth * f.height) / f.width);
  const p = q.positions;
  const byColour = new Map<string, string[]>();
  for (let k = 0; k < q.quads.length / 4; ++k) {
    const colour = qualityColour(q.scaledJacobian[k]!);
    let d = '';
    for (let j = 0; j < 4; ++j) {
      const v = q.quads[4 * k + j]!;
      d += `${j === 0 ? 'M' : 'L'}${num(p[2 * v]!)} ${num(p[2 * v + 1]!)}`;
    }
    if (!byColour.has(colour)) byColour.set(colour, []);
    byColour.get(colour)!.push(d + 'Z');
  }
  const parts: string[] = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${pixelWidth}" height="${pixelHeight + 40}" ` +
      `viewBox="${num(f.minX)} ${num(-f.minY - f.height)} ${num(f.width)} ${num(f.height * (1 + 40 / pixelHeight))}">`,
    '<g transform="scale(1,-1)" stroke-linejoin="round">',
  ];
  for (const [colour, paths] of byColour)
    parts.push(`<path fill="${colour}" stroke="#333" stroke-width="0.4" vector-effect="non-scaling-stroke" d="${paths.join('')}"/>`);
  const edges: string[] = [];
  for (let i = 0; i < q.curveEdges.length / 2; ++i) {
    const a = q.curveEdges[2 * i]!,
      b = q.curveEdges[2 * i + 1]!;
    edges.push(`M${num(p[2 * a]!)} ${num(p[2 * a + 1]!)}L${num(p[2 * b]!)} ${num(p[2 * b + 1]!)}`);
  }
  parts.push(`<path fill="none" stroke="#000" stroke-width="1.5" vector-effect="non-scaling-stroke" d="${edges.join('')}"/>`, '</g>');
  // Legend under the mesh, in screen-proportional units of the frame.
  const unit = f.width / pixelWidth;
  const y0 = -f.minY + 8 * unit;
  for (let i = 0; i < 10; ++i)
    parts.push(
      `<rect x="${num(f.minX + (10 + 30 * i) * unit)}" y="${num(y0)}" width="${num(30 * unit)}" height="${num(12 * unit)}" fill="${qualityColour((i + 0.5) / 10)}"/>`,
    );
  parts.push(
    `<text x="${num(f.minX + 320 * unit)}" y="${num(y0 + 11 * unit)}" font-size="${num(13 * unit)}" font-family="sans-serif">scaled Jacobian 0 … 1 (magenta: inverted)</text>`,
    '</svg>',
  );
  return parts.join('\n');
}
