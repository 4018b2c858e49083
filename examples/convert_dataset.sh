#!/usr/bin/env bash
# Batch conversion of a whole dataset to animators' files, on all cores: every sequence of
# an SBU-layout folder (or every .bvh/.json/.csv under a folder) becomes OUT/<same path>.glb,
# _A.bvh/_B.bvh and _A.exr/_B.exr (joint textures: width joints, height frames, RGB = xyz).
# Bad files are listed at the end and skipped; the exit status is 1 when any failed.
#
#   examples/convert_dataset.sh DATA_DIR OUT_DIR [extra convert options]
#
# Without DATA_DIR it converts the real SBU copy when ../shared/data/sbu is there, else a
# small synthetic dataset it writes first.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
reactgan=${REACTGAN:-$here/build/bin/reactgan}
[ -x "$reactgan" ] || { echo "build reactgan first: ./run.sh test (or scripts/setup.sh)" >&2; exit 1; }

data=${1:-}
out=${2:-converted}
shift $(( $# > 2 ? 2 : $# ))
if [ -z "$data" ]; then
  if [ -d "$here/../shared/data/sbu" ]; then
    data="$here/../shared/data/sbu"
  else
    data=$(mktemp -d)/synthetic
    "$reactgan" synth --out "$data" --per-class 1 >/dev/null
  fi
fi
"$reactgan" convert --data "$data" --out "$out" --formats glb,bvh,exr "$@"
