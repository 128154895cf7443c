// The page follows the engine's JSON: www/types.gen.d.ts is generated from the JSON the
// Rust code writes (tests/types_gen/, which fails while the file is stale), and this shows
// that a Rust field renamed there fails `tsc` on www. It copies www/ and the wasm
// package's declarations into a temporary folder, renames one field the page uses
// (`Scene.obstacles` → `walls`) in the copy's generated types, and expects tsc to fail
// there, naming the old field. Run by `make typecheck`, after tsc passed on the real tree.
import { cpSync, mkdtempSync, readFileSync, rmSync, writeFileSync, mkdirSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { spawnSync } from 'node:child_process';

const root = fileURLToPath(new URL('..', import.meta.url));
const tmp = mkdtempSync(join(tmpdir(), 'turnpath-types-'));
try {
  cpSync(join(root, 'www'), join(tmp, 'www'), { recursive: true });
  mkdirSync(join(tmp, 'pkg'));
  cpSync(join(root, 'pkg', 'turnpath.d.ts'), join(tmp, 'pkg', 'turnpath.d.ts'));
  cpSync(join(root, 'tsconfig.json'), join(tmp, 'tsconfig.json'));
  const gen = join(tmp, 'www', 'types.gen.d.ts');
  const text = readFileSync(gen, 'utf8');
  const at = text.indexOf('export type Scene = {');
  const field = text.indexOf('\n  obstacles: ', at);
  const end = text.indexOf('\n};', at);
  if (at < 0 || field < 0 || field > end) throw new Error('www/types.gen.d.ts: no Scene.obstacles to rename');
  writeFileSync(gen, text.slice(0, field) + '\n  walls: ' + text.slice(field + '\n  obstacles: '.length));
  const tsc = join(root, 'node_modules', 'typescript', 'bin', 'tsc');
  const run = spawnSync(process.execPath, [tsc, '--noEmit', '-p', join(tmp, 'tsconfig.json')], { encoding: 'utf8' });
  const out = `${run.stdout}${run.stderr}`;
  const errors = out.split('\n').filter((l) => /error TS\d+/.test(l) && l.includes("'obstacles'"));
  if (run.status === 0 || errors.length === 0) {
    console.error(out);
    throw new Error('check-types-follow: the page still typechecked with Scene.obstacles renamed');
  }
  console.log(
    `check-types-follow: Scene.obstacles renamed in the generated types fails tsc on www (${errors.length} errors, e.g. ${errors[0].trim()})`,
  );
} finally {
  rmSync(tmp, { recursive: true, force: true });
}
