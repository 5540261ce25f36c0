#!/usr/bin/env bash
# Uploads every view of a scene folder to an affmapd map, then prints the map's liftable
# candidates.
#
#   upload_scene.sh [-u URL] [-t TOKEN] [-a AFFORDANCE] [-n LIMIT] SCENE_DIR MAP
#
# SCENE_DIR holds scene.json (the views: file and sensor_pose; optionally robot_base_pose) and
# the view files (../shared/spec/affordance-labels.md, "Labelled data formats").
# URL defaults to $AFFMAP_URL or http://127.0.0.1:8080; TOKEN to $AFFMAP_TOKEN (a write token
# when the server has tokens; none needed otherwise).
# Needs bash, curl, and jq (python3 is used instead when jq is missing, or when
# AFFMAP_JSON_TOOL=python3).
# A 503 (queue full or draining) is retried after its Retry-After, up to 5 times.
set -euo pipefail
export LC_NUMERIC=C  # printf %f with a decimal point whatever the locale

url="${AFFMAP_URL:-http://127.0.0.1:8080}"
token="${AFFMAP_TOKEN:-}"
affordance="liftable"
limit=10

usage() {
  sed -n '4,12p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}

while getopts "u:t:a:n:h" opt; do
  case "$opt" in
    u) url="$OPTARG" ;;
    t) token="$OPTARG" ;;
    a) affordance="$OPTARG" ;;
    n) limit="$OPTARG" ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[[ $# -eq 2 ]] || usage
scene_dir="$1"
map="$2"
[[ -f "$scene_dir/scene.json" ]] || { echo "upload_scene: no $scene_dir/scene.json" >&2; exit 2; }
url="${url%/}"

if [[ "${AFFMAP_JSON_TOOL:-}" == python3 ]] && command -v python3 >/dev/null 2>&1; then
  json_tool=python3
elif command -v jq >/dev/null 2>&1; then
  json_tool=jq
elif command -v python3 >/dev/null 2>&1; then
  json_tool=python3
else
  echo "upload_scene: needs jq (or python3)" >&2
  exit 2
fi

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

auth=()
[[ -n "$token" ]] && auth=(-H "Authorization: Bearer $token")

# One line per view: file name, a tab, the ScanMeta JSON of that view.
list_views() {
  local scene_json="$1" name
  name="$(basename "$(cd "$scene_dir" && pwd)")"
  if [[ $json_tool == jq ]]; then
    jq -r --arg scene "$name" '
      (.robot_base_pose // {"t": [0, 0, 0], "q": [1, 0, 0, 0]}) as $base
      | .views[]
      | [.file, ({"sensor_pose": .sensor_pose, "base_pose": (.base_pose // $base),
                  "name": ($scene + "/" + .file)} | tojson)]
      | @tsv' "$scene_json"
  else
    python3 - "$scene_json" "$name" <<'PY'
import json, sys
scene = json.load(open(sys.argv[1]))
base = scene.get("robot_base_pose", {"t": [0, 0, 0], "q": [1, 0, 0, 0]})
for view in scene["views"]:
    meta = {"sensor_pose": view["sensor_pose"], "base_pose": view.get("base_pose", base),
            "name": sys.argv[2] + "/" + view["file"]}
    print(view["file"] + "\t" + json.dumps(meta, separators=(",", ":")))
PY
  fi
}

# Prints one field of a JSON object read from stdin.
json_field() {
  if [[ $json_tool == jq ]]; then
    jq -r ".$1"
  else
    python3 -c "import json,sys; print(json.load(sys.stdin)['$1'])"
  fi
}

# The candidates answer on stdin as an aligned table.
print_candidates() {
  printf '%-4s  %-7s  %-6s  %-5s  %-5s  %-5s  %s\n' rank kind id p H score \
    "centroid x, y, z (map frame, m)"
  if [[ $json_tool == jq ]]; then
    jq -r '.candidates[] | [.rank, .kind, .id, .probability, .entropy, .score, .centroid[]]
      | @tsv'
  else
    python3 -c '
import json, sys
for c in json.load(sys.stdin)["candidates"]:
    print("\t".join(str(v) for v in [c["rank"], c["kind"], c["id"], c["probability"],
                                       c["entropy"], c["score"]] + c["centroid"]))'
  fi | while IFS=$'\t' read -r rank kind id p h score x y z; do
    printf '%-4s  %-7s  %-6s  %.3f  %.3f  %.3f  %.2f, %.2f, %.2f\n' "$rank" "$kind" "$id" "$p" \
      "$h" "$score" "$x" "$y" "$z"
  done
}

# POSTs one view; retries 503 after Retry-After. Prints the 201 body.
upload_view() {
  local file="$1" meta_file="$2" attempt status wait
  for attempt in 1 2 3 4 5 6; do
    status="$(curl -sS "${auth[@]}" -o "$work/body" -D "$work/headers" -w '%{http_code}' \
      -F "cloud=@$scene_dir/$file;type=application/octet-stream" \
      -F "meta=<$meta_file;type=application/json" \
      "$url/v1/maps/$map/scans")"
    if [[ $status == 201 ]]; then
      cat "$work/body"
      return 0
    fi
    if [[ $status == 503 && $attempt -lt 6 ]]; then
      wait="$(tr -d '\r' <"$work/headers" | awk -F': *' 'tolower($1) == "retry-after" {print $2}')"
      sleep "${wait:-1}"
      continue
    fi
    echo "upload_scene: $file: HTTP $status: $(cat "$work/body")" >&2
    return 1
  done
}

echo "uploading $scene_dir to $url/v1/maps/$map (json: $json_tool)"
count=0
while IFS=$'\t' read -r file meta; do
  printf '%s' "$meta" >"$work/meta.json"
  start_us=${EPOCHREALTIME/./}
  answer="$(upload_view "$file" "$work/meta.json")"
  seconds="$(awk -v us=$((${EPOCHREALTIME/./} - start_us)) 'BEGIN {printf "%.2f", us / 1e6}')"
  id="$(json_field id <<<"$answer")"
  points="$(json_field num_points <<<"$answer")"
  segments="$(json_field num_segments <<<"$answer")"
  printf '  %-12s -> scan %s: %s points, %s segments (%s s)\n' "$file" "$id" "$points" \
    "$segments" "$seconds"
  count=$((count + 1))
done < <(list_views "$scene_dir/scene.json")
echo "$count views uploaded"

echo
echo "top $limit $affordance candidates in map $map:"
curl -sS --fail-with-body "${auth[@]}" \
  "$url/v1/maps/$map/candidates?affordance=$affordance&limit=$limit" >"$work/candidates" || {
  echo "upload_scene: candidates: $(cat "$work/candidates")" >&2
  exit 1
}
print_candidates <"$work/candidates"
