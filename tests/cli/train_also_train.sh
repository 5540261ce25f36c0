#!/usr/bin/env bash
# `affmap train --also-train`: a scene given to both --scenes and --also-train is refused before
# anything is loaded (exit 2, the folder named); a good run scores only the --scenes segments,
# in Table II and in the segmentation figures.
# Usage: train_also_train.sh AFFMAP_BINARY
set -euo pipefail
test_name=train-also-train
source "$(dirname "$0")/common.sh"
synth scored 901-902
synth extra 903-904

status=0
"$affmap" train --scenes "$work/scored" --also-train "$work/extra" "$work/scored/scene_0902" \
  --out "$work/m.json" --folds 2 >/dev/null 2>"$work/err" || status=$?
[ "$status" -eq 2 ] || fail "overlap: exit $status, expected 2"
grep -q "scene_0902 is in both --scenes and --also-train" "$work/err" ||
  fail "overlap: no message naming the scene: $(cat "$work/err")"

"$affmap" train --scenes "$work/scored" --out "$work/alone.json" --folds 2 >"$work/alone.txt" 2>/dev/null
"$affmap" train --scenes "$work/scored" --also-train "$work/extra" --out "$work/m.json" --folds 2 \
  --rows-csv "$work/rows.csv" >"$work/out.txt" 2>/dev/null
scored=$(sed -n 's/^Table II: 2-fold cross-validation by scene, \([0-9]*\) segments$/\1/p' "$work/alone.txt")
with_extra=$(sed -n 's/^Table II: 2-fold cross-validation by scene, \([0-9]*\) segments$/\1/p' "$work/out.txt")
[ -n "$scored" ] && [ "$scored" = "$with_extra" ] ||
  fail "scored segments: $scored alone, '$with_extra' with --also-train"
[ "$(($(wc -l <"$work/rows.csv") - 1))" = "$scored" ] || fail "rows.csv holds train-only rows"
# The segmentation figures cover the scored views only: 2 scenes of 2 views.
seg_alone=$(grep '^Segmentation: ' "$work/alone.txt" || true)
seg_extra=$(grep '^Segmentation: ' "$work/out.txt" || true)
case "$seg_alone" in *" segments in 4 views; "*) ;; *)
  fail "segmentation line of 4 views expected, got '$seg_alone'" ;; esac
[ "$seg_alone" = "$seg_extra" ] || fail "segmentation figures count train-only views: '$seg_extra'"
# The model is trained on both sets of scenes.
grep -q '"scene_0903"' "$work/m.json" || fail "the model does not list the extra scenes"
echo "also-train: ok ($scored scored segments)"
