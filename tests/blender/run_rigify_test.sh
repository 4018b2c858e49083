#!/usr/bin/env bash
# Blender's own rigs, made in Blender with its bundled Rigify (the Human meta-rig, Basic
# Human, and the rig Rigify generates, exported for an engine with deform bones only; each
# as .glb and .fbx), retargeted with no --map; read back by Blender, every limb and the
# spine must point as on reactgan's own humanoid for the same real SBU handshake.
set -euo pipefail
reactgan=$1
source_dir=$2
MAKE_SCRIPT="$source_dir/scripts/make_rigify_rigs.py"
# shellcheck source=rig_test_setup.sh
source "$source_dir/tests/blender/rig_test_setup.sh"
cases=()
for rig in "$work"/rigs/*.glb "$work"/rigs/*.fbx; do
  name=$(basename "$rig" | tr . _)
  "$reactgan" rig "$rig" --json >"$work/$name.json"
  "$reactgan" export --input "$shake" --rig "$rig" --out "$work/$name.glb" >/dev/null
  cases+=(--case "$name" "$work/$name.glb" "$work/$name.json")
done
[ ${#cases[@]} -eq 24 ] || { echo "expected 6 rigs, made $(( ${#cases[@]} / 4 ))" >&2; exit 1; }
# The check can fail: the meta-rig with its arms' map swapped left for right.
python3 - "$work/metarig_glb.json" "$work/swapped.json" <<'PY'
import json, sys
report = json.load(open(sys.argv[1]))
m = report["map"]
for joint in ("shoulder", "elbow", "hand"):
    m["left_" + joint], m["right_" + joint] = m["right_" + joint], m["left_" + joint]
json.dump(report, open(sys.argv[2], "w"))
PY
cases+=(--case swapped_control "$work/metarig_glb.glb" "$work/swapped.json")
blender -b --factory-startup -noaudio --python "$source_dir/tests/blender/check_rig_directions.py" -- \
  --humanoid "$work/humanoid.glb" "${cases[@]}" >"$work/check.log" 2>&1 || true
grep -E "^(ok|FAIL) |failures|Error|Traceback" "$work/check.log" || true
# 12 characters (6 rigs x A, B) pass; the swapped control fails for both characters.
[ "$(grep -c '^ok ' "$work/check.log")" -eq 12 ] || exit 1
[ "$(grep -c '^FAIL swapped_control' "$work/check.log")" -eq 2 ] || exit 1
grep -qx "2 failures" "$work/check.log"
