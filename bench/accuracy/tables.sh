#!/usr/bin/env bash
# Every row of the README's accuracy tables in one run: Table II's positive-class averages
# (P / R) for the logistic regression and the boosted trees, and the class-weighted ones
# (W.P / W.R) for the boosted trees, trained and evaluated as the README's commands do. Prints
# a Markdown table; each command's full Table II goes to OUT/<row>.<lr|gbt>.txt, its progress
# to OUT/<row>.<lr|gbt>.log, its model to OUT/<row>.<lr|gbt>.json.
#
# Usage: bench/accuracy/tables.sh [--affmap BIN] [--shared DIR] [--out DIR]
#                                 [--lr-options JSON] [--gbt-options JSON] [--prior training|scored]
#   --affmap       the affmap binary (default: build/bin/affmap of this checkout)
#   --shared       the folder holding data/synthetic-office and data/mosd-affordance
#                  (default: ../shared beside this checkout)
#   --out          where everything goes (default: out/accuracy of this checkout); OUT/train is
#                  made again unless an earlier run completed it
#   --lr-options, --gbt-options   one classifier's --options for every row that trains, e.g.
#                  '{"positive_weight": 0.8}' (default: {}, the classifier's defaults)
#   --prior        affmap train's --prior for every row that trains (default: training); it
#                  changes only the rows with --also-train
# Reads ../shared/data (labelled scenes that are not in the repository). The 60 generated scenes
# are made once, in OUT/train (affmap synth --seeds 1-60). About 10 minutes on 2 cores: the two
# classifiers' rows run side by side.
set -euo pipefail

here="$(CDPATH='' cd -- "$(dirname -- "${BASH_SOURCE[0]}")" && pwd)"
root="$(CDPATH='' cd -- "$here/../.." && pwd)"
affmap="$root/build/bin/affmap"
shared="$root/../shared"
out="$root/out/accuracy"
lr_options="{}"
gbt_options="{}"
prior="training"
usage() { sed -n '8,18s/^# \{0,1\}//p' "$0"; }
while (($#)); do
  case "$1" in
    -h | --help) usage; exit 0 ;;
    --affmap | --shared | --out | --lr-options | --gbt-options | --prior) ;;
    *) echo "tables.sh: unknown argument $1" >&2; usage >&2; exit 2 ;;
  esac
  if (($# < 2)) || [[ "$2" == --* ]]; then echo "tables.sh: $1 needs a value" >&2; exit 2; fi
  case "$1" in
    --affmap) affmap="$2" ;;
    --shared) shared="$2" ;;
    --out) out="$2" ;;
    --lr-options) lr_options="$2" ;;
    --gbt-options) gbt_options="$2" ;;
    --prior) prior="$2" ;;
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
# The stamp is written only after synth succeeded: an interrupted run is made again.
if [[ ! -f "$train/.complete" ]]; then
  echo "tables.sh: generating 60 scenes in $train" >&2
  rm -rf "$train"
  "$affmap" synth --out "$train" --seeds 1-60 >/dev/null
  touch "$train/.complete"
fi

rows=(office_cv both_cv gen60_cv gen60_office gen60_mosd office_cv_gen both_cv_gen)

# Sets the array named $3 to the affmap arguments of row $1 for the classifier short name $2
# ("lr" or "gbt"). The eval rows read the model the gen60_cv row wrote.
# shellcheck disable=SC2034  # row_args names the caller's array
row_command() {
  local -n row_args=$3
  local model="$out/$1.$2.json" gen60="$out/gen60_cv.$2.json"
  case "$1" in
    office_cv) row_args=(train --scenes "$office" --out "$model") ;;
    both_cv) row_args=(train --scenes "$office" "$mosd" --out "$model") ;;
    gen60_cv) row_args=(train --scenes "$train" --out "$gen60") ;;
    gen60_office) row_args=(eval --scenes "$office" --model "$gen60") ;;
    gen60_mosd) row_args=(eval --scenes "$mosd" --model "$gen60") ;;
    office_cv_gen) row_args=(train --scenes "$office" --also-train "$train" --out "$model") ;;
    both_cv_gen) row_args=(train --scenes "$office" "$mosd" --also-train "$train" --out "$model") ;;
  esac
}

# Runs every row for one classifier (short name, plugin, options), one after another; stops
# at the first row that fails.
run_rows() {
  local short="$1" plugin="$2" options="$3" name
  local -a args
  for name in "${rows[@]}"; do
    row_command "$name" "$short" args
    if [[ "${args[0]}" == train ]]; then
      args+=(--folds 4 --classifier "$plugin" --options "$options" --prior "$prior")
    fi
    "$affmap" "${args[@]}" >"$out/$name.$short.txt" 2>"$out/$name.$short.log"
  done
}

echo "tables.sh: running 14 rows (about 10 minutes)" >&2
set -m  # each row loop in its own process group, so that an interrupt can stop it
run_rows lr classifier_logreg "$lr_options" &
lr_job=$!
run_rows gbt classifier_gbt "$gbt_options" &
gbt_job=$!
set +m
trap 'kill -- -"$lr_job" -"$gbt_job" 2>/dev/null; exit 130' INT TERM
status=0
wait "$lr_job" || status=$?
wait "$gbt_job" || status=$?
trap - INT TERM
((status == 0)) || { echo "tables.sh: a row failed (see $out/*.log)" >&2; exit "$status"; }

# "P / R" (or "W.P / W.R" when $3 is 1) of a row's Average line; fails when there is none.
average() {
  awk -v w="$3" '$1 == "Average" { print (w ? $4 " / " $5 : $2 " / " $3); found = 1; exit }
                 END { if (!found) exit 1 }' "$out/$1.$2.txt" ||
    { echo "tables.sh: no Average line in $out/$1.$2.txt" >&2; return 1; }
}
echo "| row | logistic regression | boosted trees | boosted trees W. |"
echo "|---|---|---|---|"
for name in "${rows[@]}"; do
  lr=$(average "$name" lr 0)
  gbt=$(average "$name" gbt 0)
  gbt_weighted=$(average "$name" gbt 1)
  echo "| $name | $lr | $gbt | $gbt_weighted |"
done
echo "(options: logistic regression $lr_options, boosted trees $gbt_options; prior $prior)"
