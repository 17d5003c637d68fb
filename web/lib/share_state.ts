// A configuration (the geometry and the panel's options) as text for a URL, so that a
// teacher can send a link that opens the demo (or the walkthrough) exactly so: JSON,
// deflated (CompressionStream, in browsers and Node), base64url. A geometry of a few
// hundred points fits in a URL of a few kilobytes.

/** What a link carries: the geometry JSON as given and the options as the panel has them. */
export interface ShareState {
  geometry: unknown;
  options: Record<string, string | number | boolean>;
}

/** The prefix of a link's fragment: `#s=` followed by the encoded state. */
export const SHARE_PREFIX = 's=';
const VERSION = 1;

function toBase64Url(bytes: Uint8Array): string {
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

function fromBase64Url(text: string): Uint8Array {
  if (!/^[A-Za-z0-9_-]*$/.test(text)) throw new Error('shared link: the state has characters outside base64url');
  const binary = atob(text.replace(/-/g, '+').replace(/_/g, '/') + '='.repeat((4 - (text.length % 4)) % 4));
  return Uint8Array.from(binary, (c) => c.charCodeAt(0));
}

async function through(bytes: Uint8Array, stream: CompressionStream | DecompressionStream): Promise<Uint8Array> {
  const out = new Response(new Blob([bytes as BlobPart]).stream().pipeThrough(stream));
  return new Uint8Array(await out.arrayBuffer());
}

export async function encodeShareState(state: ShareState): Promise<string> {
  const json = JSON.stringify({ v: VERSION, g: state.geometry, o: state.options });
  return toBase64Url(await through(new TextEncoder().encode(json), new CompressionStream('deflate-raw')));
}

/** The state of encodeShareState's text; throws an Error that says what is wrong with it. */
export async function decodeShareState(text: string): Promise<ShareState> {
  let json: string;
  try {
    json = new TextDecoder().decode(await through(fromBase64Url(text), new DecompressionStream('deflate-raw')));
  } catch (error) {
    if (error instanceof Error && error.message.startsWith('shared link:')) throw error;
    throw new Error('shared link: the state is not a compressed configuration (the link was cut or changed)');
  }
  let parsed: unknown;
  try {
    parsed = JSON.parse(json);
  } catch {
    throw new Error('shared link: the state is not JSON');
  }
  const p = parsed as { v?: unknown; g?: unknown; o?: unknown };
  if (typeof parsed !== 'object' || parsed === null || p.v !== VERSION)
    throw new Error(`shared link: unknown version ${JSON.stringify(p?.v)} (this page reads version ${VERSION})`);
  if (typeof p.g !== 'object' || p.g === null) throw new Error('shared link: no geometry in the state');
  const options: ShareState['options'] = {};
  if (typeof p.o === 'object' && p.o !== null)
    for (const [k, v] of Object.entries(p.o as Record<string, unknown>))
      if (typeof v === 'string' || typeof v === 'number' || typeof v === 'boolean') options[k] = v;
  return { geometry: p.g, options };
}
