#!/usr/bin/env bash
# B's reaction to every motion of a dataset in one call: an SBU-layout folder, or any folder
# of .bvh / .json / .csv motions. Writes OUT mirroring the folders (OUT/s01s02/05/001.txt,
# OUT/s01s02/05/001.glb, ...) on all cores, and lists the inputs it could not use.
#
#   examples/react_to_dataset.sh [DATA] [OUT] [FORMATS] [-- extra react options]
#
# DATA defaults to the real SBU copy at ../shared/data/sbu when it is there, else a
# synthetic dataset made here; FORMATS to txt,glb (any of txt, json, glb, gltf, bvh, exr).
# Extra options after -- go to `reactgan react` (--model, --rig, --contacts, --jobs, ...).
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
reactgan=${REACTGAN:-$here/build/bin/reactgan}
[ -x "$reactgan" ] || { echo "build reactgan first: ./run.sh test (or scripts/setup.sh)" >&2; exit 1; }

data=${1:-}
out=${2:-reactions}
formats=${3:-txt,glb}
shift $(( $# > 3 ? 3 : $# ))
[ "${1:-}" = "--" ] && shift
if [ -z "$data" ]; then
  data="$here/../shared/data/sbu"
  if [ ! -d "$data" ]; then
    data=$(mktemp -d)/synthetic
    "$reactgan" synth --out "$data" --per-class 1 >/dev/null
  fi
fi
# One process, one model load, every core: SBU's 261 clips take seconds.
"$reactgan" react --input "$data" --out "$out" --formats "$formats" "$@"
echo "reactions in $out (same folders as $data)"
