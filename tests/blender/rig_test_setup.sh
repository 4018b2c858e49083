# Sourced by the rig tests (run_rigify_test.sh, run_production_rigs_test.sh) after they set
# reactgan and source_dir: a work folder removed on exit, Blender's user folders inside it,
# the rigs that MAKE_SCRIPT (a Blender script) writes to $work/rigs, and a real SBU handshake
# ($shake; a synthetic one without the data) exported on reactgan's humanoid as
# $work/humanoid.glb, the reference every retargeted rig is read back against.
command -v blender >/dev/null || { echo "blender is not installed: run scripts/setup.sh" >&2; exit 1; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export BLENDER_USER_SCRIPTS="$work/user-scripts" BLENDER_USER_CONFIG="$work/user-config"
blender -b --factory-startup -noaudio --python "$MAKE_SCRIPT" -- \
  "$work/rigs" >"$work/make.log" 2>&1 || { tail -20 "$work/make.log"; exit 1; }
sbu=${REACTGAN_SBU_DIR:-$source_dir/../shared/data/sbu}
shake="$sbu/s01s02/05/001/skeleton_pos.txt"
if [ ! -f "$shake" ]; then
  "$reactgan" synth --out "$work/synthetic" --per-class 1 --classes shake >/dev/null
  shake="$work/synthetic/s01s02/05/001/skeleton_pos.txt"
fi
"$reactgan" export --input "$shake" --out "$work/humanoid.glb" >/dev/null
