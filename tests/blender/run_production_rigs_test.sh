#!/usr/bin/env bash
# Characters as other tools make them (tests/blender/make_production_rigs.py: an FBX with
# Maya-style pre-rotations, a game rig with IK feet and poles hung from the root, VRM 1.0
# and 0.x avatars that only their declaration maps, a Rigify character's deform bones in one
# hierarchy), retargeted with no --map; read back by Blender, every limb and the spine must
# point as on reactgan's own humanoid for a real SBU handshake, the IK rig's legs must follow
# the fit with its IK on, and `reactgan rig` must say what decided each joint.
set -euo pipefail
reactgan=$1
source_dir=$2
MAKE_SCRIPT="$source_dir/tests/blender/make_production_rigs.py"
# shellcheck source=rig_test_setup.sh
source "$source_dir/tests/blender/rig_test_setup.sh"

# The files are what they claim: Assimp, left to itself, puts $AssimpFbx$ helpers between
# the FBX's bones; the IK rig's feet hang from its root.
# (Into files first: grep -q stops reading at the match, and with pipefail assimp's SIGPIPE
# would fail the test whenever it had more to write.)
assimp info "$work/rigs/mixamo_pivots.fbx" >"$work/pivots.txt"
assimp info "$work/rigs/ik_feet.fbx" >"$work/ik_feet.txt"
grep -q 'mixamorig:LeftLeg_\$AssimpFbx\$_PreRotation' "$work/pivots.txt"
grep -q '^    ├╴foot.L' "$work/ik_feet.txt"

cases=()
for rig in mixamo_pivots.fbx ik_feet.fbx avatar_vrm1.vrm avatar_vrm0.vrm rigify_game.fbx rigify_game.glb; do
  name=$(echo "$rig" | tr . _)
  "$reactgan" rig "$work/rigs/$rig" --json >"$work/$name.json"
  "$reactgan" export --input "$shake" --rig "$work/rigs/$rig" --out "$work/$name.glb" >/dev/null
  cases+=(--case "$name" "$work/$name.glb" "$work/$name.json")
done

# What decided each joint: the VRMs' declarations (bone_NN says nothing, and the feet have
# no toes), the structure elsewhere; the IK rig names its four IK bones.
python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
def report(name):
    return json.load(open("%s/%s.json" % (work, name)))
for vrm, version in (("avatar_vrm1_vrm", "VRM 1.0"), ("avatar_vrm0_vrm", "VRM 0.x")):
    r = report(vrm)
    assert r["mapped_by"] == "declared by the file (%s)" % version, r["mapped_by"]
    assert set(r["sources"].values()) == {"declared"}, r["sources"]
for other in ("mixamo_pivots_fbx", "ik_feet_fbx", "rigify_game_fbx", "rigify_game_glb"):
    assert set(report(other)["sources"].values()) == {"structure"}, other
m = report("mixamo_pivots_fbx")["map"]
assert m["left_knee"] == "mixamorig:LeftLeg" and m["left_foot"] == "mixamorig:LeftFoot", m
assert not any("AssimpFbx" in v for v in m.values()), m
ik = report("ik_feet_fbx")["ik_targets"]
assert ik == {"foot.L": "left_knee", "foot.R": "right_knee",
              "knee_pole.L": "left_hip", "knee_pole.R": "right_hip"}, ik
g = report("rigify_game_fbx")["map"]
assert (g["left_shoulder"], g["left_elbow"], g["left_hand"]) == \
    ("DEF-upper_arm.L", "DEF-forearm.L", "DEF-hand.L"), g
assert report("rigify_game_fbx")["ik_targets"] == {}, "a Rigify body has no IK bones outside it"
print("sources ok")
PY

blender -b --factory-startup -noaudio --python "$source_dir/tests/blender/check_rig_directions.py" -- \
  --humanoid "$work/humanoid.glb" "${cases[@]}" >"$work/check.log" 2>&1 || true
grep -E "^(ok|FAIL) |failures|Error|Traceback" "$work/check.log" || true
[ "$(grep -c '^ok ' "$work/check.log")" -eq 12 ] || exit 1  # 6 rigs x A, B
grep -qx "0 failures" "$work/check.log"

blender -b "$work/rigs/ik_feet.blend" -noaudio --python "$source_dir/tests/blender/check_ik_targets.py" -- \
  "$work/ik_feet_fbx.glb" >"$work/ik.log" 2>&1 || true
grep -E "^(ok|FAIL) |failures|Error|Traceback" "$work/ik.log" || true
grep -qx "0 failures" "$work/ik.log"
