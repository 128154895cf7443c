#!/usr/bin/env bash
# `make fuzz`: fuzz the share-link decoder, the scene JSON reader, the planner, the SVG reader and the
# map readers (PGM, map_server YAML, Moving AI .map), each for a bounded time
# (FUZZ_SECONDS, default 60); then the npm package's entry points (npm.mjs, on pkg/).
# Installs cargo-fuzz (and nightly) if missing; exits non-zero when the fuzzer finds a crash.
set -euo pipefail
cd "$(dirname "$0")"
export PATH="$HOME/.cargo/bin:$PATH"
SECONDS_TO_RUN="${FUZZ_SECONDS:-60}"
if ! cargo fuzz --version >/dev/null 2>&1; then
  echo "installing cargo-fuzz (once)"
  cargo install cargo-fuzz
fi
if ! rustup toolchain list | grep -q '^nightly'; then
  echo "installing the nightly toolchain (libFuzzer needs it)"
  rustup toolchain install nightly --profile minimal
fi
# The corpus persists between runs (git-ignored); decode_link wraps inputs into valid
# zlib streams, so the fuzzer reaches the body parser without seeds; plan_scene turns
# bytes into small scenes on a half-pixel grid (repeated vertices, touching obstacles);
# scene_json feeds raw text to Scene::from_json (refused with a field, or read back equal);
# svg_import and map_readers feed raw bytes, and the same behind a valid root or header.
for target in decode_link scene_json plan_scene svg_import map_readers; do
  mkdir -p "corpus/$target"
  cargo +nightly fuzz run "$target" "corpus/$target" -- \
    -max_total_time="$SECONDS_TO_RUN" -max_len=4096 -print_final_stats=1
done
# The npm entry points: random and invalid arguments at every function and Engine method
# of pkg/index.js (built by `make pkg`), each returning or throwing a clear Error.
FUZZ_SECONDS="$SECONDS_TO_RUN" node npm.mjs
