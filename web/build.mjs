#!/usr/bin/env node
// Builds the static page into OUTDIR, beside the module's csmp.js/csmp.wasm (tools/build-web
// runs `npm ci --prefix web` then `node web/build.mjs OUTDIR`):
//   index.html, app.js, app.css, worker.js, graph-worker.js   the page, bundled by esbuild
//   examples.json      the shipped decks and the files they INCLUDE, by repo-relative path
//   tutorial.html      docs/tutorial.md rendered (with docs/tutorial/ beside it), when present
//   sw.js              a service worker caching all of these, so the page works offline
//   licences.txt       the licences of the npm packages bundled into the page
// Usage: node web/build.mjs OUTDIR [--mock] [--sourcemap]
//   --mock  copies tests/web/mock/csmp.js in as csmp.js when OUTDIR has none: for developing
//           the page without the real module. Never for a shipped site.

import { build } from 'esbuild';
import { marked } from 'marked';
import crypto from 'node:crypto';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
import { includeCards, resolveInclude, deckTitle } from './src/deck.js';

const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.resolve(here, '..');

const args = process.argv.slice(2);
const outdir = args.find((a) => !a.startsWith('--'));
if (!outdir) {
  console.error('usage: node web/build.mjs OUTDIR [--mock] [--sourcemap]');
  process.exit(64);
}
const out = path.resolve(outdir);
fs.mkdirSync(out, { recursive: true });

// ---- the page ----
const bundle = await build({
  absWorkingDir: here,
  entryPoints: {
    app: 'src/main.js',
    worker: 'src/worker.js',
    'graph-worker': 'src/graph-worker.js',
    'app.css': 'src/style.css',
  },
  outdir: out,
  entryNames: '[name]',
  bundle: true,
  format: 'iife',        // classic scripts and classic workers: importScripts works in them
  target: ['chrome109', 'firefox115', 'safari16'],
  minify: true,
  sourcemap: args.includes('--sourcemap') ? 'linked' : false,
  legalComments: 'none', // licences.txt below holds them all
  metafile: true,
  logLevel: 'warning',
});
writeLicences(bundle.metafile, path.join(out, 'licences.txt'));
// esbuild names a CSS entry 'app.css.css'.
fs.renameSync(path.join(out, 'app.css.css'), path.join(out, 'app.css'));
fs.copyFileSync(path.join(here, 'index.html'), path.join(out, 'index.html'));

// ---- examples.json ----
const rel = (p) => path.relative(repo, p).split(path.sep).join('/');
const decksIn = (dir) => {
  const abs = path.join(repo, dir);
  if (!fs.existsSync(abs)) return [];
  return fs.readdirSync(abs).filter((f) => f.endsWith('.csmp')).sort().map((f) => rel(path.join(abs, f)));
};

const files = {};
const missing = [];
const addWithIncludes = (p) => {
  if (p in files) return;
  files[p] = fs.readFileSync(path.join(repo, p), 'utf8');
  for (const { line, target } of includeCards(files[p])) {
    const t = resolveInclude(p, target);
    if (fs.existsSync(path.join(repo, t))) addWithIncludes(t);
    else missing.push(`${p}:${line}: INCLUDE ${target} (${t}) not found`);
  }
};

const groups = [
  { name: 'Examples', decks: decksIn('examples') },
  { name: 'Tutorial', decks: decksIn('examples/tutorial') },
  { name: 'F/A-18 figures (Graves 1984)', decks: decksIn('examples/fa18') },
].filter((g) => g.decks.length).map((g) => ({
  name: g.name,
  decks: g.decks.map((p) => {
    addWithIncludes(p);
    return { path: p, name: path.basename(p, '.csmp'), title: deckTitle(files[p], p) };
  }),
}));
for (const m of missing) console.warn(`warning: ${m}`);

// ---- tutorial.html ----
let tutorial = null;
const tutorialMd = path.join(repo, 'docs/tutorial.md');
if (fs.existsSync(tutorialMd)) {
  tutorial = 'tutorial.html';
  fs.writeFileSync(path.join(out, tutorial), renderTutorial(fs.readFileSync(tutorialMd, 'utf8')));
  const images = path.join(repo, 'docs/tutorial');
  if (fs.existsSync(images)) {
    fs.cpSync(images, path.join(out, 'tutorial'), {
      recursive: true,
      filter: (f) => fs.statSync(f).isDirectory() || /\.(svg|png|jpe?g|gif)$/i.test(f),
    });
  }
}

fs.writeFileSync(path.join(out, 'examples.json'), JSON.stringify({ groups, files, tutorial }));

// A link in docs/tutorial.md to a shipped deck opens that deck in the page; images under
// docs/tutorial/ are copied beside tutorial.html, so their relative links hold.
function renderTutorial(md) {
  const deckPaths = new Set(Object.keys(files));
  const deckLink = (p) => `index.html#example=${encodeURIComponent(p)}`;
  marked.use({
    gfm: true,
    renderer: {
      // `examples/tutorial/01_decay.csmp` in the text: a link that opens the deck in the page.
      codespan({ text }) {
        if (deckPaths.has(text)) return `<a href="${deckLink(text)}" title="open in the page"><code>${text}</code></a>`;
        return false; // marked's own rendering
      },
    },
    walkTokens(token) {
      if (token.type !== 'link' || /^[a-z]+:|^#/i.test(token.href)) return;
      const [target] = token.href.split('#');
      const p = resolveInclude('docs/tutorial.md', target);
      if (deckPaths.has(p)) token.href = deckLink(p);
    },
  });
  const body = marked.parse(md);
  const title = (md.match(/^#\s+(.*)$/m) || [, 'csmp tutorial'])[1];
  return `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1">
<title>${escapeHtml(title)}</title>
<style>
body { font: 16px/1.55 system-ui, "DejaVu Sans", sans-serif; max-width: 52em; margin: 2em auto; padding: 0 1em; color: #1f2328; }
pre, code { font-family: ui-monospace, "DejaVu Sans Mono", monospace; font-size: 13px; }
pre { background: #f6f8fa; padding: 10px 12px; overflow: auto; border-radius: 6px; }
img { max-width: 100%; }
table { border-collapse: collapse; } th, td { border: 1px solid #d0d7de; padding: 3px 8px; }
a { color: #0969da; }
nav { font-size: 14px; margin-bottom: 1em; }
</style></head><body>
<nav><a href="index.html">← back to the csmp page</a></nav>
${body}
</body></html>
`;
}

// The licence of every npm package bundled into the page, from the package's own files.
function writeLicences(metafile, file) {
  const packages = new Set();
  for (const input of Object.keys(metafile.inputs)) {
    const m = input.match(/node_modules\/((?:@[^/]+\/)?[^/]+)\//);
    if (m) packages.add(m[1]);
  }
  const parts = ['Third-party software bundled into this page (npm packages, by name).\n'];
  for (const name of [...packages].sort()) {
    const dir = path.join(here, 'node_modules', name);
    const pkg = JSON.parse(fs.readFileSync(path.join(dir, 'package.json'), 'utf8'));
    const licenceFile = fs.readdirSync(dir).find((f) => /^(licen[cs]e|copying)/i.test(f));
    const text = licenceFile ? fs.readFileSync(path.join(dir, licenceFile), 'utf8').trim()
      : `${pkg.license || 'see the package'} (no licence file in the package)`;
    parts.push(`==== ${name} ${pkg.version} (${pkg.license || '?'}) ====\n${text}\n`);
  }
  if (packages.has('@viz-js/viz')) {
    parts.push('@viz-js/viz contains Graphviz (https://www.graphviz.org, EPL-1.0) and Expat ' +
      '(https://libexpat.github.io, MIT) in object code form.\n');
  }
  fs.writeFileSync(file, parts.join('\n'));
}

function escapeHtml(s) {
  return s.replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]);
}

// ---- development only ----
if (args.includes('--mock') && !fs.existsSync(path.join(out, 'csmp.js'))) {
  fs.copyFileSync(path.join(repo, 'tests/web/mock/csmp.js'), path.join(out, 'csmp.js'));
  console.warn('warning: csmp.js is the MOCK module (tests/web/mock/csmp.js), not the interpreter');
}

// ---- sw.js: the site offline once loaded (every file, with a version that changes with them) ----
const siteFiles = fs.readdirSync(out, { recursive: true })
  .map((f) => f.split(path.sep).join('/'))
  .filter((f) => fs.statSync(path.join(out, f)).isFile() && f !== 'sw.js' && !/\.(map|LEGAL\.txt)$/.test(f))
  .sort();
const hash = crypto.createHash('sha256');
for (const f of siteFiles) hash.update(f).update(fs.readFileSync(path.join(out, f)));
fs.writeFileSync(path.join(out, 'sw.js'),
  `const VERSION = '${hash.digest('hex').slice(0, 16)}';\nconst FILES = ${JSON.stringify(['./', ...siteFiles])};\n` +
  fs.readFileSync(path.join(here, 'src/sw.js'), 'utf8'));

// ---- summary ----
for (const f of fs.readdirSync(out).sort()) {
  const st = fs.statSync(path.join(out, f));
  if (st.isFile()) console.log(`${path.join(outdir, f)}  ${(st.size / 1024).toFixed(1)} KiB`);
}
console.log(`examples.json: ${groups.reduce((n, g) => n + g.decks.length, 0)} decks, ${Object.keys(files).length} files${tutorial ? ', tutorial.html' : ''}`);
