// The npm package as another project gets it (issue 15, item 3): `npm pack` in pkg/ (made
// by `make pkg`), install the tarball into a fresh temporary project, import it under Node
// and plan the paper's Figure 9. Run by `make test-npm`.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, writeFileSync, rmSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = fileURLToPath(new URL('../../', import.meta.url));
const PKG = join(ROOT, 'pkg');
const FIGURE9 = join(ROOT, 'tests', 'data', 'figure9.json');
const FIGURE9_LENGTH = 37.43459725897824;

const npm = (/** @type {string[]} */ args, /** @type {string} */ cwd) =>
  execFileSync('npm', [...args, '--no-audit', '--no-fund', '--loglevel=error'], { cwd, encoding: 'utf8' });

test('npm pack → install → import → plan Figure 9', (t) => {
  assert.ok(existsSync(join(PKG, 'package.json')), 'run `make pkg` first: pkg/package.json is missing');
  const meta = JSON.parse(readFileSync(join(PKG, 'package.json'), 'utf8'));
  const cargoVersion = readFileSync(join(ROOT, 'Cargo.toml'), 'utf8').match(/^version = "([^"]+)"/m)?.[1];
  assert.equal(meta.name, 'turnpath');
  assert.equal(meta.version, cargoVersion);
  assert.equal(meta.type, 'module');
  assert.equal(meta.sideEffects, false);
  assert.equal(meta.exports['.'].types, './index.d.ts');

  const dir = mkdtempSync(join(tmpdir(), 'turnpath-npm-'));
  t.after(() => rmSync(dir, { recursive: true, force: true }));
  const packed = JSON.parse(npm(['pack', '--json', '--pack-destination', dir], PKG));
  const files = packed[0].files.map((/** @type {{path:string}} */ f) => f.path).sort();
  assert.deepEqual(files, [...meta.files, 'package.json'].sort(), 'the tarball holds exactly the listed files');

  const project = join(dir, 'project');
  execFileSync('mkdir', ['-p', project]);
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'uses-turnpath', private: true, type: 'module' }));
  npm(['install', '--offline', join(dir, packed[0].filename)], project);
  writeFileSync(join(project, 'main.mjs'), `
    import { readFileSync } from 'node:fs';
    import { init, plan, plan_json, Engine } from 'turnpath';
    await init();
    const scene = readFileSync(process.argv[2], 'utf8');
    const viaPlan = await plan(JSON.parse(scene));
    const viaJson = JSON.parse(plan_json(scene));
    const engine = new Engine();
    engine.set_scene(scene);
    engine.plan();
    let refused = '';
    try { plan_json('{"start":[0,0]}'); } catch (e) { refused = e.message; }
    console.log(JSON.stringify({ plan: viaPlan, json: viaJson, engine: engine.length(), refused }));
  `);
  const out = JSON.parse(execFileSync('node', ['main.mjs', FIGURE9], { cwd: project, encoding: 'utf8' }));
  for (const length of [out.plan.length, out.json.length, out.engine]) {
    assert.ok(Math.abs(length - FIGURE9_LENGTH) < 1e-9, `length ${length}`);
  }
  assert.deepEqual(out.plan.path, [[0, 0], [10, 5], [22, 15], [23, 16], [25, 25]]);
  assert.equal(out.refused, 'scene: goal: missing (the goal point [x, y])');

  // The README's npm example (its `js` block) runs as written in the same project.
  const readme = readFileSync(join(ROOT, 'README.md'), 'utf8');
  const example = readme.match(/^```js\n([\s\S]*?)^```$/m)?.[1];
  assert.ok(example?.includes("from 'turnpath'"), 'the README shows the npm package in a js block');
  writeFileSync(join(project, 'readme.mjs'), `${example}\nconsole.log(JSON.stringify(r));\n`);
  const r = JSON.parse(execFileSync('node', ['readme.mjs'], { cwd: project, encoding: 'utf8' }));
  assert.equal(r.reachable, true, 'the README example finds a path');
  assert.ok(r.length > Math.hypot(25, 25), `the README example's path goes round the triangle: ${r.length}`);
});
