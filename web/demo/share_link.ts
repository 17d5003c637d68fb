// Shareable links: the geometry and the panel's options in the address (#s=...),
// compressed (web/lib/share_state.ts), so that a link restores a configuration.
import { decodeShareState, encodeShareState, SHARE_PREFIX } from '../lib/share_state.js';
import { $ } from './dom.js';

/** The panel's fields a link carries, by option name. */
const SHARED_FIELDS = {
  backgroundSize: '#size',
  size: '#quad-size',
  mode: '#mode',
  method: '#method',
  maxIterations: '#max-iterations',
  tolerance: '#tolerance',
} as const;

function panelOptions(): Record<string, string> {
  const out: Record<string, string> = {};
  for (const [name, selector] of Object.entries(SHARED_FIELDS)) {
    const value = $<HTMLInputElement | HTMLSelectElement>(selector).value;
    if (value !== '') out[name] = value;
  }
  return out;
}

/** The link to `geometry` with the panel's options; it is put in the address bar too. */
export async function makeShareLink(geometry: unknown): Promise<string> {
  const text = await encodeShareState({ geometry, options: panelOptions() });
  const url = `${location.origin}${location.pathname}#${SHARE_PREFIX}${text}`;
  history.replaceState(null, '', url);
  return url;
}

/**
 * The geometry of the link the page was opened with (its options set in the panel),
 * undefined when there is none; throws when the link cannot be read.
 */
export async function readShareLink(): Promise<unknown> {
  const hash = location.hash.slice(1);
  if (!hash.startsWith(SHARE_PREFIX)) return undefined;
  const state = await decodeShareState(hash.slice(SHARE_PREFIX.length));
  for (const [name, selector] of Object.entries(SHARED_FIELDS)) {
    const value = state.options[name];
    $<HTMLInputElement | HTMLSelectElement>(selector).value = value === undefined ? '' : String(value);
  }
  return state.geometry;
}
