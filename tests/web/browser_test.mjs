#!/usr/bin/env node
// The web page in a real browser:
//   node tests/web/browser_test.mjs SITE_DIR [--no-screenshots] [--strict-timing] [--allow-mock]
//
// Serves SITE_DIR (the built site: the page beside csmp.js/csmp.wasm) on a free port, opens it
// in Debian's headless Chromium through puppeteer-core (never a downloaded browser), and checks:
//   - an F/A-18 figure deck chosen from the examples menu runs and is plotted;
//   - a PARAMETER changed in the data-value panel re-runs, and the chart then holds the new
//     curve and the old one overlaid (more series, different data);
//   - a broken card gets a lint marker at its line;
//   - the Explain tab shows the text and the drawn graph, the Trace stepper steps both ways;
//   - a share link restores the deck; a long run shows progress and can be stopped;
// and prints the time from Run to the first plot (F/A-18 deck: target < 1 s; a small example
// after an edit: target < 100 ms). Screenshots go to docs/web/*.png. Exit 1 on any failure.

import fs from 'node:fs';
import { createRequire } from 'node:module';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const repo = path.resolve(here, '../..');
const web = path.join(repo, 'web');

const site = process.argv[2];
if (!site) {
  console.error('usage: node tests/web/browser_test.mjs SITE_DIR   (SITE_DIR holds index.html, csmp.js, csmp.wasm)');
  process.exit(64);
}
// Exit 77 (CTest: skipped) on a machine without the web set-up (tools/setup --web, then
// tools/build-web): no puppeteer-core, no site, no module or no browser. Every check comes
// before the first import of an npm package, which is therefore dynamic: a static import of a
// missing package fails while the module is linked, before any line of it runs.
function skip(why) {
  console.log(`${why}: skipped`);
  process.exit(77);
}
// puppeteer-core is a devDependency of web/ (npm ci --prefix web), not of the repository root.
let puppeteerPath;
try {
  puppeteerPath = createRequire(path.join(web, 'package.json')).resolve('puppeteer-core');
} catch {
  skip(`no puppeteer-core in ${path.join(web, 'node_modules')} (tools/setup --web installs it)`);
}
if (!fs.existsSync(path.join(site, 'index.html'))) skip(`no site in ${site} (tools/build-web makes it)`);
const screenshots = !process.argv.includes('--no-screenshots');
const shotDir = path.join(repo, 'docs/web');
const CHROMIUM = process.env.CHROMIUM || '/usr/bin/chromium';
if (!fs.existsSync(path.join(site, 'csmp.wasm')) && !process.argv.includes('--allow-mock')) {
  skip(`no WebAssembly build in ${site} (tools/build-web makes it)`);
}
if (!fs.existsSync(CHROMIUM)) skip(`no browser at ${CHROMIUM} (apt-get install chromium)`);
const mock = fs.readFileSync(path.join(site, 'csmp.js'), 'utf8').includes('A stand-in for build-web/site/csmp.js');
if (mock && !process.argv.includes('--allow-mock')) {
  console.error(`${site}/csmp.js is the mock module (web/build.mjs --mock): the test needs the interpreter`);
  process.exit(1);
}
const { startServer } = await import(pathToFileURL(path.join(web, 'serve.mjs')).href);
const puppeteer = (await import(pathToFileURL(puppeteerPath).href)).default;

const FA18 = 'examples/fa18/fig4_01.csmp';
const FA18_PARAM = 'PR1A';            // the lateral stick force of figure 4.1
const FA18_VAR = 'RSTDEF';            // the figure's right stabilator deflection
const SMALL = 'examples/mass_spring_damper.csmp';

const failures = [];
const numbers = [];
function check(ok, what) {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}`);
  if (!ok) failures.push(what);
}
// Speed targets depend on the machine and what else it runs (CI shares two cores with the
// build): a missed target is reported, and fails the test only with --strict-timing.
const strictTiming = process.argv.includes('--strict-timing');
function target(ok, what) {
  if (strictTiming || ok) check(ok, what);
  else console.log(`SLOW ${what}`);
}

const { server, url: localUrl } = await startServer({ dir: site, port: 0 });
const url = localUrl.replace('localhost', '127.0.0.1');
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'csmp-chromium-'));
const browser = await puppeteer.launch({
  executablePath: CHROMIUM,
  headless: true,
  userDataDir: profile,
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--window-size=1600,1000'],
  defaultViewport: { width: 1600, height: 1000 },
});

const pageErrors = [];
async function openPage(hash = '') {
  const page = await browser.newPage();
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  page.on('console', (m) => { if (m.type() === 'error') pageErrors.push(`console: ${m.text()}`); });
  // The site must work offline: any request off this server is an error. (Watched, not
  // intercepted: puppeteer's interception stalls the worker's fetch of csmp.wasm.)
  page.on('request', (r) => {
    if (!/^(blob|data):/.test(r.url()) && !r.url().startsWith(url)) pageErrors.push(`request off the site: ${r.url()}`);
  });
  await page.goto(url + hash, { waitUntil: 'load' });
  await page.waitForFunction(() => window.csmp && window.csmp.view, { timeout: 20000 });
  return page;
}

// Waits until the page has drawn the first chart of a run newer than `before` runs.
async function nextPlot(page, before, timeout = 30000) {
  await page.waitForFunction((n) => window.csmp.timings.length > n, { timeout }, before);
  return page.evaluate(() => window.csmp.timings[window.csmp.timings.length - 1]);
}

const timingsCount = (page) => page.evaluate(() => window.csmp.timings.length);
const status = (page) => page.$eval('#status', (e) => e.textContent);

// The series labels and data of the chart of one variable.
const chartOf = (page, name) => page.evaluate((n) => {
  const c = window.csmp.plots.charts.find((x) => x.name === n);
  if (!c || !c.plot) return null;
  return { labels: c.plot.series.slice(1).map((s) => s.label), data: c.plot.data.map((a) => Array.from(a)) };
}, name);

// Replaces one line of the deck, as typing would (a user edit: the live re-run follows).
async function replaceLine(page, lineNo, text) {
  await page.evaluate((n, t) => {
    const v = window.csmp.view;
    const line = v.state.doc.line(n);
    v.dispatch({ changes: { from: line.from, to: line.to, insert: t }, userEvent: 'input.type' });
  }, lineNo, text);
}

async function findLine(page, re) {
  return page.evaluate((src) => {
    const lines = window.csmp.view.state.doc.toString().split('\n');
    const i = lines.findIndex((l) => new RegExp(src, 'i').test(l));
    return i < 0 ? null : { line: i + 1, text: lines[i] };
  }, re.source);
}

async function shot(page, name) {
  if (!screenshots) return;
  fs.mkdirSync(shotDir, { recursive: true });
  await new Promise((r) => setTimeout(r, 300));
  await page.screenshot({ path: path.join(shotDir, name) });
  console.log(`     screenshot docs/web/${name}`);
}

let page;
try {
  page = await openPage();
  await page.waitForFunction(() => window.csmp.catalog.groups.length > 0, { timeout: 20000 });
  await nextPlot(page, 0, 30000); // the default deck, so the module is warm
  check(true, 'the page loads and runs its default deck');

  // ---- an F/A-18 figure deck from the menu ----
  const menu = await page.$$eval('#examples option', (os) => os.map((o) => o.value));
  check(menu.includes(FA18), `the examples menu lists ${FA18} (${menu.filter(Boolean).length} decks)`);
  let n = await timingsCount(page);
  await page.select('#examples', FA18);
  let t = await nextPlot(page, n, 60000);
  check(await chartOf(page, FA18_VAR) !== null, `${FA18} runs and ${FA18_VAR} is plotted`);
  numbers.push(`F/A-18 ${FA18}, chosen from the menu at once (a cold module): first plot ${t.toFirstPlotMs.toFixed(0)} ms (module ${t.moduleMs.toFixed(0)} ms)`);
  n = await timingsCount(page);
  await page.click('#run');
  t = await nextPlot(page, n, 60000);
  numbers.push(`F/A-18 ${FA18}, Run pressed: first plot ${t.toFirstPlotMs.toFixed(0)} ms (result in the page ${t.toResultMs.toFixed(0)} ms, module ${t.moduleMs.toFixed(0)} ms)`);
  target(t.toFirstPlotMs < 1000, `F/A-18 Run -> first plot under 1 s (${t.toFirstPlotMs.toFixed(0)} ms)`);
  const fa18Status = await status(page);
  check(/^ok/.test(fa18Status), `the F/A-18 run ends ok (${fa18Status})`);

  // ---- a PARAMETER changed: the plot changes, the old curve overlaid ----
  const before = await chartOf(page, FA18_VAR);
  const param = await page.$(`.param[data-name="${FA18_PARAM}"] .param-number`);
  check(param !== null, `the data-value panel has ${FA18_PARAM}`);
  if (param) {
    n = await timingsCount(page);
    await param.click({ clickCount: 3 });
    await param.type('3');
    await nextPlot(page, n, 60000);
    const after = await chartOf(page, FA18_VAR);
    const runs = before.labels.filter((l) => !l.startsWith('before:')).length;
    check(after.labels.length === 2 * runs && after.labels.some((l) => l.startsWith('before:')),
      `after the change ${FA18_VAR}'s chart has ${after.labels.length} series: ${after.labels.join(', ')}`);
    const cur = after.data[1], old = after.data[1 + runs];
    const differs = cur.some((v, i) => v !== old[i]);
    check(differs, `the new ${FA18_VAR} curve differs from the overlaid old one`);
    check(JSON.stringify(old) === JSON.stringify(before.data[1]), 'the overlaid curve is the previous result');
    const text = await page.evaluate(() => window.csmp.view.state.doc.toString());
    check(!/PR1A=3/.test(text), 'the override did not edit the deck text');
    const cards = await findLine(page, /^INCLUDE /);
    await page.evaluate((l) => window.csmp.revealLine(Math.max(1, l - 12)), cards.line);
    await shot(page, 'editor-plots.png');
  }

  // ---- Listing tab ----
  await page.click('[data-tab=listing]');
  const listing = await page.$eval('#listing', (e) => e.textContent);
  check(listing.length > 1000 && /TIME/.test(listing), `the Listing tab holds the print table (${listing.length} characters)`);

  // ---- Explain tab: text and the drawn graph ----
  await page.click('[data-tab=explain]');
  await page.waitForFunction(() => document.querySelector('.explain-text').textContent.length > 0, { timeout: 60000 });
  const explainText = await page.$eval('.explain-text', (e) => e.textContent);
  check(explainText.length > 100, `Explain shows the text (${explainText.length} characters)`);
  const drawn = await page.waitForFunction(() => document.querySelector('.graph-canvas svg') ||
    /Graphviz|No dependency|may take long/.test(document.querySelector('.explain-status').textContent),
  { timeout: 120000 }).then(() => page.$('.graph-canvas svg'));
  const graphStatus = await page.$eval('.explain-status', (e) => e.textContent);
  check(drawn !== null, `Explain draws the dependency graph (${graphStatus})`);
  await shot(page, 'explain.png');

  // ---- Trace tab: step forward and back ----
  await page.click('[data-tab=trace]');
  await page.waitForFunction(() => /pass 1 of \d+/.test(document.querySelector('.trace-position').textContent), { timeout: 60000 });
  const pos = () => page.$eval('.trace-position', (e) => e.textContent);
  const total = Number((await pos()).match(/of (\d+)/)[1]);
  check(total >= 3, `Trace recorded ${total} passes`);
  await page.click('.trace-stepper button:nth-child(4)'); // forward
  const p2 = await pos();
  await page.focus('.trace-record');
  await page.keyboard.press('ArrowRight');
  const p3 = await pos();
  await page.click('.trace-stepper button:nth-child(2)'); // back
  const p2b = await pos();
  await page.keyboard.press('ArrowLeft');
  const p1 = await pos();
  check(p2.startsWith('pass 2') && p3.startsWith('pass 3') && p2b.startsWith('pass 2') && p1.startsWith('pass 1'),
    `the stepper steps forward and back (${[p2, p3, p2b, p1].join(' → ')})`);
  const rows = await page.$$eval('.trace-values tr', (r) => r.filter((x) => x.querySelector('td')).length);
  check(rows > 0, `the pass record is a table (${rows} values)`);
  await page.click('.trace-stepper button:nth-child(4)');
  await shot(page, 'trace.png');
  await page.click('[data-tab=plots]');

  // ---- a small example: edit, Ctrl-Enter, first plot ----
  n = await timingsCount(page);
  await page.select('#examples', SMALL);
  await nextPlot(page, n);
  const k = await findLine(page, /^PARAMETER M=/);
  const edits = [];
  for (const value of ['9.0', '10.0', '11.0']) {
    n = await timingsCount(page);
    await page.evaluate((line, v) => {
      const view = window.csmp.view;
      const l = view.state.doc.line(line);
      const at = l.text.indexOf('K=') + 2;
      const end = l.text.indexOf(',', at);
      view.dispatch({ changes: { from: l.from + at, to: l.from + end, insert: v }, userEvent: 'input.type' });
      view.focus();
    }, k.line, value);
    await page.keyboard.down('Control');
    await page.keyboard.press('Enter');
    await page.keyboard.up('Control');
    t = await nextPlot(page, n);
    edits.push(t.toFirstPlotMs);
  }
  const best = Math.min(...edits);
  numbers.push(`small example ${SMALL} after an edit, Ctrl-Enter: first plot ${edits.map((e) => e.toFixed(0)).join(', ')} ms (result in the page ${t.toResultMs.toFixed(0)} ms, module ${t.moduleMs.toFixed(0)} ms)`);
  target(best < 100, `small example edit -> first plot under 100 ms (best ${best.toFixed(0)} ms)`);

  // ---- a broken card: the lint marker at its line ----
  const card = await findLine(page, /^\s+XD\s*=\s*INTGRL/);
  await replaceLine(page, card.line, card.text.replace(/\)\s*$/, ''));
  await page.waitForFunction(() => window.csmp.lintMarkers().some((m) => m.severity === 'error'), { timeout: 10000 });
  const markers = await page.evaluate(() => window.csmp.lintMarkers());
  const here = markers.filter((m) => m.severity === 'error' && m.line === card.line);
  check(here.length > 0, `a lint error marker at card ${card.line}: ${here.map((m) => `col ${m.column}: ${m.message}`).join('; ') || JSON.stringify(markers)}`);
  const gutter = await page.evaluate((lineNo) => {
    const v = window.csmp.view;
    const top = v.coordsAtPos(v.state.doc.line(lineNo).from).top;
    return [...document.querySelectorAll('.cm-lint-marker-error')].some((m) => Math.abs(m.getBoundingClientRect().top - top) < 8);
  }, card.line);
  check(gutter, `the gutter marker stands at card ${card.line}`);
  const problems = await page.$eval('#problems', (e) => e.textContent);
  check(problems.includes(`card ${card.line}`), 'the diagnostics list names the card');
  const range = await page.$('.cm-lintRange-error');
  check(range !== null, 'the broken card is underlined');
  if (range) await range.hover(); // the message tooltip in the screenshot
  await new Promise((r) => setTimeout(r, 600));
  await shot(page, 'diagnostics.png');
  n = await timingsCount(page);
  await replaceLine(page, card.line, card.text);
  await nextPlot(page, n);
  check((await page.evaluate(() => window.csmp.lintMarkers())).every((m) => m.severity !== 'error'), 'the repaired card clears the marker');

  // ---- share link ----
  await page.click('#share');
  await page.waitForFunction(() => location.hash.length > 1, { timeout: 5000 });
  const link = await page.evaluate(() => location.href);
  const deckText = await page.evaluate(() => window.csmp.view.state.doc.toString());
  const other = await openPage(link.slice(link.indexOf('#')));
  await other.waitForFunction((t) => window.csmp.view.state.doc.toString() === t, { timeout: 10000 }, deckText);
  await nextPlot(other, 0);
  check(true, `a share link (${link.length} characters) restores the deck and runs it`);
  await other.close();

  // ---- a long run: progress, stop, and the page goes on ----
  const timer = await findLine(page, /^TIMER /);
  await replaceLine(page, timer.line, 'TIMER FINTIM=2.0E4, PRDEL=1.0, DELT=0.001');
  const sawProgress = await page.waitForFunction(() => !document.getElementById('progress').hidden &&
    /TIME/.test(document.getElementById('progress-text').textContent), { timeout: 15000 }).then(() => true, () => false);
  const ptext = await page.$eval('#progress-text', (e) => e.textContent);
  check(sawProgress, `a long run shows its progress (${ptext})`);
  if (sawProgress) {
    await page.click('#stop');
    await page.waitForFunction(() => /stopped/.test(document.getElementById('status').textContent), { timeout: 5000 });
    check(true, 'Stop ends the run');
  }
  n = await timingsCount(page);
  await replaceLine(page, timer.line, timer.text);
  t = await nextPlot(page, n);
  check(/^ok/.test(await status(page)), `after a stop the next run works (first plot ${t.toFirstPlotMs.toFixed(0)} ms)`);

  // ---- a visitor who looks around first: the F/A-18 deck after the worker's warm-up ----
  const fresh = await openPage();
  await nextPlot(fresh, 0);
  const warmed = await fresh.waitForFunction(() => window.csmp.runner && window.csmp.runner.warm, { timeout: 90000 })
    .then(() => true, () => false);
  check(warmed, 'the page warms its worker up in the background');
  n = await timingsCount(fresh);
  await fresh.select('#examples', FA18);
  t = await nextPlot(fresh, n, 60000);
  numbers.push(`F/A-18 ${FA18}, chosen from the menu of a page that has warmed up: first plot ${t.toFirstPlotMs.toFixed(0)} ms (module ${t.moduleMs.toFixed(0)} ms)`);
  target(t.toFirstPlotMs < 1000, `F/A-18 chosen after the warm-up -> first plot under 1 s (${t.toFirstPlotMs.toFixed(0)} ms)`);
  await fresh.close();

  check(pageErrors.length === 0, `no page errors${pageErrors.length ? ': ' + pageErrors.join(' | ') : ''}`);

  // ---- offline once loaded: the server gone, a reload still runs decks (sw.js) ----
  const controlled = await page.evaluate(async () => {
    await navigator.serviceWorker.ready;
    return true;
  }).catch(() => false);
  if (controlled) {
    await page.evaluate(async () => {
      // Wait until the install has cached every file (the install is the 'ready' above).
      for (let i = 0; i < 50 && !(await caches.keys()).length; i++) await new Promise((r) => setTimeout(r, 100));
    });
    server.closeAllConnections();
    await new Promise((r) => server.close(r));
    const offline = await browser.newPage();
    offline.on('pageerror', (e) => pageErrors.push(`offline: ${e}`));
    await offline.goto(`${url}#example=${encodeURIComponent(SMALL)}`, { waitUntil: 'load' });
    await offline.waitForFunction(() => window.csmp && window.csmp.timings.length > 0, { timeout: 30000 })
      .then(() => check(true, 'with the server stopped, a reload still runs a deck (service worker cache)'),
        (e) => check(false, `offline reload: ${e.message}`));
    await offline.close();
  } else {
    check(false, 'the service worker (sw.js) took control of the page');
  }
} catch (e) {
  failures.push(String(e && e.stack || e));
  console.log(`FAIL ${e && e.stack || e}`);
  if (page) await page.screenshot({ path: path.join(os.tmpdir(), 'csmp-browser-failure.png') }).catch(() => {});
  console.log(`     page errors: ${pageErrors.join(' | ') || 'none'}; screenshot ${path.join(os.tmpdir(), 'csmp-browser-failure.png')}`);
} finally {
  await browser.close();
  if (server.listening) server.close();
  fs.rmSync(profile, { recursive: true, force: true });
}

console.log('\nmeasured:');
for (const line of numbers) console.log(`  ${line}`);
console.log(failures.length ? `\n${failures.length} check(s) failed` : '\nall browser checks passed');
process.exit(failures.length ? 1 : 0);
