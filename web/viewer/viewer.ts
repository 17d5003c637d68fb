// A small three.js viewer for 2D stages (STYLE.md "The viewer"): an orthographic
// camera with pan (drag) and zoom (wheel, about the cursor), named layers that are
// replaced, shown and hidden independently, and pointer hooks for an editor on top.
// Every layer is drawn without depth test in its fixed order, so a layer on top
// (crosses, singularities) is never hidden by one below (the filled triangles).
import * as THREE from 'three';
import { LineMaterial } from 'three/addons/lines/LineMaterial.js';

/** Layers in drawing order, bottom first. */
export const LAYER_ORDER = [
  'triangles',
  'blocks',
  'quads',
  'triangleEdges',
  'quadEdges',
  'boundary',
  'blockEdges',
  'separatrices',
  'mirrorAxes',
  'vectors',
  'crosses',
  'singularities',
  'sketch',
] as const;
export type LayerName = (typeof LAYER_ORDER)[number];

export interface WorldPoint {
  x: number;
  y: number;
}

/** What the editor does with a press: drag something (then the view does not pan) or nothing. */
export interface PressHandler {
  move(p: WorldPoint, event: PointerEvent): void;
  end(p: WorldPoint, event: PointerEvent): void;
}

export interface PointerHooks {
  /** A press at p; return a handler to take the drag, or undefined to pan the view. */
  press?(p: WorldPoint, event: PointerEvent): PressHandler | undefined;
  /** A press and release without movement (a click) that no handler took. */
  click?(p: WorldPoint, event: PointerEvent): void;
  /** The pointer moved with no button down. */
  hover?(p: WorldPoint, event: PointerEvent): void;
  dblclick?(p: WorldPoint, event: MouseEvent): void;
}

export interface Bounds {
  minX: number;
  minY: number;
  maxX: number;
  maxY: number;
}

export interface Viewer {
  readonly renderer: THREE.WebGLRenderer;
  readonly canvas: HTMLCanvasElement;
  /**
   * Replace a layer's content (the old one is disposed); undefined removes it. A function
   * builds the content when the layer is first visible: a hidden layer (the field's
   * glyphs, the background's edges) costs nothing until it is shown.
   */
  setLayer(name: LayerName, object: THREE.Object3D | (() => THREE.Object3D) | undefined): void;
  setLayerVisible(name: LayerName, visible: boolean): void;
  hasLayer(name: LayerName): boolean;
  /** Frame these bounds with a margin. */
  fit(bounds: Bounds): void;
  /** World units per screen pixel at the current zoom. */
  worldPerPixel(): number;
  worldFromClient(clientX: number, clientY: number): WorldPoint;
  clientFromWorld(p: WorldPoint): { clientX: number; clientY: number };
  setHooks(hooks: PointerHooks): void;
  /** Render now (the viewer also renders after every change, batched to one frame). */
  render(): void;
  resize(): void;
  /** The view as a PNG data URL. */
  toPng(): string;
  dispose(): void;
}

function disposeObject(object: THREE.Object3D): void {
  object.traverse((child) => {
    const mesh = child as THREE.Mesh;
    mesh.geometry?.dispose();
    const materials = mesh.material === undefined ? [] : Array.isArray(mesh.material) ? mesh.material : [mesh.material];
    for (const material of materials) {
      for (const value of Object.values(material)) if (value instanceof THREE.Texture) value.dispose();
      material.dispose();
    }
  });
}

/** Tiny drags are clicks (pixels). */
const CLICK_SLOP_PX = 4;

export function createViewer(container: HTMLElement): Viewer {
  const renderer = new THREE.WebGLRenderer({ antialias: true, preserveDrawingBuffer: true });
  renderer.setPixelRatio(window.devicePixelRatio);
  renderer.setClearColor(0xffffff);
  const canvas = renderer.domElement;
  canvas.style.display = 'block';
  canvas.style.touchAction = 'none';
  container.appendChild(canvas);

  const scene = new THREE.Scene();
  const camera = new THREE.OrthographicCamera(-1, 1, 1, -1, -10, 10);
  const layers = new Map<LayerName, THREE.Object3D>();
  /** Layers given as builders while hidden: built by setLayerVisible(name, true). */
  const pending = new Map<LayerName, () => THREE.Object3D>();
  const hidden = new Set<LayerName>();
  const resolution = new THREE.Vector2(1, 1);
  let centre = new THREE.Vector2(0, 0);
  let halfHeight = 1;
  let hooks: PointerHooks = {};
  let frameRequested = false;

  const width = (): number => Math.max(1, container.clientWidth);
  const height = (): number => Math.max(1, container.clientHeight);

  function updateCamera(): void {
    const aspect = width() / height();
    camera.left = centre.x - halfHeight * aspect;
    camera.right = centre.x + halfHeight * aspect;
    camera.top = centre.y + halfHeight;
    camera.bottom = centre.y - halfHeight;
    camera.updateProjectionMatrix();
  }

  function render(): void {
    frameRequested = false;
    renderer.render(scene, camera);
  }

  function requestRender(): void {
    if (frameRequested) return;
    frameRequested = true;
    requestAnimationFrame(render);
  }

  function prepare(name: LayerName, object: THREE.Object3D): void {
    const order = LAYER_ORDER.indexOf(name);
    object.traverse((child) => {
      child.renderOrder = order;
      child.frustumCulled = false;
      const material = (child as THREE.Mesh).material;
      for (const m of material === undefined ? [] : Array.isArray(material) ? material : [material]) {
        m.depthTest = false;
        m.depthWrite = false;
        if (m instanceof LineMaterial) m.resolution.copy(resolution);
      }
    });
    object.visible = !hidden.has(name);
  }

  function setLayer(name: LayerName, content: THREE.Object3D | (() => THREE.Object3D) | undefined): void {
    const old = layers.get(name);
    if (old) {
      scene.remove(old);
      disposeObject(old);
      layers.delete(name);
    }
    pending.delete(name);
    if (typeof content === 'function' && hidden.has(name)) {
      pending.set(name, content);
      return;
    }
    const object = typeof content === 'function' ? content() : content;
    if (object) {
      // Every layer in a group of its own with the layer's order: three.js sorts the
      // descendants of a Group by the group's renderOrder first, so a layer that is a
      // Group (the blocks) would otherwise be drawn after every plain mesh (the quads)
      // whatever their orders.
      const holder = new THREE.Group();
      holder.add(object);
      holder.renderOrder = LAYER_ORDER.indexOf(name);
      prepare(name, holder);
      layers.set(name, holder);
      scene.add(holder);
    }
    requestRender();
  }

  function setLayerVisible(name: LayerName, visible: boolean): void {
    if (visible) hidden.delete(name);
    else hidden.add(name);
    const build = visible ? pending.get(name) : undefined;
    if (build) setLayer(name, build());
    const object = layers.get(name);
    if (object) object.visible = visible;
    requestRender();
  }

  function fit(b: Bounds): void {
    const w = Math.max(1e-12, b.maxX - b.minX),
      h = Math.max(1e-12, b.maxY - b.minY);
    centre = new THREE.Vector2((b.minX + b.maxX) / 2, (b.minY + b.maxY) / 2);
    halfHeight = 0.54 * Math.max(h, w / (width() / height()));
    updateCamera();
    requestRender();
  }

  const worldPerPixel = (): number => (2 * halfHeight) / height();

  function worldFromClient(clientX: number, clientY: number): WorldPoint {
    const rect = canvas.getBoundingClientRect();
    const s = worldPerPixel();
    return { x: centre.x + (clientX - rect.left - rect.width / 2) * s, y: centre.y - (clientY - rect.top - rect.height / 2) * s };
  }

  function clientFromWorld(p: WorldPoint): { clientX: number; clientY: number } {
    const rect = canvas.getBoundingClientRect();
    const s = worldPerPixel();
    return { clientX: rect.left + rect.width / 2 + (p.x - centre.x) / s, clientY: rect.top + rect.height / 2 - (p.y - centre.y) / s };
  }

  function resize(): void {
    renderer.setSize(width(), height());
    resolution.set(width(), height());
    scene.traverse((child) => {
      const m = (child as THREE.Mesh).material;
      if (m instanceof LineMaterial) m.resolution.copy(resolution);
    });
    updateCamera();
    render();
  }

  // Pointer: a press goes to the editor first; if it does not take it, drag pans.
  let press:
    { id: number; x: number; y: number; moved: boolean; handler: PressHandler | undefined; panFrom: { x: number; y: number } } | undefined;
  canvas.addEventListener('pointerdown', (e) => {
    if (e.button !== 0 && e.button !== 1) return;
    const handler = e.button === 0 ? hooks.press?.(worldFromClient(e.clientX, e.clientY), e) : undefined;
    press = { id: e.pointerId, x: e.clientX, y: e.clientY, moved: false, handler, panFrom: { x: e.clientX, y: e.clientY } };
    canvas.setPointerCapture(e.pointerId);
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!press || press.id !== e.pointerId) {
      hooks.hover?.(worldFromClient(e.clientX, e.clientY), e);
      return;
    }
    if (Math.hypot(e.clientX - press.x, e.clientY - press.y) > CLICK_SLOP_PX) press.moved = true;
    if (press.handler) {
      press.handler.move(worldFromClient(e.clientX, e.clientY), e);
      return;
    }
    const s = worldPerPixel();
    centre.x -= (e.clientX - press.panFrom.x) * s;
    centre.y += (e.clientY - press.panFrom.y) * s;
    press.panFrom = { x: e.clientX, y: e.clientY };
    canvas.style.cursor = 'grabbing';
    updateCamera();
    requestRender();
  });
  const release = (e: PointerEvent): void => {
    if (!press || press.id !== e.pointerId) return;
    const p = worldFromClient(e.clientX, e.clientY);
    const { handler, moved } = press;
    press = undefined;
    canvas.style.cursor = '';
    if (handler) handler.end(p, e);
    else if (!moved && e.type === 'pointerup') hooks.click?.(p, e);
  };
  canvas.addEventListener('pointerup', release);
  canvas.addEventListener('pointercancel', release);
  canvas.addEventListener('dblclick', (e) => hooks.dblclick?.(worldFromClient(e.clientX, e.clientY), e));
  canvas.addEventListener(
    'wheel',
    (e) => {
      e.preventDefault();
      const p = worldFromClient(e.clientX, e.clientY);
      const factor = Math.exp(Math.max(-1, Math.min(1, e.deltaY * (e.deltaMode === 1 ? 0.05 : 0.0015))));
      halfHeight *= factor;
      centre.set(p.x + (centre.x - p.x) * factor, p.y + (centre.y - p.y) * factor);
      updateCamera();
      requestRender();
    },
    { passive: false },
  );

  const observer = new ResizeObserver(() => resize());
  observer.observe(container);
  resize();

  return {
    renderer,
    canvas,
    setLayer,
    setLayerVisible,
    hasLayer: (name) => layers.has(name) || pending.has(name),
    fit,
    worldPerPixel,
    worldFromClient,
    clientFromWorld,
    setHooks(h) {
      hooks = h;
    },
    render,
    resize,
    toPng(): string {
      render();
      return canvas.toDataURL('image/png');
    },
    dispose(): void {
      observer.disconnect();
      for (const name of [...layers.keys()]) setLayer(name, undefined);
      pending.clear();
      renderer.dispose();
      canvas.remove();
    },
  };
}
