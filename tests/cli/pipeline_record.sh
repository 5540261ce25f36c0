#!/usr/bin/env bash
# The pipeline record of a model file: `affmap train --config` records the configuration it
# trained under, and `affmap predict` / `affmap eval` warn, naming the setting and both values,
# when they run the model under another one; under the same one they say nothing.
# Usage: pipeline_record.sh AFFMAP_BINARY
set -euo pipefail
test_name=pipeline-record
source "$(dirname "$0")/common.sh"
synth train 921-922
synth test 923
echo '{"features_context": {"grouping": "rules"}, "threads": 1}' >"$work/rules.json"

"$affmap" train --scenes "$work/train" --out "$work/model.json" --folds 2 \
  --config "$work/rules.json" >/dev/null 2>&1
grep -q '"grouping": "rules"' "$work/model.json" || fail "the model does not record the grouping"

warning='features_context.grouping: trained with "rules", this run uses its default'
"$affmap" predict --scene "$work/test/scene_0923" --model "$work/model.json" \
  --out "$work/default.json" 2>"$work/default.err"
grep -qF "$warning" "$work/default.err" || fail "predict did not warn: $(cat "$work/default.err")"
"$affmap" eval --scenes "$work/test" --model "$work/model.json" >/dev/null 2>"$work/eval.err"
grep -qF "$warning" "$work/eval.err" || fail "eval did not warn: $(cat "$work/eval.err")"

"$affmap" predict --scene "$work/test/scene_0923" --model "$work/model.json" \
  --config "$work/rules.json" --out "$work/rules_out.json" 2>"$work/rules.err"
grep -q "warning" "$work/rules.err" && fail "warned under the same configuration: $(cat "$work/rules.err")"
cmp -s "$work/default.json" "$work/rules_out.json" && fail "--config changed nothing in predict"

echo "pipeline-record: ok"
