// The Explain tab: explain()'s text, and its dependency graph (`dot`) drawn by Graphviz in a
// worker of its own (graph-worker.js), with wheel zoom and drag pan.

import { button, el } from './dom.js';

const MAX_AUTO_NODES = 2500; // beyond this, layout waits for a click (it can take many seconds)
const MIN_FIRST_SCALE = 0.6;  // a graph first shows at least this large (names readable)

export class Explain {
  constructor(root) {
    this.root = root;
    this.worker = null;
    this.nextId = 1;
    this.pending = new Map();

    this.graphBar = el('div', 'explain-bar');
    this.graphStatus = el('span', 'explain-status');
    const fit = button('Fit', () => this.fit(), { cls: 'small' });
    fit.title = 'the whole graph (double-click)';
    const dotLink = button('DOT text', () => download('deck.dot', this.dot || '', 'text/vnd.graphviz'), { cls: 'small' });
    const svgLink = button('SVG', () => download('deck.svg', this.svg || '', 'image/svg+xml'), { cls: 'small' });
    this.drawButton = button('Draw graph', () => this.layout(true), { cls: 'small' });
    this.drawButton.hidden = true;
    this.graphBar.append(this.graphStatus, this.drawButton, fit, dotLink, svgLink);

    this.viewport = el('div', 'graph-viewport');
    this.canvas = el('div', 'graph-canvas');
    this.viewport.append(this.canvas);
    this.text = el('pre', 'explain-text mono');
    root.append(this.graphBar, this.viewport, this.text);
    this.view = { scale: 1, x: 0, y: 0 };
    this.enablePanZoom();
  }

  show(result) {
    this.text.textContent = result.text || (result.ok ? '' : 'The deck does not translate; see the diagnostics.');
    this.dot = result.dot || '';
    this.layout(false);
  }

  graphWorker() {
    if (!this.worker) {
      this.worker = new Worker(new URL('graph-worker.js', document.baseURI));
      this.worker.onmessage = ({ data }) => {
        const p = this.pending.get(data.id);
        this.pending.delete(data.id);
        if (p) p(data);
      };
    }
    return this.worker;
  }

  async layout(force) {
    const dot = this.dot;
    this.canvas.replaceChildren();
    this.svg = '';
    if (!dot) {
      this.graphStatus.textContent = 'No dependency graph.';
      return;
    }
    const nodes = (dot.match(/->/g) || []).length;
    if (!force && nodes > MAX_AUTO_NODES) {
      this.graphStatus.textContent = `${nodes} edges: the layout may take long.`;
      this.drawButton.hidden = false;
      return;
    }
    this.drawButton.hidden = true;
    this.graphStatus.textContent = `Laying out ${nodes} edges…`;
    const id = this.nextId++;
    const answer = await new Promise((resolve) => {
      this.pending.set(id, resolve);
      this.graphWorker().postMessage({ id, dot });
    });
    if (dot !== this.dot) return; // a newer graph came meanwhile
    if (answer.error) {
      this.graphStatus.textContent = `Graphviz: ${answer.error}`;
      return;
    }
    this.svg = answer.svg;
    this.canvas.innerHTML = answer.svg;
    this.graphStatus.textContent = `${nodes} edges · laid out in ${Math.round(answer.ms)} ms · wheel to zoom, drag to pan, double-click to fit`;
    this.fit(MIN_FIRST_SCALE);
  }

  // Fits the graph into the view; `minScale` keeps the names legible on a first look at a big
  // graph (it then opens at its top, centred; Fit shows all of it).
  fit(minScale = 0) {
    const svg = this.canvas.querySelector('svg');
    if (!svg) return;
    const w = svg.width.baseVal.value || svg.getBBox().width;
    const h = svg.height.baseVal.value || svg.getBBox().height;
    const vw = this.viewport.clientWidth, vh = this.viewport.clientHeight;
    const fitScale = Math.min(1.5, vw / w, vh / h) || 1;
    const scale = Math.max(fitScale, minScale);
    this.view = {
      scale,
      x: (vw - w * scale) / 2,
      y: scale > fitScale ? 8 : (vh - h * scale) / 2,
    };
    this.apply();
  }

  apply() {
    const { scale, x, y } = this.view;
    this.canvas.style.transform = `translate(${x}px, ${y}px) scale(${scale})`;
  }

  enablePanZoom() {
    this.viewport.addEventListener('wheel', (e) => {
      e.preventDefault();
      const r = this.viewport.getBoundingClientRect();
      const px = e.clientX - r.left, py = e.clientY - r.top;
      const k = Math.exp(-e.deltaY * 0.0015);
      const v = this.view;
      this.view = { scale: v.scale * k, x: px - (px - v.x) * k, y: py - (py - v.y) * k };
      this.apply();
    }, { passive: false });
    let drag = null;
    this.viewport.addEventListener('pointerdown', (e) => {
      drag = { x: e.clientX - this.view.x, y: e.clientY - this.view.y };
      this.viewport.setPointerCapture(e.pointerId);
    });
    this.viewport.addEventListener('pointermove', (e) => {
      if (!drag) return;
      this.view = { ...this.view, x: e.clientX - drag.x, y: e.clientY - drag.y };
      this.apply();
    });
    this.viewport.addEventListener('pointerup', () => { drag = null; });
    this.viewport.addEventListener('dblclick', () => this.fit());
  }
}

export function download(name, text, type = 'text/plain') {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}


