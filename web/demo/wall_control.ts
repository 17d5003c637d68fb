// The demo's wall control, beside the curve control: for the picked curve, a distance
// size field from it (the geometry's "sizeField", fine near the curve) and a boundary
// layer on its loop (the geometry's "boundaryLayers"). Like the curve control, a change
// goes through the page's edit path (validated and meshed again by the library).
import type { GeometryJson } from './document.js';
import { $ } from './dom.js';
import { shapeDiagonal } from './shape_extent.js';

const pick = (): HTMLSelectElement => $<HTMLSelectElement>('#curve-pick');
const fine = (): HTMLInputElement => $<HTMLInputElement>('#wall-fine');
const sizeMin = (): HTMLInputElement => $<HTMLInputElement>('#wall-size-min');
const distMax = (): HTMLInputElement => $<HTMLInputElement>('#wall-dist-max');
const layered = (): HTMLInputElement => $<HTMLInputElement>('#wall-layers');
const firstHeight = (): HTMLInputElement => $<HTMLInputElement>('#wall-first-height');
const growth = (): HTMLInputElement => $<HTMLInputElement>('#wall-growth');
const layers = (): HTMLInputElement => $<HTMLInputElement>('#wall-layer-count');

interface SizeFieldJson {
  type: 'distance';
  curves: string[];
  sizeMin: number;
  sizeMax: number;
  distMin: number;
  distMax: number;
}
interface BoundaryLayerJson {
  curves: string[];
  firstHeight: number;
  growth: number;
  layers: number;
}

const round = (x: number): number => Number(x.toPrecision(2));

/** The loop (curve ids) the curve is on, or undefined. */
function loopOf(geometry: GeometryJson, id: string): string[] | undefined {
  for (const d of geometry.domains) for (const loop of d.loops) if (loop.includes(id)) return loop;
  return undefined;
}

/** Shows the picked curve's settings (and defaults scaled to the shape where it has none). */
export function showWalls(geometry: GeometryJson): void {
  const id = pick().value;
  const d = shapeDiagonal(geometry);
  const sf = geometry['sizeField'] as SizeFieldJson | undefined;
  const bl = (geometry['boundaryLayers'] as BoundaryLayerJson[] | undefined)?.[0];
  fine().checked = sf?.curves.includes(id) ?? false;
  sizeMin().value = String(sf?.sizeMin ?? round(d / 300));
  distMax().value = String(sf?.distMax ?? round(d / 4));
  layered().checked = bl?.curves.includes(id) ?? false;
  firstHeight().value = String(bl?.firstHeight ?? round(d / 3000));
  growth().value = String(bl?.growth ?? 1.2);
  layers().value = String(bl?.layers ?? 8);
}

/** Writes the fields into the geometry's "sizeField" and "boundaryLayers" for the picked curve. */
function apply(geometry: GeometryJson): void {
  const id = pick().value;
  const d = shapeDiagonal(geometry);
  const sf = (geometry['sizeField'] as SizeFieldJson | undefined) ?? {
    type: 'distance',
    curves: [],
    sizeMin: 0,
    sizeMax: round(d / 50),
    distMin: 0,
    distMax: 0,
  };
  sf.curves = sf.curves.filter((c) => c !== id);
  if (fine().checked) sf.curves.push(id);
  sf.sizeMin = Number(sizeMin().value);
  sf.distMax = Number(distMax().value);
  sf.distMin = round(sf.distMax / 20);
  sf.sizeMax = Math.max(sf.sizeMax, sf.sizeMin);
  if (sf.curves.length > 0) geometry['sizeField'] = sf;
  else delete geometry['sizeField'];

  const loop = loopOf(geometry, id) ?? [id];
  const bl = (geometry['boundaryLayers'] as BoundaryLayerJson[] | undefined)?.[0] ?? { curves: [], firstHeight: 0, growth: 1, layers: 1 };
  bl.curves = bl.curves.filter((c) => !loop.includes(c));
  if (layered().checked) bl.curves.push(...loop);
  bl.firstHeight = Number(firstHeight().value);
  bl.growth = Number(growth().value);
  bl.layers = Number(layers().value);
  if (bl.curves.length > 0) geometry['boundaryLayers'] = [bl];
  else delete geometry['boundaryLayers'];
}

/** Wires the fields: a change edits the geometry through `edit` (which meshes again). */
export function bindWallControl(geometry: () => GeometryJson, edit: (change: () => void) => void): void {
  pick().addEventListener('change', () => showWalls(geometry()));
  for (const field of [fine(), sizeMin(), distMax(), layered(), firstHeight(), growth(), layers()])
    field.addEventListener('change', () => edit(() => apply(geometry())));
}
