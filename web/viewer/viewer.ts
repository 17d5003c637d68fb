// A small three.js viewer for 2D stages: an orthographic camera fitted to the
// content, pan (drag) and zoom (wheel) about the cursor, crisp 1 px lines.
import * as THREE from 'three';

import { DOMAIN_COLOURS } from '../lib/io/svg.js';
import type { Triangulation } from '../lib/triangulation/types.js';

export interface Viewer {
  showTriangulation(t: Triangulation): void;
  render(): void;
  resize(): void;
  dispose(): void;
  readonly renderer: THREE.WebGLRenderer;
}

export function createViewer(container: HTMLElement): Viewer {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setClearColor(0xffffff);
  container.appendChild(renderer.domElement);
  const scene = new THREE.Scene();
  const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, -10, 10);
  const content = new THREE.Group();
  scene.add(content);
  let bounds = new THREE.Box2(new THREE.Vector2(-1, -1), new THREE.Vector2(1, 1));
  let centre = new THREE.Vector2();
  let halfHeight = 1;

  function updateCamera(): void {
    const aspect = container.clientWidth / Math.max(1, container.clientHeight);
    camera.left = centre.x - halfHeight * aspect;
    camera.right = centre.x + halfHeight * aspect;
    camera.top = centre.y + halfHeight;
    camera.bottom = centre.y - halfHeight;
    camera.updateProjectionMatrix();
  }

  function fit(): void {
    const size = bounds.getSize(new THREE.Vector2());
    const aspect = container.clientWidth / Math.max(1, container.clientHeight);
    centre = bounds.getCenter(new THREE.Vector2());
    halfHeight = 0.55 * Math.max(size.y, size.x / aspect);
    updateCamera();
  }

  function clear(): void {
    for (const child of [...content.children]) {
      content.remove(child);
      const mesh = child as THREE.Mesh;
      mesh.geometry?.dispose();
      (mesh.material as THREE.Material | undefined)?.dispose();
    }
  }

  function showTriangulation(t: Triangulation): void {
    clear();
    const m = t.triangleDomain.length;
    const positions = new Float32Array(9 * m);
    const colours = new Float32Array(9 * m);
    const colour = new THREE.Color();
    for (let i = 0; i < m; ++i) {
      colour.set(DOMAIN_COLOURS[t.triangleDomain[i]! % DOMAIN_COLOURS.length]!);
      for (let k = 0; k < 3; ++k) {
        const v = t.triangles[3 * i + k]!;
        positions.set([t.positions[2 * v]!, t.positions[2 * v + 1]!, 0], 9 * i + 3 * k);
        colours.set([colour.r, colour.g, colour.b], 9 * i + 3 * k);
      }
    }
    const fill = new THREE.BufferGeometry();
    fill.setAttribute('position', new THREE.BufferAttribute(positions, 3));
    fill.setAttribute('color', new THREE.BufferAttribute(colours, 3));
    content.add(new THREE.Mesh(fill, new THREE.MeshBasicMaterial({ vertexColors: true })));

    const edgePositions = new Float32Array(18 * m);
    for (let i = 0; i < m; ++i)
      for (let k = 0; k < 3; ++k) {
        const a = t.triangles[3 * i + k]!, b = t.triangles[3 * i + ((k + 1) % 3)]!;
        edgePositions.set([t.positions[2 * a]!, t.positions[2 * a + 1]!, 0.1, t.positions[2 * b]!, t.positions[2 * b + 1]!, 0.1], 18 * i + 6 * k);
      }
    const edges = new THREE.BufferGeometry();
    edges.setAttribute('position', new THREE.BufferAttribute(edgePositions, 3));
    content.add(new THREE.LineSegments(edges, new THREE.LineBasicMaterial({ color: 0x8a8a8a })));

    const k = t.constrainedEdgeCurve.length;
    const boundaryPositions = new Float32Array(6 * k);
    for (let i = 0; i < k; ++i) {
      const a = t.constrainedEdges[2 * i]!, b = t.constrainedEdges[2 * i + 1]!;
      boundaryPositions.set([t.positions[2 * a]!, t.positions[2 * a + 1]!, 0.2, t.positions[2 * b]!, t.positions[2 * b + 1]!, 0.2], 6 * i);
    }
    const boundary = new THREE.BufferGeometry();
    boundary.setAttribute('position', new THREE.BufferAttribute(boundaryPositions, 3));
    content.add(new THREE.LineSegments(boundary, new THREE.LineBasicMaterial({ color: 0x000000 })));

    fill.computeBoundingBox();
    const box = fill.boundingBox!;
    bounds = new THREE.Box2(new THREE.Vector2(box.min.x, box.min.y), new THREE.Vector2(box.max.x, box.max.y));
    fit();
    render();
  }

  function render(): void {
    renderer.render(scene, camera);
  }

  function resize(): void {
    renderer.setSize(container.clientWidth, container.clientHeight);
    updateCamera();
    render();
  }

  // Pan by dragging, zoom with the wheel about the point under the cursor.
  let drag: { x: number; y: number } | undefined;
  const el = renderer.domElement;
  const worldPerPixel = (): number => (2 * halfHeight) / Math.max(1, container.clientHeight);
  el.addEventListener('pointerdown', (e) => {
    drag = { x: e.clientX, y: e.clientY };
    el.setPointerCapture(e.pointerId);
  });
  el.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const s = worldPerPixel();
    centre.x -= (e.clientX - drag.x) * s;
    centre.y += (e.clientY - drag.y) * s;
    drag = { x: e.clientX, y: e.clientY };
    updateCamera();
    render();
  });
  el.addEventListener('pointerup', () => (drag = undefined));
  el.addEventListener(
    'wheel',
    (e) => {
      e.preventDefault();
      const rect = el.getBoundingClientRect();
      const s = worldPerPixel();
      const px = centre.x + (e.clientX - rect.left - rect.width / 2) * s;
      const py = centre.y - (e.clientY - rect.top - rect.height / 2) * s;
      const factor = Math.exp(e.deltaY * 0.001);
      halfHeight *= factor;
      centre.set(px + (centre.x - px) * factor, py + (centre.y - py) * factor);
      updateCamera();
      render();
    },
    { passive: false },
  );
  const observer = new ResizeObserver(() => resize());
  observer.observe(container);
  resize();

  return {
    showTriangulation,
    render,
    resize,
    renderer,
    dispose(): void {
      observer.disconnect();
      clear();
      renderer.dispose();
      el.remove();
    },
  };
}
