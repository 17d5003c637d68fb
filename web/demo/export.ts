// The export buttons: the picture as SVG (the visible layers, from the same arrays the
// canvas draws), the result as JSON, the quad mesh as .msh / .vtk (once the quad
// stage exists), the input geometry, and a PNG of the view.
import { writeMsh } from '../lib/io/msh.js';
import { resultJson } from '../lib/io/result_json.js';
import { writeVtk } from '../lib/io/vtk.js';
import { COLOURS, blockColour, domainColour, rgbCss, jacobianRgb } from '../viewer/index.js';
import {
  boundarySegments,
  crossSegments,
  glyphVertices,
  layoutDrawing,
  polylineSegments,
  quadEdgeSegments,
  triangleEdgeSegments,
  vectorSegments,
  type Segments,
} from '../viewer/index.js';
import type { MeshResult } from '../lib/mesher.js';
import type { LayerName } from '../viewer/index.js';
import { glyphSpacing, singularityXY, type FieldView } from '../viewer/index.js';

export function download(filename: string, content: string | Blob, type = 'text/plain'): void {
  const blob = typeof content === 'string' ? new Blob([content], { type }) : content;
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

export function downloadDataUrl(filename: string, dataUrl: string): void {
  const a = document.createElement('a');
  a.href = dataUrl;
  a.download = filename;
  document.body.appendChild(a);
  a.click();
  a.remove();
}

const num = (v: number): string => String(Number(v.toPrecision(7)));

function segmentPath(s: Segments): string {
  const parts: string[] = [];
  for (let i = 0; i < s.length; i += 4) parts.push(`M${num(s[i]!)} ${num(s[i + 1]!)}L${num(s[i + 2]!)} ${num(s[i + 3]!)}`);
  return parts.join('');
}

function polygonPath(xy: ArrayLike<number>): string {
  const parts: string[] = [];
  for (let i = 0; i < xy.length; i += 2) parts.push(`${i === 0 ? 'M' : 'L'}${num(xy[i]!)} ${num(xy[i + 1]!)}`);
  return parts.join('') + 'Z';
}

/** The visible layers as an SVG document (y up; stroke widths in screen units). */
export function resultSvg(result: MeshResult, visible: ReadonlySet<LayerName>, view?: FieldView, pixelWidth = 1200): string {
  const t = result.triangulation;
  const p = t.positions;
  let minX = Infinity,
    minY = Infinity,
    maxX = -Infinity,
    maxY = -Infinity;
  for (let i = 0; i < p.length; i += 2) {
    minX = Math.min(minX, p[i]!);
    maxX = Math.max(maxX, p[i]!);
    minY = Math.min(minY, p[i + 1]!);
    maxY = Math.max(maxY, p[i + 1]!);
  }
  const pad = 0.03 * Math.max(maxX - minX, maxY - minY);
  minX -= pad;
  minY -= pad;
  maxX += pad;
  maxY += pad;
  const width = maxX - minX,
    height = maxY - minY;
  const out: string[] = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${pixelWidth}" height="${Math.round((pixelWidth * height) / width)}" viewBox="${num(minX)} ${num(-maxY)} ${num(width)} ${num(height)}">`,
    `<title>crossquad: ${result.geometry.name}</title>`,
    '<g transform="scale(1,-1)" stroke-linejoin="round" stroke-linecap="round">',
  ];
  const stroke = (d: string, colour: string, w: number): void => {
    if (d) out.push(`<path fill="none" stroke="${colour}" stroke-width="${w}" vector-effect="non-scaling-stroke" d="${d}"/>`);
  };
  if (visible.has('triangles')) {
    const byDomain = new Map<number, string[]>();
    for (let i = 0; i < t.triangleDomain.length; ++i) {
      const d = t.triangleDomain[i]!;
      const tri = [0, 1, 2].flatMap((k) => [p[2 * t.triangles[3 * i + k]!]!, p[2 * t.triangles[3 * i + k]! + 1]!]);
      if (!byDomain.has(d)) byDomain.set(d, []);
      byDomain.get(d)!.push(polygonPath(tri));
    }
    // A hairline stroke in the fill colour hides the anti-aliasing seams between triangles.
    for (const [d, paths] of byDomain)
      out.push(
        `<path fill="${domainColour(d)}" stroke="${domainColour(d)}" stroke-width="0.5" vector-effect="non-scaling-stroke" d="${paths.join('')}"/>`,
      );
  }
  const layout = layoutDrawing(result.layout);
  if (visible.has('blocks') && layout)
    layout.blockPolygons.forEach((poly, b) => out.push(`<path fill="${blockColour(b)}" d="${polygonPath(poly)}"/>`));
  const quads = result.quads?.quads.length ? result.quads : undefined;
  if (visible.has('quads') && quads) {
    for (let i = 0; i < quads.quads.length / 4; ++i) {
      const xy = [0, 1, 2, 3].flatMap((k) => [
        quads.positions[2 * quads.quads[4 * i + k]!]!,
        quads.positions[2 * quads.quads[4 * i + k]! + 1]!,
      ]);
      out.push(`<path fill="${rgbCss(jacobianRgb(quads.scaledJacobian[i] ?? 1))}" d="${polygonPath(xy)}"/>`);
    }
  }
  if (visible.has('triangleEdges')) stroke(segmentPath(triangleEdgeSegments(t)), COLOURS.triangleEdge, 0.5);
  if (visible.has('quadEdges') && quads) stroke(segmentPath(quadEdgeSegments(quads)), COLOURS.quadEdge, 0.7);
  if (visible.has('boundary')) stroke(segmentPath(boundarySegments(t)), COLOURS.boundary, 2);
  if (visible.has('blockEdges') && layout) stroke(segmentPath(polylineSegments(layout.edges)), COLOURS.blockEdge, 1.6);
  if (visible.has('separatrices') && layout) stroke(segmentPath(polylineSegments(layout.separatrices)), COLOURS.separatrix, 2);
  const field = view?.field ?? result.field?.field;
  const singularities = view?.singularities ?? result.singularities;
  if (field?.length) {
    const spacing = glyphSpacing(result);
    const glyphs = glyphVertices(p, spacing);
    if (visible.has('vectors')) stroke(segmentPath(vectorSegments(p, field, glyphs, 0.7 * spacing)), COLOURS.vector, 1.2);
    if (visible.has('crosses')) stroke(segmentPath(crossSegments(p, field, glyphs, 0.38 * spacing)), COLOURS.cross, 1.2);
  }
  if (visible.has('singularities') && singularities) {
    const r = 0.006 * Math.max(width, height);
    for (const c of singularities.concaveCorners)
      out.push(
        `<circle cx="${num(c.x)}" cy="${num(c.y)}" r="${num(0.7 * r)}" fill="${COLOURS.concaveCorner}" stroke="#fff" stroke-width="1" vector-effect="non-scaling-stroke"/>`,
      );
    for (const valence of [3, 5]) {
      const xy = singularityXY(singularities, valence);
      const colour = valence === 3 ? COLOURS.valence3 : COLOURS.valence5;
      for (let i = 0; i < xy.length; i += 2)
        out.push(
          `<circle cx="${num(xy[i]!)}" cy="${num(xy[i + 1]!)}" r="${num(r)}" fill="${colour}" stroke="#fff" stroke-width="1.5" vector-effect="non-scaling-stroke"><title>valence ${valence}</title></circle>`,
        );
    }
  }
  out.push('</g></svg>');
  return out.join('\n');
}

export function resultJsonText(result: MeshResult): string {
  const base = resultJson(result) as Record<string, unknown>;
  const extra: Record<string, unknown> = {};
  if (result.field) extra['field'] = { field: Array.from(result.field.field), energyHistory: Array.from(result.field.energyHistory) };
  if (result.singularities) extra['singularities'] = result.singularities;
  return JSON.stringify({ ...base, ...extra }, null, 1);
}

export function meshNames(result: MeshResult): { domains: string[]; curves: string[] } {
  return { domains: result.geometry.domains.map((d) => d.id), curves: result.geometry.curves.map((c) => c.id) };
}

export function quadExports(result: MeshResult): { msh: () => string; vtk: () => string } | undefined {
  const quads = result.quads?.quads.length ? result.quads : undefined;
  if (!quads) return undefined;
  return { msh: () => writeMsh(quads, meshNames(result)), vtk: () => writeVtk(quads, `crossquad ${result.geometry.name}`) };
}
