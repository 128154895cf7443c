// @ts-check
// The header's summary line (obstacles, turning points, the path or why there is none) and
// the timings behind their details toggle. The summary keeps to its box (one line on a
// desktop, two on a phone's own row, the CSS): where that is narrow it takes the longest
// of its shorter forms that fits whole, never cut mid-number; its full text, with the
// suggestion when there is no path, is its tooltip.
import { inPixels, lengthAndPx, lengthText } from './units.js';
import { outerRing } from './engine.js';
import { showFrame, whyText } from './maps.js';

/**
 * @typedef {import('./main.js').App} App
 * @typedef {import('./maps.js').FrameHost & Pick<App, 'planError' | 'lastTimings' | 'detection'> & {
 *   ui: Pick<App['ui'], 'fromImage'>,
 * }} StatusHost  what the summary and the timings read (main.js's App is one): the map, its
 *   plan or the refusal, the frame's read-out, the last timings
 */

/** @param {string} id */
const el = (id) => /** @type {HTMLElement} */ (document.getElementById(id));

/** @param {StatusHost} app */
export function showStatus(app) {
  const s = app.editor.scene,
    p = app.plan;
  if (!s) return;
  const n = s.obstacles.length;
  const parts = [`${n} obstacle${n === 1 ? '' : 's'}`];
  /** The answer's words a narrow header may leave out, in that order (see `fitAnswer`). @type {string[]} */
  let optional = [];
  if (app.ui.fromImage) {
    // The detected polygons' corners are the turning points (also for a shared map, which has no image).
    let m = 0;
    for (const poly of s.obstacles) m += outerRing(poly).length;
    parts.push(`${m} turning points`);
  }
  let title = '';
  if (p && p.reachable) {
    whyText(app); // hides the last "no path" note
    // In the map's own unit (cells, metres), the pixels beside: the engine's words (units.js).
    const own = lengthText(s, p.length);
    const full = lengthAndPx(s, p.length);
    parts.push(`path ${full}`);
    optional = inPixels(s) || full === own ? ['path '] : [full.slice(own.length), 'path '];
  } else if (p) {
    const why = whyText(app);
    parts.push(`no path: ${why.short}`);
    title = why.full;
  } else {
    whyText(app);
    // A new map whose first plan has not landed (a refused map says so in the alert).
    if (!app.planError) parts.push('planning…');
  }
  const summary = parts.join(' · ');
  const se = el('summary');
  const key = `${summary}|${se.clientWidth}`;
  if (se.dataset.shown !== key) {
    se.dataset.shown = key;
    // The path or why there is none last, the counts before it in a span that a phone's
    // narrow header leaves out (the CSS), so what it shows is the answer.
    const last = parts.pop() ?? '';
    const detail = document.createElement('span');
    detail.className = 'summary-detail';
    detail.textContent = parts.length ? `${parts.join(' · ')} · ` : '';
    se.replaceChildren(detail, ...answerSpans(last, optional));
    fitAnswer(se);
  }
  if (se.title !== (title || summary)) se.title = title || summary;
  showFrame(app);
  const t = app.lastTimings;
  const ms = (/** @type {number} */ v) => (v < 10 ? v.toFixed(2) : v.toFixed(1));
  const bits = [];
  if (app.detection && t.detect)
    bits.push(
      `detect ${ms(t.detect[5])} ms (gray ${ms(t.detect[0])}, threshold ${ms(t.detect[1])}, edges ${ms(t.detect[2])}, boundaries ${ms(t.detect[3])}, corners ${ms(t.detect[4])})`,
    );
  if (t.plan)
    bits.push(
      // (A map's plan over its navigation mesh: the mesh's build and search are the middle two.)
      `plan ${ms(t.plan[3])} ms (obstacles ${ms(t.plan[0])}, ${p?.graph === 'mesh' ? 'mesh' : 'visibility'} ${ms(t.plan[1])}, search ${ms(t.plan[2])})`,
    );
  if (t.frame) bits.push(`frame ${ms(t.frame)} ms`);
  const tt = bits.join(' · ');
  const te = el('timings');
  if (te.textContent !== tt) {
    te.textContent = tt;
    te.title = tt;
  }
}

/**
 * The answer in spans: the words a narrow header may leave out each in its own span
 * (`optional`, in the order they go), the rest plain text. Text stays whole: a hidden
 * span is out of view, not out of the summary's text.
 * @param {string} text @param {string[]} optional
 */
function answerSpans(text, optional) {
  /** @type {(string|HTMLElement)[]} */
  let out = [text];
  optional.forEach((word, rank) => {
    out = out.flatMap((piece) => {
      if (typeof piece !== 'string' || !piece.includes(word)) return [piece];
      const [before, ...after] = piece.split(word);
      const span = document.createElement('span');
      span.className = 'summary-optional';
      span.dataset.rank = String(rank);
      span.textContent = word;
      return [before, span, after.join(word)].filter((x) => x !== '');
    });
  });
  return out;
}

/**
 * Shorten the summary until it fits its box: the answer's optional words, in their order,
 * then the counts before it, then whole words from its end (an ellipsis in their place).
 * Never a number cut: what is left out is out of view only, the text stays whole.
 * @param {HTMLElement} se the summary
 */
function fitAnswer(se) {
  const fits = () => se.scrollWidth <= se.clientWidth && se.scrollHeight <= se.clientHeight + 1;
  const spans = [...se.querySelectorAll('.summary-optional')].sort(
    (a, b) => Number(/** @type {HTMLElement} */ (a).dataset.rank) - Number(/** @type {HTMLElement} */ (b).dataset.rank),
  );
  for (const span of spans) {
    if (fits()) return;
    span.classList.add('summary-left-out');
  }
  if (fits()) return;
  se.querySelector('.summary-detail')?.classList.add('summary-left-out');
  if (!fits()) cutWords(se, fits);
}

/**
 * Keep the most whole words of the answer's last text that fit (a binary search), the
 * rest in a left-out span after an ellipsis mark (CSS `::after`, so not in the text).
 * @param {HTMLElement} se the summary @param {() => boolean} fits
 */
function cutWords(se, fits) {
  const node = [...se.childNodes].filter((n) => n.nodeType === Node.TEXT_NODE).pop();
  if (!node) return;
  const words = (node.textContent ?? '').split(/(?<=\s)/);
  const more = document.createElement('span');
  more.className = 'summary-more';
  const rest = document.createElement('span');
  rest.className = 'summary-left-out';
  node.after(more, rest);
  const keep = (/** @type {number} */ k) => {
    node.textContent = words.slice(0, k).join('');
    rest.textContent = words.slice(k).join('');
  };
  let [lo, hi] = [0, words.length - 1];
  while (lo < hi) {
    const mid = Math.ceil((lo + hi) / 2);
    keep(mid);
    if (fits()) lo = mid;
    else hi = mid - 1;
  }
  keep(lo);
}
