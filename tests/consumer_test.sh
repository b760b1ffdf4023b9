#!/usr/bin/env bash
# Installs the build (cmake --install) into a fresh prefix, builds examples/consumer against the
# installed package alone (find_package(ppcbed)), runs it and checks its summary.
#   tests/consumer_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=${1:?usage: consumer_test.sh BUILD_DIR SOURCE_DIR}
source=${2:?usage: consumer_test.sh BUILD_DIR SOURCE_DIR}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
# The consumer sees the installed headers and libraries, never the source tree.
cmake -S "$source/examples/consumer" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$work/configure.log" || { cat "$work/configure.log"; exit 1; }
cmake --build "$work/consumer" > "$work/build.log" || { cat "$work/build.log"; exit 1; }
if grep -q -- "$source/src" "$work/consumer/CMakeFiles/step_first_order.dir/flags.make"; then
  echo "the consumer was compiled against the source tree, not the installed headers"; exit 1
fi
"$work/consumer/step_first_order" > "$work/out.txt"
cat "$work/out.txt"
grep -q '"status": "ok"' "$work/out.txt"
grep -q '"controller": "sappc"' "$work/out.txt"
grep -q '^t = 4 s' "$work/out.txt"

# The Python package, when it was built: importable from the install alone, and it runs.
site=$(find "$work/prefix" -type d -name ppcbed -path "*-packages/ppcbed" | head -1)
if [ -n "$site" ]; then
  python=$(grep -oP '^PYTHON = "\K[^"]+' "$site/_build_info.py")
  (cd "$work" && PYTHONPATH=$(dirname "$site") "$python" -c "
import ppcbed, sys
assert ppcbed.__file__.startswith('$work/prefix'), ppcbed.__file__
r = ppcbed.run('$source/scenarios/paper/e3_sappc.yaml')
assert r.status == 'ok' and r.trace.rows == 5000, r
print('python: import ppcbed from', ppcbed.__file__, '->', r.status)
")
fi
