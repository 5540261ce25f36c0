#!/usr/bin/env bash
# Scale curve of affmapd: query latency and resident memory against the scans in one map.
# One server fills map `scale` step by step (10, 100, 1,000, 10,000 scans by default) with small
# synthetic scans and, at each step, records its memory (VmRSS and VmHWM of /proc/PID/status)
# and runs short wrk loads on candidates and segments: unpaced, then paced to about RATE
# requests/s. Not a test: it writes figures, it judges nothing.
#
#   bench/scale/server_scale.sh OUT.json
#
# Environment (all optional):
#   AFFMAPD=path      the server binary (default <repo>/build-bench/bin/affmapd)
#   SIZES="10 100 1000 10000"   the scan counts measured, ascending
#   STRIDE=8          fill views: the synthetic-office views decimated by this (8: 80 x 60)
#   UNPACED=5         seconds of each unpaced wrk run (16 connections)
#   DURATION=10       seconds of each paced wrk run
#   RATE=2000         requests/s of the paced runs
#   SETTLE=3          seconds waited after a fill step before measuring (octree insertion of
#                     the last scan runs after its answer)
#   STEP_BUDGET=600   seconds of uploading allowed per step: a step that runs out measures the
#                     scans it reached and is marked capped (uploads slow down as the map grows)
#   CHUNK=100         uploads per upload.py call (the budget is checked between calls)
#   KEEP=1            keep the temp folder
# Needs: wrk, curl, jq, python3, openssl; reuses bench/server's upload.py, shrink_views.py and
# report.lua.
set -euo pipefail

out="${1:?usage: server_scale.sh OUT.json}"
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
server_dir="$repo/bench/server"
affmapd="${AFFMAPD:-$repo/build-bench/bin/affmapd}"
read -r -a sizes <<<"${SIZES:-10 100 1000 10000}"
stride="${STRIDE:-8}"
unpaced="${UNPACED:-5}"
duration="${DURATION:-10}"
rate="${RATE:-2000}"
settle="${SETTLE:-3}"
step_budget="${STEP_BUDGET:-600}"
chunk="${CHUNK:-100}"
shared="${AFFMAP_SHARED_DATA_DIR:-$repo/../shared/data}"
map="scale"
connections=16

for tool in wrk curl jq python3 openssl; do
  command -v "$tool" >/dev/null || { echo "server_scale.sh: needs $tool" >&2; exit 2; }
done
[[ -x "$affmapd" ]] || { echo "server_scale.sh: no server binary at $affmapd" >&2; exit 2; }
if [[ ! -d "$shared/synthetic-office" ]]; then
  echo "server_scale.sh: no $shared/synthetic-office" >&2
  exit 2
fi

work="$(mktemp -d /tmp/affmap-scale.XXXXXX)"
server_pid=""
cleanup() {
  if [[ -n "$server_pid" ]] && kill -0 "$server_pid" 2>/dev/null; then
    kill -TERM "$server_pid"
    wait "$server_pid" || true
  fi
  if [[ "${KEEP:-0}" == 1 ]]; then echo "kept $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT
log() { printf '[%s] scale: %s\n' "$(date +%H:%M:%S)" "$*" >&2; }

read_token="scale-read-$(openssl rand -hex 12)"
write_token="scale-write-$(openssl rand -hex 12)"
cat >"$work/affmapd.json" <<EOF
{
  "listen": "127.0.0.1:0",
  "data_dir": "$work/data",
  "tokens": [
    {"token": "$read_token", "role": "read", "name": "scale-reader"},
    {"token": "$write_token", "role": "write", "name": "scale-robot"}
  ],
  "limits": {"upload_workers": 1, "upload_queue": 64, "http_threads": 16}
}
EOF

log "starting $affmapd"
"$affmapd" --config "$work/affmapd.json" 2>"$work/affmapd.log" &
server_pid=$!
url=""
for _ in $(seq 600); do
  url="$(sed -n 's/^affmapd: serving \(http:[^ ]*\) from .*/\1/p' "$work/affmapd.log")"
  [[ -n "$url" ]] && break
  kill -0 "$server_pid" 2>/dev/null || { cat "$work/affmapd.log" >&2; exit 1; }
  sleep 0.1
done
[[ -n "$url" ]] || { echo "server_scale.sh: the server did not start" >&2; exit 1; }
version="$(curl -sS "$url/healthz" | jq -r .version)"
log "serving at $url (affmapd $version)"

python3 "$server_dir/shrink_views.py" --stride "$stride" --out "$work/views" \
  "$shared"/synthetic-office/scene_*/ >/dev/null
view_size="$(jq -r '.[0] | "\(.width)x\(.height)"' "$work/views/views.json")"

declare -A paths=(
  [candidates]="/v1/maps/$map/candidates?affordance=liftable&limit=10"
  [segments]="/v1/maps/$map/segments?limit=100"
)
run_wrk() {  # path seconds delay_ms report
  WRK_TOKEN="$read_token" WRK_DELAY_MS="$3" WRK_REPORT="$4" \
    wrk -t2 -c"$connections" -d"$2s" --latency -s "$server_dir/report.lua" "$url$1" \
    >"${4%.json}.txt"
}
memory_kb() {  # field of /proc/PID/status, in kB
  awk -v field="$1:" '$1 == field { print $2 }' "/proc/$server_pid/status"
}

steps="$work/steps.jsonl"
: >"$steps"
done_scans=0
for size in "${sizes[@]}"; do
  # Fill in chunks until the step's size or its time budget is reached.
  log "uploading $((size - done_scans)) scans of $view_size (to $size, budget ${step_budget} s)"
  step_start=$SECONDS
  : >"$work/fill-$size.jsonl"
  while ((done_scans < size && SECONDS - step_start < step_budget)); do
    count=$((size - done_scans < chunk ? size - done_scans : chunk))
    python3 "$server_dir/upload.py" --url "$url" --map "$map" --token "$write_token" \
      --views "$work/views/views.json" --count "$count" --concurrency 2 \
      --first-index "$done_scans" --out "$work/fill-chunk.json" >&2 || true
    [[ -f "$work/fill-chunk.json" ]] || echo '{"uploads": 0}' >"$work/fill-chunk.json"
    jq -c . "$work/fill-chunk.json" >>"$work/fill-$size.jsonl"
    uploaded="$(jq .uploads "$work/fill-chunk.json")"
    rm -f "$work/fill-chunk.json"
    ((uploaded > 0)) || { log "no upload succeeded in a chunk: stopping the fill"; break; }
    done_scans=$((done_scans + uploaded))
  done
  # The step's fill: all its chunks together, and the rate of its last chunk.
  jq -s --argjson target "$size" --argjson reached "$done_scans" \
    'if length == 0 then null else
     {target_scans: $target, reached_scans: $reached, capped: ($reached < $target),
      uploads: (map(.uploads) | add), seconds: (map(.seconds) | add),
      uploads_per_s: ((map(.uploads) | add) / ([(map(.seconds) | add), 0.001] | max)),
      last_chunk_uploads_per_s: .[-1].uploads_per_s, last_chunk_latency_ms: .[-1].latency_ms,
      failures: (map(.failures) | add), retries_503: (map(.retries_503) | add)} end' \
    "$work/fill-$size.jsonl" >"$work/fill-$size.json"
  if ((done_scans < size)); then log "step $size capped at $done_scans scans"; fi
  sleep "$settle"
  rss_kb="$(memory_kb VmRSS)"
  hwm_kb="$(memory_kb VmHWM)"
  curl -sS -H "Authorization: Bearer $read_token" "$url/v1/maps/$map" >"$work/map-$size.json"
  for name in candidates segments; do
    # Warm-up (the first query after an upload may rebuild a cached ranking), then unpaced.
    curl -sS -o /dev/null -H "Authorization: Bearer $read_token" "$url${paths[$name]}"
    run_wrk "${paths[$name]}" "$unpaced" 0 "$work/wrk-$name-$size-unpaced.json"
    delay_ms="$(jq -r --argjson c "$connections" --argjson rate "$rate" \
      '[($c * 1000 / $rate) - .latency_ms.p50 | floor, 1] | max' \
      "$work/wrk-$name-$size-unpaced.json")"
    run_wrk "${paths[$name]}" "$duration" "$delay_ms" "$work/wrk-$name-$size-paced.json"
    summary='{requests_per_s, p50: .latency_ms.p50, p99: .latency_ms.p99}'
    log "$done_scans scans, $name:" \
      "unpaced $(jq -c "$summary" "$work/wrk-$name-$size-unpaced.json")," \
      "paced $(jq -c "$summary" "$work/wrk-$name-$size-paced.json")"
  done
  jq -c -n --argjson scans "$done_scans" --argjson target "$size" \
    --argjson rss_kb "$rss_kb" --argjson hwm_kb "$hwm_kb" \
    --slurpfile map "$work/map-$size.json" \
    --slurpfile fill "$work/fill-$size.json" \
    --slurpfile cu "$work/wrk-candidates-$size-unpaced.json" \
    --slurpfile cp "$work/wrk-candidates-$size-paced.json" \
    --slurpfile su "$work/wrk-segments-$size-unpaced.json" \
    --slurpfile sp "$work/wrk-segments-$size-paced.json" \
    '{scans: $scans, target_scans: $target, capped: ($scans < $target),
      rss_mb: ($rss_kb / 1024), peak_rss_mb: ($hwm_kb / 1024),
      num_segments: $map[0].num_segments, num_objects: $map[0].num_objects, fill: $fill[0],
      candidates: {unpaced: $cu[0], paced: $cp[0]}, segments: {unpaced: $su[0], paced: $sp[0]}}' \
    >>"$steps"
  log "$done_scans scans: RSS $((rss_kb / 1024)) MB," \
    "$(jq -c '{num_segments, num_objects}' "$work/map-$size.json")"
done

kill -0 "$server_pid" || { echo "server_scale.sh: the server died" >&2; exit 1; }
mkdir -p "$(dirname "$out")"
jq -s --arg version "$version" --arg view_size "$view_size" --argjson stride "$stride" \
  --argjson rate "$rate" --argjson connections "$connections" \
  --argjson unpaced "$unpaced" --argjson duration "$duration" \
  --argjson step_budget "$step_budget" \
  '{affmapd_version: $version, view_size: $view_size, stride: $stride,
    step_budget_s: $step_budget,
    paced_target_requests_per_s: $rate, connections: $connections, wrk_threads: 2,
    unpaced_seconds: $unpaced, paced_seconds: $duration, steps: .}' "$steps" >"$out"
log "wrote $out"
