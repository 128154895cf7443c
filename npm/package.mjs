// Writes pkg/package.json for the npm package (run by `make pkg` after wasm-bindgen): the
// name and version come from Cargo.toml, so they are defined once.
import { readFileSync, writeFileSync, copyFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { join } from 'node:path';

const root = fileURLToPath(new URL('..', import.meta.url));
const pkg = join(root, 'pkg');
const cargo = readFileSync(join(root, 'Cargo.toml'), 'utf8');
const field = (/** @type {string} */ k) => {
  const section = cargo.slice(cargo.indexOf('[package]'), cargo.indexOf('\n[', cargo.indexOf('[package]') + 1));
  const m = section.match(new RegExp(`^${k} = "([^"]*)"`, 'm'));
  if (!m) throw new Error(`Cargo.toml: no ${k} in [package]`);
  return m[1];
};
for (const f of ['index.js', 'index.d.ts', 'README.md']) copyFileSync(join(root, 'npm', f), join(pkg, f));
// The JSON types, generated from the engine's (tests/types_gen/), as the page has them.
copyFileSync(join(root, 'www', 'types.gen.d.ts'), join(pkg, 'types.gen.d.ts'));
const json = {
  name: field('name'),
  version: field('version'),
  description: field('description'),
  license: field('license'),
  type: 'module',
  main: './index.js',
  types: './index.d.ts',
  exports: {
    '.': { types: './index.d.ts', default: './index.js' },
    './turnpath_bg.wasm': './turnpath_bg.wasm',
    './package.json': './package.json',
  },
  files: ['index.js', 'index.d.ts', 'types.gen.d.ts', 'turnpath.js', 'turnpath.d.ts', 'turnpath_bg.wasm', 'turnpath_bg.wasm.d.ts', 'README.md'],
  sideEffects: false,
  engines: { node: '>=18' },
  keywords: ['path-planning', 'visibility-graph', 'shortest-path', 'wasm', 'computer-vision'],
};
writeFileSync(join(pkg, 'package.json'), `${JSON.stringify(json, null, 2)}\n`);
console.log(`pkg/package.json: ${json.name}@${json.version}`);
