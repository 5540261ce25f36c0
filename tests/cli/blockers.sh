#!/usr/bin/env bash
# `affmap blockers`: on a hand-written scene (a box 0.05 m before a wall, a post 0.07 m to its
# left, a flat tile below the reach band) each push the labels block is named with what blocks
# it and the travel at which it first meets it; a stored label the rules call free is "none";
# no --scenes is a usage error (exit 2), a missing folder a failure (exit 1). On a generated
# scene every blocked push has a blocker, and a first contact within the clearance exactly
# when an object is in the way.
# Usage: blockers.sh AFFMAP_BINARY
set -euo pipefail
test_name=blockers
source "$(dirname "$0")/common.sh"

# labels FORWARD BACKWARD LEFT RIGHT: a labels object (lift and grasp false).
labels() {
  echo "{\"pushable_forward\": $1, \"pushable_backward\": $2, \"pushable_left\": $3," \
    "\"pushable_right\": $4, \"liftable\": false, \"graspable\": false}"
}
# box ID CLASS X Y Z_CENTRE SX SY SZ STATIC LABELS: one object of one box part.
box() {
  echo "{\"id\": $1, \"class\": \"$2\", \"static\": $9, \"labels\": ${10}, \"parts\":" \
    "[{\"type\": \"box\", \"centre\": [$3, $4, $5], \"size\": [$6, $7, $8], \"yaw\": 0}]}"
}
mkdir -p "$work/hand/scene_0001"
no=$(labels false false false false)
cat >"$work/hand/scene_0001/scene.json" <<JSON
{"scene": "scene_0001", "views": [{"file": "view0.pcd",
  "sensor_pose": {"t": [0, 0, 1.3], "q": [0.5, -0.5, 0.5, -0.5]}}],
 "objects": [
  $(box 1 floor 2 0 -0.05 10 10 0.1 true "$no"),
  $(box 2 wall 2.3 0 1.25 0.1 6 2.5 true "$no"),
  $(box 3 box 2.0 0 0.2 0.4 0.4 0.4 false "$(labels false true false false)"),
  $(box 4 post 2.0 0.32 0.15 0.1 0.1 0.3 false "$(labels true true true false)"),
  $(box 5 tile 1.0 -1.0 0.02 0.3 0.3 0.04 false "$no")]}
JSON
"$affmap" blockers --scenes "$work/hand" >"$work/hand.csv"
expected="scene,object,class,label,blockers,contact_m
scene_0001,3,box,pushable_forward,wall:2,0.06
scene_0001,3,box,pushable_left,post:4,0.08
scene_0001,3,box,pushable_right,none,
scene_0001,4,post,pushable_right,box:3,0.08
scene_0001,5,tile,pushable_forward,out of reach,
scene_0001,5,tile,pushable_backward,out of reach,
scene_0001,5,tile,pushable_left,out of reach,
scene_0001,5,tile,pushable_right,out of reach,"
[ "$(cat "$work/hand.csv")" = "$expected" ] ||
  fail "hand-written scene: got
$(cat "$work/hand.csv")
expected
$expected"

synth gen 911
"$affmap" blockers --scenes "$work/gen" >"$work/gen.csv"
[ "$(wc -l <"$work/gen.csv")" -gt 1 ] || fail "generated scene: no blocked push listed"
grep -q ',none,$' "$work/gen.csv" && fail "a generated label the rules call free: $(grep ',none,$' "$work/gen.csv")"
# 0.10: the default profile's block_clearance, the furthest a push sweeps.
bad_contact=$(awk -F, 'NR > 1 && (($5 ~ /:/) != ($6 >= 0.01 && $6 <= 0.10))' "$work/gen.csv")
[ -z "$bad_contact" ] || fail "generated scene: a first contact disagrees with the blockers: $bad_contact"

status=0
"$affmap" blockers >/dev/null 2>"$work/err" || status=$?
[ "$status" -eq 2 ] || fail "no --scenes: exit $status, expected 2"
status=0
"$affmap" blockers --scenes "$work/absent" >/dev/null 2>"$work/err" || status=$?
[ "$status" -eq 1 ] || fail "a missing folder: exit $status, expected 1"
grep -q "absent" "$work/err" || fail "a missing folder: not named: $(cat "$work/err")"
echo "blockers: ok ($(($(wc -l <"$work/gen.csv") - 1)) blocked pushes in the generated scene)"
