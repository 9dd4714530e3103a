// Deck text helpers shared by the page, build.mjs and the node unit test (no DOM here).

export const TAB_SIZE = 8; // the card reader expands tabs to multiples of 8 (card_reader.cpp)

// 'a/b/../c/./d' -> 'a/c/d'. Paths are repo-relative with '/' separators, as the module's VFS
// keys them (web/wasm/README.md).
export function normalizePath(path) {
  const out = [];
  for (const part of path.replace(/\\/g, '/').split('/')) {
    if (part === '' || part === '.') continue;
    if (part === '..') {
      if (out.length && out[out.length - 1] !== '..') out.pop();
      else out.push('..');
    } else {
      out.push(part);
    }
  }
  return out.join('/');
}

export function dirname(path) {
  const i = path.lastIndexOf('/');
  return i < 0 ? '' : path.slice(0, i);
}

// An INCLUDE path is relative to the including deck's own path.
export function resolveInclude(deckPath, target) {
  if (target.startsWith('/')) return normalizePath(target);
  const dir = dirname(deckPath);
  return normalizePath(dir ? `${dir}/${target}` : target);
}

// The INCLUDE cards of a deck's model part (before STOP): [{line, target}], 1-based lines.
export function includeCards(text) {
  const out = [];
  const lines = text.split('\n');
  for (let i = 0; i < lines.length; i++) {
    const card = lines[i].replace(/\r$/, '').slice(0, 72);
    if (card.startsWith('*')) continue;
    if (/^\s*STOP\s*$/i.test(card)) break;
    const m = card.match(/^\s*INCLUDE\s+(\S+)/i);
    if (m) out.push({ line: i + 1, target: m[1] });
  }
  return out;
}

// The files a deck INCLUDEs, transitively, from `files` (path -> text): the VFS to send with a
// request. Missing targets are left out; the module reports them at their card.
export function includeClosure(deckPath, text, files) {
  const vfs = {};
  const visit = (path, body) => {
    for (const { target } of includeCards(body)) {
      const p = resolveInclude(path, target);
      if (p in vfs || !(p in files)) continue;
      vfs[p] = files[p];
      visit(p, files[p]);
    }
  };
  visit(deckPath, text);
  return vfs;
}

// A 1-based card column (tabs expanded) -> the 0-based character index in the line.
export function columnToIndex(lineText, column) {
  let col = 1;
  for (let i = 0; i < lineText.length; i++) {
    const width = lineText[i] === '\t' ? TAB_SIZE - ((col - 1) % TAB_SIZE) : 1;
    if (col + width > column) return i;
    col += width;
  }
  return lineText.length;
}

// The 0-based character index -> the 1-based card column.
export function indexToColumn(lineText, index) {
  let col = 1;
  for (let i = 0; i < index && i < lineText.length; i++) {
    col += lineText[i] === '\t' ? TAB_SIZE - ((col - 1) % TAB_SIZE) : 1;
  }
  return col;
}

// A deck's TITLE card (the first), else its first comment line, else the file name.
export function deckTitle(text, path = '') {
  const title = text.match(/^\s*TITLE\s+(.*)$/im);
  if (title) return title[1].slice(0, 66).trim();
  const comment = text.match(/^\*+\s*(\S.*)$/m);
  if (comment) return comment[1].slice(0, 70).trim();
  return path.split('/').pop();
}

// A number input's slider range around a value: a decade either side of zero-safe magnitude.
export function sliderRange(value) {
  const v = Number(value);
  if (!Number.isFinite(v) || v === 0) return { min: -1, max: 1, step: 0.01 };
  const span = Math.abs(v);
  const lo = v > 0 ? 0 : 2 * v;
  const hi = v > 0 ? 2 * v : 0;
  const step = niceStep(span / 200);
  return { min: lo, max: hi, step };
}

function niceStep(x) {
  const p = 10 ** Math.floor(Math.log10(x));
  const m = x / p;
  return (m < 2 ? 1 : m < 5 ? 2 : 5) * p;
}

// A value shown in an input: short, exact enough to round-trip what the user typed.
export function formatValue(v) {
  if (!Number.isFinite(v)) return String(v);
  return String(Number(v.toPrecision(12)));
}

// translate().parameters lists every assignment on a data card, so a name set in an INCLUDEd
// model and again by the deck comes twice; the later card wins (its value is the run's). One
// entry per name, the deck's own cards first (what a user edits), then the INCLUDEd files'.
export function mergeParameters(list, deckFile) {
  const byName = new Map();
  for (const p of list) byName.set(p.name, p); // later entries replace earlier ones
  const own = (p) => !p.file || normalizePath(p.file) === normalizePath(deckFile);
  const merged = [...byName.values()];
  return [...merged.filter(own), ...merged.filter((p) => !own(p))];
}
