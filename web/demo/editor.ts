// The sketch editor on top of the viewer: drag the vertices of the geometry (every
// point of a line / polyline / spline curve, arc centres), and draw new loops by
// clicking (click the first point, double-click or press Enter to close). The editor
// only changes the geometry JSON and says so; main.ts decides when to re-mesh.
import * as THREE from 'three';

import { COLOURS } from '../viewer/index.js';
import { markers, thickLines } from '../viewer/index.js';
import type { Viewer, WorldPoint } from '../viewer/index.js';
import { addLoop, handlesOf, moveHandle, outlineOf, type GeometryJson, type Handle, type XY } from './document.js';

/** How close (pixels) a press must be to a vertex to grab it, or to the first draft point to close. */
const PICK_RADIUS_PX = 9;

export type EditorMode = 'edit' | 'draw';

export interface EditorHost {
  geometry(): GeometryJson;
  /** The geometry changed; `live` while a drag goes on, false when it ends. */
  changed(live: boolean): void;
  /** The domain whose interior contains p in the current mesh, if any (a drawn loop there becomes a hole). */
  domainAt(p: WorldPoint): string | undefined;
  message(text: string): void;
  /** A mesh of the current geometry is shown. */
  meshed(): boolean;
}

export interface Editor {
  mode: EditorMode;
  setMode(mode: EditorMode): void;
  /** Draw handles and outlines again (after the geometry was replaced). */
  redraw(): void;
  finishDraft(): void;
  cancelDraft(): void;
  undoPoint(): void;
  readonly draftLength: number;
  showHandles: boolean;
}

function polylineSegments(lines: readonly XY[][]): Float64Array {
  const out: number[] = [];
  for (const line of lines) for (let i = 1; i < line.length; ++i) out.push(line[i - 1]![0], line[i - 1]![1], line[i]![0], line[i]![1]);
  return Float64Array.from(out);
}

export function createEditor(viewer: Viewer, host: EditorHost): Editor {
  let mode: EditorMode = 'edit';
  let draft: XY[] = [];
  let cursor: XY | undefined;
  let handles: Handle[] = [];
  let active: Handle | undefined;
  let showHandles = true;

  function redraw(): void {
    const group = new THREE.Group();
    const g = host.geometry();
    handles = handlesOf(g);
    if (showHandles || mode === 'draw') {
      // The outline only while it differs from the meshed boundary (during a drag) or when nothing is meshed.
      const outline = active || !host.meshed() ? polylineSegments(outlineOf(g)) : new Float64Array(0);
      if (outline.length) group.add(thickLines(outline, COLOURS.sketch, 1.6));
      if (handles.length && mode === 'edit')
        group.add(
          markers(
            handles.flatMap((h) => [h.x, h.y]),
            COLOURS.handle,
            9,
            COLOURS.handleRing,
          ),
        );
      if (active) group.add(markers([active.x, active.y], COLOURS.handleRing, 13, '#ffffff'));
    }
    if (draft.length) {
      const line = cursor ? [...draft, cursor] : draft;
      if (line.length >= 2) group.add(thickLines(polylineSegments([line]), COLOURS.sketchDraft, 2));
      group.add(
        markers(
          draft.flatMap((p) => p),
          COLOURS.sketchDraft,
          9,
        ),
      );
    }
    viewer.setLayer('sketch', group.children.length ? group : undefined);
  }

  function nearestHandle(p: WorldPoint): Handle | undefined {
    const r = PICK_RADIUS_PX * viewer.worldPerPixel();
    let best: Handle | undefined,
      bestD = r * r;
    for (const h of handles) {
      const d = (h.x - p.x) ** 2 + (h.y - p.y) ** 2;
      if (d <= bestD) {
        best = h;
        bestD = d;
      }
    }
    return best;
  }

  function finishDraft(): void {
    // A double-click adds its own two clicks: drop repeated points first.
    const r = PICK_RADIUS_PX * viewer.worldPerPixel();
    const pts: XY[] = [];
    for (const p of draft) {
      const last = pts[pts.length - 1];
      if (!last || Math.hypot(p[0] - last[0], p[1] - last[1]) > r) pts.push(p);
    }
    if (pts.length > 3 && Math.hypot(pts[0]![0] - pts[pts.length - 1]![0], pts[0]![1] - pts[pts.length - 1]![1]) <= r) pts.pop();
    if (pts.length < 3) {
      host.message('a loop needs at least 3 points');
      return;
    }
    const inside = host.domainAt({ x: pts[0]![0], y: pts[0]![1] });
    draft = [];
    cursor = undefined;
    const id = addLoop(host.geometry(), pts, inside);
    host.message(
      inside
        ? `added loop "${id}" as a hole of domain "${inside}" (use "fill" in Loops to give it a domain)`
        : `added loop "${id}" as a new domain`,
    );
    redraw();
    host.changed(false);
  }

  viewer.setHooks({
    press(p) {
      if (mode !== 'edit' || !showHandles) return undefined;
      const h = nearestHandle(p);
      if (!h) return undefined;
      active = h;
      redraw();
      return {
        move(q) {
          moveHandle(host.geometry(), h, q.x, q.y);
          redraw();
          host.changed(true);
        },
        end() {
          active = undefined;
          redraw();
          host.changed(false);
        },
      };
    },
    click(p) {
      if (mode !== 'draw') return;
      const r = PICK_RADIUS_PX * viewer.worldPerPixel();
      if (draft.length >= 3 && Math.hypot(draft[0]![0] - p.x, draft[0]![1] - p.y) <= r) {
        finishDraft();
        return;
      }
      draft.push([p.x, p.y]);
      redraw();
    },
    dblclick() {
      if (mode === 'draw' && draft.length >= 3) finishDraft();
    },
    hover(p) {
      if (mode === 'draw' && draft.length) {
        cursor = [p.x, p.y];
        redraw();
      } else if (mode === 'edit' && showHandles) {
        viewer.canvas.style.cursor = nearestHandle(p) ? 'move' : '';
      }
    },
  });

  return {
    get mode() {
      return mode;
    },
    set mode(m: EditorMode) {
      this.setMode(m);
    },
    setMode(m: EditorMode) {
      mode = m;
      if (m === 'edit') {
        draft = [];
        cursor = undefined;
      }
      viewer.canvas.style.cursor = m === 'draw' ? 'crosshair' : '';
      redraw();
    },
    redraw,
    finishDraft,
    cancelDraft() {
      draft = [];
      cursor = undefined;
      redraw();
    },
    undoPoint() {
      draft.pop();
      redraw();
    },
    get draftLength() {
      return draft.length;
    },
    get showHandles() {
      return showHandles;
    },
    set showHandles(v: boolean) {
      showHandles = v;
      redraw();
    },
  };
}
