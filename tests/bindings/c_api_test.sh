#!/usr/bin/env bash
# The C API as an engine programmer meets it: the header is plain C99 (and C++); the C
# example, built in the tree and again from an install through pkg-config, and the C#
# example under Mono reproduce the C++ runtime's output (examples/runtime_react), for a whole
# clip with the default model and frame by frame with the streaming model, with and without
# B's start pose; the library exports only reactgan_* and links no LibTorch.
#
#   c_api_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$(cd "$1" && pwd)
source=$(cd "$2" && pwd)
bin=$build/bin
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

echo "-- the header compiles as C99 and as C++17, with every warning an error"
for language in "c -std=c99" "c++ -std=c++17"; do
  set -- $language
  cc -x "$1" "$2" -pedantic-errors -Wall -Wextra -Werror -fsyntax-only \
    "$source/bindings/c/reactgan_runtime.h" || fail "the header is not clean $1 ($2)"
done

echo "-- the library exports the C API only, and no LibTorch"
library=$build/lib/libreactgan_runtime.so
others=$(nm -D --defined-only "$library" | awk '{print $3}' | grep -v '^reactgan_' || true)
[ -z "$others" ] || fail "libreactgan_runtime.so exports more than reactgan_*: $(echo $others | head -c 300)"
! ldd "$library" | grep -qi torch || fail "libreactgan_runtime.so links LibTorch"

echo "-- a clip of A and B's start pose as CSV (a synthetic handshake)"
"$bin/reactgan" synth --out "$work/synth" --per-class 1 --classes shaking_hands >/dev/null 2>&1
clip=$(find "$work/synth" -name skeleton_pos.txt | head -1)
"$bin/reactgan" react --input "$clip" --out "$work/clip.json" >/dev/null
python3 - "$work" <<'PY'
import json, sys
work = sys.argv[1]
clip = json.load(open(f"{work}/clip.json"))
with open(f"{work}/a.csv", "w") as f:
    f.write(",".join(f"{n}_{axis}" for n in clip["joint_names"] for axis in "xyz") + "\n")
    for frame in clip["a"]:
        f.write(",".join(repr(v) for v in frame) + "\n")
with open(f"{work}/start.csv", "w") as f:
    f.write(",".join(repr(v) for v in clip["b"][0]) + "\n")
PY

echo "-- the C example (in the tree) equals the C++ runtime"
# NAME CMD...: its output must equal runtime_react's for the same inputs, to the 1e-6 m that
# runtime_react prints (C# prints every digit, C rounds to 6 decimals as runtime_react does).
compare() {
  local name=$1
  shift
  "$@" >"$work/$name.csv" || fail "$name failed: $*"
  python3 - "$work/$name.csv" "$work/expected.csv" <<'PY' || fail "$name differs from runtime_react ($*)"
import sys
rows = [[[float(v) for v in line.split(",")] for line in open(path)] for path in sys.argv[1:]]
assert len(rows[0]) == len(rows[1]) > 10, f"{len(rows[0])} frames against {len(rows[1])}"
worst = max(abs(x - y) for r, s in zip(*rows) for x, y in zip(r, s))
assert worst <= 1e-6, f"differs by {worst} m"
PY
}
cases=("$source/models/sbu" "$source/models/sbu-streaming")
for model in "${cases[@]}"; do
  for start in "" "$work/start.csv"; do
    "$bin/runtime_react" "$model/generator.safetensors" "$work/a.csv" $start >"$work/expected.csv"
    compare "c_$(basename "$model")" "$bin/react_csv" "$model" "$work/a.csv" $start
  done
done
# Streaming and whole-clip B differ (another model), so the comparison above can fail.
"$bin/react_csv" "$source/models/sbu" "$work/a.csv" >"$work/whole.csv"
! cmp -s "$work/whole.csv" "$work/c_sbu-streaming.csv" || fail "the two models gave the same B"

echo "-- installed, found by pkg-config, the C example builds as C99 and runs"
cmake --install "$build" --prefix "$work/prefix" >/dev/null
pc=$(dirname "$(find "$work/prefix" -name reactgan_runtime.pc)")
flags=$(PKG_CONFIG_PATH=$pc pkg-config --cflags --libs reactgan_runtime)
cc -std=c99 -pedantic-errors -Wall -Wextra -Werror "$source/examples/c_runtime/react_csv.c" \
  $flags -o "$work/react_csv_installed" || fail "the C example does not build from the install"
libdir=$(PKG_CONFIG_PATH=$pc pkg-config --variable=libdir reactgan_runtime)
"$bin/runtime_react" "$source/models/sbu-streaming/generator.safetensors" "$work/a.csv" "$work/start.csv" >"$work/expected.csv"
compare c_installed env LD_LIBRARY_PATH="$libdir" "$work/react_csv_installed" \
  "$work/prefix/share/reactgan/models/sbu-streaming" "$work/a.csv" "$work/start.csv"

echo "-- the installed Python module imports and finds the installed models"
(cd "$work" && PYTHONPATH="$work/prefix/lib/python3/dist-packages" /usr/bin/python3 - "$work/prefix" <<'PY'
import sys, reactgan
prefix = sys.argv[1]
assert reactgan.__file__.startswith(prefix), reactgan.__file__
model = reactgan.Model()
assert model.path.startswith(prefix + "/share/reactgan/models/sbu"), model.path
assert reactgan.shipped_model("sbu-streaming").startswith(prefix), reactgan.shipped_model("sbu-streaming")
PY
) || fail "the installed module does not find its models"

echo "-- errors come back as a status and a message naming what is wrong"
if "$bin/react_csv" "$work/no-such-model" "$work/a.csv" 2>"$work/error.txt"; then
  fail "a missing model was accepted"
fi
grep -q "no-such-model" "$work/error.txt" || fail "the error does not name the model: $(cat "$work/error.txt")"

echo "-- the C# example under Mono equals the C++ runtime (P/Invoke through bindings/csharp)"
mcs -nologo -warnaserror "$source/examples/csharp/ReactToCsv.cs" \
  "$source/bindings/csharp/ReactganRuntime.cs" -out:"$work/react_csv.exe" || fail "the C# does not compile"
for model in "${cases[@]}"; do
  "$bin/runtime_react" "$model/generator.safetensors" "$work/a.csv" "$work/start.csv" >"$work/expected.csv"
  compare "cs_$(basename "$model")" env LD_LIBRARY_PATH="$build/lib" mono "$work/react_csv.exe" \
    "$model" "$work/a.csv" "$work/start.csv"
done
echo "C API: all checks passed"
