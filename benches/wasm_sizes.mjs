// Where the wasm's bytes go: code bytes per function and per crate, read from a wasm that still
// has its name section (wasm-bindgen's output without --remove-name-section, or cargo's own
// target/wasm32-unknown-unknown/release/turnpath.wasm), or the difference between two builds
// (B − A). Built with `-C symbol-mangling-version=v0` the names carry their generic arguments,
// so each sort or collect is told apart by its element type and closure.
// Usage: node benches/wasm_sizes.mjs A.wasm [B.wasm]   (TOP=N rows, default 60)
import { readFileSync } from "node:fs";

function parse(file) {
  const b = readFileSync(file);
  let p = 8;
  const leb = () => { let r = 0, s = 0, x; do { x = b[p++]; r += (x & 0x7f) * 2 ** s; s += 7; } while (x & 0x80); return r; };
  const str = () => { const n = leb(); const s = b.toString("utf8", p, p + n); p += n; return s; };
  let imports = 0;
  const bodies = [], names = new Map(), sections = {};
  while (p < b.length) {
    const id = b[p++], len = leb(), end = p + len;
    if (id === 0) {
      const n = str();
      sections[`custom ${n}`] = len;
      if (n === "name") while (p < end) {
        const sub = b[p++], subEnd = leb() + p;
        if (sub === 1) for (let i = 0, c = leb(); i < c; i++) { const idx = leb(); names.set(idx, str()); }
        p = subEnd;
      }
    } else {
      sections[id] = len;
      // Imported functions come first in the function index space.
      if (id === 2) for (let i = 0, c = leb(); i < c; i++) {
        str(); str();
        const kind = b[p++];
        if (kind === 0) { leb(); imports++; } else if (kind === 1) { p++; if (b[p++] & 1) leb(); leb(); } else if (kind === 2) { if (b[p++] & 1) leb(); leb(); } else p += 2;
      }
      if (id === 10) for (let i = 0, c = leb(); i < c; i++) { const l = leb(); bodies.push(l); p += l; }
    }
    p = end;
  }
  return { fns: bodies.map((size, i) => ({ name: clean(names.get(i + imports) ?? `f${i + imports}`), size })), sections };
}
// Without the legacy hash suffix and the std crates' [hash] disambiguators.
const clean = (s) => s.replace(/::h[0-9a-f]{16}$/, "").replace(/\[[0-9a-f]{5,}\]/g, "");
const crateOf = (n) => n.match(/^[<&]*(?:mut |dyn )?([a-z_][a-z0-9_]*)::/)?.[1] ?? n.slice(0, 30);
const sum = (fns, key) => { const m = new Map(); for (const f of fns) m.set(key(f.name), (m.get(key(f.name)) ?? 0) + f.size); return m; };
const TOP = Number(process.env.TOP ?? 60);
const show = (title, m, k = TOP) => {
  console.log(`\n${title}`);
  [...m].sort((x, y) => Math.abs(y[1]) - Math.abs(x[1])).slice(0, k).forEach(([n, s]) => console.log(String(s).padStart(8), n));
};
const [fileA, fileB] = process.argv.slice(2);
if (!fileA) { console.error("usage: node benches/wasm_sizes.mjs A.wasm [B.wasm]"); process.exit(2); }
const A = parse(fileA);
const codeA = A.fns.reduce((s, f) => s + f.size, 0);
console.log(`${fileA}: sections (bytes) ${JSON.stringify(A.sections)}; ${A.fns.length} functions, ${codeA} code bytes`);
if (!A.fns.some((f) => !/^f\d+$/.test(f.name))) console.log("no name section: every function is f<index>");
if (!fileB) {
  show("code bytes by crate", sum(A.fns, crateOf), 30);
  show("code bytes by function (copies of one generic summed)", sum(A.fns, (n) => n));
} else {
  const B = parse(fileB);
  const [a, b] = [sum(A.fns, (n) => n), sum(B.fns, (n) => n)];
  const d = new Map([...b].map(([k, v]) => [k, v - (a.get(k) ?? 0)]));
  for (const [k, v] of a) if (!b.has(k)) d.set(k, -v);
  console.log(`${fileB}: ${B.fns.reduce((s, f) => s + f.size, 0) - codeA} code bytes more than ${fileA}`);
  show("B − A by crate", sum([...d].map(([name, size]) => ({ name, size })), crateOf), 30);
  show("B − A by function", d);
}
