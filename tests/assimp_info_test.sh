#!/usr/bin/env bash
# Assimp (the importer behind many engines and DCC tools; Debian's assimp-utils, installed
# by scripts/setup.sh) reads our .glb and .bvh: `assimp info FILE -r` must load each and
# see the characters, their bones and one animation with a channel per joint.
set -euo pipefail
reactgan=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
command -v assimp >/dev/null || { echo "assimp (assimp-utils) is not installed: run scripts/setup.sh" >&2; exit 1; }
"$reactgan" synth --out "$work/d" --per-class 1 --classes kick --seed 5 >/dev/null
input="$work/d/s01s02/03/001/skeleton_pos.txt"
"$reactgan" export --input "$input" --out "$work/kick.glb" >/dev/null
"$reactgan" export --input "$input" --out "$work/kick.bvh" >/dev/null

expect() {  # file, pattern
  if ! grep -Eq "$2" "$1.info"; then
    echo "assimp info $1: expected /$2/ in:" >&2
    cat "$1.info" >&2
    exit 1
  fi
}
for file in "$work/kick.glb" "$work/kick_A.bvh" "$work/kick_B.bvh"; do
  assimp info "$file" -r >"$file.info" 2>&1 || { cat "$file.info" >&2; exit 1; }
  expect "$file" "Importing file \.+ *OK"
  expect "$file" "^Animations: +1$"
done
# glTF: two stickman meshes, 16 joints each, one channel per joint of both characters.
expect "$work/kick.glb" "^Meshes: +2$"
expect "$work/kick.glb" "^Animation Channels: +32$"
expect "$work/kick.glb" "A_stickman"
expect "$work/kick.glb" "B_stickman"
# BVH: the 16-joint hierarchy with a channel per joint.
for file in "$work/kick_A.bvh" "$work/kick_B.bvh"; do
  expect "$file" "^Animation Channels: +16$"
  expect "$file" "left_knee"
done
echo "assimp reads kick.glb, kick_A.bvh and kick_B.bvh"
