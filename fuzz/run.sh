#!/usr/bin/env bash
# `make fuzz`: fuzz the share-link decoder, the scene JSON reader, the planner, the SVG reader and the
# map readers (PGM, map_server YAML, Moving AI .map), each for a bounded time
# (FUZZ_SECONDS, default 60); then the npm package's entry points (npm.mjs, on pkg/).
# Installs nightly if missing; exits non-zero when the fuzzer finds a crash.
set -euo pipefail
cd "$(dirname "$0")"
export PATH="$HOME/.cargo/bin:$PATH"
SECONDS_TO_RUN="${FUZZ_SECONDS:-60}"
if ! rustup toolchain list | grep -q '^nightly'; then
  echo "installing the nightly toolchain (libFuzzer needs it)"
  rustup toolchain install nightly --profile minimal
fi
# With cargo-fuzz when it is there; else the same coverage flags cargo-fuzz passes (without
# its address sanitizer) and the targets run as they are, so no install is needed.
if cargo fuzz --version >/dev/null 2>&1; then
  run() { cargo +nightly fuzz run "$1" "corpus/$1" -- "${@:2}"; }
else
  export RUSTFLAGS="-Cpasses=sancov-module -Cllvm-args=-sanitizer-coverage-level=4 \
-Cllvm-args=-sanitizer-coverage-inline-8bit-counters -Cllvm-args=-sanitizer-coverage-pc-table \
-Cllvm-args=-sanitizer-coverage-trace-compares --cfg fuzzing -Cdebug-assertions -Coverflow-checks"
  host=$(rustc -vV | sed -n "s/^host: //p")
  cargo +nightly build --release --bins --target "$host"
  mkdir -p artifacts
  run() { "target/$host/release/$1" "corpus/$1" -artifact_prefix="artifacts/$1-" "${@:2}"; }
fi
# The corpus persists between runs (git-ignored); decode_link wraps inputs into valid
# zlib streams, so the fuzzer reaches the body parser without seeds; plan_scene turns
# bytes into small scenes on a half-pixel grid (repeated vertices, touching obstacles);
# scene_json feeds raw text to Scene::from_json (refused with a field, or read back equal);
# svg_import and map_readers feed raw bytes, and the same behind a valid root or header.
for target in decode_link scene_json plan_scene svg_import map_readers; do
  mkdir -p "corpus/$target"
  run "$target" -max_total_time="$SECONDS_TO_RUN" -max_len=4096 -print_final_stats=1
done
# The npm entry points: random and invalid arguments at every function and Engine method
# of pkg/index.js (built by `make pkg`), each returning or throwing a clear Error.
FUZZ_SECONDS="$SECONDS_TO_RUN" node npm.mjs
