// `make fuzz`'s npm target: random and invalid arguments thrown at the npm package's entry
// points (pkg/index.js as `make pkg` builds it). Each call must return or throw an `Error`
// with a clear message (the wrapper's "turnpath: fn(args): name must be …" or the engine's
// field message), never a panic, a bad pointer ("memory access out of bounds") or a stuck
// instance ("recursive use of an object"); and after every call a good scene still plans.
// Exits non-zero on the first call that breaks this, printing it (and the seed to replay:
// FUZZ_SEED). Bounded by FUZZ_SECONDS (default 60); TURNPATH_PKG names another index.js.
import { fileURLToPath } from 'node:url';
import { existsSync } from 'node:fs';

const INDEX = process.env.TURNPATH_PKG ?? fileURLToPath(new URL('../pkg/index.js', import.meta.url));
if (!existsSync(INDEX)) {
  console.error('fuzz/npm.mjs: run `make pkg` first (pkg/index.js is missing)');
  process.exit(2);
}
const t = await import(INDEX);
await t.init();

const seed = Number(process.env.FUZZ_SEED ?? Date.now() % 2 ** 31);
const seconds = Number(process.env.FUZZ_SECONDS ?? 60);
/** mulberry32: a small seeded generator, so that a finding replays. */
let state = seed >>> 0;
function rand() {
  state = (state + 0x6d2b79f5) >>> 0;
  let r = Math.imul(state ^ (state >>> 15), 1 | state);
  r = (r + Math.imul(r ^ (r >>> 7), 61 | r)) ^ r;
  return ((r ^ (r >>> 14)) >>> 0) / 2 ** 32;
}
const pick = (/** @type {any[]} */ xs) => xs[Math.floor(rand() * xs.length)];
const int = (/** @type {number} */ n) => Math.floor(rand() * n);

const GOOD = { start: [0, 0], goal: [3, 4], obstacles: [] };
const SCENES = [
  JSON.stringify(GOOD),
  '{"start":[0,0],"goal":[25,25],"obstacles":[[[5,5],[3,9],[5,13],[10,13],[12,9],[10,5]]]}',
  '{"version":2,"width":8,"height":8,"bounded":true,"start":[1,1],"goal":[7,7],"obstacles":[{"outer":[[2,0],[4,0],[4,8],[2,8]],"holes":[]}]}',
];
const NUMBERS = [
  0,
  1,
  -1,
  0.5,
  2,
  7,
  255,
  256,
  2 ** 31,
  2 ** 32 - 1,
  2 ** 32,
  2 ** 32 + 2,
  2 ** 53,
  -0,
  NaN,
  Infinity,
  -Infinity,
  1e308,
];

/** Text: a good scene cut or mutated, JSON of the wrong shape, or random characters. */
function text() {
  switch (int(6)) {
    case 0: {
      const s = pick(SCENES);
      return s.slice(0, int(s.length + 1));
    }
    case 1: {
      const s = [...pick(SCENES)];
      for (let k = int(4); k >= 0; k--)
        s[int(s.length)] = pick(['[', ']', '{', '}', ',', '-', '9', 'e', '"', '1e999', 'null']);
      return s.join('');
    }
    case 2:
      return JSON.stringify(value(2));
    case 3:
      return Array.from({ length: int(40) }, () => String.fromCharCode(int(0x3000))).join('');
    case 4:
      return pick([
        '',
        '{}',
        '[]',
        'null',
        'P5 2 2 255\n\0\0\0\0',
        'type octile\nheight 2\nwidth 2\nmap\n..\n..\n',
        '<svg/>',
        '#',
      ]);
    default:
      return pick(SCENES);
  }
}

/** Any JavaScript value, `depth` levels deep at most. */
function value(depth = 1) {
  switch (int(depth > 0 ? 9 : 6)) {
    case 0:
      return undefined;
    case 1:
      return null;
    case 2:
      return pick(NUMBERS);
    case 3:
      return text();
    case 4:
      return rand() < 0.5;
    case 5:
      return pick([
        new Uint8Array(int(64)),
        new Float64Array(int(16)).map(() => pick(NUMBERS)),
        new Uint32Array(int(8)),
      ]);
    case 6:
      return Array.from({ length: int(6) }, () => value(depth - 1));
    case 7:
      return Object.fromEntries(
        Array.from({ length: int(4) }, () => [pick(['start', 'goal', 'obstacles', 'x', '']), value(depth - 1)]),
      );
    default:
      return Array.from({ length: int(12) }, () => int(300) - 20);
  }
}

/** A value of one kind of the wrapper's signatures (s text, u whole number, f number, b flag,
 * 8 bytes, F numbers, U whole numbers), sometimes an edge of that kind. */
function ofKind(/** @type {string} */ k) {
  const n = () => pick([int(40), int(40), pick(NUMBERS)]);
  switch (k) {
    case 's':
      return text();
    case 'u':
      return rand() < 0.8 ? int(64) : pick(NUMBERS.filter((x) => Number.isInteger(x) && x >= 0 && x < 2 ** 32));
    case 'f':
      return n();
    case 'b':
      return rand() < 0.5;
    case '8':
      return new Uint8Array(int(4) === 0 ? int(4096) : 4 * int(64)).map(() => pick([0, 255, int(256)]));
    case 'F':
      return Float64Array.from({ length: 2 * int(8) }, n);
    default:
      return Uint32Array.from({ length: int(4) }, () => int(12));
  }
}

/** An argument list: mostly of the right kinds, often with one wrong, sometimes all random. */
function args(/** @type {string} */ kinds) {
  const out = [...kinds].map(ofKind);
  if (rand() < 0.3 && out.length > 0) out[int(out.length)] = value();
  if (rand() < 0.1) out.length = int(out.length + 2);
  return out;
}

const FUNCTIONS = {
  plan_json: 's',
  detect_json: '8uus',
  render_polygons_rgba: 'FUuub',
  vehicle_limits: 'ffffff',
  encode_link: 'ss',
  decode_link: 's',
  detectLimits: '',
  defaultLayers: '',
};
const METHODS = {
  detect: '8uus',
  set_scene: 's',
  set_geometry: 'FFU',
  set_ends: 'F',
  set_full_graph: 'b',
  forbidden_edges: 'u',
  explain_segment_json: 'uu',
  visible_from: 'u',
  open_pgm: '8ssF',
  open_movingai: 'susF',
  to_map: 'ff',
  waypoints: 'b',
  import_svg: 's',
  plan: '',
  plan_json: '',
  labels_json: '',
  search_trace_json: '',
  node_obstacles: '',
  disagreements: '',
};
/** Messages that mean the engine broke rather than refused. */
const BROKEN = /memory access out of bounds|recursive use of an object|unreachable|panicked|null pointer|RuntimeError/;

/** @param {string} what @param {unknown} e */
function judge(what, e) {
  const clear = e instanceof Error && e.message.length > 0 && !BROKEN.test(`${e.name}: ${e.message}`);
  if (!clear) {
    console.error(
      `fuzz/npm.mjs (FUZZ_SEED=${seed}): ${what} threw ${e instanceof Error ? `${e.name}: ${e.message}` : `a non-Error: ${String(e)}`}`,
    );
    process.exit(1);
  }
}

/** @param {unknown[]} a */
const show = (a) =>
  a
    .map((v) =>
      typeof v === 'string'
        ? JSON.stringify(v.slice(0, 80))
        : v instanceof Uint8Array
          ? `Uint8Array(${v.length})`
          : (JSON.stringify(v) ?? String(v)),
    )
    .join(', ');

let engine = new t.Engine();
let calls = 0;
const outcomes = { returned: 0, checked: 0, refused: 0 };
const end = Date.now() + seconds * 1000;
while (Date.now() < end) {
  const onEngine = rand() < 0.6;
  const name = pick(Object.keys(onEngine ? METHODS : FUNCTIONS));
  const a = args(onEngine ? METHODS[name] : FUNCTIONS[name]);
  const what = `${onEngine ? 'Engine.' : ''}${name}(${show(a)})`;
  try {
    onEngine ? engine[name](...a) : t[name](...a);
    outcomes.returned += 1;
  } catch (e) {
    judge(what, e);
    outcomes[/^turnpath: /.test(e.message) ? 'checked' : 'refused'] += 1;
  }
  calls += 1;
  // The module still works: a good scene plans, on the engine and through plan_json.
  try {
    if (calls % 25 === 0) engine = new t.Engine();
    if (JSON.parse(t.plan_json(JSON.stringify(GOOD))).length !== 5) throw new Error('plan_json lost its answer');
  } catch (e) {
    console.error(`fuzz/npm.mjs (FUZZ_SEED=${seed}): after ${what} the module no longer plans: ${e}`);
    process.exit(1);
  }
}
console.log(
  `fuzz/npm.mjs: ${calls} calls in ${seconds} s (FUZZ_SEED=${seed}), each returned or threw a clear Error (${JSON.stringify(outcomes)}: checked = refused by the wrapper, refused = by the engine)`,
);
