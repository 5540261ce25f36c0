#!/usr/bin/env bash
# `affmap train --options '{"monotone": ...}'` with the boosted trees: a misspelt feature is
# refused by name (exit 2) before any scene is segmented; "physical" trains, and the model
# records the constraints as the plugin's arrays, one per label of one sign per feature.
# Usage: train_monotone.sh AFFMAP_BINARY
set -euo pipefail
test_name=train-monotone
source "$(dirname "$0")/common.sh"
synth scenes 905-906

status=0
"$affmap" train --scenes "$work/scenes" --out "$work/m.json" --folds 2 --classifier classifier_gbt \
  --options '{"monotone": {"liftable": {"lift_log_hitz": -1}}}' >/dev/null 2>"$work/err" ||
  status=$?
[ "$status" -eq 2 ] || fail "misspelt feature: exit $status, expected 2"
grep -q "monotone.liftable: no feature named 'lift_log_hitz'" "$work/err" ||
  fail "misspelt feature: no message naming it: $(cat "$work/err")"
grep -q "segments so far" "$work/err" && fail "the scenes were segmented before the refusal"

"$affmap" train --scenes "$work/scenes" --out "$work/m.json" --folds 2 --classifier classifier_gbt \
  --options '{"monotone": "physical", "num_trees": 10}' >/dev/null 2>/dev/null
signs=$(tr -d ' \n' <"$work/m.json" | grep -o '"monotone":\[\[[-0-9,]*\]' | head -1 || true)
[ -n "$signs" ] || fail "the model records no monotone arrays"
case "$signs" in *-1*) ;; *) fail "the first label's array has no falling feature: $signs" ;; esac
echo "monotone: ok"
