#!/usr/bin/env bash
# Every shell block of the README and docs/ runs as written (tests/docs/run_docs_blocks.py).
#   docs_test.sh SOURCE_DIR BUILD_DIR
set -euo pipefail
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
# Debian's python3 (python3-numpy's): a pyenv shim first on PATH would put its own Python's
# paths into the environment of the Blender the docs run, whose glTF exporter then finds no
# numpy.
python=/usr/bin/python3
[ -x "$python" ] || python=python3
# The blocks' own python3 is Debian's too, as on a user's Debian machine (numpy, the module).
[ -x /usr/bin/python3 ] && export PATH=/usr/bin:$PATH
"$python" "$1/tests/docs/run_docs_blocks.py" "$1" "$2" "$scratch"
