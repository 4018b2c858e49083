#!/usr/bin/env bash
# The game-engine build: REACTGAN_RUNTIME_ONLY configures and builds core + runtime with
# neither LibTorch nor the CLI, tests or benchmarks.
set -euo pipefail
source_dir=$1
build_dir=$(mktemp -d)
trap 'rm -rf "$build_dir"' EXIT
cmake -S "$source_dir" -B "$build_dir" -DREACTGAN_RUNTIME_ONLY=ON -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build_dir" -j2 >/dev/null
test -f "$build_dir/model/runtime/libreactgan_runtime.a"
if grep -q "^Torch_DIR" "$build_dir/CMakeCache.txt"; then
  echo "the runtime-only build looked for LibTorch" >&2
  exit 1
fi
if [ -e "$build_dir/bin/reactgan" ]; then
  echo "the runtime-only build built the CLI" >&2
  exit 1
fi
echo "runtime-only build: ok"
