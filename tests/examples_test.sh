#!/usr/bin/env bash
# The scripts in examples/ run as documented (with tiny settings where they train).
set -euo pipefail
reactgan=$1
source_dir=$2
export REACTGAN=$reactgan
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
"$reactgan" synth --out "$work/d" --per-class 1 --classes kick,push >/dev/null
input="$work/d/s01s02/03/001/skeleton_pos.txt"

"$source_dir/examples/react_to_gltf.sh" "$input" "$work/kick" -- --truth >/dev/null
for file in kick.glb kick_A.bvh kick_B.bvh; do
  [ -s "$work/$file" ] || { echo "react_to_gltf.sh wrote no $file" >&2; exit 1; }
done
"$source_dir/examples/react_to_gltf.sh" "$work/kick_A.bvh" "$work/from_bvh" >/dev/null
[ -s "$work/from_bvh.glb" ] || { echo "react_to_gltf.sh did not react to a BVH" >&2; exit 1; }

"$source_dir/examples/convert_dataset.sh" "$work/d" "$work/converted" >/dev/null 2>&1
count=$(find "$work/converted" -type f | wc -l)
[ "$count" -eq $((42 * 5)) ] || { echo "convert_dataset.sh wrote $count files, not 210" >&2; exit 1; }

"$source_dir/examples/react_to_dataset.sh" "$work/d" "$work/reactions" txt,bvh >/dev/null 2>&1
count=$(find "$work/reactions" -type f | wc -l)
[ "$count" -eq $((42 * 3)) ] || { echo "react_to_dataset.sh wrote $count files, not 126" >&2; exit 1; }
[ -s "$work/reactions/s01s02/03/001_B.bvh" ] || { echo "react_to_dataset.sh: no s01s02/03/001_B.bvh" >&2; exit 1; }

# The paper's tables: every variant cross-validated (two folds, tiny, on synthetic data).
EPOCHS=1 PRESET=tiny CLASSIFIER_EPOCHS=1 ONLY="1 2" \
  "$source_dir/examples/paper_tables.sh" "" "$work/tables" >"$work/tables.log" 2>&1 ||
  { cat "$work/tables.log" >&2; exit 1; }
rows=$(grep -c "^| Table\|^| Fig" "$work/tables/tables.md")
[ "$rows" -eq 9 ] || { echo "paper_tables.sh wrote $rows rows, not 9" >&2; exit 1; }

sbu=${REACTGAN_SBU_DIR:-$source_dir/../shared/data/sbu}
if [ -d "$sbu" ]; then
  EPOCHS=1 PRESET=tiny CLASSIFIER_EPOCHS=1 \
    "$source_dir/examples/train_and_evaluate_sbu.sh" "$sbu" "$work/model" >"$work/train.log" 2>&1 ||
    { cat "$work/train.log" >&2; exit 1; }
  grep -q "AFD" "$work/train.log" || { echo "no AFD table in the evaluation" >&2; exit 1; }
  [ -s "$work/model/eval_fold1.json" ] || { echo "no evaluation report written" >&2; exit 1; }
else
  echo "no SBU copy at $sbu: train_and_evaluate_sbu.sh not run"
fi
echo "examples run"
