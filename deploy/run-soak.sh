#!/usr/bin/env bash
# Soak test of affmapd: mixed load at a bounded rate (uploads with the oldest scans deleted beyond
# a window, queries over every read endpoint, label edits) against a fresh server on loopback,
# sampling its resident memory (VmRSS) every 10 s. Passes when no request got a 5xx or went
# unanswered and RSS grew less than 10 % between the end of the warm-up and the end.
# Usage: deploy/run-soak.sh [MINUTES] (10). The warm-up is 2 minutes (a third of the run when
# that is shorter than 6 minutes). Extra arguments after MINUTES go to affmap_soak (e.g.
# --upload-rate 4 --query-rate 80 --label-rate 4 --keep-scans 40 --max-growth-percent 10).
# Environment: AFFMAP_BUILD_DIR (build; the soak client is built there when missing),
# AFFMAPD_BIN (<build>/bin/affmapd), AFFMAP_SOAK_REPORT (<build>/soak-report.json),
# AFFMAP_JOBS (2).
set -euo pipefail
cd "$(dirname "$0")/.."
minutes=${1:-10}
[[ "$minutes" =~ ^[0-9]+$ && "$minutes" -gt 0 ]] || { echo "usage: $0 [MINUTES] [affmap_soak flags]" >&2; exit 2; }
shift || true
build_dir=${AFFMAP_BUILD_DIR:-build}
export AFFMAPD_BIN=${AFFMAPD_BIN:-$(pwd)/$build_dir/bin/affmapd}
soak=$build_dir/tests/affmap_soak
report=${AFFMAP_SOAK_REPORT:-$build_dir/soak-report.json}

if [[ ! -x "$AFFMAPD_BIN" ]]; then
  echo "run-soak: no affmapd at $AFFMAPD_BIN (build it, or set AFFMAPD_BIN)" >&2
  exit 2
fi
if [[ ! -x "$soak" ]]; then
  [[ -f "$build_dir/CMakeCache.txt" ]] || cmake -S . -B "$build_dir" -DAFFMAP_BUILD_BENCH=OFF
  cmake --build "$build_dir" -j "${AFFMAP_JOBS:-2}" --target affmap_soak
fi

seconds=$((minutes * 60))
warmup=120
if (( seconds < 360 )); then warmup=$((seconds / 3)); fi
echo "run-soak: $minutes min against $AFFMAPD_BIN (warm-up $warmup s), report $report"
exec "$soak" --seconds "$seconds" --warmup-seconds "$warmup" --sample-seconds 10 \
  --report "$report" "$@"
