// The WebAssembly build against the native CLI: every deck under tests/decks and examples is
// run by both, and the wasm module's listing, CSV and exit code must equal the CLI's standard
// output, `--csv` file and exit code byte for byte. The decks' INCLUDE files reach the module
// through its virtual file system, as in the page.
//
//   node tests/web/compare_with_cli.mjs SITE_DIR CSMP_BINARY
//
// Exit 0: all equal; 1: a difference (each is listed); 77: no wasm build (CTest: skipped).
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const [siteDir, csmp] = process.argv.slice(2);
if (!siteDir || !csmp) {
  console.error('usage: compare_with_cli.mjs SITE_DIR CSMP_BINARY');
  process.exit(2);
}
const moduleFile = path.resolve(siteDir, 'csmp.js');
if (!fs.existsSync(moduleFile)) {
  console.log(`no WebAssembly build at ${moduleFile} (tools/build-web makes it): skipped`);
  process.exit(77);
}

// Every deck and every file a deck may INCLUDE, by repository-relative path.
function walk(dir, out = []) {
  for (const e of fs.readdirSync(dir, { withFileTypes: true })) {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) walk(p, out);
    else out.push(p);
  }
  return out;
}
const rel = (p) => path.relative(root, p).split(path.sep).join('/');
const textFiles = [];
for (const d of ['models', 'examples', 'tests/decks']) {
  for (const f of walk(path.join(root, d))) {
    if (fs.statSync(f).size < 4 << 20 && !/\.(png|svg|so|o)$/.test(f)) textFiles.push(f);
  }
}
const files = {};
for (const f of textFiles) files[rel(f)] = fs.readFileSync(f, 'latin1');
const decks = textFiles.filter((f) => f.endsWith('.csmp')).map(rel).sort();

const createCsmp = (await import(pathToFileURL(moduleFile).href)).default;
const csmpModule = await createCsmp();

// Decks whose numbers depend on how the C library rounds transcendental functions in their
// last bit: the browser's (emscripten's musl) and glibc (which picks FMA-compiled variants of
// sin, cos, exp, pow at run time on this CPU) differ there by one unit in the last place, and
// an integrator carries the difference on. CVODE's step-size control calls pow(), so every
// STIFF deck whose steps it chooses is sensitive. For these the test holds the same exit code,
// the same rows and columns, and every number within 1e-6 relative or 1e-7 absolute (the
// decks' own integration tolerances are looser), and says how many cells differ.
const libmSensitive = new Map([
  ['examples/tutorial/02_oscillator.csmp', 'EXP and COS of the exact solution'],
  ['examples/tutorial/05_macro_filter.csmp', 'SIN input, SQRT and ATAN in TERMINAL'],
  ['tests/decks/analytic/sources_rksfx.csmp', 'SINE sources'],
  ['tests/decks/stiff/robertson_decades.csmp', "CVODE's step control (pow)"],
  ['tests/decks/stiff/robertson_decades_tight.csmp', "CVODE's step control (pow)"],
  ['tests/decks/stiff/switch_lags_stiff.csmp', "CVODE's step control (pow)"],
  ['tests/decks/stiff/vdpol_mu1000.csmp', "CVODE's step control (pow)"],
  // Since CVODE's bounds are 0.003 x RELERR/ABSERR (docs/semantics.md), these take more steps
  // chosen by pow() too.
  ['tests/decks/stiff/robertson_1e11.csmp', "CVODE's step control (pow)"],
  ['tests/decks/stiff/sten_ex4_cascade_stiff.csmp', "CVODE's step control (pow)"],
  ['tests/decks/stiff/vdpol_eps1e-6.csmp', "CVODE's step control (pow)"],
]);

function numericallyClose(a, b) {
  const ra = a.split('\n'), rb = b.split('\n');
  if (ra.length !== rb.length) return { ok: false, why: `${ra.length} rows vs ${rb.length}` };
  let differing = 0, worst = 0;
  for (let i = 0; i < ra.length; i++) {
    const ca = ra[i].split(','), cb = rb[i].split(',');
    if (ca.length !== cb.length) return { ok: false, why: `row ${i + 1}: ${ca.length} cells vs ${cb.length}` };
    for (let j = 0; j < ca.length; j++) {
      if (ca[j] === cb[j]) continue;
      const x = Number(ca[j]), y = Number(cb[j]);
      if (!Number.isFinite(x) || !Number.isFinite(y)) return { ok: false, why: `row ${i + 1}: ${ca[j]} vs ${cb[j]}` };
      const d = Math.abs(x - y);
      if (d > 1e-6 * Math.max(Math.abs(x), Math.abs(y)) && d > 1e-7) {
        return { ok: false, why: `row ${i + 1} column ${j + 1}: ${ca[j]} vs ${cb[j]}` };
      }
      differing++;
      worst = Math.max(worst, d / Math.max(Math.abs(y), 1e-300));
    }
  }
  return { ok: true, differing, worst };
}

const scratch = fs.mkdtempSync(path.join(os.tmpdir(), 'csmp-compare-'));
let failures = 0;
let compared = 0;
let closeOnly = 0;
for (const deck of decks) {
  const csv = path.join(scratch, 'out.csv');
  fs.rmSync(csv, { force: true });
  // As a user runs it from the repository's root, so file names in messages match; PREPAR's
  // data set goes to the scratch folder.
  const native = spawnSync(csmp, ['run', deck, '--csv', csv, '--prepar', path.join(scratch, 'p.csv')], {
    cwd: root,
    encoding: 'latin1',
    maxBuffer: 1 << 30,
  });
  const nativeCsv = fs.existsSync(csv) ? fs.readFileSync(csv, 'latin1') : '';
  const started = performance.now();
  const answer = JSON.parse(csmpModule.run(JSON.stringify({ file: deck, text: files[deck], files })));
  const wasmMs = performance.now() - started;
  const problems = [];
  if (answer.exit_code !== native.status) problems.push(`exit code: wasm ${answer.exit_code}, CLI ${native.status}`);
  let note = '';
  if (native.status !== 65 && libmSensitive.has(deck) && answer.csv !== nativeCsv) {
    const c = numericallyClose(answer.csv, nativeCsv);
    if (!c.ok) problems.push(`CSV: ${c.why}`);
    const la = answer.listing.split('\n').length, lb = native.stdout.split('\n').length;
    if (la !== lb) problems.push(`listing: ${la} lines vs ${lb}`);
    note = ` close, not identical: ${c.differing} cells differ, at most ${c.worst?.toExponential(1)} relative (${libmSensitive.get(deck)})`;
    closeOnly++;
  } else if (native.status !== 65) {
    if (answer.listing !== native.stdout) problems.push(firstDifference('listing', answer.listing, native.stdout));
    if (answer.csv !== nativeCsv) problems.push(firstDifference('CSV', answer.csv, nativeCsv));
  } else {
    // A deck that does not translate: the same diagnostics (the CLI prints them on stderr).
    const wasmText = answer.diagnostics.map((d) => d.text).join('');
    if (!native.stderr.startsWith(wasmText)) problems.push(firstDifference('diagnostics', wasmText, native.stderr));
  }
  compared++;
  if (problems.length) {
    failures++;
    console.log(`DIFFERS ${deck}\n  ${problems.join('\n  ')}`);
  } else {
    console.log(`same    ${deck} (wasm ${wasmMs.toFixed(1)} ms)${note}`);
  }
}
fs.rmSync(scratch, { recursive: true, force: true });
console.log(`${compared} decks compared: ${compared - failures - closeOnly} byte-identical, ${closeOnly} the same to rounding, ${failures} differ`);
process.exit(failures ? 1 : 0);

function firstDifference(what, a, b) {
  let i = 0;
  while (i < a.length && i < b.length && a[i] === b[i]) i++;
  const line = a.slice(0, i).split('\n').length;
  return `${what} differs at line ${line}: wasm ${JSON.stringify(a.slice(i, i + 60))} vs CLI ${JSON.stringify(b.slice(i, i + 60))}`;
}

