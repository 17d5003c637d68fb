// The demo's curve control: pick a curve of the geometry, give it an exact segment
// count ("segments") and a grading ("grading": r or {"bump": r}); the change goes
// through the page's edit path (validated and meshed again by the library).
import type { GeometryJson, RawCurveJson } from './document.js';
import { $ } from './dom.js';

const pick = (): HTMLSelectElement => $<HTMLSelectElement>('#curve-pick');
const segments = (): HTMLInputElement => $<HTMLInputElement>('#curve-segments');
const grading = (): HTMLInputElement => $<HTMLInputElement>('#curve-grading');
const bump = (): HTMLInputElement => $<HTMLInputElement>('#curve-bump');

/** The picker lists the geometry's curves (kept on the same curve when it is still there); the fields show its settings. */
export function showCurves(geometry: GeometryJson): void {
  const keep = pick().value;
  pick().replaceChildren(...geometry.curves.map((c) => new Option(c.id, c.id, false, c.id === keep)));
  showPicked(geometry);
}

function showPicked(geometry: GeometryJson): void {
  const curve = geometry.curves.find((c) => c.id === pick().value);
  const g = curve?.['grading'];
  segments().value = typeof curve?.['segments'] === 'number' ? String(curve['segments']) : '';
  const ratio = typeof g === 'number' ? g : typeof g === 'object' && g !== null ? (g as { bump?: unknown }).bump : undefined;
  grading().value = typeof ratio === 'number' ? String(ratio) : '';
  bump().checked = typeof g === 'object' && g !== null;
}

/** Writes the fields into the picked curve (empty fields remove the settings). */
function apply(curve: RawCurveJson): void {
  const n = segments().value.trim();
  if (n === '') delete curve['segments'];
  else curve['segments'] = Number(n);
  const r = grading().value.trim();
  if (r === '') delete curve['grading'];
  else curve['grading'] = bump().checked ? { bump: Number(r) } : Number(r);
}

/** Wires the fields: a change edits the geometry through `edit` (which meshes again). */
export function bindCurveControl(geometry: () => GeometryJson, edit: (change: () => void) => void): void {
  pick().addEventListener('change', () => showPicked(geometry()));
  for (const field of [segments(), grading(), bump()])
    field.addEventListener('change', () =>
      edit(() => {
        const curve = geometry().curves.find((c) => c.id === pick().value);
        if (curve) apply(curve);
      }),
    );
}
