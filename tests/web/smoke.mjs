// Smoke test of the WebAssembly build (tools/build-web): node loads csmp.js + csmp.wasm as the
// page's worker does (the MODULARIZE factory createCsmp) and calls version(); with the full
// bindings (web/wasm/README.md) it also runs a METHOD STIFF deck (CVODE compiled to wasm) and
// a deck whose syntax error Spirit X3 reports by throwing (C++ exceptions in wasm).
//
//   node tests/web/smoke.mjs [SITE_DIR]      (default build-web/site)
//
// Exit 0: passed; 1: failed; 77: no wasm build (CTest: skipped).
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const siteDir = path.resolve(process.argv[2] ?? path.join(root, 'build-web', 'site'));
const moduleFile = path.join(siteDir, 'csmp.js');
if (!fs.existsSync(moduleFile)) {
  console.log(`no WebAssembly build at ${moduleFile} (tools/build-web makes it): skipped`);
  process.exit(77);
}

let failures = 0;
const check = (ok, what, detail = '') => {
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${what}${!ok && detail ? `: ${detail}` : ''}`);
  if (!ok) failures++;
};

const started = Date.now();
const createCsmp = (await import(pathToFileURL(moduleFile).href)).default;
const csmp = await createCsmp();
check(typeof csmp.version === 'function', 'the module exports version()');
const version = csmp.version();
const project = fs.readFileSync(path.join(root, 'CMakeLists.txt'), 'utf8').match(/project\(csmp VERSION ([0-9.]+)/);
check(project && version === project[1], `version() is the project's version (${version})`,
  `expected ${project && project[1]}`);
console.log(`     loaded in ${Date.now() - started} ms`);

if (typeof csmp.run === 'function' && typeof csmp.translate === 'function') {
  // A stiff linear system (time constants 1 and 1e-4): CVODE's BDF with the dense solver.
  const stiff = [
    'TITLE STIFF SMOKE TEST',
    'INCON Y10=1.0, Y20=0.0',
    'Y1=INTGRL(Y10,-Y1)',
    'Y2=INTGRL(Y20,10000.0*(Y1-Y2))',
    'TIMER FINTIM=2.0, PRDEL=0.5, DELT=0.01',
    'METHOD STIFF',
    'PRINT Y1,Y2',
    'END',
    'STOP',
    '',
  ].join('\n');
  const call = (fn, req) => {
    try {
      return JSON.parse(csmp[fn](JSON.stringify(req)));
    } catch (e) {
      return { ok: false, error: String(e) };
    }
  };
  const r = call('run', { file: 'stiff.csmp', text: stiff, files: {} });
  check(r.ok === true && r.status === 'ok', 'METHOD STIFF runs (CVODE in wasm)', JSON.stringify(r).slice(0, 400));
  if (r.ok && Array.isArray(r.runs) && r.runs[0]) {
    const run = r.runs[0];
    const last = run.columns.Y1[run.columns.Y1.length - 1];
    check(Math.abs(last - Math.exp(-2)) < 1e-3, `Y1(2) = exp(-2) (${last})`);
  }
  const bad = call('translate', { file: 'bad.csmp', text: 'X=INTGRL(1.0,\nEND\nSTOP\n', files: {} });
  check(bad.ok === false && Array.isArray(bad.diagnostics) && bad.diagnostics.some((d) => d.severity === 'error'),
    'a syntax error comes back as a diagnostic (exceptions caught in wasm)', JSON.stringify(bad).slice(0, 400));
}

process.exit(failures ? 1 : 0);
