#!/usr/bin/env bash
# `affmap train --model-per-also-train`: with one --also-train folder, or given a value, it is
# refused (exit 2, the flag named); with two it writes a format_version 2 model of two members,
# scores the same --scenes segments as without, and `affmap predict` uses that model.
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
count() { sed -n 's/^Table II: 2-fold cross-validation by scene, \([0-9]*\) segments$/\1/p' "$1"; }
[ -n "$(count "$work/one.txt")" ] && [ "$(count "$work/one.txt")" = "$(count "$work/m.txt")" ] ||
  fail "scored segments: $(count "$work/one.txt") alone, $(count "$work/m.txt") with members"

"$affmap" predict --scene "$work/scored/scene_0901" --model "$work/m.json" \
  --out "$work/p.json" 2>/dev/null
grep -q '"pushable_forward"' "$work/p.json" || fail "predict with members wrote no probabilities"
echo "members: ok ($(count "$work/m.txt") scored segments)"
