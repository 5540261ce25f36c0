#!/usr/bin/env bash
# `affmap train --also-train`: a scene given to both --scenes and --also-train is refused before
# anything is loaded (exit 2, the folder named); a good run scores only the --scenes segments,
# in Table II and in the segmentation figures.
# Usage: train_also_train.sh AFFMAP_BINARY
set -euo pipefail
affmap=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$affmap" synth --out "$work/scored" --seeds 901-902 2>/dev/null
"$affmap" synth --out "$work/extra" --seeds 903-904 2>/dev/null

status=0
"$affmap" train --scenes "$work/scored" --also-train "$work/extra" "$work/scored/scene_0902" \
  --out "$work/m.json" --folds 2 >/dev/null 2>"$work/err" || status=$?
[ "$status" -eq 2 ] || { echo "overlap: exit $status, expected 2" >&2; exit 1; }
grep -q "scene_0902 is in both --scenes and --also-train" "$work/err" ||
  { echo "overlap: no message naming the scene:" >&2; cat "$work/err" >&2; exit 1; }

"$affmap" train --scenes "$work/scored" --out "$work/alone.json" --folds 2 >"$work/alone.txt" 2>/dev/null
"$affmap" train --scenes "$work/scored" --also-train "$work/extra" --out "$work/m.json" --folds 2 \
  --rows-csv "$work/rows.csv" >"$work/out.txt" 2>/dev/null
scored=$(sed -n 's/^Table II: 2-fold cross-validation by scene, \([0-9]*\) segments$/\1/p' "$work/alone.txt")
with_extra=$(sed -n 's/^Table II: 2-fold cross-validation by scene, \([0-9]*\) segments$/\1/p' "$work/out.txt")
[ -n "$scored" ] && [ "$scored" = "$with_extra" ] ||
  { echo "scored segments: $scored alone, '$with_extra' with --also-train" >&2; exit 1; }
[ "$(($(wc -l <"$work/rows.csv") - 1))" = "$scored" ] ||
  { echo "rows.csv holds train-only rows" >&2; exit 1; }
# The segmentation figures cover the scored views only: 2 scenes of 2 views.
seg_alone=$(grep '^Segmentation: ' "$work/alone.txt" || true)
seg_extra=$(grep '^Segmentation: ' "$work/out.txt" || true)
case "$seg_alone" in *" segments in 4 views; "*) ;; *)
  echo "segmentation line of 4 views expected, got '$seg_alone'" >&2; exit 1 ;; esac
[ "$seg_alone" = "$seg_extra" ] ||
  { echo "segmentation figures count train-only views: '$seg_extra'" >&2; exit 1; }
# The model is trained on both sets of scenes.
grep -q '"scene_0903"' "$work/m.json" || { echo "model does not list the extra scenes" >&2; exit 1; }
echo "also-train: ok ($scored scored segments)"
