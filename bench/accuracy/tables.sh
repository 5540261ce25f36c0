#!/usr/bin/env bash
# Every row of the README's accuracy tables in one run: Table II's averages (positive class
# P / R, class-weighted W.P / W.R) for the logistic regression and the boosted trees, trained
# and evaluated as the README's commands do. Prints a Markdown table; each command's full
# Table II goes to OUT/<row>.<classifier>.txt.
#
# Usage: bench/accuracy/tables.sh [--affmap BIN] [--shared DIR] [--out DIR]
#                                 [--lr-options JSON] [--gbt-options JSON]
#   --affmap       the affmap binary (default: build/bin/affmap of this checkout)
#   --shared       the folder holding data/synthetic-office and data/mosd-affordance
#                  (default: ../shared beside this checkout)
#   --out          where models, tables and the generated scenes go (default: out/accuracy)
#   --lr-options, --gbt-options   the classifiers' --options for every row, e.g.
#                  '{"positive_weight": 0.8}' (default: none, the classifiers' defaults)
# Reads ../shared/data (labelled scans that are not in the repository). The 60 generated
# scenes are made once in OUT/train (affmap synth --seeds 1-60). About 10 minutes on 2 cores:
# the two classifiers' rows run side by side.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
affmap="$root/build/bin/affmap"
shared="$root/../shared"
out="out/accuracy"
lr_options="{}"
gbt_options="{}"
while (($#)); do
  (($# >= 2)) || { echo "tables.sh: $1 needs a value" >&2; exit 2; }
  case "$1" in
    --affmap) affmap="$2" ;;
    --shared) shared="$2" ;;
    --out) out="$2" ;;
    --lr-options) lr_options="$2" ;;
    --gbt-options) gbt_options="$2" ;;
    *) echo "tables.sh: unknown argument $1 (see the usage at the top of $0)" >&2; exit 2 ;;
  esac
  shift 2
done
[[ -x "$affmap" ]] || { echo "tables.sh: no executable at $affmap (build affmap)" >&2; exit 1; }
office="$shared/data/synthetic-office"
mosd="$shared/data/mosd-affordance"
for set in "$office" "$mosd"; do
  [[ -d "$set" ]] || { echo "tables.sh: $set not found (use --shared)" >&2; exit 1; }
done
mkdir -p "$out"
train="$out/train"
if [[ ! -f "$train/scene_0060/scene.json" ]]; then
  echo "tables.sh: generating 60 scenes in $train" >&2
  "$affmap" synth --out "$train" --seeds 1-60 >/dev/null
fi

# The rows: name, then the arguments after `affmap`. A row that evaluates reads the model the
# row named gen60 wrote. MODEL and CLASSIFIER are filled in per classifier.
rows=(
  "office_cv|train --scenes $office --out MODEL --folds 4 CLASSIFIER"
  "both_cv|train --scenes $office $mosd --out MODEL --folds 4 CLASSIFIER"
  "gen60_cv|train --scenes $train --out GEN60 --folds 4 CLASSIFIER"
  "gen60_office|eval --scenes $office --model GEN60"
  "gen60_mosd|eval --scenes $mosd --model GEN60"
  "office_cv_gen|train --scenes $office --also-train $train --out MODEL --folds 4 CLASSIFIER"
  "both_cv_gen|train --scenes $office $mosd --also-train $train --out MODEL --folds 4 CLASSIFIER"
)

# Runs every row for one classifier (short name, plugin, options), one after another.
run_rows() {
  local short="$1" plugin="$2" options="$3" row name args
  for row in "${rows[@]}"; do
    name="${row%%|*}"
    args="${row#*|}"
    args="${args//MODEL/$out/$name.$short.json}"
    args="${args//GEN60/$out/gen60.$short.json}"
    # shellcheck disable=SC2086  # the row's words split on purpose; paths hold no spaces
    if [[ "$args" == train* ]]; then
      "$affmap" ${args//CLASSIFIER/--classifier $plugin} --options "$options" \
        >"$out/$name.$short.txt" 2>"$out/$name.$short.log"
    else
      "$affmap" $args >"$out/$name.$short.txt" 2>"$out/$name.$short.log"
    fi
  done
}

echo "tables.sh: running 14 rows (about 10 minutes)" >&2
run_rows lr classifier_logreg "$lr_options" &
lr_job=$!
run_rows gbt classifier_gbt "$gbt_options" &
gbt_job=$!
status=0
wait "$lr_job" || status=$?
wait "$gbt_job" || status=$?
((status == 0)) || { echo "tables.sh: a row failed (see $out/*.log)" >&2; exit "$status"; }

# "P / R" or "W.P / W.R" of a row's Average line.
average() { awk -v w="$3" '$1 == "Average" { print (w ? $4 " / " $5 : $2 " / " $3); exit }' \
  "$out/$1.$2.txt"; }
echo "| row | logistic regression | boosted trees | boosted trees W. |"
echo "|---|---|---|---|"
for row in "${rows[@]}"; do
  name="${row%%|*}"
  echo "| $name | $(average "$name" lr 0) | $(average "$name" gbt 0) | $(average "$name" gbt 1) |"
done
echo "(options: logistic regression $lr_options, boosted trees $gbt_options)"
