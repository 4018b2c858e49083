#!/usr/bin/env bash
# Live's costs, paired in one run on one machine: the C++ (Google Benchmark: the runtime's
# forward at batch 1, T = 40; one streaming frame; one LiveReactor frame on the shipped
# streaming model; one frame's IK), the Python module against the C API, and a Blender frame
# change with Live on a Mixamo-like rig. Needs a build (./run.sh test) and ../shared/data/sbu
# (a synthetic handshake without it).
#
#   bench/live_bench.sh
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=$root/build
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
taskset_one=""
command -v taskset >/dev/null && taskset_one="taskset -c 0"  # one core, as the targets say
echo "== C++ (one core)"
$taskset_one "$build/bin/reactgan_bench" --benchmark_repetitions=3 --benchmark_report_aggregates_only=true \
  --benchmark_filter='BM_ReactRuntime/T:40/batch:1$|BM_StreamingFrame|BM_LiveFrame|BM_LiveFitFrame|BM_ReactShipped' |
  grep -E "median|^-|Benchmark"
echo "== Python module (one core)"
PYTHONPATH=$build/python $taskset_one /usr/bin/python3 "$root/bench/live_bench.py" "$root/models" \
  "$build/lib/libreactgan_runtime.so"
echo "== Blender (Live on, one core)"
shake=$root/../shared/data/sbu/s01s02/05/001/skeleton_pos.txt
if [ ! -f "$shake" ]; then
  "$build/bin/reactgan" synth --out "$work/synthetic" --per-class 1 --classes shake >/dev/null 2>&1
  shake=$work/synthetic/s01s02/05/001/skeleton_pos.txt
fi
"$build/bin/reactgan" export --input "$shake" --out "$work/shake.glb" >/dev/null
BLENDER_USER_SCRIPTS=$work/scripts BLENDER_USER_CONFIG=$work/config $taskset_one \
  blender -b --factory-startup -noaudio --python "$root/bench/blender_live_bench.py" -- \
  "$build/io_reactgan.zip" "$build/bin/reactgan" "$work/shake.glb" 2>&1 | grep "^blender Live"
