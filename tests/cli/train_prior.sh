#!/usr/bin/env bash
# `affmap train --prior`: a value other than training or scored is refused by name (exit 2)
# before any scene is segmented, and so is scored with balanced classes. By default the model
# file's log_odds_offsets are all zero; with --prior scored and --also-train scenes they are the
# shift to the scored scenes' label frequencies, which differ from the mix's.
# Usage: train_prior.sh AFFMAP_BINARY
set -euo pipefail
test_name=train-prior
source "$(dirname "$0")/common.sh"
synth scored 907-908
synth extra 909-910

status=0
"$affmap" train --scenes "$work/scored" --out "$work/m.json" --prior median >/dev/null \
  2>"$work/err" || status=$?
[ "$status" -eq 2 ] || fail "--prior median: exit $status, expected 2"
grep -q "prior must be training or scored, not 'median'" "$work/err" ||
  fail "--prior median: no message naming it: $(cat "$work/err")"
grep -q "segments so far" "$work/err" && fail "the scenes were segmented before the refusal"

status=0
"$affmap" train --scenes "$work/scored" --out "$work/m.json" --prior scored \
  --options '{"balance_classes": true}' >/dev/null 2>"$work/err" || status=$?
[ "$status" -eq 2 ] || fail "--prior scored with balance_classes: exit $status, expected 2"
grep -q "balance_classes" "$work/err" || fail "balance_classes: not named: $(cat "$work/err")"

# The offsets as one line of six numbers.
offsets() { tr -d ' \n' <"$1" | grep -o '"log_odds_offsets":\[[^]]*\]' | sed 's/.*\[//; s/\]//'; }
"$affmap" train --scenes "$work/scored" --also-train "$work/extra" --out "$work/mix.json" \
  --folds 2 >/dev/null 2>&1
[ "$(offsets "$work/mix.json")" = "0.0,0.0,0.0,0.0,0.0,0.0" ] ||
  fail "default prior: offsets $(offsets "$work/mix.json"), expected zeros"
"$affmap" train --scenes "$work/scored" --also-train "$work/extra" --out "$work/scored.json" \
  --folds 2 --prior scored >/dev/null 2>&1
shifted=$(offsets "$work/scored.json")
echo "$shifted" | grep -Eq '^[-0-9.e,]+$' || fail "no offsets in the model: '$shifted'"
[ "$shifted" != "0.0,0.0,0.0,0.0,0.0,0.0" ] || fail "--prior scored: the offsets are all zero"
echo "prior: ok ($shifted)"
