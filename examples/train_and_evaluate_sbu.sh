#!/usr/bin/env bash
# Training and evaluation on SBU as the paper does it: fold 1 held out, the sbu preset
# (part-based attentive generator, dual discriminator), then AFD, MPJPE, the
# nearest-neighbour baseline and the classifier accuracy per class. About 4 minutes of
# training on 2 CPU cores at the default 120 epochs.
#
#   examples/train_and_evaluate_sbu.sh [SBU_DIR] [MODEL_DIR]
#
# EPOCHS, FOLD, PRESET and CLASSIFIER_EPOCHS (environment) change the run; for example
# FOLD=3 trains the third official split, PRESET=sbu_streaming the causal model for live use.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
reactgan=${REACTGAN:-$here/build/bin/reactgan}
[ -x "$reactgan" ] || { echo "build reactgan first: ./run.sh test (or scripts/setup.sh)" >&2; exit 1; }

data=${1:-$here/../shared/data/sbu}
model=${2:-models/my-sbu-fold${FOLD:-1}}
[ -d "$data" ] || { echo "$data: no SBU copy there; pass its folder (sAAsBB/CC/NNN/skeleton_pos.txt)" >&2; exit 1; }
"$reactgan" info --data "$data" --no-sets
"$reactgan" train --data "$data" --fold "${FOLD:-1}" --preset "${PRESET:-sbu}" \
  --epochs "${EPOCHS:-120}" --out "$model"
"$reactgan" eval --model "$model" --data "$data" --fold "${FOLD:-1}" \
  --classifier-epochs "${CLASSIFIER_EPOCHS:-40}" --report "$model/eval_fold${FOLD:-1}.json"
