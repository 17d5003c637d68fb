// three.js objects for the viewer's layers, built from the flat arrays of
// stage_data.ts. Thin lines (the dense triangle and quad edges) are native 1 px
// LineSegments; lines whose thickness matters (boundary, crosses, separatrices,
// block edges, the sketch) are LineSegments2 with a width in screen pixels.
import * as THREE from 'three';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';
import { LineSegments2 } from 'three/addons/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/addons/lines/LineSegmentsGeometry.js';

import type { QuadMeshData } from '../lib/quad_mesh.js';
import type { Triangulation } from '../lib/triangulation/types.js';
import { blockColour, domainColour, jacobianRgb } from '../lib/palette.js';
import type { Segments } from './stage_data.js';

/** Segments (x0, y0, x1, y1 each) as crisp 1 px lines. */
export function thinLines(segments: Segments, colour: string, opacity = 1): THREE.LineSegments {
  const count = segments.length / 4;
  const positions = new Float32Array(6 * count);
  for (let i = 0; i < count; ++i)
    positions.set([segments[4 * i]!, segments[4 * i + 1]!, 0, segments[4 * i + 2]!, segments[4 * i + 3]!, 0], 6 * i);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  return new THREE.LineSegments(geometry, new THREE.LineBasicMaterial({ color: colour, transparent: opacity < 1, opacity }));
}

/** Segments as lines `widthPx` screen pixels wide (LineSegments2). */
export function thickLines(segments: Segments, colour: string | Float32Array, widthPx: number): LineSegments2 {
  const count = segments.length / 4;
  const positions = new Float32Array(6 * count);
  for (let i = 0; i < count; ++i)
    positions.set([segments[4 * i]!, segments[4 * i + 1]!, 0, segments[4 * i + 2]!, segments[4 * i + 3]!, 0], 6 * i);
  const geometry = new LineSegmentsGeometry();
  geometry.setPositions(positions);
  const perSegment = typeof colour !== 'string';
  if (perSegment) geometry.setColors(colour);
  const material = new LineMaterial({
    color: perSegment ? 0xffffff : colour,
    linewidth: widthPx,
    worldUnits: false,
    vertexColors: perSegment,
  });
  const lines = new LineSegments2(geometry, material);
  lines.computeLineDistances();
  return lines;
}

/** The background triangles filled with their domain's colour. */
export function triangleFill(t: Triangulation): THREE.Mesh {
  const m = t.triangles.length / 3;
  const positions = new Float32Array(9 * m);
  const colours = new Float32Array(9 * m);
  const colour = new THREE.Color();
  for (let i = 0; i < m; ++i) {
    // setStyle reads sRGB and stores linear; the renderer converts back on output, so the pixels are the CSS colour.
    colour.setStyle(domainColour(t.triangleDomain[i]!));
    for (let k = 0; k < 3; ++k) {
      const v = t.triangles[3 * i + k]!;
      positions.set([t.positions[2 * v]!, t.positions[2 * v + 1]!, 0], 9 * i + 3 * k);
      colours.set([colour.r, colour.g, colour.b], 9 * i + 3 * k);
    }
  }
  return coloredMesh(positions, colours);
}

function coloredMesh(positions: Float32Array, colours: Float32Array): THREE.Mesh {
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
  return new THREE.Mesh(geometry, new THREE.MeshBasicMaterial({ vertexColors: true, side: THREE.DoubleSide }));
}

/**
 * The background triangles coloured by a value per vertex, interpolated across each
 * triangle (the walkthrough's |u| of the linear solve); `colour` gives sRGB in [0, 1].
 */
export function vertexScalarFill(t: Triangulation, values: Float64Array, colour: (value: number) => [number, number, number]): THREE.Mesh {
  const m = t.triangles.length / 3;
  const positions = new Float32Array(9 * m);
  const colours = new Float32Array(9 * m);
  const c = new THREE.Color();
  for (let i = 0; i < m; ++i)
    for (let k = 0; k < 3; ++k) {
      const v = t.triangles[3 * i + k]!;
      positions.set([t.positions[2 * v]!, t.positions[2 * v + 1]!, 0], 9 * i + 3 * k);
      const [r, g, b] = colour(values[v]!);
      c.setRGB(r, g, b, THREE.SRGBColorSpace);
      colours.set([c.r, c.g, c.b], 9 * i + 3 * k);
    }
  return coloredMesh(positions, colours);
}

/** The quads filled by scaled Jacobian (two triangles each). */
export function quadFill(q: QuadMeshData): THREE.Mesh {
  const count = q.quads.length / 4;
  const positions = new Float32Array(18 * count);
  const colours = new Float32Array(18 * count);
  const colour = new THREE.Color();
  for (let i = 0; i < count; ++i) {
    // The palette's RGB is sRGB (as in the SVG pictures); vertex colours are linear,
    // and the renderer converts back on output, so the pixels are the palette's.
    const [r, g, b] = jacobianRgb(q.scaledJacobian[i] ?? 1);
    colour.setRGB(r, g, b, THREE.SRGBColorSpace);
    const rgb = [colour.r, colour.g, colour.b];
    const corners = [0, 1, 2, 0, 2, 3];
    corners.forEach((k, j) => {
      const v = q.quads[4 * i + k]!;
      positions.set([q.positions[2 * v]!, q.positions[2 * v + 1]!, 0], 18 * i + 3 * j);
      colours.set(rgb, 18 * i + 3 * j);
    });
  }
  return coloredMesh(positions, colours);
}

/** Each block filled with its own colour (polygons triangulated by three.js's ear clipping). */
export function blockFill(polygons: readonly Float64Array[]): THREE.Group {
  const group = new THREE.Group();
  polygons.forEach((polygon, b) => {
    if (polygon.length < 6) return;
    const contour: THREE.Vector2[] = [];
    for (let i = 0; i < polygon.length; i += 2) contour.push(new THREE.Vector2(polygon[i]!, polygon[i + 1]!));
    const shape = new THREE.Shape(contour);
    const material = new THREE.MeshBasicMaterial({ color: new THREE.Color().setStyle(blockColour(b)), side: THREE.DoubleSide });
    group.add(new THREE.Mesh(new THREE.ShapeGeometry(shape), material));
  });
  return group;
}

function discTexture(fill: string, ring: string | undefined): THREE.CanvasTexture {
  const size = 64;
  const canvas = document.createElement('canvas');
  canvas.width = canvas.height = size;
  const g = canvas.getContext('2d')!;
  g.beginPath();
  g.arc(size / 2, size / 2, size / 2 - 4, 0, 2 * Math.PI);
  g.fillStyle = fill;
  g.fill();
  g.lineWidth = 6;
  g.strokeStyle = ring ?? '#ffffff';
  g.stroke();
  const texture = new THREE.CanvasTexture(canvas);
  texture.colorSpace = THREE.SRGBColorSpace;
  return texture;
}

/** Round markers of a fixed screen size (pixels), e.g. singularities coloured by valence. */
export function markers(xy: readonly number[] | Float64Array, fill: string, sizePx: number, ring?: string): THREE.Points {
  const count = xy.length / 2;
  const positions = new Float32Array(3 * count);
  for (let i = 0; i < count; ++i) positions.set([xy[2 * i]!, xy[2 * i + 1]!, 0], 3 * i);
  const geometry = new THREE.BufferGeometry();
  geometry.setAttribute('position', new THREE.BufferAttribute(positions, 3));
  const material = new THREE.PointsMaterial({
    size: sizePx * window.devicePixelRatio,
    sizeAttenuation: false,
    map: discTexture(fill, ring),
    transparent: true,
    alphaTest: 0.05,
  });
  return new THREE.Points(geometry, material);
}

/** Per-segment colours for thickLines from one colour per segment. */
export function segmentColours(colours: readonly string[]): Float32Array {
  const out = new Float32Array(6 * colours.length);
  const c = new THREE.Color();
  colours.forEach((css, i) => {
    c.setStyle(css);
    out.set([c.r, c.g, c.b, c.r, c.g, c.b], 6 * i);
  });
  return out;
}
