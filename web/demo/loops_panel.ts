// The loops panel: one row per loop of the geometry (a domain's outer boundary, with
// its name to edit, or a hole), with buttons to fill a hole with a new domain and to
// delete a loop. Changes go through `edit`, which re-meshes.
import { deleteLoop, fillHole, loopRows, renameDomain, type GeometryJson } from './document.js';
import { elements } from './dom.js';

export function renderLoops(geometry: GeometryJson, edit: (change: () => void) => void): void {
  const view = elements.loops;
  view.replaceChildren();
  for (const row of loopRows(geometry)) {
    const div = document.createElement('div');
    div.className = 'loop';
    const what = document.createElement('span');
    if (row.role === 'outer') {
      const name = document.createElement('input');
      name.type = 'text';
      name.value = row.domain;
      name.title = 'domain name (the loop is its outer boundary)';
      name.addEventListener('change', () => edit(() => renameDomain(geometry, row.domain, name.value)));
      what.append(name);
      if (row.partner) what.append(` in ${row.partner}`);
    } else {
      what.textContent = `hole of ${row.domain}${row.partner ? ` (filled by ${row.partner})` : ''}`;
    }
    what.title = `curves: ${row.curves.join(', ')}`;
    const fill = document.createElement('button');
    fill.textContent = row.role === 'hole' && !row.partner ? 'fill' : '';
    fill.disabled = !(row.role === 'hole' && !row.partner);
    fill.title = 'assign a new domain to this hole (its boundary becomes an interface)';
    if (!fill.disabled) fill.addEventListener('click', () => edit(() => fillHole(geometry, row.domain, row.loopIndex)));
    else fill.style.visibility = 'hidden';
    const del = document.createElement('button');
    del.textContent = '✕';
    del.title = row.role === 'outer' ? `delete domain ${row.domain}` : 'delete this hole';
    del.addEventListener('click', () => edit(() => deleteLoop(geometry, row.domain, row.loopIndex)));
    div.append(what, fill, del);
    view.append(div);
  }
  if (!geometry.domains.length) view.innerHTML = '<p class="hint">No loops yet: press "Draw loop" and click in the view.</p>';
}
