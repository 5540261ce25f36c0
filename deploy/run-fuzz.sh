#!/usr/bin/env bash
# Fuzzes every parser with libFuzzer (clang from Debian): PCD, PLY, LZF, the upload meta JSON,
# the query parameters / request guards, and the octree readers (.bt and snapshots).
# Usage: deploy/run-fuzz.sh [SECONDS_PER_TARGET] (60).
# Builds the fuzzers in build-san/ (clang, ASan + UBSan, deploy/clang-sanitizer-build.sh; the
# folder deploy/run-sanitizers.sh uses, so that CI compiles the libraries once), seeds a
# temporary corpus from tests/fuzz/seeds/ (committed, incl. every past crash) and ../shared/data,
# runs each target for the given time and fails on any crash, leak, timeout or out-of-memory.
# Environment: AFFMAP_FUZZ_BUILD_DIR (build-san), AFFMAP_JOBS (2), AFFMAP_SHARED_DATA_DIR
# (../shared/data), AFFMAP_FUZZ_CORPUS_DIR (kept corpus; default: a temporary folder),
# AFFMAP_FUZZ_TARGETS (space-separated subset).
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
seconds=${1:-60}
[[ "$seconds" =~ ^[0-9]+$ ]] || { echo "usage: $0 [SECONDS_PER_TARGET]" >&2; exit 2; }
build_dir=${AFFMAP_FUZZ_BUILD_DIR:-build-san}
shared=${AFFMAP_SHARED_DATA_DIR:-$repo/../shared/data}
targets=(${AFFMAP_FUZZ_TARGETS:-fuzz_pcd fuzz_ply fuzz_lzf fuzz_scan_meta fuzz_query_params fuzz_octree})

# --- build ---
bash deploy/install-deps.sh
source deploy/clang-sanitizer-build.sh
ensure_clang_sanitizers
start_build=$(date +%s)
configure_clang_sanitizer_build "$build_dir"
cmake --build "$build_dir" -j"${AFFMAP_JOBS:-2}" --target affmap_fuzzers >/dev/null
echo "run-fuzz: built in $(($(date +%s) - start_build)) s" >&2
bin=$build_dir/fuzz

# --- corpus: committed seeds, cut-down shared data, and seeds derived from it ---
if [ -n "${AFFMAP_FUZZ_CORPUS_DIR:-}" ]; then
  corpus=$AFFMAP_FUZZ_CORPUS_DIR
else
  corpus=$(mktemp -d -t affmap-fuzz.XXXXXX)
  trap 'rm -rf "$corpus"' EXIT
fi
for t in "${targets[@]}"; do
  mkdir -p "$corpus/$t"
  cp tests/fuzz/seeds/"$t"/* "$corpus/$t/"
done
# Copies a file into a target's corpus, cut down to its first 64 KB.
add_seed() {
  local target=$1 file=$2
  [ -d "$corpus/$target" ] || return 0
  head -c 65536 "$file" >"$corpus/$target/shared_$(echo "$file" | tr '/' '_' | tail -c 80)"
}
if [ -d "$shared" ]; then
  for f in "$shared"/edge-cases/*.pcd "$shared"/real/*.pcd "$shared"/real/room-views/capture000[12].pcd \
           "$shared"/mosd-affordance/scene_learn[0-3]/view0.pcd; do
    [ -f "$f" ] && add_seed fuzz_pcd "$f"
  done
  for f in "$shared"/edge-cases/*.ply; do [ -f "$f" ] && add_seed fuzz_ply "$f"; done
  for f in "$shared"/mosd-affordance/scene_learn[0-2]/scene.json; do
    [ -f "$f" ] && add_seed fuzz_scan_meta "$f"
  done
  "$bin/fuzz_make_seeds" "$shared" "$corpus" >&2
else
  echo "run-fuzz: $shared not found: committed seeds only" >&2
fi

# --- run ---
artifacts=$build_dir/fuzz-artifacts
mkdir -p "$artifacts"
summary=$build_dir/fuzz-summary.md
{
  echo "| target | seconds | executions | exec/s | coverage (cov) | features (ft) | corpus (files/bytes) | peak RSS MB | result |"
  echo "|---|---|---|---|---|---|---|---|---|"
} >"$summary"
max_len() {
  case $1 in
    fuzz_pcd | fuzz_ply | fuzz_octree) echo 65536 ;;
    fuzz_query_params) echo 32768 ;;
    *) echo 8192 ;;
  esac
}
failed=()
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
for t in "${targets[@]}"; do
  log=$build_dir/$t.log
  echo "run-fuzz: $t for $seconds s" >&2
  set +e
  "$bin/$t" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len="$(max_len "$t")" \
    -print_final_stats=1 -artifact_prefix="$artifacts/$t-" "$corpus/$t" >"$log" 2>&1
  rc=$?
  set -e
  status_line=$(grep -E '^#[0-9]+' "$log" | tail -1 || true)
  field() { echo "$status_line" | grep -oE "$1: [0-9]+" | grep -oE '[0-9]+' || echo "?"; }
  final_stat() { grep -oE "stat::$1: *[0-9]+" "$log" | grep -oE '[0-9]+$' || echo "?"; }
  corp=$(echo "$status_line" | grep -oE 'corp: [0-9]+/[0-9]+[a-zA-Z]*' | cut -d' ' -f2 || echo "?")
  result=ok
  if [ $rc -ne 0 ]; then
    result="FAILED (exit $rc): $(grep -m1 -oE 'ERROR: [^ ]+ [^ ]+|deadly signal|timeout|out-of-memory|FUZZ_CHECK failed[^\n]*' "$log" || true)"
    failed+=("$t")
    grep -E '^(==[0-9]+==ERROR|SUMMARY|FUZZ_CHECK|.*runtime error)' "$log" >&2 || true
    ls "$artifacts/$t-"* >&2 2>/dev/null || true
  fi
  echo "| $t | $seconds | $(final_stat number_of_executed_units) | $(final_stat average_exec_per_sec) | $(field cov) | $(field ft) | $corp | $(final_stat peak_rss_mb) | $result |" >>"$summary"
done
cat "$summary"
if [ ${#failed[@]} -gt 0 ]; then
  echo "run-fuzz: FAILED: ${failed[*]}; inputs in $artifacts/, logs in $build_dir/<target>.log" >&2
  exit 1
fi
echo "run-fuzz: all ${#targets[@]} targets clean" >&2
