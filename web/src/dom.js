// The two DOM helpers the tabs share: an element with a class, and a button.

export function el(tag, cls) {
  const e = document.createElement(tag);
  if (cls) e.className = cls;
  return e;
}

// A button that calls `onClick`; `title` (a tooltip) and `cls` are optional.
export function button(text, onClick, { title = '', cls = '' } = {}) {
  const b = el('button', cls);
  b.type = 'button';
  b.textContent = text;
  if (title) b.title = title;
  b.addEventListener('click', onClick);
  return b;
}
