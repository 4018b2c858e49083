#!/usr/bin/env bash
# The layer check (cmake/check_layers.cmake) passes on this tree and fails, naming the file,
# on a tree with an upward include, a foreign internal/ header, LibTorch below model/train or
# an include that does not name its folder.
set -euo pipefail
source_dir=$1
check=$source_dir/cmake/check_layers.cmake
cmake -DROOT="$source_dir" -P "$check"
bad=$(mktemp -d)
trap 'rm -rf "$bad"' EXIT
mkdir -p "$bad/core" "$bad/retarget" "$bad/pipeline" "$bad/model/runtime"
echo '#include "pipeline/reaction_files.h"' >"$bad/core/upward.h"
echo '#include "pipeline/internal/input_errors.h"' >"$bad/retarget/private.cpp"
echo '#include <torch/torch.h>' >"$bad/model/runtime/torch.cpp"
echo '#include "motion.h"' >"$bad/pipeline/rootless.cpp"
if output=$(cmake -DROOT="$bad" -P "$check" 2>&1); then
  echo "the layer check passed a tree with upward includes" >&2
  exit 1
fi
for expected in 'core/upward.h: includes "pipeline/reaction_files.h" from pipeline/, above core/' \
  'retarget/private.cpp: includes "pipeline/internal/input_errors.h" from pipeline/' \
  'model/runtime/torch.cpp: includes LibTorch' \
  'pipeline/rootless.cpp: "motion.h" does not name its folder'; do
  if ! grep -qF "$expected" <<<"$output"; then
    echo "the layer check did not report: $expected" >&2
    echo "$output" >&2
    exit 1
  fi
done
echo "layer check: ok"
