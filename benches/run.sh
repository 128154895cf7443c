#!/usr/bin/env bash
# `make bench`: every benchmark piece in one run, on this machine, as one Markdown report.
# Each piece prints a Markdown section (### title + table) on stdout; their chatter goes to
# target/bench/bench.log. The report is also written to target/bench/bench.md.
# On a loaded machine a whole run takes long; two filters keep it to what is asked:
#   BENCH_MAPS=NAME[,NAME…]   the big-map pieces run only the maps whose name holds one
#                             (e.g. BENCH_MAPS=Paris,brc203d,maze,gen-city-1024);
#   BENCH_PIECES=NAME[,NAME…] only these pieces (names as below: detect-native, plan-native,
#                             map-native, …, big-maps, big-maps-wasm, wasm-size, browser,
#                             issue25), e.g. BENCH_PIECES=big-maps,big-maps-wasm,issue25.
# (BIG_ONLY=1 runs only the browser piece's big maps: the generated 1024-cell city always,
# Paris and NewYork when measured.)
set -uo pipefail
cd "$(dirname "$0")/.."
mkdir -p target/bench
log=target/bench/bench.log
out=target/bench/bench.md
: > "$log"
cpu=$(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//')
{
  echo "## turnpath benchmarks"
  echo
  echo "$(date -u +%Y-%m-%d), ${cpu:-unknown CPU}, $(nproc) cores, rustc $(rustc --version | cut -d' ' -f2), node $(node --version), load average $(cut -d' ' -f1-3 /proc/loadavg 2>/dev/null)"
  [ -n "${BENCH_MAPS:-}" ] && echo && echo "Big maps: only those named in BENCH_MAPS=$BENCH_MAPS."
  [ -n "${BENCH_PIECES:-}" ] && echo && echo "Pieces: only BENCH_PIECES=$BENCH_PIECES."
  echo
} | tee "$out"
status=0
# Whether piece NAME runs in this run (BENCH_PIECES).
runs() { [ -z "${BENCH_PIECES:-}" ] || [[ ",$BENCH_PIECES," == *",$1,"* ]]; }
# The big-map pieces' raw figures for the issue 25 table: a piece that runs now replaces its
# file; one left out keeps its last run's (so `BENCH_PIECES=big-maps-wasm,issue25` still judges
# the native figures, and the table says which run each came from).
runs big-maps && rm -f target/bench/big_maps.json
runs big-maps-wasm && rm -f target/bench/wasm_big_maps.json
runs browser && rm -f target/bench/browser_big_maps.json
# A piece that fails (non-zero exit, a crash) is reported with the end of its stderr, and the
# run goes on with the next piece; `make bench` exits non-zero at the end.
err=target/bench/piece.err
piece() { # name, command…
  local name=$1; shift
  runs "$name" || return 0
  echo "== $name: $*" >> "$log"
  # Its stderr into the log as it comes and into $err for the tail (fd 3: its stdout, past
  # the stderr pipe, into the report's).
  { "$@" 2>&1 >&3 3>&- | tee -a "$log" > "$err"; } 3>&1 | tee -a "$log" | sed -n '/^###/,$p' | tee -a "$out"
  local rc=$? how
  if [ "$rc" -ne 0 ]; then
    how="exit code $rc"
    [ "$rc" -gt 128 ] && how="signal SIG$(kill -l $((rc - 128)))"
    {
      echo "(bench piece '$name' failed, $how; the end of its stderr, all of it in $log:)"
      echo
      echo '```'
      tail -n 15 "$err" | cut -c1-300
      echo '```'
    } | tee -a "$out"
    status=1
  fi
  echo | tee -a "$out"
}

# Native (criterion); each bench's main prints its Markdown summary after criterion runs.
piece detect-native cargo bench --bench detect
piece plan-native cargo bench --bench plan
# Picture → path on a 600×500 SLAM-like map (writes the map wasm_map.mjs reads).
piece map-native cargo bench --bench map
# The same workloads in the wasm build under Node.
[ -f benches/wasm_detect.mjs ] && piece detect-wasm node benches/wasm_detect.mjs
[ -f benches/wasm_plan.mjs ] && piece plan-wasm node benches/wasm_plan.mjs
[ -f benches/wasm_map.mjs ] && piece map-wasm node benches/wasm_map.mjs
# Peers measured in the same run.
[ -f benches/opencv_detect.py ] && piece opencv python3 benches/opencv_detect.py
[ -f benches/pyvisgraph_plan.py ] && piece pyvisgraph python3 benches/pyvisgraph_plan.py
# Polyanya (bench-only crate benches/polyanya/), native and wasm32-wasip1, same scenes.
[ -f benches/polyanya_plan.mjs ] && piece polyanya node benches/polyanya_plan.mjs
# Real maps at scale (issue 25): the shared Moving AI maps when ../shared is there, generated
# ones always; the Polyanya peer built natively first, run by the bench on the same free region.
# Without the peer (its build failed: no registry, say) turnpath's figures still run, the
# Polyanya columns empty ("no peer").
big_maps() {
  if cargo build --release --manifest-path benches/polyanya/Cargo.toml >&2; then
    cargo bench --bench big_maps -- --peer benches/polyanya/target/release/polyanya-bench
  else
    echo "note: the Polyanya peer (benches/polyanya) did not build; big maps run without it" >&2
    cargo bench --bench big_maps
  fi
}
piece big-maps big_maps
[ -f benches/wasm_big_maps.mjs ] && piece big-maps-wasm node benches/wasm_big_maps.mjs
# The shipped wasm's size (`make dist` built it above): what a visitor downloads, gzipped
# as served (-n: no name or time in the header), beside wasm-opt -Oz's output, which
# `make pkg` keeps only when it is smaller gzipped.
wasm_size() {
  local shipped=dist/pkg/turnpath_bg.wasm bindgen=target/wasm-opt/in.wasm opt=target/wasm-opt/opt.wasm
  row() { [ -f "$2" ] && printf '| %s | %s | %s |\n' "$1" "$(wc -c < "$2")" "$(gzip -9n < "$2" | wc -c)"; }
  [ -f "$shipped" ] || { echo "no $shipped" >&2; return 1; }
  echo "### wasm size"
  echo
  # The budget's one definition is the Makefile's (WASM_BUDGET_GZ, which `make wasm-size` checks).
  local budget
  budget=$(sed -n 's/^WASM_BUDGET_GZ := *//p' Makefile)
  echo "Bytes of the engine's wasm (\`make dist\`, opt-level s, name section removed); the budget is $((budget / 1024)) KB ($(echo "$budget" | sed ':a;s/\B[0-9]\{3\}\>/,&/;ta') bytes) gzipped (the Makefile's WASM_BUDGET_GZ)."
  echo
  echo "| file | bytes | gzip -9 bytes |"
  echo "|---|---:|---:|"
  row "wasm-bindgen output" "$bindgen"
  row "wasm-opt -Oz output" "$opt"
  row "shipped (dist/pkg/turnpath_bg.wasm)" "$shipped"
  local gz
  gz=$(gzip -9n < "$shipped" | wc -c)
  echo
  echo "Shipped, gzipped: $gz of $budget bytes ($(( (budget - gz) / 1024 )) KB left)."
}
piece wasm-size wasm_size
# The app in headless Chromium.
[ -f benches/browser_bench.mjs ] && piece browser node benches/browser_bench.mjs
# Issue 25's targets in one table, from the big-map pieces' figures above.
piece issue25 node benches/issue25.mjs
echo "report: $out (full log: $log)"
exit $status
