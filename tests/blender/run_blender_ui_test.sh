#!/usr/bin/env bash
# Generate in Blender's interactive UI, on a virtual display (Debian's xvfb, Mesa's
# software OpenGL), so that the modal path a user sees is tested too.
set -euo pipefail
reactgan=$1
addon_zip=$2
source_dir=$3
for tool in blender xvfb-run; do
  command -v "$tool" >/dev/null || { echo "$tool is not installed: run scripts/setup.sh" >&2; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$reactgan" synth --out "$work/d" --per-class 1 --classes kick >/dev/null
"$reactgan" export --input "$work/d/s01s02/03/001/skeleton_pos.txt" --out "$work/kick.bvh" >/dev/null
# An empty .blend to open keeps the splash screen away.
blender -b --factory-startup -noaudio --python-exit-code 1 --python-expr \
  "import bpy; [bpy.data.objects.remove(o) for o in list(bpy.data.objects)]; bpy.ops.wm.save_as_mainfile(filepath='$work/empty.blend')" >/dev/null
# The binary the add-on runs: reactgan behind a gate that the UI's timer opens.
printf '#!/bin/sh\nwhile [ ! -e "%s" ]; do sleep 0.05; done\nexec "%s" "$@"\n' "$work/gate" "$reactgan" >"$work/gated-reactgan"
chmod +x "$work/gated-reactgan"
export BLENDER_USER_SCRIPTS="$work/user-scripts"
export BLENDER_USER_CONFIG="$work/user-config"
# The timeout only ends a hang; nothing is measured against it.
timeout 600 xvfb-run -a -s "-screen 0 1280x720x24" blender --factory-startup -noaudio "$work/empty.blend" \
  --python "$source_dir/tests/blender/test_addon_ui.py" -- \
  --zip "$addon_zip" --binary "$work/gated-reactgan" --bvh "$work/kick_A.bvh" --gate "$work/gate" >"$work/blender.log" 2>&1 || {
  status=$?
  cat "$work/blender.log" >&2
  exit "$status"
}
grep -E "^(ok|FAIL) " "$work/blender.log"
