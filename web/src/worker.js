// The worker that owns the WebAssembly interpreter: every translate/run/explain/trace happens
// here, so a long run never freezes the page. A run inside wasm cannot read messages, so the
// page stops one by terminating this worker (runner.js keeps a warm spare).
//
// Messages in:  {id, op: 'translate'|'run'|'explain'|'trace', req}
// Messages out: {type: 'ready', ms} once the module is instantiated,
//               {type: 'progress', id, time, fintim, run} while a run goes on,
//               {type: 'result', id, op, result, ms} or {type: 'result', id, op, error}.

let current = null; // the id of the request being served, for progress messages

// The module calls this a few times a second during a run (web/wasm/README.md).
globalThis.csmpProgress = (time, fintim, run) => {
  postMessage({ type: 'progress', id: current, time, fintim, run });
};

// csmp.js sits beside this worker. An emscripten MODULARIZE build is either a classic script
// that defines `createCsmp` (importScripts) or an ES module exporting it (import()); both work.
async function loadFactory() {
  const url = new URL('csmp.js', self.location.href).href;
  try {
    importScripts(url);
    if (typeof self.createCsmp === 'function') return self.createCsmp;
  } catch (e) {
    if (!(e instanceof SyntaxError)) throw e; // 'export' in a classic script: an ES module
  }
  const mod = await import(/* webpackIgnore: true */ url);
  const factory = mod.default ?? mod.createCsmp;
  if (typeof factory !== 'function') throw new Error('csmp.js defines no createCsmp factory');
  return factory;
}

const t0 = performance.now();
const ready = loadFactory().then((createCsmp) => createCsmp());
ready.then(
  () => postMessage({ type: 'ready', ms: performance.now() - t0 }),
  (e) => postMessage({ type: 'fatal', error: String((e && e.message) || e) }),
);

// Requests are served one at a time in arrival order (a run is synchronous inside wasm anyway).
let queue = Promise.resolve();
self.onmessage = ({ data }) => {
  queue = queue.then(() => serve(data));
};

async function serve({ id, op, req }) {
  let csmp;
  try {
    csmp = await ready;
  } catch (e) {
    postMessage({ type: 'result', id, op, error: `the interpreter did not load: ${e.message || e}` });
    return;
  }
  if (typeof csmp[op] !== 'function') {
    postMessage({ type: 'result', id, op, error: `the module has no function ${op}` });
    return;
  }
  current = id;
  const start = performance.now();
  try {
    const text = await csmp[op](JSON.stringify(req));
    const result = typeof text === 'string' ? JSON.parse(text) : text;
    postMessage({ type: 'result', id, op, result, ms: performance.now() - start });
  } catch (e) {
    postMessage({ type: 'result', id, op, error: String((e && e.message) || e) });
  } finally {
    current = null;
  }
}
