#!/usr/bin/env bash
# Builds the libFuzzer targets with clang (ASan + UBSan) and runs each for SECONDS on one
# core from its seed corpus in fuzz/corpus/<target>/ (copied: the tree stays as it is).
#   fuzz/run.sh 600          ten minutes each
#   FUZZ_BUILD=dir fuzz/run.sh 20
#   FUZZ_TARGETS="rig_file model_config" fuzz/run.sh 600   some of them
# Exits non-zero on the first crash, leak, sanitizer report or uncaught exception; the
# reproducer is left in the work folder it names.
set -euo pipefail
seconds=${1:-20}
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
build=${FUZZ_BUILD:-$here/../build-fuzz}
command -v clang++ >/dev/null || { echo "fuzz: clang++ is not installed (Debian: clang libclang-rt-14-dev)" >&2; exit 1; }
CXX=clang++ cmake -S "$here/.." -B "$build" -DREACTGAN_FUZZ=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build "$build" -j"$(nproc 2>/dev/null || echo 2)" >/dev/null
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
for target in ${FUZZ_TARGETS:-sbu_text motion_csv_json named_json bvh safetensors rig_map model_config crossval_json declared_humanoid rig_file}; do
  mkdir -p "$work/$target/corpus" "$work/$target/tmp"
  cp "$here/corpus/$target/"* "$work/$target/corpus/" 2>/dev/null || true
  # Assimp (Debian's, not ours) leaks on some malformed files: leaks are not checked behind it.
  # Nor is it fast on them: a mutated Collada file can make it allocate up to the reader's
  # 6 GB limit before it gives up, 30-90 s on a busy two-core machine; past 300 s it hangs.
  leaks=1 timeout=60
  [ "$target" = rig_file ] && leaks=0 timeout=300
  # -rss_limit_mb: a parser that allocates what a file claims fails here, at 2 GB.
  if ! TMPDIR="$work/$target/tmp" "$build/bin/fuzz_$target" -max_total_time="$seconds" \
      -rss_limit_mb=2048 -timeout="$timeout" -detect_leaks="$leaks" -artifact_prefix="$work/$target/" \
      "$work/$target/corpus" >"$work/$target.log" 2>&1; then
    tail -40 "$work/$target.log" >&2
    trap - EXIT
    echo "fuzz_$target: FAILED; log and reproducer in $work" >&2
    exit 1
  fi
  runs=$(grep -o 'Done [0-9]* runs' "$work/$target.log" | tail -1 || true)
  echo "fuzz_$target: ${runs:-done} in ${seconds} s, no crash"
done
