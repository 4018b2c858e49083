#!/usr/bin/env bash
# Trains the models reactgan ships for users: the default model, the lively model (the peak
# speed term: B moves further and faster, nearer a person, at a larger AFD), the sampler
# and the streaming models for live use (the C API, the Python module, Blender's Live; the
# default's and the lively one's), each on every clip of the real SBU copy (train --fold 0:
# nothing held out, so their held-out scores come from crossval; see docs/evaluation.md). The fold-1 models (models/sbu-fold1*) stay for the
# paper's comparison.
#
#   scripts/train_shipped_models.sh [SBU_DIR] [MODELS_DIR]
#
# EPOCHS (environment, 150 as train's default) changes the run; ONLY=NAME (e.g. sbu-lively)
# trains that model alone. About 3 minutes for the default model and 6 for the sampler on
# two cores.
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
reactgan=${REACTGAN:-$here/build/bin/reactgan}
data=${1:-$here/../shared/data/sbu}
models=${2:-$here/models}
[ -x "$reactgan" ] || { echo "build reactgan first: ./run.sh test (or scripts/setup.sh)" >&2; exit 1; }
[ -d "$data" ] || { echo "$data: no SBU copy there; pass its folder" >&2; exit 1; }
train() {
  local out=$1
  shift
  [ -z "${ONLY:-}" ] || [ "$(basename "$out")" = "$ONLY" ] || return 0
  rm -rf "$out.tmp"
  "$reactgan" train --data "$data" --fold 0 --epochs "${EPOCHS:-150}" --out "$out.tmp" "$@"
  rm -f "$out.tmp/checkpoint.pt" "$out.tmp/training_log.csv"  # weights and config are what ships
  rm -rf "$out" && mv "$out.tmp" "$out"
}
train "$models/sbu"
# The sampler's typical B and the streaming model score lower on SBU's held-out people with
# the default's --mirror and --hand-contact 0.05 than without (measured 2026-12-24, second
# session), and train with them. The lively ones keep the options they were measured and
# shipped with (2026-12-22): the mirror lowers their AFD but takes a tenth of their movement
# back, and moving further is what they are for (docs/evaluation.md, "Levers with the actor
# first").
lively_as_shipped=(--no-mirror --hand-contact 0.1)
train "$models/sbu-lively" --losses adv,dm,skl,con,l1,articulation,reach,timing,peak --peak-weight 3 \
  --timing-of body "${lively_as_shipped[@]}"
train "$models/sbu-sampler" --noise 16
train "$models/sbu-streaming" --preset sbu_streaming  # Live: causal, 2 frames of look-ahead
train "$models/sbu-streaming-lively" --preset sbu_streaming "${lively_as_shipped[@]}" \
  --losses adv,dm,skl,con,l1,articulation,reach,timing,peak --peak-weight 3 --timing-of body  # Live, Lively
