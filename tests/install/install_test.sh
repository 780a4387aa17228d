#!/usr/bin/env bash
# Installs the built takt into a temporary prefix and builds a consumer project against it with
# find_package(takt). Needs BUILD (the build tree) and SOURCE (this folder).
set -euo pipefail
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$BUILD" --prefix "$work/prefix" >/dev/null
cmake -S "$SOURCE/consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_FLAGS="${CONSUMER_FLAGS:-}" -DCMAKE_EXE_LINKER_FLAGS="${CONSUMER_FLAGS:-}" >/dev/null
cmake --build "$work/build" >/dev/null
out=$("$work/build/consumer")
[ "$out" = "1.53011" ] || { echo "consumer printed '$out', expected 1.53011"; exit 1; }
test -x "$work/prefix/bin/takt" || { echo "takt command not installed"; exit 1; }
echo "1 passed, 0 failed"
