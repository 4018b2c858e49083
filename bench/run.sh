#!/usr/bin/env bash
# Runs every benchmark and writes one JSON file (default bench-results.json).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
out=${1:-$root/bench-results.json}
"$root/scripts/setup.sh"
"$root/build/bin/reactgan_bench" --benchmark_out="$out" --benchmark_out_format=json
echo "wrote $out"
