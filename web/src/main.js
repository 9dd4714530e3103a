// The page: wires the editor, the worker, the result tabs, the data-value panel, the examples
// menu and share links together. All computing happens in the worker (runner.js/worker.js).

import { createEditor, setText, showDiagnostics, goTo, revealLine, lintMarkers } from './editor.js';
import { Runner, Stopped } from './runner.js';
import { Plots } from './plots.js';
import { Explain, download } from './explain.js';
import { Trace } from './trace.js';
import { Params } from './params.js';
import { includeClosure, mergeParameters, normalizePath } from './deck.js';
import { fragmentFor, parseFragment } from './share.js';

const LIVE_DELAY_MS = 300;  // re-run this long after the last keystroke
const STALE_MS = 400;       // a superseded run older than this is ended rather than awaited
const DEFAULT_DECK = 'examples/mass_spring_damper.csmp';
const STORE_KEY = 'csmp.deck';

const $ = (id) => document.getElementById(id);

const app = {
  catalog: { groups: [], files: {}, tutorial: null },
  file: 'deck.csmp',
  wanted: 0,      // the newest run asked for
  done: 0,        // the newest run finished (or given up)
  busy: false,
  lastRuns: [],   // the last result's runs: drawn dashed under the next one
  result: null,   // the last run() result
  stale: { explain: true, trace: true },
  timings: [],    // per run: ms from the request to the first chart (read by the browser test)
  tab: 'plots',
};
window.csmp = app; // for the console and tests/web/browser_test.mjs

const runner = new Runner(new URL('worker.js', document.baseURI), { onProgress: progress });

const editor = createEditor($('editor'), {
  onChange: () => {
    if (app.loading) return; // a deck being loaded runs at once, and keeps its link
    clearTimeout(app.liveTimer);
    app.liveTimer = setTimeout(() => requestRun('edit'), LIVE_DELAY_MS);
    saveLocally();
    if (location.hash) history.replaceState(null, '', location.pathname + location.search);
  },
  onRun: () => requestRun('key'),
  onCursor: ({ line, column }) => { $('cursor').textContent = `card ${line}, column ${column}`; },
});
app.view = editor;

const plots = new Plots($('panel-plots'), { onFirstDraw: firstPlot });
const explain = new Explain($('panel-explain'));
const trace = new Trace($('panel-trace'), { onRequest: () => refreshTab('trace', true) });
const params = new Params($('params'), { onChange: () => requestRun('data') });
Object.assign(app, {
  plots, params, trace,
  lintMarkers: () => lintMarkers(editor),
  revealLine: (n) => revealLine(editor, n),
});

// ---- running ------------------------------------------------------------------------------

function request() {
  const text = editor.state.doc.toString();
  return { file: app.file, text, files: includeClosure(app.file, text, app.catalog.files) };
}

// Asks for a run of the deck as it is now; runs already asked for are superseded.
function requestRun(reason) {
  clearTimeout(app.liveTimer);
  app.wanted++;
  app.pendingTiming = { seq: app.wanted, reason, start: performance.now() };
  pump();
}

async function pump() {
  if (app.busy) {
    // The worker is busy with an older deck: a short run is awaited, a long one is ended (its
    // result is of no use any more) and the spare worker takes over.
    if (runner.busyFor() > STALE_MS) runner.stop();
    return;
  }
  app.busy = true;
  try {
    while (app.done < app.wanted) {
      const seq = app.wanted;
      await execute(seq);
      app.done = Math.max(app.done, seq);
    }
  } finally {
    app.busy = false;
    showRunning(false);
  }
}

async function execute(seq) {
  const req = request();
  const timing = app.pendingTiming && app.pendingTiming.seq === seq ? app.pendingTiming : { seq, start: performance.now() };
  const runningTimer = setTimeout(() => showRunning(true), 150);
  try {
    // The run comes first, so nothing but the run stands between Run and the plot; translate()
    // (the data values for the panel) follows only when the text changed. Overrides go only
    // for names the deck had at its last translation: an unknown name is a model error.
    const set = knownOverrides(params.params);
    let { result, ms } = await runner.request('run', { ...req, set, progress: true });
    if (seq !== app.wanted) return;
    timing.runDone = performance.now();
    timing.moduleMs = result.ms;
    timing.workerMs = ms;
    const key = `${req.file}\n${req.text}`;
    const translated = app.translatedKey === key;
    if (translated || result.status !== 'model error' || Object.keys(set).length === 0) {
      show(result, timing);
    }
    if (!translated) {
      // translate() gets no overrides: the panel shows the deck's own values.
      const tr = (await runner.request('translate', req)).result;
      if (seq !== app.wanted) return;
      app.translatedKey = key;
      params.update(mergeParameters(tr.parameters || [], req.file));
      const again = knownOverrides(params.params);
      if (JSON.stringify(again) !== JSON.stringify(set)) {
        // The overrides the deck's names allow differ from those sent: an override of a name
        // the edit removed (the model error above), or a share link's for a new deck.
        ({ result, ms } = await runner.request('run', { ...req, set: again, progress: true }));
        if (seq !== app.wanted) return;
        timing.runDone = performance.now();
        timing.moduleMs = result.ms;
        show(result, timing);
      }
    }
  } catch (e) {
    if (e instanceof Stopped) {
      if (app.userStopped) setStatus('stopped', 'warn');
      return;
    }
    setStatus(`the interpreter failed: ${e.message}`, 'error');
  } finally {
    clearTimeout(runningTimer);
  }
}

function knownOverrides(parameters) {
  const names = new Set(parameters.map((p) => p.name));
  return Object.fromEntries(Object.entries(params.set()).filter(([n]) => names.has(n)));
}

function show(result, timing) {
  const diagnostics = result.diagnostics || [];
  showDiagnostics(editor, app.file, diagnostics);
  listProblems(diagnostics);
  app.stale = { explain: true, trace: true };
  if (result.status === 'model error') {
    setStatus(result.error || 'model error: see the marked cards', 'error');
    // The last result stays, faded, under a note: once the deck is repaired its new result
    // is drawn over it (dashed), so the repair can be compared with what ran before.
    plots.markStale('The deck does not translate: see the marked cards. The plots are of the last deck that ran.');
    if (app.tab === 'explain' || app.tab === 'trace') refreshTab(app.tab);
    return;
  }
  app.result = result;
  const runs = result.runs || [];
  app.timing = timing;
  const t0 = performance.now();
  plots.render(runs, app.lastRuns);
  timing.renderMs = performance.now() - t0;
  if (runs.length) app.lastRuns = runs;
  app.listingShown = false; // 300 KB of text for the F/A-18 decks: set when its tab is shown
  if (app.tab === 'listing') showListing();
  timing.showMs = performance.now() - timing.runDone;
  $('csv').disabled = !result.csv;
  const n = runs.length;
  const kind = result.status === 'ok' ? 'ok' : result.status === 'failed' ? 'warn' : 'error';
  if (result.error) setStatus(result.error, 'error'); // a request the module could not read
  else setStatus(`${result.status} · ${n} run${n === 1 ? '' : 's'} · ${Math.round(result.ms ?? 0)} ms in the module`, kind);
  if (app.tab === 'explain' || app.tab === 'trace') refreshTab(app.tab);
}

function firstPlot() {
  const t = app.timing;
  if (!t || t.firstPlot) return;
  t.firstPlot = performance.now();
  app.timings.push({
    seq: t.seq, reason: t.reason, toFirstPlotMs: t.firstPlot - t.start,
    toResultMs: t.runDone - t.start, moduleMs: t.moduleMs, workerMs: t.workerMs,
    renderMs: t.renderMs, showMs: t.showMs,
  });
  $('timing').textContent = `first plot ${Math.round(t.firstPlot - t.start)} ms after ${t.reason === 'edit' ? 'the edit settled' : 'Run'}`;
}

function progress(time, fintim, run) {
  const frac = fintim > 0 ? Math.min(1, Math.max(0, time / fintim)) : 0;
  $('progress-bar').style.width = `${(frac * 100).toFixed(1)}%`;
  $('progress-text').textContent = `${run ? `run ${run}: ` : ''}TIME ${Number(time.toPrecision(4))} of ${fintim}`;
  showRunning(true);
}

function showRunning(on) {
  $('progress').hidden = !on;
  $('stop').disabled = !on;
  document.body.classList.toggle('running', on);
  if (!on) {
    $('progress-bar').style.width = '0%';
    $('progress-text').textContent = 'running…';
  }
}

function stop() {
  app.userStopped = true;
  app.done = app.wanted;
  runner.stop();
  setTimeout(() => { app.userStopped = false; }, 0);
}

// ---- explain and trace (asked for when their tab is shown) --------------------------------

async function refreshTab(tab, force = false) {
  if (!force && !app.stale[tab]) return;
  app.stale[tab] = false;
  const req = { ...request(), set: knownOverrides(params.params) };
  try {
    if (tab === 'explain') {
      const { result } = await runner.request('explain', req);
      explain.show(result);
    } else if (tab === 'trace') {
      const { result } = await runner.request('trace', { ...req, ...trace.options() });
      trace.show(result);
    }
  } catch (e) {
    app.stale[tab] = true;
    if (!(e instanceof Stopped)) setStatus(`${tab} failed: ${e.message}`, 'error');
  }
}

function showListing() {
  if (app.listingShown) return;
  app.listingShown = true;
  $('listing').textContent = (app.result && app.result.listing) || '';
}

function selectTab(tab) {
  app.tab = tab;
  for (const b of document.querySelectorAll('[role=tab]')) {
    const on = b.dataset.tab === tab;
    b.setAttribute('aria-selected', String(on));
    $(`panel-${b.dataset.tab}`).hidden = !on;
  }
  if (tab === 'listing') showListing();
  refreshTab(tab);
}

// ---- diagnostics list ---------------------------------------------------------------------

function listProblems(diagnostics) {
  const box = $('problems');
  box.replaceChildren();
  box.hidden = diagnostics.length === 0;
  for (const d of diagnostics.slice(0, 200)) {
    const item = document.createElement('button');
    item.type = 'button';
    item.className = `problem ${d.severity}`;
    const own = !d.file || normalizePath(d.file) === normalizePath(app.file);
    const where = own ? `card ${d.line}` : `${d.file}:${d.line}`;
    item.textContent = `${where}:${d.column} ${d.severity}: ${d.message}`;
    item.title = d.text || d.message;
    item.addEventListener('click', () => {
      if (own) goTo(editor, d.line || 1, d.column || 1);
    });
    box.append(item);
  }
}

function setStatus(text, kind = 'ok') {
  const s = $('status');
  s.textContent = text;
  s.dataset.kind = kind;
}

// ---- decks: examples, share links, local copy --------------------------------------------

function loadDeck({ file, text, set = {} }) {
  app.file = file || 'deck.csmp';
  app.lastRuns = [];
  $('deck-name').textContent = app.file;
  params.clear();
  Object.assign(params.overrides, set);
  app.loading = true;
  setText(editor, text);
  app.loading = false;
  saveLocally();
  requestRun('load');
}

function loadExample(path) {
  const text = app.catalog.files[path];
  if (text === undefined) {
    setStatus(`no example ${path}`, 'error');
    return false;
  }
  $('examples').value = path;
  loadDeck({ file: path, text });
  return true;
}

function saveLocally() {
  clearTimeout(app.saveTimer);
  app.saveTimer = setTimeout(() => {
    try {
      localStorage.setItem(STORE_KEY, JSON.stringify({ file: app.file, text: editor.state.doc.toString() }));
    } catch { /* private mode or full: the deck is still in the editor */ }
  }, 500);
}

function buildMenu() {
  const menu = $('examples');
  menu.replaceChildren();
  const placeholder = new Option('Examples…', '');
  placeholder.disabled = true;
  menu.append(placeholder);
  for (const group of app.catalog.groups) {
    const og = document.createElement('optgroup');
    og.label = group.name;
    for (const d of group.decks) og.append(new Option(`${d.name} — ${d.title}`, d.path));
    menu.append(og);
  }
  menu.value = '';
  menu.addEventListener('change', () => { if (menu.value) loadExample(menu.value); });
}

async function share() {
  const fragment = await fragmentFor(
    { file: app.file, text: editor.state.doc.toString(), set: params.set() }, app.catalog.files);
  history.replaceState(null, '', fragment);
  const url = location.href;
  const out = $('share-url');
  out.value = url;
  out.hidden = false;
  out.select();
  try {
    await navigator.clipboard.writeText(url);
    setStatus(`link copied (${url.length} characters)`);
  } catch {
    setStatus(`link in the address bar (${url.length} characters)`);
  }
}

async function openFromLocation() {
  try {
    const f = await parseFragment(location.hash);
    if (f && f.example && loadExample(f.example)) return;
    if (f && f.deck) {
      loadDeck(f.deck);
      if (f.deck.file in app.catalog.files) $('examples').value = f.deck.file;
      return;
    }
  } catch (e) {
    setStatus(`the link's deck could not be read: ${e.message}`, 'error');
  }
  try {
    const saved = JSON.parse(localStorage.getItem(STORE_KEY) || 'null');
    if (saved && typeof saved.text === 'string' && saved.text.trim()) {
      loadDeck(saved);
      return;
    }
  } catch { /* ignore a damaged local copy */ }
  loadExample(DEFAULT_DECK) || loadDeck({ file: 'deck.csmp', text: '' });
}

// The spare worker's warm-up (runner.js): the first F/A-18 figure deck exercises the code the
// heaviest shipped decks need (the F/A-18 listing's native schedules, procedural macros,
// RKSFX, the print table). Measured in Chromium, module time of that deck's runs in one
// worker: 1900, 550, 220, 260 ms: the browser optimises in steps, so it is run twice.
function warmupRequests() {
  const decks = app.catalog.groups.flatMap((g) => g.decks.map((d) => d.path));
  const file = decks.find((p) => p.startsWith('examples/fa18/'));
  if (!file || !(file in app.catalog.files)) return [];
  const text = app.catalog.files[file];
  const req = { file, text, files: includeClosure(file, text, app.catalog.files) };
  return [{ op: 'translate', req }, { op: 'run', req }, { op: 'translate', req }, { op: 'run', req }];
}

// ---- start --------------------------------------------------------------------------------

async function start() {
  $('run').addEventListener('click', () => requestRun('button'));
  $('stop').addEventListener('click', stop);
  $('share').addEventListener('click', share);
  $('csv').addEventListener('click', () => {
    if (app.result && app.result.csv) {
      download(app.file.split('/').pop().replace(/\.csmp$/i, '') + '.csv', app.result.csv, 'text/csv');
    }
  });
  for (const b of document.querySelectorAll('[role=tab]')) {
    b.addEventListener('click', () => selectTab(b.dataset.tab));
  }
  document.addEventListener('keydown', (e) => {
    if (e.key === 'Enter' && (e.ctrlKey || e.metaKey) && !editor.hasFocus) {
      e.preventDefault();
      requestRun('key');
    }
  });
  window.addEventListener('hashchange', () => { if (location.hash) openFromLocation(); });
  runner.ready.catch((e) => setStatus(`the interpreter did not load: ${e.message}`, 'error'));
  showRunning(false);
  selectTab('plots');

  try {
    const res = await fetch('examples.json');
    if (!res.ok) throw new Error(`HTTP ${res.status}`);
    app.catalog = await res.json();
  } catch (e) {
    setStatus(`examples.json did not load (${e.message}); INCLUDE will find nothing`, 'warn');
  }
  app.runner = runner;
  buildMenu();
  runner.setWarmup(warmupRequests());
  if (app.catalog.tutorial) {
    $('tutorial').href = app.catalog.tutorial;
    $('tutorial').hidden = false;
  }
  await openFromLocation();
  // Offline once loaded (sw.js: network first, the cache when there is none). Browsers allow
  // service workers on https and localhost only; elsewhere the page simply needs the server.
  if ('serviceWorker' in navigator && window.isSecureContext) {
    navigator.serviceWorker.register('sw.js').catch(() => {});
  }
}

start();
