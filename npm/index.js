// @ts-check
/**
 * turnpath for JavaScript: the Rust engine (obstacles from a picture, a safety band, the
 * visibility graph and the exact shortest path) compiled to WebAssembly.
 *
 * ```js
 * import { init, Engine, plan } from 'turnpath';
 * await init();                       // once: loads turnpath_bg.wasm (Node or browser)
 * const result = await plan({ start: [0, 0], goal: [25, 25], obstacles: [[[5, 5], [20, 5], [12, 18]]] });
 * result.length;                      // the shortest path's length in pixels
 * const engine = new Engine();        // the handle the turnpath app uses (flat typed arrays)
 * ```
 *
 * Coordinates are in the pixel-area frame: pixel i covers [i, i+1], y down. Scenes are the
 * JSON the turnpath CLI reads (`turnpath plan --help`); bad input throws an `Error` whose
 * message names the field, also given as data: `field` (e.g. `obstacles[0]`, or null when
 * the message names none) and `reason` (the message without the field's name). Arguments are checked here before they reach the engine (a
 * number where text belongs reached it as a bad pointer, a width of 2³²+2 as 2). Should the
 * engine ever panic, the call throws an `Error` saying so, the module is instantiated
 * afresh, and engines made before it throw instead of answering from a broken state.
 */
import * as first from './turnpath.js';

/** @typedef {typeof import('./turnpath.js')} Glue */

/** The glue module in use, the compiled wasm, a spare glue copy for the next panic. */
/** @type {Glue} */
let current = first;
/** @type {WebAssembly.Module|undefined} */
let compiled;
/** @type {Glue|undefined} */
let spare;
/** How many times the engine has been instantiated afresh after a panic. */
let generation = 0;

/** @type {Promise<unknown>|undefined} */
let ready;

/**
 * A fresh copy of the glue module (its own `wasm` instance once initialised): the URL's
 * query makes it a module of its own.
 * @returns {Promise<Glue>}
 */
function freshGlue() {
  return import(`./turnpath.js?instance=${generation + 1}`);
}

/**
 * Load and instantiate the engine; later calls return the same promise. Without `source`,
 * Node reads `turnpath_bg.wasm` beside this file and a browser fetches it from there.
 * @param {BufferSource|WebAssembly.Module|URL|Response|Promise<Response>} [source] the wasm, when it lives elsewhere
 * @returns {Promise<unknown>}
 */
export function init(source) {
  ready ??= (async () => {
    compiled = await compile(source);
    const out = await first.default({ module_or_path: compiled });
    spare = await freshGlue();
    return out;
  })();
  return ready;
}

/**
 * The wasm compiled once, so that a panic's fresh instance needs no second download.
 * @param {BufferSource|WebAssembly.Module|URL|Response|Promise<Response>|undefined} source
 * @returns {Promise<WebAssembly.Module>}
 */
async function compile(source) {
  if (source instanceof WebAssembly.Module) return source;
  if (source instanceof ArrayBuffer || ArrayBuffer.isView(source)) return WebAssembly.compile(source);
  const url = source === undefined ? new URL('./turnpath_bg.wasm', import.meta.url) : source;
  if (url instanceof URL && url.protocol === 'file:') {
    // Node's fetch() cannot read file: URLs, so read the bytes.
    const { readFile } = await import('node:fs/promises');
    return WebAssembly.compile(await readFile(url));
  }
  const response = await (url instanceof URL ? fetch(url) : url);
  return WebAssembly.compile(await response.arrayBuffer());
}

/** @param {string} where @param {string} message */
function refuse(where, message) {
  return new TypeError(`turnpath: ${where}: ${message}`);
}

/** @param {unknown} v */
function describe(v) {
  if (v === null || v === undefined) return String(v);
  if (Array.isArray(v)) return 'an array';
  if (typeof v === 'string') return `a string`;
  return typeof v === 'object' ? `an object` : `${typeof v} ${String(v).slice(0, 20)}`;
}

/**
 * Argument kinds as the engine's signatures have them: text, a whole number 0…2³²−1, a
 * number, a flag, bytes, numbers, whole numbers.
 * @typedef {'str'|'u32'|'f64'|'bool'|'u8s'|'f64s'|'u32s'} Kind
 */

/** @type {Record<Kind, (v: unknown) => boolean>} */
const KINDS = {
  str: (v) => typeof v === 'string',
  u32: (v) => typeof v === 'number' && Number.isInteger(v) && v >= 0 && v <= 0xffffffff,
  f64: (v) => typeof v === 'number',
  bool: (v) => typeof v === 'boolean',
  u8s: (v) =>
    v instanceof Uint8Array ||
    v instanceof Uint8ClampedArray ||
    (Array.isArray(v) && v.every((x) => Number.isInteger(x) && x >= 0 && x <= 255)),
  f64s: (v) => v instanceof Float64Array || (Array.isArray(v) && v.every((x) => typeof x === 'number')),
  u32s: (v) => v instanceof Uint32Array || (Array.isArray(v) && v.every((x) => KINDS.u32(x))),
};

/** @type {Record<Kind, string>} */
const WANT = {
  str: 'text (a string)',
  u32: 'a whole number from 0 to 4294967295',
  f64: 'a number',
  bool: 'true or false',
  u8s: 'bytes (a Uint8Array or an array of 0…255)',
  f64s: 'numbers (a Float64Array or an array of numbers)',
  u32s: 'whole numbers (a Uint32Array or an array)',
};

/**
 * Check `args` against `kinds` (parameter names and kinds), naming the first wrong one.
 * @param {string} fn
 * @param {[string, Kind][]} kinds
 * @param {unknown[]} args
 */
function check(fn, kinds, args) {
  kinds.forEach(([name, kind], k) => {
    if (!KINDS[kind](args[k])) {
      throw refuse(
        `${fn}(${kinds.map((p) => p[0]).join(', ')})`,
        `${name} must be ${WANT[kind]}, not ${describe(args[k])}`,
      );
    }
  });
}

/**
 * Call into the engine; a panic (a `WebAssembly.RuntimeError`: the instance is unusable
 * after it) instantiates the engine afresh and throws an `Error` with the panic's message.
 * @template T
 * @param {() => T} call
 * @returns {T}
 */
function guarded(call) {
  try {
    return call();
  } catch (e) {
    if (!(e instanceof WebAssembly.RuntimeError)) throw e;
    let why = '';
    try {
      why = current.last_panic() ?? '';
    } catch {
      // The broken instance cannot even say why.
    }
    restart();
    throw new Error(
      `turnpath engine panicked${why ? `: ${why}` : ''}; it was restarted (engines made before are closed)`,
      {
        cause: e,
      },
    );
  }
}

/** @type {Promise<void>|undefined} */
let restarting;

/**
 * A fresh instance in place of the broken one: at once from the spare glue (the call that
 * broke it is synchronous), else as soon as a fresh glue has loaded (calls meanwhile are
 * refused; `plan()` waits).
 */
function restart() {
  const use = (/** @type {Glue} */ g) => {
    g.initSync({ module: /** @type {WebAssembly.Module} */ (compiled) });
    current = g;
    generation += 1;
    spare = undefined;
    freshGlue().then((next) => {
      spare = next;
    });
  };
  if (spare) return use(spare);
  restarting ??= freshGlue().then((g) => {
    use(g);
    restarting = undefined;
  });
}

/** @param {string} fn */
function needInit(fn) {
  if (!compiled) throw new Error(`turnpath: ${fn}: call (and await) init() first`);
  if (restarting) throw new Error(`turnpath: ${fn}: the engine is restarting after a panic; try again in a moment`);
}

/**
 * @param {string} name
 * @param {[string, Kind][]} kinds
 * @returns {(...args: any[]) => any}
 */
function entry(name, kinds) {
  return (...args) => {
    needInit(name);
    check(name, kinds, args);
    return guarded(() => /** @type {any} */ (current)[name](...args));
  };
}

export const plan_json = entry('plan_json', [['scene_json', 'str']]);
export const detect_json = entry('detect_json', [
  ['rgba', 'u8s'],
  ['width', 'u32'],
  ['height', 'u32'],
  ['options_json', 'str'],
]);
export const render_polygons_rgba = entry('render_polygons_rgba', [
  ['xy', 'f64s'],
  ['offsets', 'u32s'],
  ['width', 'u32'],
  ['height', 'u32'],
  ['antialias', 'bool'],
]);
export const vehicle_limits = entry(
  'vehicle_limits',
  /** @type {[string, Kind][]} */ (
    ['wheelbase_m', 'tread_m', 'max_steer_deg', 'length_m', 'width_m', 'turn_angle_deg'].map((n) => [n, 'f64'])
  ),
);
export const encode_link = entry('encode_link', [
  ['scene_json', 'str'],
  ['ui_json', 'str'],
]);
export const decode_link = entry('decode_link', [['hash', 'str']]);
export const detectLimits = entry('detectLimits', []);
export const defaultLayers = entry('defaultLayers', []);
export const last_panic = entry('last_panic', []);
export const debug_panic = entry('debug_panic', [['message', 'str']]);

/** The Engine methods that take arguments, with their kinds (the others take none). */
/** @type {Record<string, [string, Kind][]>} */
const METHODS = {
  detect: [
    ['rgba', 'u8s'],
    ['width', 'u32'],
    ['height', 'u32'],
    ['options_json', 'str'],
  ],
  set_scene: [['scene_json', 'str']],
  set_geometry: [
    ['start_goal', 'f64s'],
    ['xy', 'f64s'],
    ['offsets', 'u32s'],
  ],
  set_ends: [['start_goal', 'f64s']],
  set_full_graph: [['on', 'bool']],
  forbidden_edges: [['max_nodes', 'u32']],
  explain_segment_json: [
    ['a', 'u32'],
    ['b', 'u32'],
  ],
  visible_from: [['node', 'u32']],
  open_pgm: [
    ['pgm', 'u8s'],
    ['yaml', 'str'],
    ['options_json', 'str'],
    ['start_goal', 'f64s'],
  ],
  open_movingai: [
    ['text', 'str'],
    ['cell_px', 'u32'],
    ['options_json', 'str'],
    ['start_goal', 'f64s'],
  ],
  to_map: [
    ['x', 'f64'],
    ['y', 'f64'],
  ],
  waypoints: [['yaml', 'bool']],
  import_svg: [['svg', 'str']],
  import_svg_noted: [['svg', 'str']],
};

/**
 * The engine handle: the wasm `Engine`'s methods, each checking its arguments, each
 * guarded against a panic. After a panic this engine is closed: its calls throw (its
 * state died with the instance); make a new one.
 */
export class Engine {
  constructor() {
    needInit('new Engine()');
    this.generation = generation;
    /** @type {any} */
    const inner = guarded(() => new current.Engine());
    return new Proxy(this, {
      get(target, prop) {
        if (prop === 'generation') return target.generation;
        const value = inner[prop];
        if (typeof value !== 'function' || typeof prop !== 'string') return value;
        return (/** @type {unknown[]} */ ...args) => {
          if (target.generation !== generation) {
            throw new Error(`turnpath: Engine.${prop}: this engine was closed by an engine panic; make a new Engine`);
          }
          const kinds = METHODS[prop];
          if (kinds) check(`Engine.${prop}`, kinds, args);
          return guarded(() => value.apply(inner, args));
        };
      },
    });
  }

  /**
   * The `image` of a map_server YAML (the PGM it names).
   * @param {string} yaml
   * @returns {string}
   */
  static yaml_image(yaml) {
    needInit('Engine.yaml_image');
    check('Engine.yaml_image', [['yaml', 'str']], [yaml]);
    return guarded(() => current.Engine.yaml_image(yaml));
  }
}

/**
 * Plan a scene (an object or its JSON text) and return the CLI's plan JSON as an object:
 * `{reachable, reason, length, path, nodes, visible_edges, forbidden_edges, sweeps}`.
 * "No path" is a result (`reachable: false`), not an error.
 * @param {object|string} scene
 * @returns {Promise<{reachable: boolean, reason: string|null, length: number|null, path: number[][], nodes: number, visible_edges: number, forbidden_edges: number, sweeps: number}>}
 */
export async function plan(scene) {
  const ok = typeof scene === 'string' || (typeof scene === 'object' && scene !== null && !Array.isArray(scene));
  if (!ok) throw refuse('plan(scene)', `scene must be a scene object or its JSON text, not ${describe(scene)}`);
  await init();
  await restarting;
  return JSON.parse(plan_json(typeof scene === 'string' ? scene : JSON.stringify(scene)));
}
