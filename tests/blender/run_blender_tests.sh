#!/usr/bin/env bash
# Runs tests/blender/test_addon.py in Debian's Blender, headless, on files reactgan makes
# from a real SBU sequence (a synthetic one when the data is not here).
set -euo pipefail
reactgan=$1
addon_zip=$2
source_dir=$3
command -v blender >/dev/null || { echo "blender is not installed: run scripts/setup.sh" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sbu=${REACTGAN_SBU_DIR:-$source_dir/../shared/data/sbu}
input="$sbu/s01s02/03/002/skeleton_pos.txt"  # a kick whose first skeleton kicks
if [ ! -f "$input" ]; then
  "$reactgan" synth --out "$work/synthetic" --per-class 1 --classes kick >/dev/null
  input="$work/synthetic/s01s02/03/001/skeleton_pos.txt"
fi
"$reactgan" export --input "$input" --out "$work/kick.glb" >/dev/null
"$reactgan" export --input "$input" --out "$work/kick.bvh" >/dev/null
# A handshake for the reactor tests (fold 1, held out from the shipped model's training).
shake="$sbu/s01s02/05/001/skeleton_pos.txt"
if [ ! -f "$shake" ]; then
  "$reactgan" synth --out "$work/synthetic-shake" --per-class 1 --classes shake >/dev/null
  shake="$work/synthetic-shake/s01s02/05/001/skeleton_pos.txt"
fi
"$reactgan" export --input "$shake" --out "$work/shake.glb" >/dev/null
# The same handshake on Blender's own Rigify Human meta-rig, made here in Blender.
export BLENDER_USER_SCRIPTS="$work/user-scripts"
export BLENDER_USER_CONFIG="$work/user-config"
blender -b --factory-startup -noaudio --python "$source_dir/scripts/make_rigify_rigs.py" -- \
  "$work/rigs" >"$work/rigs.log" 2>&1 || { tail -20 "$work/rigs.log"; exit 1; }
"$reactgan" export --input "$shake" --rig "$work/rigs/metarig.fbx" --out "$work/shake_rigify.glb" >/dev/null
# What the CLI answers for A's BVH: Generate must give the same reaction.
"$reactgan" react --input "$work/kick_A.bvh" --contacts --out "$work/reference.json" >/dev/null
# The shipped lively model by its name, as Generate's Reaction "Lively" names it.
"$reactgan" react --model sbu-lively --input "$work/kick_A.bvh" --contacts --out "$work/lively.json" >/dev/null
# The CLI's sample 2 of 3 from the shipped sampler: Generate's variation 2 must be the same.
sampler="$source_dir/models/sbu-fold1-sampler"
"$reactgan" react --model "$sampler" --input "$work/kick_A.bvh" --contacts --samples 3 --seed 2 \
  --out "$work/sampled.json" >/dev/null
frames=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['a']))" "$work/reference.json")
# The add-on is installed into a private user-scripts folder, never the user's own.
export BLENDER_USER_SCRIPTS="$work/user-scripts"
export BLENDER_USER_CONFIG="$work/user-config"
# Blender's exit code does not carry sys.exit() from a --python script: the verdict is the
# script's own "N failures" line.
status=0
blender -b --factory-startup -noaudio --python-exit-code 1 \
  --python "$source_dir/tests/blender/test_addon.py" -- \
  --zip "$addon_zip" --binary "$reactgan" --work "$work" --glb "$work/kick.glb" \
  --bvh "$work/kick_A.bvh" --reference "$work/reference.json" --shake_glb "$work/shake.glb" \
  --shake_rigify_glb "$work/shake_rigify.glb" \
  --sampler_model "$sampler" --sampled_reference "$work/sampled_2.json" \
  --lively_reference "$work/lively.json" \
  --frames "$frames" >"$work/blender.log" 2>&1 || status=$?
grep -E "^(ok|FAIL) |failures|Error|Traceback|File \"|^  " "$work/blender.log" || true
grep -qx "0 failures" "$work/blender.log" || status=${status/#0/1}
exit "$status"
