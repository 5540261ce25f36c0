#!/usr/bin/env bash
# `affmap train-grouping`: fits a pair model on generated scenes and writes a grouping model
# file; the pipeline reads it back through "features_context": {"grouping_model_file": ...}, and
# changes what it predicts against the rules alone; a file that is not a grouping model is
# refused with its path named.
# Usage: train_grouping.sh AFFMAP_BINARY
set -euo pipefail
test_name=train-grouping
source "$(dirname "$0")/common.sh"
synth train 911-913
synth test 914

"$affmap" train-grouping --scenes "$work/train" --out "$work/grouping.json" >"$work/out.txt" 2>/dev/null
grep -Eq '^[0-9]+ pairs of 6 views; one object: [0-9.]+ %; the rules agree on [0-9.]+ %' \
  "$work/out.txt" || fail "summary line missing: $(cat "$work/out.txt")"
grep -q '"format":"affmap-grouping-model"' "$work/grouping.json" || fail "no grouping model written"

echo "{\"features_context\": {\"grouping_model_file\": \"$work/grouping.json\"}}" >"$work/own.json"
echo '{"features_context": {"grouping": "rules"}}' >"$work/rules.json"
"$affmap" eval --scenes "$work/test" --config "$work/own.json" >"$work/own.txt" 2>/dev/null ||
  fail "eval with the trained grouping model failed"
"$affmap" eval --scenes "$work/test" --config "$work/rules.json" >"$work/rules.txt" 2>/dev/null
grep -q '^Average' "$work/own.txt" || fail "no Table II with the trained model"
cmp -s "$work/own.txt" "$work/rules.txt" && fail "the trained grouping changed nothing"

echo "{\"features_context\": {\"grouping_model_file\": \"$work/train/scene_0911/scene.json\"}}" \
  >"$work/bad.json"
status=0
"$affmap" eval --scenes "$work/test" --config "$work/bad.json" >/dev/null 2>"$work/err" || status=$?
[ "$status" -ne 0 ] || fail "a scene.json was taken for a grouping model"
grep -q "grouping_model_file $work/train/scene_0911/scene.json" "$work/err" ||
  fail "the refusal does not name the file: $(cat "$work/err")"

echo "train-grouping: ok"
