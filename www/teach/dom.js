// @ts-check
// Small DOM builders. Everything the teaching panel shows is built with createElement and
// textContent: nothing from a scene, a file or the URL is ever parsed as HTML.

/**
 * Make an element with classes, attributes and children (strings become text nodes).
 * @template {keyof HTMLElementTagNameMap} K
 * @param {K} tag
 * @param {{class?: string, attrs?: Record<string, string>, text?: string}} [opts]
 * @param {(Node|string)[]} [children]
 * @returns {HTMLElementTagNameMap[K]}
 */
export function el(tag, opts = {}, children = []) {
  const e = document.createElement(tag);
  if (opts.class) e.className = opts.class;
  if (opts.attrs) for (const [k, v] of Object.entries(opts.attrs)) e.setAttribute(k, v);
  if (opts.text !== undefined) e.textContent = opts.text;
  for (const c of children) e.append(typeof c === 'string' ? document.createTextNode(c) : c);
  return e;
}

/**
 * A labelled button.
 * @param {string} label
 * @param {() => void} onClick
 * @param {string} [cls]
 */
export function button(label, onClick, cls) {
  const b = el('button', { class: cls, attrs: { type: 'button' }, text: label });
  b.addEventListener('click', onClick);
  return b;
}

/**
 * A checkbox with its label; returns the label element (holding the input).
 * @param {string} label
 * @param {(on: boolean) => void} onChange
 * @param {boolean} [checked]
 */
export function checkbox(label, onChange, checked = false) {
  const input = el('input', { attrs: { type: 'checkbox' } });
  input.checked = checked;
  input.addEventListener('change', () => onChange(input.checked));
  const wrap = el('label', { class: 'teach-check' }, [input, ' ' + label]);
  return { wrap, input };
}

/**
 * A labelled <select>.
 * @param {string} label
 * @param {[string, string][]} options value, text
 * @param {(value: string) => void} onChange
 */
export function select(label, options, onChange) {
  const s = el('select');
  for (const [value, text] of options) s.append(el('option', { attrs: { value }, text }));
  s.addEventListener('change', () => onChange(s.value));
  const wrap = el('label', { class: 'teach-select' }, [label + ' ', s]);
  return { wrap, select: s };
}

/** Remove every child of `e`. @param {Element} e */
export function clear(e) {
  while (e.firstChild) e.firstChild.remove();
}

/** A number with two decimals, or ∞ for non-finite / null. @param {number|null|undefined} v */
export function fmt(v) {
  return v === null || v === undefined || !Number.isFinite(v) ? '∞' : v.toFixed(2);
}

/** A point as "(x, y)" with up to two decimals. @param {number} x @param {number} y */
export function fmtPoint(x, y) {
  /** @param {number} v */
  const f = (v) => (Number.isInteger(v) ? String(v) : v.toFixed(2));
  return `(${f(x)}, ${f(y)})`;
}

/** The paper's 1-based node name for a 0-based index. @param {number} i */
export function dname(i) {
  return `D${i + 1}`;
}
