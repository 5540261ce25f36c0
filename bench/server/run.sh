#!/usr/bin/env bash
# Benchmark of affmapd on loopback: query latency and throughput on a map of many scans, and
# upload throughput of 640 x 480 scans while queries run. Not a test: it prints and saves
# figures, it does not judge them.
#
#   bench/server/run.sh
#
# Environment (all optional):
#   AFFMAPD=path        the server binary (default <repo>/build/bin/affmapd)
#   SCANS=1000          scans uploaded to fill the map
#   STRIDE=4            fill views are the synthetic-office views decimated by this (4: 160x120)
#   DURATION=20         seconds per wrk run
#   MIXED_DURATION=30   seconds of the uploads-while-querying phase
#   RATE=2000           requests/s of the paced runs (the target load)
#   PACED_CONNECTIONS=16  connections of the paced runs (<= the server's http_threads, 16)
#   UPLOAD_WORKERS=1    limits.upload_workers of the server
#   RESULTS_DIR=dir     where results.json and results.md go (default bench/server/results)
#   KEEP=1              keep the temp folder (server log, data, raw reports)
# Needs: wrk (Debian package), curl, jq, python3, openssl.
set -euo pipefail

here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
affmapd="${AFFMAPD:-$repo/build/bin/affmapd}"
scans="${SCANS:-1000}"
stride="${STRIDE:-4}"
duration="${DURATION:-20}"
mixed_duration="${MIXED_DURATION:-30}"
rate="${RATE:-2000}"
upload_workers="${UPLOAD_WORKERS:-1}"
results="${RESULTS_DIR:-$here/results}"
shared="${AFFMAP_SHARED_DATA_DIR:-$repo/../shared/data}"
map="bench"
threads=2
saturation_connections=(16 64)
# Paced runs use no more connections than the server has HTTP threads: cpp-httplib gives each
# keep-alive connection a thread until it closes, so extra connections wait for a thread.
paced_connections="${PACED_CONNECTIONS:-16}"

for tool in wrk curl jq python3 openssl; do
  command -v "$tool" >/dev/null || { echo "run.sh: needs $tool" >&2; exit 2; }
done
[[ -x "$affmapd" ]] || { echo "run.sh: no server binary at $affmapd (set AFFMAPD)" >&2; exit 2; }
[[ -d "$shared/synthetic-office" ]] || { echo "run.sh: no $shared/synthetic-office" >&2; exit 2; }

work="$(mktemp -d /tmp/affmap-bench.XXXXXX)"
server_pid=""
cleanup() {
  if [[ -n "$server_pid" ]] && kill -0 "$server_pid" 2>/dev/null; then
    kill -TERM "$server_pid"
    wait "$server_pid" || true
  fi
  if [[ "${KEEP:-0}" == 1 ]]; then echo "kept $work"; else rm -rf "$work"; fi
}
trap cleanup EXIT

log() { printf '[%s] %s\n' "$(date +%H:%M:%S)" "$*"; }

read_token="bench-read-$(openssl rand -hex 12)"
write_token="bench-write-$(openssl rand -hex 12)"
admin_token="bench-admin-$(openssl rand -hex 12)"
cat >"$work/affmapd.json" <<EOF
{
  "listen": "127.0.0.1:0",
  "data_dir": "$work/data",
  "tokens": [
    {"token": "$read_token", "role": "read", "name": "bench-reader"},
    {"token": "$write_token", "role": "write", "name": "bench-robot"},
    {"token": "$admin_token", "role": "admin", "name": "bench-admin"}
  ],
  "limits": {"upload_workers": $upload_workers, "upload_queue": 64, "http_threads": 16}
}
EOF

# --- Start the server on a free loopback port ------------------------------------------------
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
[[ -n "$url" ]] || { echo "run.sh: the server did not start" >&2; cat "$work/affmapd.log" >&2; exit 1; }
version="$(curl -sS "$url/healthz" | jq -r .version)"
log "serving at $url (affmapd $version)"

# --- Fill the map -----------------------------------------------------------------------------
log "decimating the synthetic-office views by $stride"
python3 "$here/shrink_views.py" --stride "$stride" --out "$work/fill-views" \
  "$shared"/synthetic-office/scene_*/ >/dev/null
log "uploading $scans scans (2 client connections)"
python3 "$here/upload.py" --url "$url" --map "$map" --token "$write_token" \
  --views "$work/fill-views/views.json" --count "$scans" --concurrency 2 --out "$work/fill.json"
curl -sS -H "Authorization: Bearer $read_token" "$url/v1/maps/$map" >"$work/map.json"
log "map: $(jq -c '{num_scans, num_segments, num_objects}' "$work/map.json")"

# --- Queries ----------------------------------------------------------------------------------
declare -A paths=(
  [candidates]="/v1/maps/$map/candidates?affordance=liftable&limit=10"
  [segments]="/v1/maps/$map/segments?limit=100"
)
for name in candidates segments; do
  curl -sS -o "$work/sample-$name.json" -w "%{http_code}" -H "Authorization: Bearer $read_token" \
    "$url${paths[$name]}" >"$work/sample-$name.status"
done

run_wrk() {  # name connections seconds delay_ms report
  local name="$1" connections="$2" seconds="$3" delay_ms="$4" report="$5"
  WRK_TOKEN="$read_token" WRK_DELAY_MS="$delay_ms" WRK_REPORT="$report" \
    wrk -t"$threads" -c"$connections" -d"${seconds}s" --latency -s "$here/report.lua" \
    "$url${paths[$name]}" >"${report%.json}.txt"
}

for name in candidates segments; do
  for connections in "${saturation_connections[@]}"; do
    log "wrk $name: $threads threads, $connections connections, ${duration} s, unpaced"
    run_wrk "$name" "$connections" "$duration" 0 "$work/wrk-$name-c$connections.json"
    log "  $(jq -c '{requests_per_s, latency_ms: {p50: .latency_ms.p50, p99: .latency_ms.p99}, errors}' \
      "$work/wrk-$name-c$connections.json")"
  done
done

# Paced at about $rate requests/s: each connection waits delay_ms between requests; the delay
# is the connection's share of the period less the unpaced median latency.
paced_delay() {  # name
  jq -r --argjson c "$paced_connections" --argjson rate "$rate" \
    '[($c * 1000 / $rate) - .latency_ms.p50 | floor, 1] | max' \
    "$work/wrk-$1-c${saturation_connections[0]}.json"
}
for name in candidates segments; do
  delay_ms="$(paced_delay "$name")"
  log "wrk $name: paced, $paced_connections connections x ${delay_ms} ms delay, ${duration} s"
  run_wrk "$name" "$paced_connections" "$duration" "$delay_ms" "$work/wrk-$name-paced.json"
  log "  $(jq -c '{requests_per_s, latency_ms: {p50: .latency_ms.p50, p99: .latency_ms.p99}, errors}' \
    "$work/wrk-$name-paced.json")"
done

# --- Uploads of 640 x 480 scans while the paced candidate queries run ------------------------
mkdir -p "$work/big-views"
office1="$shared/real/office1.pcd"
if [[ -f "$office1" ]]; then
  cp "$office1" "$work/big-views/office1.pcd"
  # A Kinect level at 1.2 m looking along the base's +x (optical z forward, x right, y down).
  echo '[{"file": "office1.pcd", "width": 640, "height": 480,
          "sensor_pose": {"t": [0, 0, 1.2], "q": [0.5, -0.5, 0.5, -0.5]}}]' \
    >"$work/big-views/views.json"
  big_source="real/office1.pcd"
else
  python3 "$here/shrink_views.py" --stride 1 --out "$work/big-views" \
    "$shared/synthetic-office/scene_0001" >/dev/null
  big_source="synthetic-office/scene_0001 (no real/office1.pcd)"
fi
log "uploads of 640x480 $big_source alone into a new map (5 scans, 1 connection)"
python3 "$here/upload.py" --url "$url" --map "$map-big" --token "$write_token" \
  --views "$work/big-views/views.json" --count 5 --concurrency 1 --first-index 5000 \
  --out "$work/upload-alone.json"

delay_ms="$(paced_delay candidates)"
log "uploads of 640x480 $big_source into map $map for ${mixed_duration} s (2 connections) under paced candidate queries"
WRK_TOKEN="$read_token" WRK_DELAY_MS="$delay_ms" WRK_REPORT="$work/wrk-mixed.json" \
  wrk -t"$threads" -c"$paced_connections" -d"$((mixed_duration + 5))s" --latency \
  -s "$here/report.lua" "$url${paths[candidates]}" >"$work/wrk-mixed.txt" &
wrk_pid=$!
sleep 2
python3 "$here/upload.py" --url "$url" --map "$map" --token "$write_token" \
  --views "$work/big-views/views.json" --duration "$mixed_duration" --concurrency 2 \
  --first-index 6000 --out "$work/upload-mixed.json"
wait "$wrk_pid"
log "  queries: $(jq -c '{requests_per_s, latency_ms: {p50: .latency_ms.p50, p99: .latency_ms.p99}, errors}' \
  "$work/wrk-mixed.json")"

curl -sS "$url/healthz" >"$work/healthz-after.json"
kill -0 "$server_pid" || { echo "run.sh: the server died" >&2; exit 1; }

# --- Results ----------------------------------------------------------------------------------
mkdir -p "$results"
python3 "$here/summarize.py" --work "$work" --out "$results" --affmapd "$affmapd" \
  --version "$version" --threads "$threads" --paced-connections "$paced_connections" \
  --rate "$rate" --stride "$stride" --big-source "$big_source" \
  --upload-workers "$upload_workers"
log "wrote $results/results.md and $results/results.json"
cat "$results/results.md"
