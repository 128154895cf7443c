#!/usr/bin/env bash
# `make fuzz`: fuzz the share-link decoder for a bounded time (FUZZ_SECONDS, default 60).
# Installs cargo-fuzz if missing; exits non-zero when the fuzzer finds a crash.
set -euo pipefail
cd "$(dirname "$0")"
export PATH="$HOME/.cargo/bin:$PATH"
SECONDS_TO_RUN="${FUZZ_SECONDS:-60}"
if ! cargo fuzz --version >/dev/null 2>&1; then
  echo "installing cargo-fuzz (once)"
  cargo install cargo-fuzz
fi
mkdir -p corpus/decode_link
# Seed the corpus with a few real links so the fuzzer starts from valid structure.
for seed in seeds/*.txt; do
  [ -e "$seed" ] && cp -n "$seed" corpus/decode_link/ || true
done
cargo +nightly fuzz run decode_link corpus/decode_link -- \
  -max_total_time="$SECONDS_TO_RUN" -max_len=4096 -print_final_stats=1
