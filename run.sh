#!/usr/bin/env bash
# The two quick-start commands:
#   ./run.sh demo   install what is missing, build in Release, run `reactgan demo`
#   ./run.sh test   install what is missing, build, run the whole test suite through ctest
# Anything after the word is passed on (to reactgan demo, or to ctest).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
what=${1:-}
case "$what" in
  demo | test) shift ;;
  *) echo "usage: ./run.sh demo|test [args...]" >&2; exit 2 ;;
esac
"$root/scripts/setup.sh"
cd "$root"
if [ "$what" = demo ]; then
  exec build/bin/reactgan demo "$@"
fi
exec ctest --test-dir build --output-on-failure -j"$(nproc 2>/dev/null || echo 2)" "$@"
