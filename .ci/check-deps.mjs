#!/usr/bin/env node
// Module-graph gate (`make lint`): dependencies inside the crate run one way,
//
//   geom, error, num, raster → limits → stages → detect → scene → scene importers → plan → why
//   → teach → wasm, bin
//
// (src/lib.rs states the same order). A file may name modules of its own layer or of earlier
// layers only, and the modules of one layer (each stage, each importer) form no cycle.
// Why a script and not a workspace of crates whose order Cargo enforces: the root must stay
// the one `turnpath` crate (its docs, its features, the npm package and the wasm build are one
// unit), and splitting it into eight crates would cost every build eight link steps on
// these 2-core machines. The script sees what Cargo would: `crate::` paths, `super::` paths
// (resolved against the file's module path), `use` trees with braces, and re-exports
// (`pub use` counts as a use). Unit-test modules (`#[cfg(test)] mod … { … }`) do not: they
// are not part of the library a caller builds, and a stage's test may check it against the
// whole planner.
//
// No dependencies: plain Node. `node .ci/check-deps.mjs --self-test` runs it on the fixture
// trees in .ci/deps-fixtures/ (one clean, one with a cycle, one reaching upward) whose
// answers are known.

import { readFileSync, readdirSync, statSync } from 'node:fs';
import { join, dirname } from 'node:path';
import { fileURLToPath } from 'node:url';

/** Layers in order; a module path's first segments pick its layer (longest match wins). */
const LAYERS = [
  ['geom', 'error', 'num', 'raster'],
  ['limits'],
  ['stages'],
  ['detect'],
  ['scene'],
  // (scene::units formats lengths and places for messages, through a ROS map's frame.)
  ['scene::ros', 'scene::movingai', 'scene::occupancy', 'scene::svg', 'scene::picture', 'scene::units'],
  ['plan'],
  ['why'],
  ['teach'],
  ['wasm', 'wasm_convert'],
];

/** Module paths whose children are units of their own (one stage, one importer). */
const SPLIT = new Set(['stages', 'scene']);

// Known edges against the order, each with its reason; an entry that no longer occurs is an
// error too, so the list only shrinks.
export const ALLOW = new Map([
  // Detection hands a map's outlines over as the occupancy importer's obstacles: goes with
  // the one polygon-with-holes type in geom (issue 26 item 1).
  ['detect -> scene::occupancy', "MapObstacles is the importers' type until geom has the polygon with holes"],
  // The scene's `frame` field is the importers' MapFrame (the JSON reads it through
  // MapFrame::from_json too); the share link carries it the same way (scene/link/frame.rs).
  [
    'scene -> scene::occupancy',
    "the scene's frame is occupancy::MapFrame, which the link's map extension writes and reads",
  ],
]);

/** The layer index of a module path (`['stages','visibility']`), or -1 outside the crate's modules. */
export function layerOf(path) {
  let best = -1;
  let bestLen = 0;
  LAYERS.forEach((names, i) => {
    for (const n of names) {
      const segs = n.split('::');
      if (segs.length > bestLen && segs.every((s, k) => path[k] === s)) {
        best = i;
        bestLen = segs.length;
      }
    }
  });
  return best;
}

/** The unit a module path belongs to: a stage or importer, else its top-level module. */
export function unitOf(path) {
  if (path.length >= 2 && SPLIT.has(path[0])) {
    const sub = `${path[0]}::${path[1]}`;
    // The scene's own files (json, strict, validate, link) are one unit: the scene core.
    if (path[0] === 'scene' && layerOf(path) === layerOf(['scene'])) return 'scene';
    return sub;
  }
  return path[0];
}

/** Source text with comments and string/char literals blanked (newlines kept). */
export function codeOnly(text) {
  let out = '';
  let i = 0;
  const n = text.length;
  while (i < n) {
    const c = text[i];
    const d = text[i + 1];
    if (c === '/' && d === '/') {
      while (i < n && text[i] !== '\n') i++;
    } else if (c === '/' && d === '*') {
      let depth = 1;
      i += 2;
      while (i < n && depth > 0) {
        if (text[i] === '/' && text[i + 1] === '*') (depth++, (i += 2));
        else if (text[i] === '*' && text[i + 1] === '/') (depth--, (i += 2));
        else ((out += text[i] === '\n' ? '\n' : ''), i++);
      }
    } else if (
      c === 'r' &&
      (d === '"' || (d === '#' && /^r#+"/.test(text.slice(i, i + 10)))) &&
      !/\w/.test(text[i - 1] ?? '')
    ) {
      const hashes = /^r(#*)"/.exec(text.slice(i))[1];
      const close = '"' + hashes;
      i += 2 + hashes.length;
      while (i < n && text.slice(i, i + close.length) !== close) ((out += text[i] === '\n' ? '\n' : ''), i++);
      i += close.length;
      out += '""';
    } else if (c === '"') {
      i++;
      while (i < n && text[i] !== '"') {
        if (text[i] === '\\') i++;
        else if (text[i] === '\n') out += '\n';
        i++;
      }
      i++;
      out += '""';
    } else if (c === "'" && /^'(\\.[^']*|[^'\\])'/.test(text.slice(i, i + 12))) {
      // A char literal (a lifetime has no closing quote right after one character).
      const m = /^'(\\.[^']*|[^'\\])'/.exec(text.slice(i, i + 12));
      i += m[0].length;
      out += "' '";
    } else {
      out += c;
      i++;
    }
  }
  return out;
}

/** Code with every `#[cfg(test)]` module's body blanked (newlines kept). */
export function withoutTestModules(code) {
  const re = /#\[cfg\(test\)\]\s*(?:pub(?:\([^)]*\))?\s+)?mod\s+\w+\s*\{/g;
  let out = '';
  let from = 0;
  let m;
  while ((m = re.exec(code))) {
    let depth = 1;
    let i = m.index + m[0].length;
    while (i < code.length && depth > 0) {
      if (code[i] === '{') depth++;
      else if (code[i] === '}') depth--;
      i++;
    }
    out += code.slice(from, m.index) + code.slice(m.index, i).replace(/[^\n]/g, ' ');
    from = i;
    re.lastIndex = i;
  }
  return out + code.slice(from);
}

/** The module path of a source file under `src/` (`src/stages/visibility/lazy.rs` → stages::visibility::lazy). */
export function modulePath(file) {
  const parts = file.replace(/\.rs$/, '').split(/[\\/]/);
  if (parts[parts.length - 1] === 'mod' || parts[parts.length - 1] === 'lib') parts.pop();
  return parts;
}

/** Every crate path a file names: `crate::a::b…` and `super::…` resolved, `use` trees expanded. */
export function referencedPaths(code, self) {
  const found = [];
  // Expand `use` items (their trees may nest braces) first, then bare paths in code.
  const useRe = /\buse\s+([^;]+);/g;
  let m;
  const rest = code.replace(useRe, (_, tree) => {
    // Renames (`a as b`) go before the spaces do: `stages as st` is `stages`, not `stagesasst`.
    for (const p of expandTree(tree.replace(/\s+as\s+\w+/g, '').replace(/\s+/g, ''))) found.push(p);
    return ' ';
  });
  const pathRe = /\b((?:crate|super|self)(?:::(?:super|[A-Za-z_]\w*))+)/g;
  while ((m = pathRe.exec(rest))) found.push(m[1]);
  const out = [];
  for (const p of found) {
    const r = resolve(p.split('::'), self);
    if (r && r.length) out.push(r);
  }
  return out;
}

/** `a::{b, c::{d, e}}` → [`a::b`, `a::c::d`, `a::c::e`]. */
export function expandTree(tree) {
  const open = tree.indexOf('{');
  if (open < 0) return [tree.replace(/\bas\b.*$/, '')];
  const head = tree.slice(0, open);
  const body = tree.slice(open + 1, tree.lastIndexOf('}'));
  const items = [];
  let depth = 0;
  let start = 0;
  for (let i = 0; i < body.length; i++) {
    if (body[i] === '{') depth++;
    else if (body[i] === '}') depth--;
    else if (body[i] === ',' && depth === 0) (items.push(body.slice(start, i)), (start = i + 1));
  }
  items.push(body.slice(start));
  return items.filter((s) => s).flatMap((s) => expandTree(head + s).map((p) => p.replace(/::self$/, '')));
}

/** A path's crate-absolute module segments, or null when it is not a crate path. */
function resolve(segs, self) {
  let base;
  let i = 0;
  if (segs[0] === 'crate') ((base = []), (i = 1));
  else if (segs[0] === 'self') ((base = [...self]), (i = 1));
  else if (segs[0] === 'super') {
    base = [...self];
    while (segs[i] === 'super') (base.pop(), i++);
  } else return null;
  return [...base, ...segs.slice(i)];
}

/** Rust files under a directory, as paths relative to it. */
function rustFiles(dir, sub = '') {
  const out = [];
  for (const name of readdirSync(join(dir, sub)).sort()) {
    const rel = sub ? join(sub, name) : name;
    if (statSync(join(dir, rel)).isDirectory()) {
      if (rel === 'bin') continue; // the CLI is a separate crate over the library
      out.push(...rustFiles(dir, rel));
    } else if (name.endsWith('.rs')) out.push(rel);
  }
  return out;
}

/** Check a crate's `src/`: violations (upward edges, cycles) as messages. */
export function check(srcDir, allow = ALLOW) {
  const problems = [];
  const edges = new Map(); // unit → Map(unit → first file naming it)
  const seen = new Set();
  const reported = new Set(); // one message per file and edge
  for (const file of rustFiles(srcDir)) {
    const self = modulePath(file);
    if (self.length === 0) continue; // lib.rs declares the modules; it depends on none
    const fromLayer = layerOf(self);
    const fromUnit = unitOf(self);
    if (fromLayer < 0) {
      problems.push(`${file}: module ${self.join('::')} is in no layer (add it to LAYERS)`);
      continue;
    }
    const code = withoutTestModules(codeOnly(readFileSync(join(srcDir, file), 'utf8')));
    for (const target of referencedPaths(code, self)) {
      const toLayer = layerOf(target);
      if (toLayer < 0) continue; // `crate::Error` and other root items: the root re-exports leaves
      const toUnit = unitOf(target);
      if (toUnit === fromUnit) continue;
      const key = `${fromUnit} -> ${toUnit}`;
      if (toLayer > fromLayer) {
        seen.add(key);
        if (!allow.has(key) && !reported.has(`${file} ${key}`)) {
          reported.add(`${file} ${key}`);
          problems.push(
            `${file}: ${fromUnit} (layer ${fromLayer}) uses ${target.join('::')} (layer ${toLayer}): dependencies run one way`,
          );
        }
        continue;
      }
      if (!edges.has(fromUnit)) edges.set(fromUnit, new Map());
      if (!edges.get(fromUnit).has(toUnit)) edges.get(fromUnit).set(toUnit, file);
    }
  }
  for (const cycle of findCycles(edges)) {
    const key = cycle.slice(0, 2).join(' -> ');
    seen.add(key);
    if (allow.has(key)) continue;
    const via = cycle.slice(0, -1).map((u, k) => `${u} -> ${cycle[k + 1]} (${edges.get(u).get(cycle[k + 1])})`);
    problems.push(`import cycle: ${via.join(', ')}`);
  }
  for (const key of allow.keys()) {
    if (!seen.has(key)) problems.push(`ALLOW lists ${key}, which no longer occurs: remove it`);
  }
  return problems;
}

/** Elementary cycles, one per strongly connected component (enough to report). */
function findCycles(edges) {
  const cycles = [];
  const state = new Map(); // unit → 1 on the stack, 2 done
  const stack = [];
  const visit = (u) => {
    state.set(u, 1);
    stack.push(u);
    for (const v of (edges.get(u) ?? new Map()).keys()) {
      if (state.get(v) === 1) cycles.push([...stack.slice(stack.indexOf(v)), v]);
      else if (!state.has(v)) visit(v);
    }
    stack.pop();
    state.set(u, 2);
  };
  for (const u of [...edges.keys()].sort()) if (!state.has(u)) visit(u);
  return cycles;
}

function selfTest() {
  const here = dirname(fileURLToPath(import.meta.url));
  const fx = join(here, 'deps-fixtures');
  const cases = [
    ['clean', 0, ''],
    ['cycle', 1, 'import cycle: stages::a -> stages::b'],
    ['upward', 2, 'stages::b (layer 2) uses plan::Planner'],
  ];
  let failed = 0;
  for (const [name, count, needle] of cases) {
    const got = check(join(fx, name, 'src'), new Map());
    if (got.length !== count || (needle && !got.some((p) => p.includes(needle)))) {
      console.error(
        `self-test ${name}: expected ${count} problem(s) mentioning "${needle}", got:\n  ${got.join('\n  ')}`,
      );
      failed++;
    }
  }
  const tree = expandTree('crate::a::{b,c::{d,e},self}');
  if (tree.join(' ') !== 'crate::a::b crate::a::c::d crate::a::c::e crate::a') {
    console.error(`self-test expandTree: ${tree.join(' ')}`);
    failed++;
  }
  const renamed = referencedPaths('use crate::plan as p;\nuse crate::{stages as s, geom::{f as g}};', ['geom'])
    .map((p) => p.join('::'))
    .join(' ');
  if (renamed !== 'plan stages geom::f') {
    console.error(`self-test renamed uses: ${renamed}`);
    failed++;
  }
  if (failed) process.exit(1);
  console.log(`check-deps self-test: ${cases.length + 2} passed, 0 failed`);
}

if (process.argv[1] === fileURLToPath(import.meta.url)) {
  if (process.argv.includes('--self-test')) selfTest();
  else {
    const root = join(dirname(fileURLToPath(import.meta.url)), '..', 'src');
    const problems = check(root);
    if (problems.length) {
      console.error(problems.map((p) => `check-deps: ${p}`).join('\n'));
      process.exit(1);
    }
    console.log(`check-deps: src/ follows the layer order (${LAYERS.map((l) => l.join(', ')).join(' → ')}), no cycles`);
  }
}
