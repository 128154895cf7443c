#!/usr/bin/env node
// Size check (`make lint`, warnings only; `--strict` fails): source files over
// MAX_FILE_LINES lines and functions over MAX_FN_LINES, in src/ tests/ benches/ www/ (*.rs,
// *.js, *.mjs). Long files and functions can hide two ideas in one place; the warning
// prompts a look, and the answer is a split at a seam, never squeezing to a count.
//
// A function's length runs from the line of its `fn` / `function` / method name / arrow
// to the line of its closing brace; a nested function counts towards its parent as well
// (a factory closure whose body is 300 lines is a 300-line function). One kind is not
// held to the limit, by rule rather than by name: the callback of a `describe(…)` in the
// browser tests, a suite that only lists test cases (each `test(…)` callback in it is
// checked as a function). The summary line counts them. Strings, template
// text, comments, regex literals and Rust char literals are blanked before braces are
// counted, so a `{` in a string does not end a body.
//
// No dependencies: plain Node. `node .ci/check-size.mjs --self-test` checks the scanner on
// small inputs whose answers are known.

import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

const MAX_FILE_LINES = 800;
const MAX_FN_LINES = 150;
const ROOTS = ['src', 'tests', 'benches', 'www'];
const EXTENSIONS = ['.rs', '.js', '.mjs'];
// Folders skipped anywhere under the roots: build output and installed packages, not ours.
const SKIP_DIRS = new Set(['pkg', 'node_modules', 'target']);

// Over the limit for now, each with its reason; `path:function` or `path` (a whole file).
// An entry that is no longer over its limit is an error too, so the list only shrinks.
const ALLOW = new Map([
  // The lead's visibility work (issue #16) is rewriting these passes; they are split there.
]);

/**
 * The text with every string, comment, template text, regex and char literal replaced by
 * spaces (newlines kept, so line numbers stay), leaving only code.
 * @param {string} text @param {'rs'|'js'} lang
 */
export function codeOnly(text, lang) {
  const out = [];
  let i = 0;
  const n = text.length;
  /** Stack of contexts: 'code' braces opened inside a template's `${`, or the template itself. */
  const stack = [];
  // The last significant code character, to tell a regex literal from a division.
  let last = '';
  let lastWord = '';
  const blank = (s) => s.replace(/[^\n]/g, ' ');
  const push = (s) => {
    out.push(s);
  };
  const templateText = () => {
    // Inside a template literal, from just after ` or }: up to the closing ` or a `${`.
    let j = i;
    while (j < n && text[j] !== '`') {
      if (text[j] === '\\') j += 2;
      else if (text[j] === '$' && text[j + 1] === '{') break;
      else j++;
    }
    push(blank(text.slice(i, j)));
    i = j;
    if (text[i] === '`') {
      push(' ');
      i++;
      last = 'x';
    } else if (i < n) {
      push('  '); // the `${` itself: not a brace of the code around it
      i += 2;
      stack.push({ depth: 0 });
      last = '(';
    }
  };
  while (i < n) {
    const c = text[i];
    const c2 = text[i + 1];
    if (c === '/' && c2 === '/') {
      let j = text.indexOf('\n', i);
      if (j < 0) j = n;
      push(blank(text.slice(i, j)));
      i = j;
      continue;
    }
    if (c === '/' && c2 === '*') {
      // Rust block comments nest; JavaScript's do not.
      let depth = 1;
      let j = i + 2;
      while (j < n && depth > 0) {
        if (text[j] === '*' && text[j + 1] === '/') {
          depth--;
          j += 2;
        } else if (lang === 'rs' && text[j] === '/' && text[j + 1] === '*') {
          depth++;
          j += 2;
        } else j++;
      }
      push(blank(text.slice(i, j)));
      i = j;
      continue;
    }
    if (lang === 'rs') {
      // Raw strings: r"…", r#"…"#, br#"…"#.
      const raw = /^b?r(#*)"/.exec(text.slice(i, i + 80));
      if (raw && !/[A-Za-z0-9_]/.test(text[i - 1] ?? '')) {
        const close = '"' + raw[1];
        let j = text.indexOf(close, i + raw[0].length);
        j = j < 0 ? n : j + close.length;
        push(blank(text.slice(i, j)));
        i = j;
        last = 'x';
        continue;
      }
      if (c === "'") {
        // A char literal ('x', '\n', '\u{1F600}', '{') or a lifetime ('a).
        const ch = /^'(\\(u\{[0-9a-fA-F]+\}|x[0-9a-fA-F]{2}|.)|[^\\'\n])'/u.exec(text.slice(i, i + 16));
        if (ch) {
          push(blank(ch[0]));
          i += ch[0].length;
          last = 'x';
          continue;
        }
        push(c);
        i++;
        continue;
      }
    }
    if (c === '"' || (lang === 'js' && c === "'")) {
      let j = i + 1;
      while (j < n && text[j] !== c && !(lang === 'js' && text[j] === '\n')) j += text[j] === '\\' ? 2 : 1;
      j = Math.min(n, j + 1);
      push(blank(text.slice(i, j)));
      i = j;
      last = 'x';
      continue;
    }
    if (lang === 'js' && c === '`') {
      push(' ');
      i++;
      templateText();
      continue;
    }
    if (lang === 'js' && c === '/' && regexMayStart(last, lastWord)) {
      let j = i + 1;
      let inClass = false;
      while (j < n && text[j] !== '\n') {
        if (text[j] === '\\') j += 2;
        else if (text[j] === '[') ((inClass = true), j++);
        else if (text[j] === ']') ((inClass = false), j++);
        else if (text[j] === '/' && !inClass) break;
        else j++;
      }
      j++;
      while (j < n && /[a-z]/i.test(text[j])) j++;
      push(blank(text.slice(i, j)));
      i = j;
      last = 'x';
      continue;
    }
    if (lang === 'js' && stack.length) {
      const top = stack[stack.length - 1];
      if (c === '{') top.depth++;
      else if (c === '}') {
        if (top.depth === 0) {
          // The `}` closing a template's `${`: back to its text.
          stack.pop();
          push(' ');
          i++;
          templateText();
          continue;
        }
        top.depth--;
      }
    }
    push(c);
    if (/[A-Za-z0-9_$]/.test(c)) {
      lastWord = /[A-Za-z0-9_$]/.test(last) ? lastWord + c : c;
      last = c;
    } else if (!/\s/.test(c)) {
      last = c;
      lastWord = '';
    }
    i++;
  }
  return out.join('');
}

/** Whether a `/` after `last` (and word `word`) starts a regex literal rather than dividing. */
function regexMayStart(last, word) {
  if (last === '') return true;
  if (/[A-Za-z0-9_$]/.test(last)) return ['return', 'typeof', 'case', 'in', 'of', 'void', 'yield'].includes(word);
  return !/[)\]}]/.test(last);
}

/**
 * The functions of a source text: name, first line (1-based) and length in lines.
 * @param {string} text @param {'rs'|'js'} lang
 * @returns {{name: string, line: number, lines: number, suite: boolean}[]}
 */
export function functions(text, lang) {
  const code = codeOnly(text, lang);
  const lineAt = lineIndex(code);
  /** @type {{name: string, at: number, from: number}[]} */
  const starts = [];
  if (lang === 'rs') {
    for (const m of code.matchAll(/\bfn\s+([A-Za-z_]\w*)/g)) starts.push({ name: m[1], at: m.index, from: m.index });
  } else {
    for (const m of code.matchAll(/\bfunction\b\s*\*?\s*([A-Za-z_$][\w$]*)?\s*\(/g))
      starts.push({ name: m[1] ?? '(anonymous)', at: m.index, from: m.index });
    // Methods and getters in objects and classes: `name(…) {` first on its line.
    const KEYWORDS = new Set(['if', 'for', 'while', 'switch', 'catch', 'function', 'return', 'with', 'else']);
    for (const m of code.matchAll(/^[ \t]*(?:(?:static|async|get|set)\s+)*\*?([A-Za-z_$][\w$]*)\s*\(/gm))
      if (!KEYWORDS.has(m[1])) starts.push({ name: m[1], at: m.index + m[0].length - 1, from: m.index, method: true });
    // Arrow functions with a block body, named by what they are assigned to when it is on the line.
    for (const m of code.matchAll(/=>\s*\{/g)) {
      const head = code.slice(code.lastIndexOf('\n', m.index) + 1, m.index);
      const name = /([A-Za-z_$][\w$]*)\s*[:=]\s*(?:async\s*)?(?:\([^]*\)|[A-Za-z_$][\w$]*)\s*$/.exec(head);
      const suite = /\bdescribe\s*\(\s*[^,]*,\s*(?:async\s*)?\(\s*\)\s*$/.test(head);
      starts.push({
        name: suite ? 'describe' : name ? name[1] : '(arrow)',
        at: m.index,
        from: m.index,
        arrow: true,
        suite,
      });
    }
  }
  const found = [];
  for (const s of starts) {
    const open = bodyStart(code, s, lang);
    if (open < 0) continue;
    const close = matchBrace(code, open);
    if (close < 0) continue;
    const line = lineAt(s.from);
    found.push({ name: s.name, line, lines: lineAt(close) - line + 1, suite: s.suite === true });
  }
  return found;
}

/**
 * Where a function's body `{` is, or -1 for a declaration without one (a trait method, a
 * call such as `foo(x);` that only looked like a method).
 */
function bodyStart(code, s, lang) {
  if (s.arrow) return code.indexOf('{', s.at);
  let i = s.at;
  let depth = 0; // () and [] (a Rust signature may hold `[u8; 4]`)
  for (; i < code.length; i++) {
    const c = code[i];
    if (c === '(' || c === '[') depth++;
    else if (c === ')' || c === ']') {
      depth--;
      // A method is `name(…) {`: anything but a `{` after its `)` makes it a call.
      if (s.method && depth === 0) {
        const rest = /^\s*(\{)?/.exec(code.slice(i + 1));
        return rest && rest[1] ? i + 1 + rest[0].length - 1 : -1;
      }
    } else if (depth === 0 && c === '{') return i;
    else if (depth === 0 && c === ';') return -1;
    else if (lang === 'js' && depth === 0 && c === '=' && code[i + 1] === '>') return -1; // handled as an arrow
  }
  return -1;
}

/** The index of the `}` matching the `{` at `open`, or -1. */
function matchBrace(code, open) {
  let depth = 0;
  for (let i = open; i < code.length; i++) {
    if (code[i] === '{') depth++;
    else if (code[i] === '}' && --depth === 0) return i;
  }
  return -1;
}

/** A function from character index to 1-based line number. */
function lineIndex(text) {
  const starts = [0];
  for (let i = 0; i < text.length; i++) if (text[i] === '\n') starts.push(i + 1);
  return (at) => {
    let lo = 0;
    let hi = starts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (starts[mid] <= at) lo = mid;
      else hi = mid - 1;
    }
    return lo + 1;
  };
}

/** Every checked file under `dir`, as paths relative to `root`. */
function sourceFiles(root, dir) {
  const out = [];
  for (const name of readdirSync(join(root, dir)).sort()) {
    const rel = join(dir, name);
    if (statSync(join(root, rel)).isDirectory()) {
      if (!SKIP_DIRS.has(name)) out.push(...sourceFiles(root, rel));
    } else if (EXTENSIONS.some((e) => name.endsWith(e))) out.push(rel);
  }
  return out;
}

function check(root) {
  const problems = [];
  const allowed = [];
  const used = new Set();
  let files = 0;
  let fns = 0;
  let suites = 0;
  for (const dir of ROOTS) {
    for (const path of sourceFiles(root, dir)) {
      files++;
      const text = readFileSync(join(root, path), 'utf8');
      const lines = text.split('\n').length - (text.endsWith('\n') ? 1 : 0);
      const report = (key, message) => {
        if (ALLOW.has(key)) {
          used.add(key);
          allowed.push(`${message} (allowed: ${ALLOW.get(key)})`);
        } else problems.push(message);
      };
      if (lines > MAX_FILE_LINES) report(path, `${path}: ${lines} lines (limit ${MAX_FILE_LINES})`);
      const list = functions(text, path.endsWith('.rs') ? 'rs' : 'js');
      fns += list.length;
      for (const f of list) {
        if (f.suite) suites++;
        else if (f.lines > MAX_FN_LINES)
          report(`${path}:${f.name}`, `${path}:${f.line}: ${f.name} is ${f.lines} lines (limit ${MAX_FN_LINES})`);
      }
    }
  }
  for (const key of ALLOW.keys())
    if (!used.has(key))
      problems.push(`${key}: allowed in .ci/check-size.mjs but within its limit now: remove the entry`);
  for (const a of allowed) console.log(`check-size: ${a}`);
  // A prompt to look, not a gate (issue 26): long files and functions are listed as
  // warnings; a file over the line count is split where it has two ideas, never squeezed.
  for (const p of problems) console.error(`check-size: warning: ${p}`);
  console.log(
    `check-size: ${files} files, ${fns - suites} functions (and ${suites} describe suites, not limited); ` +
      `${problems.length} over the limits` +
      (allowed.length ? `, ${allowed.length} allowed for now` : ''),
  );
  return problems.length === 0;
}

function selfTest() {
  const cases = [
    // [lang, source, expected [name, line, lines] list]
    ['rs', 'fn a() {\n  let s = "}";\n}\n', [['a', 1, 3]]],
    ['rs', "fn a<'x>(v: &'x [u8; 4]) -> char {\n  '{'\n}\nfn b();\n", [['a', 1, 3]]],
    ['rs', 'fn a() {\n  r#"}"#;\n  /* } /* } */ } */\n  // }\n}\n', [['a', 1, 5]]],
    [
      'rs',
      'fn a() {\n  fn b() {\n  }\n}\n',
      [
        ['a', 1, 4],
        ['b', 2, 2],
      ],
    ],
    ['js', 'function a() {\n  const r = /[}]{2}/g;\n  return 1 / 2;\n}\n', [['a', 1, 4]]],
    ['js', 'function a() {\n  return `x${{ a: 1 }.a}}` + "}";\n}\n', [['a', 1, 3]]],
    [
      'js',
      'const f = (x) => {\n  g(x);\n};\nclass C {\n  m(a) {\n  }\n}\n',
      [
        ['f', 1, 3],
        ['m', 5, 2],
      ],
    ],
    ['js', 'if (x) {\n}\nfoo(1);\n', []],
    [
      'js',
      "describe('s', () => {\n  test('t', async () => {\n  });\n});\n",
      [
        ['describe', 1, 4],
        ['(arrow)', 2, 2],
      ],
    ],
  ];
  let ok = true;
  for (const [lang, src, want] of cases) {
    const got = functions(src, /** @type {'rs'|'js'} */ (lang)).map((f) => [f.name, f.line, f.lines]);
    const sort = (l) => JSON.stringify([...l].sort());
    if (sort(got) !== sort(want)) {
      ok = false;
      console.error(
        `check-size self-test: ${JSON.stringify(src)}: got ${JSON.stringify(got)}, want ${JSON.stringify(want)}`,
      );
    }
  }
  console.log(`check-size self-test: ${ok ? 'ok' : 'FAILED'} (${cases.length} cases)`);
  return ok;
}

// Run when executed (not when imported, e.g. to reuse `functions`).
if (process.argv[1] === fileURLToPath(import.meta.url)) {
  const root = join(dirname(fileURLToPath(import.meta.url)), '..');
  if (process.argv.includes('--self-test')) process.exit(selfTest() ? 0 : 1);
  // Over-long files and functions warn (exit 0); --strict makes them fail, for a local look.
  const ok = check(root);
  process.exit(ok || !process.argv.includes('--strict') ? 0 : 1);
}
