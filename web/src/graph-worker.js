// Lays out the Explain tab's dependency graph (DOT) with Graphviz compiled to wasm
// (@viz-js/viz). It is a worker of its own, loaded only when the graph is first shown: the
// layout of the F/A-18 listing's graph takes a while, and the 1.2 MB of Graphviz should cost
// nothing to a page that never opens Explain.
import { instance } from '@viz-js/viz';

const viz = instance();

self.onmessage = async ({ data: { id, dot } }) => {
  try {
    const start = performance.now();
    const result = (await viz).render(dot, { format: 'svg', engine: 'dot' });
    if (result.status !== 'success') {
      const why = result.errors.map((e) => e.message).join('; ') || 'Graphviz failed';
      postMessage({ id, error: why });
    } else {
      postMessage({ id, svg: result.output, ms: performance.now() - start });
    }
  } catch (e) {
    postMessage({ id, error: String((e && e.message) || e) });
  }
};
