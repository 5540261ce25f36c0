#!/usr/bin/env bash
# Runs bench_frame once and prints a Markdown table of the medians: per input and stage, affmap
# and the PCL baseline in ms, and the ratio baseline / affmap where both measure the same thing.
# Usage: bench/frame/report.sh [path/to/bench_frame [out.json]]
#        bench/frame/report.sh --from-json out.json   (the table of an earlier run)
# Needs bash, awk and jq (Debian: apt-get install -y jq).
set -euo pipefail

command -v jq >/dev/null || { echo "report.sh: jq not found (apt-get install -y jq)" >&2; exit 1; }
if [[ "${1:-}" == "--from-json" ]]; then
  json="${2:?report.sh: --from-json needs a file}"
else
  here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
  binary="${1:-$here/../../build-bench/bin/bench_frame}"
  json="${2:-$(dirname "$binary")/bench_frame.json}"
  [[ -x "$binary" ]] || { echo "report.sh: no executable at $binary (build bench_frame)" >&2; exit 1; }
  echo "report.sh: running $binary (about two minutes)" >&2
  "$binary" --benchmark_format=json --benchmark_out="$json" --benchmark_out_format=json >/dev/null
fi

# One line per benchmark: name (input/side/stage), median ms or "skip", error message, label.
rows="$(jq -r '
  {"ns": 1e-6, "us": 1e-3, "ms": 1, "s": 1e3} as $to_ms
  | .benchmarks[]
  | select(.aggregate_name == "median" or .error_occurred == true)
  | [(.run_name | split("/")[0:3] | join("/")),
     (if .error_occurred then "skip" else (.real_time * $to_ms[.time_unit] | tostring) end),
     (.error_message // ""), (.label // "")]
  | @tsv' "$json" | awk -F'\t' '!seen[$1]++')"
context="$(jq -r '.context | "\(.num_cpus) CPUs, load average \(.load_avg | map(. * 100 | round / 100)
  | join(" ")) at start; \(.baseline_threads)"' "$json")"

awk -F'\t' -v context="$context" '
  { ms[$1] = $2; error[$1] = $3; label[$1] = $4 }
  function has(name) { return (name in ms) && ms[name] != "skip" }
  function fmt(v) { return sprintf(v < 10 ? "%.2f" : v < 100 ? "%.1f" : "%.0f", v) }
  function cell(name) {
    if (has(name)) return fmt(ms[name])
    if (!(name in ms)) return "-"
    if (!(error[name] in skip_names)) skip_order[++num_skips] = error[name]
    skip_names[error[name]] = skip_names[error[name]] (skip_names[error[name]] == "" ? "" : ", ") name
    return "skipped"
  }
  function ratio(affmap, baseline) {
    return affmap > 0 ? sprintf("%.1f", baseline / affmap) : ""
  }
  function row(input, stage, affmap, baseline, r) {
    printf("| %s | %s | %s | %s | %s |\n", input, stage, affmap, baseline, r)
  }
  END {
    print "| input | stage | affmap (ms) | baseline (ms) | baseline / affmap |"
    print "|---|---|---:|---:|---:|"
    split("office1 synthetic", inputs, " ")
    for (i = 1; i <= 2; ++i) {
      in_ = inputs[i]; a = in_ "/affmap/"; b = in_ "/baseline/"
      row(in_, "decode (file bytes in memory)", cell(a "decode"), "-", "")
      row(in_, "NaN removal", "-", cell(b "nan_removal"), "")
      row(in_, "normals (k = 50, 2 threads)", "-", cell(b "normals"), "")
      row(in_, "region growing", "-", cell(b "region_growing"), "")
      seg = "-"; r = ""
      if (has(b "normals") && has(b "region_growing")) {
        sum = ms[b "normals"] + ms[b "region_growing"]; seg = fmt(sum)
        if (has(a "segment")) r = ratio(ms[a "segment"], sum)
      }
      row(in_, "segmentation: segment + to base / normals + region growing (sum of medians)",
          cell(a "segment"), seg, r)
      row(in_, "features", cell(a "features"), "-", "")
      row(in_, "classify", cell(a "classify"), "-", "")
      whole = "whole frame"
      if ((a "frame") in label && label[a "frame"] != "") whole = whole " (affmap " label[a "frame"] ")"
      r = has(a "frame") && has(b "frame") ? ratio(ms[a "frame"], ms[b "frame"]) : ""
      row(in_, whole, cell(a "frame"), cell(b "frame"), r)
    }
    print ""
    print "Medians of 5 repetitions, wall time. Machine: " context "."
    for (k = 1; k <= num_skips; ++k) print "Skipped (" skip_names[skip_order[k]] "): " skip_order[k]
  }' <<<"$rows"
