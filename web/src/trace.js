// The Trace tab: a stepper over the program passes of trace(): buttons and keys (← →, Home,
// End) move between passes; each pass record is a table, values that changed since the pass
// before are marked.

import { button, el } from './dom.js';

export class Trace {
  constructor(root, { onRequest }) {
    this.root = root;
    this.onRequest = onRequest;
    this.passes = [];
    this.index = 0;

    const form = el('form', 'trace-form');
    this.from = input('number', '0', 'from TIME');
    this.from.step = 'any';
    this.count = input('number', '40', 'passes');
    this.count.min = '1';
    this.vars = input('text', '', 'variables (blank: all)');
    this.vars.className = 'trace-vars';
    const go = el('button');
    go.type = 'submit';
    go.textContent = 'Trace';
    form.append(label('from TIME', this.from), label('passes', this.count), label('variables', this.vars), go);
    form.addEventListener('submit', (e) => {
      e.preventDefault();
      this.onRequest(this.options());
    });

    const stepper = el('div', 'trace-stepper');
    this.first = button('|◀', () => this.go(0), { title: 'first pass (Home)' });
    this.prev = button('◀ back', () => this.go(this.index - 1), { title: 'previous pass (←)' });
    this.next = button('forward ▶', () => this.go(this.index + 1), { title: 'next pass (→)' });
    this.last = button('▶|', () => this.go(this.passes.length - 1), { title: 'last pass (End)' });
    this.position = el('span', 'trace-position');
    stepper.append(this.first, this.prev, this.position, this.next, this.last);

    this.record = el('div', 'trace-record');
    this.record.tabIndex = 0;
    const details = el('details', 'trace-text');
    const summary = el('summary');
    summary.textContent = 'trace text';
    this.text = el('pre', 'mono');
    details.append(summary, this.text);

    root.append(form, stepper, this.record, details);
    root.tabIndex = -1;
    root.addEventListener('keydown', (e) => {
      if (e.target instanceof HTMLInputElement) return;
      const moves = { ArrowRight: this.index + 1, ArrowLeft: this.index - 1, Home: 0, End: this.passes.length - 1 };
      if (e.key in moves) {
        e.preventDefault();
        this.go(moves[e.key]);
      }
    });
    this.update();
  }

  options() {
    const vars = this.vars.value.split(/[\s,]+/).filter(Boolean).map((v) => v.toUpperCase());
    return {
      from: Number(this.from.value) || 0,
      passes: Math.max(1, Math.round(Number(this.count.value) || 40)),
      ...(vars.length ? { vars } : {}),
    };
  }

  show(result) {
    this.passes = result.passes || [];
    this.text.textContent = result.text || '';
    this.index = Math.min(this.index, Math.max(0, this.passes.length - 1));
    this.message = result.error || result.failure ||
      (result.ok === false && !this.passes.length ? 'The deck does not run; see the diagnostics.' : '');
    this.method = result.method || '';
    this.update();
  }

  go(i) {
    if (!this.passes.length) return;
    this.index = Math.max(0, Math.min(this.passes.length - 1, i));
    this.update();
  }

  update() {
    const n = this.passes.length;
    this.position.textContent = n ? `pass ${this.index + 1} of ${n}` : 'no passes';
    this.position.title = this.method ? `METHOD ${this.method}` : '';
    this.first.disabled = this.prev.disabled = this.index <= 0;
    this.next.disabled = this.last.disabled = this.index >= n - 1;
    this.record.replaceChildren();
    if (!n) {
      const p = el('p', 'muted');
      p.textContent = this.message || 'Press Trace to record passes.';
      this.record.append(p);
      return;
    }
    const pass = this.passes[this.index];
    const before = this.index > 0 ? this.passes[this.index - 1] : null;

    const head = el('table', 'trace-head');
    const fields = ['pass', 'time', 'keep', 'stage', 'step', 'committed', 'fired'];
    const hr = el('tr'), dr = el('tr');
    for (const f of fields) {
      hr.append(cell('th', f));
      const v = pass[f];
      dr.append(cell('td', Array.isArray(v) ? (v.join(', ') || '–') : v === undefined ? '' : String(v)));
    }
    head.append(hr, dr);

    // The values in tables of ROWS rows side by side (the F/A-18 listing traces ~45 names).
    const ROWS = 16;
    const values = el('div', 'trace-values');
    const entries = Object.entries(pass.values || {});
    for (let i = 0; i < entries.length; i += ROWS) {
      const table = el('table');
      table.append(row('th', ['variable', 'value', 'pass before']));
      for (const [name, v] of entries.slice(i, i + ROWS)) {
        const old = before && before.values ? before.values[name] : undefined;
        const tr = row('td', [name, fmt(v), old === undefined ? '' : fmt(old)]);
        if (old !== undefined && old !== v) tr.classList.add('changed');
        table.append(tr);
      }
      values.append(table);
    }
    this.record.append(head, values);
    if (this.message) {
      const p = el('p', 'trace-failure');
      p.textContent = this.message; // e.g. where the run failed, after the passes before it
      this.record.append(p);
    }
  }
}

function fmt(v) {
  return typeof v === 'number' ? String(Number(v.toPrecision(10))) : String(v);
}

function row(kind, cells) {
  const tr = el('tr');
  for (const c of cells) tr.append(cell(kind, c));
  return tr;
}

function cell(kind, text) {
  const c = el(kind);
  c.textContent = text;
  return c;
}

function input(type, value, placeholder) {
  const i = el('input');
  i.type = type;
  i.value = value;
  i.placeholder = placeholder;
  return i;
}

function label(text, control) {
  const l = el('label');
  l.append(text + ' ', control);
  return l;
}


