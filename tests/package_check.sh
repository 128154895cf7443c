#!/usr/bin/env bash
# The crate as crates.io users get it (issue 15, item 2): the engine builds without the
# CLI's decoders and parser, `cargo package` succeeds, and its file list holds only the
# engine, the CLI and the Rust benches: no tests or their data, no pictures, no web app, no build
# output. Run by `make test` (make package-check).
set -euo pipefail
cd "$(dirname "$0")/.."
CARGO=${CARGO:-cargo}
fail() { echo "package-check: $*" >&2; exit 1; }

$CARGO build --quiet --no-default-features --lib
tree=$($CARGO tree --no-default-features --edges normal --prefix none)
for dep in image clap clap_complete; do
  if grep -q "^$dep v" <<<"$tree"; then fail "the engine alone depends on $dep"; fi
done
grep -q "^image v" <<<"$($CARGO tree --edges normal --prefix none)" || fail "the cli feature lost image"

list=$($CARGO package --list --allow-dirty)
for must in Cargo.toml Cargo.lock src/lib.rs src/bin/turnpath.rs src/scene/svg.rs README.md; do
  grep -qx "$must" <<<"$list" || fail "$must is missing from the package"
done
bad=$(grep -Ei '\.(png|jpe?g|gif|bmp|webp|svg|wasm|mjs|html|css|py)$|^(target|pkg|dist|node_modules|www|docs|fuzz|npm|tests)/' <<<"$list" || true)
[ -z "$bad" ] || fail "files that do not belong in the crate: $(tr '\n' ' ' <<<"$bad")"
$CARGO package --allow-dirty --no-verify --quiet
size=$(wc -c < "target/package/turnpath-$(sed -n 's/^version = "\(.*\)"/\1/p' Cargo.toml | head -1).crate")
echo "package-check: $(wc -l <<<"$list") files, .crate $size bytes; the engine builds without image/clap"
