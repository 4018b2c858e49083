#!/usr/bin/env bash
# A glTF reaction for your own motion of A: a BVH (mocap, Mixamo, CMU) or an SBU
# skeleton_pos.txt. Writes OUT.glb with A (red) and the generated B (blue), and the same
# pair as BVH files, ready for Blender, three.js or a game engine.
#
#   examples/react_to_gltf.sh INPUT.bvh|skeleton_pos.txt [OUT_STEM] [-- extra react options]
#
# Without INPUT it uses a real SBU kick when ../shared/data/sbu is there, else a synthetic
# one it makes itself. Extra options after -- go to `reactgan react` (for example
# --rig my_character.fbx, --smooth savgol, --foot-contacts, --truth).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
reactgan=${REACTGAN:-$here/build/bin/reactgan}
[ -x "$reactgan" ] || { echo "build reactgan first: ./run.sh test (or scripts/setup.sh)" >&2; exit 1; }

input=${1:-}
stem=${2:-reaction}
shift $(( $# > 2 ? 2 : $# ))
[ "${1:-}" = "--" ] && shift
if [ -z "$input" ]; then
  sbu="$here/../shared/data/sbu/s01s02/03/002/skeleton_pos.txt"  # its first skeleton kicks
  if [ -f "$sbu" ]; then
    input=$sbu
  else
    work=$(mktemp -d)
    "$reactgan" synth --out "$work/synthetic" --per-class 1 --classes kick >/dev/null
    input="$work/synthetic/s01s02/03/001/skeleton_pos.txt"
  fi
fi
echo "A: $input"
# The shipped model (SBU, fold 1) runs on the LibTorch-free runtime: about 2 ms.
"$reactgan" react --input "$input" --out "$stem.glb" "$@"
"$reactgan" react --input "$input" --out "$stem.bvh" "$@"
echo "open $stem.glb in Blender (File > Import > glTF 2.0) or https://gltf-viewer.donmccurdy.com/"
