// Every PARAMETER, CONSTANT and INCON of the deck (translate().parameters) as a number input
// with a slider. A change re-runs with `set` overrides: the deck text is never edited, so the
// overrides can be reset and the deck shared as written.

import { sliderRange, formatValue } from './deck.js';

export class Params {
  constructor(root, { onChange }) {
    this.root = root;
    this.onChange = onChange;
    this.params = [];
    this.overrides = {};   // name -> value
    this.ranges = {};      // name -> {min, max, step}: kept while the deck's value stays
    this.bar = el('div', 'params-bar');
    this.title = el('span', 'params-title');
    this.resetAll = el('button', 'small');
    this.resetAll.type = 'button';
    this.resetAll.textContent = 'Reset all';
    this.resetAll.addEventListener('click', () => {
      this.overrides = {};
      this.render();
      this.onChange(this.set());
    });
    this.bar.append(this.title, this.resetAll);
    this.list = el('div', 'params-list');
    root.append(this.bar, this.list);
    this.render();
  }

  // The overrides to send with a request.
  set() {
    return { ...this.overrides };
  }

  // New parameters from a translate(); overrides of names still there are kept.
  update(params) {
    const same = params.length === this.params.length &&
      params.every((p, i) => p.name === this.params[i].name && p.value === this.params[i].value && p.kind === this.params[i].kind);
    this.params = params;
    const names = new Set(params.map((p) => p.name));
    let dropped = false;
    for (const n of Object.keys(this.overrides)) {
      if (!names.has(n)) { delete this.overrides[n]; dropped = true; }
    }
    if (!same) this.render();
    return dropped;
  }

  clear() {
    this.overrides = {};
    this.ranges = {};
    this.params = [];
    this.render();
  }

  render() {
    const n = this.params.length;
    this.title.textContent = n ? `${n} data value${n === 1 ? '' : 's'}` : 'No PARAMETER, CONSTANT or INCON';
    this.resetAll.disabled = Object.keys(this.overrides).length === 0;
    this.list.replaceChildren(...this.params.map((p) => this.row(p)));
  }

  row(p) {
    const row = el('div', 'param');
    row.dataset.name = p.name;
    const value = p.name in this.overrides ? this.overrides[p.name] : p.value;
    const key = `${p.name}=${p.value}`;
    const range = this.ranges[key] || (this.ranges[key] = sliderRange(p.value));

    const name = el('label', 'param-name');
    name.textContent = p.name;
    const family = Array.isArray(p.values) && p.values.length > 1 ? p.values : null;
    name.title = `${p.kind} ${p.name}, ${p.file ? `${p.file} ` : ''}card ${p.line}` +
      (family ? `\none run per value: ${family.join(', ')}; a value here is used in every run` : '');
    if (family) name.textContent += ` ×${family.length}`;
    const kind = el('span', `param-kind kind-${p.kind.toLowerCase()}`);
    kind.textContent = p.kind === 'PARAMETER' ? 'P' : p.kind === 'CONSTANT' ? 'C' : 'I';
    kind.title = p.kind;

    const number = el('input', 'param-number');
    number.type = 'number';
    number.step = 'any';
    number.value = formatValue(value);
    number.setAttribute('aria-label', p.name);

    const slider = el('input', 'param-slider');
    slider.type = 'range';
    slider.min = String(Math.min(range.min, value));
    slider.max = String(Math.max(range.max, value));
    slider.step = String(range.step);
    slider.value = String(value);
    slider.setAttribute('aria-label', `${p.name} slider`);

    const reset = el('button', 'param-reset small');
    reset.type = 'button';
    reset.textContent = '↺';
    reset.title = `reset ${p.name} to the deck's ${formatValue(p.value)}`;

    const changed = () => row.classList.toggle('overridden', p.name in this.overrides);
    const setValue = (v, from) => {
      if (!Number.isFinite(v)) return;
      if (v === p.value) delete this.overrides[p.name];
      else this.overrides[p.name] = v;
      if (from !== number) number.value = formatValue(v);
      if (from !== slider) {
        slider.min = String(Math.min(range.min, v));
        slider.max = String(Math.max(range.max, v));
        slider.value = String(v);
      }
      changed();
      this.resetAll.disabled = Object.keys(this.overrides).length === 0;
      this.onChange(this.set());
    };
    // 'input', not 'change': the run follows the typing (a half-typed '-' or '' is not a number
    // and is skipped by setValue).
    number.addEventListener('input', () => { if (number.value.trim() !== '') setValue(Number(number.value), number); });
    slider.addEventListener('input', () => setValue(Number(slider.value), slider));
    reset.addEventListener('click', () => setValue(p.value, reset));
    changed();
    row.append(kind, name, number, slider, reset);
    return row;
  }
}

function el(tag, cls) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  return e;
}
