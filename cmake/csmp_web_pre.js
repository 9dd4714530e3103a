// Prepended to csmp.js (emcc --pre-js). Emscripten 3.1.6 (Debian 12) instantiates the module
// with fetch() whenever fetch exists, and node 18+ has a fetch that cannot read a file path
// ("Failed to parse URL from .../csmp.wasm"): under node the .wasm is read from disk instead,
// beside csmp.js (or where the caller's locateFile says). Browsers and workers are unchanged.
if (typeof process == 'object' && typeof process.versions == 'object' &&
    typeof process.versions.node == 'string' && !Module['wasmBinary'] &&
    !Module['instantiateWasm']) {
  Module['wasmBinary'] = require('fs').readFileSync(Module['locateFile']
    ? Module['locateFile']('csmp.wasm', __dirname + '/') : __dirname + '/csmp.wasm');
}
