// The npm entry points check their arguments and survive an engine panic (issue 28 item 3):
// `plan(undefined)` was a TypeError from deep inside, `plan_json({})` "memory access out of
// bounds", a width of 2³²+2 silently 2, and after a panic every call failed with
// "recursive use of an object detected". Imports pkg/ as built by `make pkg`.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

const INDEX = fileURLToPath(new URL('../../pkg/index.js', import.meta.url));
const SCENE = { start: [0, 0], goal: [3, 4], obstacles: [] };

test('arguments are checked with a message naming them', async () => {
  assert.ok(existsSync(INDEX), 'run `make pkg` first: pkg/index.js is missing');
  const t = await import(INDEX);
  assert.throws(() => t.plan_json('{}'), /init\(\) first/);
  await t.init();
  for (const bad of [undefined, null, 5, [SCENE]]) {
    await assert.rejects(
      t.plan(bad),
      (e) => e instanceof TypeError && /^turnpath: plan\(scene\): scene must be/.test(e.message),
    );
  }
  assert.throws(() => t.plan_json({}), /^TypeError: turnpath: plan_json\(scene_json\): scene_json must be text/);
  assert.throws(() => t.plan_json(), /scene_json must be text \(a string\), not undefined/);
  const rgba = new Uint8Array(2 * 2 * 4).fill(255);
  assert.throws(
    () => t.detect_json(rgba, 2 ** 32 + 2, 2, '{}'),
    /detect_json\(rgba, width, height, options_json\): width must be a whole number from 0 to 4294967295, not number 4294967298/,
  );
  assert.throws(() => t.detect_json(rgba, 2.5, 2, '{}'), /width must be a whole number/);
  assert.throws(() => t.detect_json('pixels', 2, 2, '{}'), /rgba must be bytes/);
  const e = new t.Engine();
  assert.throws(() => e.set_scene({}), /Engine\.set_scene\(scene_json\): scene_json must be text/);
  assert.throws(() => e.open_movingai('type octile', -1, '{}', []), /cell_px must be a whole number/);
  assert.throws(() => e.forbidden_edges(2 ** 32), /max_nodes must be a whole number/);
  // Good calls still answer, and the engine's own refusals name the field.
  assert.equal((await t.plan(SCENE)).length, 5);
  assert.equal(JSON.parse(t.plan_json(JSON.stringify(SCENE))).length, 5);
  assert.throws(() => t.plan_json('{"start":[0,0]}'), /^Error: scene: goal: missing/);
  // … as data too: the field and what is wrong with it (the page marks the field from these).
  assert.throws(
    () => t.plan_json('{"start":[0,0]}'),
    (err) => err.field === 'goal' && err.message === `scene: goal: ${err.reason}`,
  );
  assert.throws(() => t.detect_json(new Uint8Array(0), 0, 0, '{}'), (err) => err.field === null);
  e.set_scene(JSON.stringify(SCENE));
  e.plan();
  assert.equal(e.length(), 5);
  assert.equal(
    t.Engine.yaml_image('image: map#1.pgm\nresolution: 1\norigin: [0,0,0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n'),
    'map#1.pgm',
  );
});

test('hostile map and SVG headers are refused in the wasm too, and the engine keeps working', async () => {
  const t = await import(INDEX);
  await t.init();
  const e = new t.Engine();
  for (const width of ['9223372036854775858', '4611686018427387929']) {
    assert.throws(
      () => e.open_movingai(`type octile\nheight 1\nwidth ${width}\nmap\n..\n`, 0, '{}', []),
      new RegExp(`^Error: map: width \\(line 3\\): ${width} cells; the largest`),
    );
  }
  const svg = '<svg viewBox="0 0 10 10"><rect x="1" y="1" width="2" height="2"/>';
  for (const end of ['<!', '<!DOCTYPE x [']) {
    assert.throws(() => e.import_svg(svg + end), /^Error: svg: a declaration \(<!…\) at line 1 is not closed/);
  }
  assert.throws(() => e.open_pgm(new Uint8Array([0x50, 0x35, 0x32, 0x20, 0x32]), '', '{}', []), /not a greyscale PGM/);
  const opened = JSON.parse(e.open_movingai('type octile\nheight 1\nwidth 2\nmap\n..\n', 0, '{}', []));
  assert.equal(opened.width, 4);
  // Ends given are the scene's; ends off the map are refused by name, the map kept.
  const given = JSON.parse(e.open_movingai('type octile\nheight 1\nwidth 2\nmap\n..\n', 0, '{}', [0.5, 1, 3.5, 1]));
  assert.deepEqual([given.start, given.goal], [[0.5, 1], [3.5, 1]]);
  assert.throws(
    () => e.open_movingai('type octile\nheight 1\nwidth 3\nmap\n...\n', 0, '{}', [0.5, 1, 6.5, 1]),
    (err) => err.field === 'goal' && /off the map/.test(err.message),
  );
  assert.equal(JSON.parse(e.scene_json()).width, 4);
});

test('after a panic the engine is instantiated afresh and old engines are closed', async () => {
  const t = await import(INDEX);
  await t.init();
  const old = new t.Engine();
  old.set_scene(JSON.stringify(SCENE));
  assert.throws(() => t.debug_panic('boom'), /^Error: turnpath engine panicked: boom .*it was restarted/);
  // Nothing stale: the old engine refuses clearly (not "recursive use of an object").
  assert.throws(() => old.plan(), /this engine was closed by an engine panic; make a new Engine/);
  assert.equal((await t.plan(SCENE)).length, 5);
  const fresh = new t.Engine();
  fresh.set_scene(JSON.stringify(SCENE));
  fresh.plan();
  assert.equal(fresh.length(), 5);
  assert.equal(t.last_panic(), undefined, 'the fresh instance has no panic of its own');
  // A second panic is recovered from too.
  await new Promise((r) => setTimeout(r, 20));
  assert.throws(() => t.debug_panic('again'), /again/);
  assert.throws(() => fresh.length(), /closed by an engine panic/);
  assert.equal((await t.plan(SCENE)).length, 5);
});

test("a TypeScript user of the package sees the engine's plan JSON, why and all", async () => {
  const { mkdtempSync, writeFileSync, rmSync } = await import('node:fs');
  const { spawnSync } = await import('node:child_process');
  const { tmpdir } = await import('node:os');
  const { join } = await import('node:path');
  const pkgIndex = fileURLToPath(new URL('../../pkg/index.js', import.meta.url));
  const tsc = fileURLToPath(new URL('../../node_modules/typescript/bin/tsc', import.meta.url));
  const dir = mkdtempSync(join(tmpdir(), 'turnpath-npm-types-'));
  try {
    const use = (/** @type {string} */ field) =>
      `import { plan, type PlanResult, type Scene } from ${JSON.stringify(pkgIndex)};
const s: Scene = { start: [1, 1], goal: [2, 2], obstacles: [[[0, 0], [1, 0], [0, 1]]], width: 3, height: 3 };
const r: PlanResult = await plan(s);
export const seen = [r.why?.kind, r.why?.suggestion, r.graph, r.expanded, r.nudged?.start, r.${field}];
`;
    const check = (/** @type {string} */ field) => {
      const file = join(dir, `use_${field}.ts`);
      writeFileSync(file, use(field));
      const args = ['--noEmit', '--strict', '--target', 'es2022', '--lib', 'esnext,dom'];
      const run = spawnSync(process.execPath, [tsc, ...args, '--module', 'es2022', '--moduleResolution', 'bundler', file], {
        encoding: 'utf8',
      });
      return { ok: run.status === 0, out: `${run.stdout}${run.stderr}` };
    };
    const good = check('reachable');
    assert.ok(good.ok, good.out);
    const bad = check('reachble');
    assert.ok(!bad.ok && /Property 'reachble' does not exist/.test(bad.out), bad.out);
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
});
