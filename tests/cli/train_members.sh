#!/usr/bin/env bash
# `affmap train --model-per-also-train`: with one --also-train folder, or given a value, it is
# refused (exit 2, the flag named), and so is a member folder without labelled segments (exit 1);
# with two it writes a format_version 2 model of two members, and `affmap predict` uses both.
# Usage: train_members.sh AFFMAP_BINARY
set -euo pipefail
test_name=train-members
source "$(dirname "$0")/common.sh"
synth scored 901-902
synth first 903
synth second 904

status=0
"$affmap" train --scenes "$work/scored" --also-train "$work/first" --model-per-also-train \
  --out "$work/m.json" --folds 2 >/dev/null 2>"$work/err" || status=$?
[ "$status" -eq 2 ] || fail "one folder: exit $status, expected 2"
grep -q -- "--model-per-also-train needs two or more --also-train folders" "$work/err" ||
  fail "one folder: no message naming the flag: $(cat "$work/err")"

status=0
"$affmap" train --scenes "$work/scored" --also-train "$work/first" --model-per-also-train \
  "$work/second" --out "$work/m.json" --folds 2 >/dev/null 2>"$work/err" || status=$?
[ "$status" -eq 2 ] || fail "a value: exit $status, expected 2"
grep -q -- "--model-per-also-train takes no value" "$work/err" ||
  fail "a value: no message naming the flag: $(cat "$work/err")"

# A member folder with no labelled segments (its objects' ids match no label) is refused, named.
cp -r "$work/second" "$work/unlabelled"
sed -i 's/"id": \([0-9]*\)/"id": 9\1/' "$work/unlabelled/scene_0904/scene.json"
status=0
"$affmap" train --scenes "$work/scored" --also-train "$work/first" "$work/unlabelled" \
  --model-per-also-train --out "$work/m.json" --folds 0 >/dev/null 2>"$work/err" || status=$?
[ "$status" -eq 1 ] || fail "unlabelled member: exit $status, expected 1"
grep -q -- "--also-train $work/unlabelled: no labelled segments" "$work/err" ||
  fail "unlabelled member: no message naming the folder: $(cat "$work/err")"

"$affmap" train --scenes "$work/scored" --also-train "$work/first" "$work/second" \
  --out "$work/one.json" --folds 2 >"$work/one.txt" 2>/dev/null
"$affmap" train --scenes "$work/scored" --also-train "$work/first" "$work/second" \
  --model-per-also-train --out "$work/m.json" --folds 2 >"$work/m.txt" 2>/dev/null
grep -q '"format_version": 1' "$work/one.json" || fail "one model: not format_version 1"
grep -q '"members"' "$work/one.json" && fail "one model has members"
grep -q '"format_version": 2' "$work/m.json" || fail "members: not format_version 2"
# Two classifier objects, the members (parameters is not repeated).
classifiers=$(tr -d ' \n' <"$work/m.json" | grep -o '"model":"logistic_regression"' | wc -l)
[ "$classifiers" -eq 2 ] || fail "members: $classifiers classifier objects, expected 2"
grep -q '"scene_0903"' "$work/m.json" && grep -q '"scene_0904"' "$work/m.json" ||
  fail "members: the model does not list both folders' scenes"

# Member 2 is used: a model of member 1 alone (the scored scenes and the first folder, the same
# options) predicts otherwise than the model of both.
"$affmap" train --scenes "$work/scored" --also-train "$work/first" --out "$work/first.json" \
  --folds 0 >/dev/null 2>&1
for model in m first; do
  "$affmap" predict --scene "$work/scored/scene_0901" --model "$work/$model.json" \
    --out "$work/p_$model.json" 2>/dev/null
done
grep -q '"pushable_forward"' "$work/p_m.json" || fail "predict with members wrote no probabilities"
# The output without its timings, which differ from run to run.
without_timings() { sed 's/"timings_ms":{[^}]*}//g' "$1"; }
[ "$(without_timings "$work/p_m.json")" = "$(without_timings "$work/p_first.json")" ] &&
  fail "members predict exactly as member 1 alone: member 2 unused"
echo "members: ok"
