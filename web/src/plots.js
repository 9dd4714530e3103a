// The Plots tab: one uPlot chart per PRINT/OUTPUT variable, every run of the deck in it (one
// colour per run, a legend naming them), the previous result overlaid dashed and faded so an
// edited law can be compared with the one before, and `stairs` variables drawn as steps.
// Charts are created when scrolled into view: the F/A-18 figure decks print ~45 variables,
// and the first chart should appear without waiting for the last.

import uPlot from 'uplot';
import { alignCurves } from './align.js';

const PALETTE = ['#0969da', '#cf222e', '#1a7f37', '#8250df', '#bc4c00', '#0a7c86', '#bf3989',
  '#57606a', '#9a6700', '#2f81f7'];

const stepped = uPlot.paths.stepped({ align: 1 }); // a held value: flat until the next row
const linear = uPlot.paths.linear();

function fade(hex, alpha) {
  const n = parseInt(hex.slice(1), 16);
  return `rgba(${n >> 16}, ${(n >> 8) & 255}, ${n & 255}, ${alpha})`;
}

// 'run 2 K=0.3': the run's number and, for a PARAMETER family, the values that make it.
function runLabel(run) {
  let family = run.family;
  if (family && typeof family === 'object') {
    family = Object.entries(family).map(([k, v]) => `${k}=${v}`).join(' ');
  }
  return family || family === 0 ? `run ${run.number} ${family}` : `run ${run.number}`;
}

// Every variable name of the runs, in the order the first run lists them.
export function variableNames(runs) {
  const names = [];
  const seen = new Set();
  for (const run of runs) {
    for (const n of run.names || []) if (!seen.has(n)) { seen.add(n); names.push(n); }
  }
  return names;
}

// The series and aligned data of one variable's chart.
export function chartData(name, runs, previous = []) {
  const curves = [];
  const series = [{ label: 'TIME' }];
  const add = (run, i, before) => {
    if (!run.columns || !(name in run.columns)) return;
    curves.push({ time: run.time, values: run.columns[name] });
    const colour = PALETTE[i % PALETTE.length];
    series.push({
      label: before ? `before: ${runLabel(run)}` : runLabel(run),
      stroke: before ? fade(colour, 0.55) : colour,
      width: before ? 1.25 : 1.75,
      dash: before ? [6, 4] : undefined,
      paths: (run.stairs || []).includes(name) ? stepped : linear,
      spanGaps: true,
      points: { show: false },
      value: (u, v) => (v == null ? '–' : formatTick(v)),
      previous: before,
    });
  };
  runs.forEach((run, i) => add(run, i, false));
  previous.forEach((run, i) => add(run, i, true));
  const { x, ys } = alignCurves(curves);
  return { series, data: [x, ...ys] };
}

function formatTick(v) {
  const a = Math.abs(v);
  if (a !== 0 && (a < 1e-3 || a >= 1e6)) return v.toExponential(3);
  return String(Number(v.toPrecision(5)));
}

export class Plots {
  constructor(root, { onFirstDraw = () => {} } = {}) {
    this.root = root;
    this.onFirstDraw = onFirstDraw;
    this.charts = [];
    this.filter = '';
    this.syncKey = 'csmp-x';
    this.bar = el('div', 'plots-bar');
    this.caption = el('span', 'plots-caption');
    this.filterInput = el('input', 'plots-filter');
    this.filterInput.type = 'search';
    this.filterInput.placeholder = 'variables: RSTDEF, LST… (blank: all)';
    this.filterInput.setAttribute('aria-label', 'Show only these variables');
    this.filterInput.addEventListener('input', () => {
      this.filter = this.filterInput.value;
      this.render(this.runs, this.previous);
    });
    const hint = el('span', 'plots-hint');
    hint.textContent = 'drag to zoom · double-click to reset';
    this.bar.append(this.caption, this.filterInput, hint);
    this.grid = el('div', 'plots-grid');
    this.empty = el('div', 'plots-empty');
    root.append(this.bar, this.empty, this.grid);
    this.observer = new IntersectionObserver((entries) => this.onVisible(entries), {
      root: null, rootMargin: '300px',
    });
    this.resize = new ResizeObserver((entries) => {
      for (const e of entries) {
        const chart = e.target._chart;
        if (chart) chart.setSize(this.size(e.target));
      }
    });
    this.runs = [];
    this.previous = [];
  }

  size(box) {
    return { width: Math.max(240, box.clientWidth - 2), height: 220 };
  }

  // runs: the run's result; previous: the result before it (drawn dashed), or [].
  render(runs = [], previous = [], { message } = {}) {
    this.destroy();
    this.grid.classList.remove('stale');
    this.empty.classList.remove('stale-note');
    this.runs = runs;
    this.previous = previous;
    this.firstDrawn = false;
    const titles = [...new Set(runs.map((r) => r.title).filter(Boolean))];
    this.caption.textContent = titles.join(' · ');
    let names = variableNames(runs);
    const wanted = this.filter.split(/[\s,]+/).filter(Boolean).map((w) => w.toUpperCase());
    if (wanted.length) names = names.filter((n) => wanted.some((w) => n.startsWith(w)));
    this.empty.textContent = message ?? (runs.length === 0 ? 'No result yet.' :
      names.length === 0 ? 'No PRINT or OUTPUT variable to plot.' : '');
    this.empty.hidden = !this.empty.textContent;
    for (const name of names) {
      const box = el('div', 'chart');
      box.dataset.variable = name;
      this.grid.append(box);
      this.charts.push({ name, box, plot: null });
    }
    // The charts already in view are drawn now (the observer would call back a frame later);
    // the others when scrolled to.
    // (Every box is measured before any is drawn: one layout, not one per chart.)
    const bottom = window.innerHeight;
    const inView = this.charts.map(({ box }) => {
      const r = box.getBoundingClientRect();
      return box.offsetParent !== null && r.top < bottom && r.bottom > 0;
    });
    this.charts.forEach((entry, i) => {
      if (inView[i]) this.draw(entry);
      else this.observer.observe(entry.box);
    });
  }

  // Keeps the charts, faded, under a message (a deck that does not translate).
  markStale(message) {
    this.empty.textContent = message;
    this.empty.hidden = false;
    this.empty.classList.add('stale-note');
    this.grid.classList.add('stale');
  }

  onVisible(entries) {
    for (const e of entries) {
      if (!e.isIntersecting) continue;
      const entry = this.charts.find((c) => c.box === e.target);
      if (entry && !entry.plot) this.draw(entry);
      this.observer.unobserve(e.target);
    }
  }

  draw(entry) {
    const { series, data } = chartData(entry.name, this.runs, this.previous);
    const opts = {
      title: entry.name,
      ...this.size(entry.box),
      series,
      scales: { x: { time: false } },
      axes: [
        { label: 'TIME', labelSize: 20, size: 36 },
        { size: 64, values: (u, ticks) => ticks.map(formatTick) },
      ],
      cursor: { sync: { key: this.syncKey, setSeries: false }, drag: { x: true, y: false } },
      legend: { live: true },
      hooks: {
        ready: [() => {
          if (!this.firstDrawn) {
            this.firstDrawn = true;
            this.onFirstDraw();
          }
        }],
        // Zooming one chart zooms all: they share TIME.
        setScale: [(u, key) => {
          if (key !== 'x' || this.syncing) return;
          this.syncing = true;
          const { min, max } = u.scales.x;
          for (const c of this.charts) {
            if (c.plot && c.plot !== u) c.plot.setScale('x', { min, max });
          }
          this.syncing = false;
        }],
      },
    };
    entry.plot = new uPlot(opts, data, entry.box);
    entry.box._chart = entry.plot;
    this.resize.observe(entry.box);
  }

  destroy() {
    for (const c of this.charts) {
      this.observer.unobserve(c.box);
      this.resize.unobserve(c.box);
      if (c.plot) c.plot.destroy();
    }
    this.charts = [];
    this.grid.replaceChildren();
  }
}

function el(tag, cls) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  return e;
}
