// Share links: the deck travels in the URL fragment, so a link works from any static server
// and never reaches a server log. The fragment is
//   #example=PATH                 an unmodified shipped deck (short)
//   #deck=BASE64URL               {file, text, set} as JSON, deflate-raw compressed
// CompressionStream is built into Chromium, Firefox, Safari and node >= 18: no package needed.

async function pipe(bytes, stream) {
  const out = new Blob([bytes]).stream().pipeThrough(stream);
  return new Uint8Array(await new Response(out).arrayBuffer());
}

export function toBase64Url(bytes) {
  let bin = '';
  for (let i = 0; i < bytes.length; i += 0x8000) {
    bin += String.fromCharCode.apply(null, bytes.subarray(i, i + 0x8000));
  }
  return btoa(bin).replace(/\+/g, '-').replace(/\//g, '_').replace(/=+$/, '');
}

export function fromBase64Url(text) {
  const b64 = text.replace(/-/g, '+').replace(/_/g, '/');
  const bin = atob(b64 + '='.repeat((4 - (b64.length % 4)) % 4));
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return bytes;
}

export async function encodeDeck(state) {
  const json = new TextEncoder().encode(JSON.stringify(state));
  return toBase64Url(await pipe(json, new CompressionStream('deflate-raw')));
}

export async function decodeDeck(encoded) {
  const bytes = await pipe(fromBase64Url(encoded), new DecompressionStream('deflate-raw'));
  const state = JSON.parse(new TextDecoder().decode(bytes));
  if (typeof state.text !== 'string') throw new Error('the link holds no deck text');
  return state;
}

// The fragment for a deck: {file, text, set}; `examples` (path -> text) lets an unmodified
// shipped deck be named instead of carried.
export async function fragmentFor({ file, text, set }, examples = {}) {
  const noOverrides = !set || Object.keys(set).length === 0;
  if (noOverrides && examples[file] === text) return `#example=${encodeURIComponent(file)}`;
  return `#deck=${await encodeDeck({ file, text, ...(noOverrides ? {} : { set }) })}`;
}

// -> {example: PATH} | {deck: {file, text, set}} | null
export async function parseFragment(hash) {
  const h = hash.replace(/^#/, '');
  if (h.startsWith('example=')) return { example: decodeURIComponent(h.slice(8)) };
  if (h.startsWith('deck=')) return { deck: await decodeDeck(h.slice(5)) };
  return null;
}
