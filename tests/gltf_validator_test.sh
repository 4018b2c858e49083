#!/usr/bin/env bash
# Every glTF reactgan writes passes the Khronos glTF Validator with 0 errors: GLB and
# .gltf, from real SBU sequences (when the data is here), a synthetic one and a reaction.
set -euo pipefail
reactgan=$1
source_dir=$2
sbu=${REACTGAN_SBU_DIR:-$source_dir/../shared/data/sbu}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
validator="$source_dir/tools/validate_gltf.js"
if [ ! -d "$source_dir/tools/node_modules/gltf-validator" ]; then
  echo "gltf-validator is not installed: run scripts/setup.sh" >&2
  exit 1
fi
files=()
if [ -d "$sbu" ]; then
  for sequence in s01s02/03/001 s02s03/04/001 s03s04/05/001 s04s02/07/001 s05s02/08/001 s01s02/01/001; do
    name=${sequence//\//_}
    "$reactgan" export --input "$sbu/$sequence/skeleton_pos.txt" --out "$work/$name.glb" >/dev/null
    files+=("$work/$name.glb")
  done
  "$reactgan" export --input "$sbu/s06s04/08/001/skeleton_pos.txt" --out "$work/punch.gltf" >/dev/null
  "$reactgan" react --input "$sbu/s01s02/08/001/skeleton_pos.txt" --out "$work/reaction.glb" >/dev/null
  # Three characters (the recorded B in green), smoothed, with planted feet.
  "$reactgan" react --input "$sbu/s02s03/03/001/skeleton_pos.txt" --out "$work/truth.glb" \
    --truth --smooth savgol --foot-contacts >/dev/null
  files+=("$work/punch.gltf" "$work/reaction.glb" "$work/truth.glb")
else
  echo "no SBU data at $sbu: validating synthetic files only"
fi
"$reactgan" synth --out "$work/synthetic" --per-class 1 --classes hug >/dev/null
"$reactgan" export --input "$work/synthetic/s01s02/06/001/skeleton_pos.txt" --out "$work/hug.glb" >/dev/null
files+=("$work/hug.glb")
# Retargeted onto another rig (here reactgan's own, read back from the GLB through Assimp).
"$reactgan" export --input "$work/synthetic/s01s02/06/001/skeleton_pos.txt" --out "$work/on_rig.glb" \
  --rig "$work/hug.glb" >/dev/null
files+=("$work/on_rig.glb")
node "$validator" "${files[@]}"
