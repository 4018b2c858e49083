#!/usr/bin/env bash
# Runs tests/blender/test_live.py in Debian's Blender, headless, on a real SBU handshake (a
# synthetic one when the data is not here), with the add-on and reactgan's Python module.
#
#   run_live_test.sh REACTGAN ADDON_ZIP SOURCE_DIR MODULE_DIR
set -euo pipefail
reactgan=$1
addon_zip=$2
source_dir=$3
module_dir=$4
command -v blender >/dev/null || { echo "blender is not installed: run scripts/setup.sh" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sbu=${REACTGAN_SBU_DIR:-$source_dir/../shared/data/sbu}
shake="$sbu/s01s02/05/001/skeleton_pos.txt"
if [ ! -f "$shake" ]; then
  "$reactgan" synth --out "$work/synthetic" --per-class 1 --classes shake >/dev/null 2>&1
  shake="$work/synthetic/s01s02/05/001/skeleton_pos.txt"
fi
"$reactgan" export --input "$shake" --out "$work/shake.glb" >/dev/null
export BLENDER_USER_SCRIPTS="$work/user-scripts"
export BLENDER_USER_CONFIG="$work/user-config"
status=0
blender -b --factory-startup -noaudio --python-exit-code 1 \
  --python "$source_dir/tests/blender/test_live.py" -- \
  --zip "$addon_zip" --binary "$reactgan" --work "$work" --shake_glb "$work/shake.glb" \
  --module_dir "$module_dir" >"$work/blender.log" 2>&1 || status=$?
grep -E "^(ok|FAIL) |failures|Live frame change|Error|Traceback|File \"|^  " "$work/blender.log" || true
grep -qx "0 failures" "$work/blender.log" || status=${status/#0/1}
exit "$status"
