#!/usr/bin/env bash
# test_install.sh - `cmake --install` into a fresh prefix, then build and run
# a consumer through find_package(growphase) and through pkg-config.
# usage: test_install.sh BUILD_DIR SOURCE_DIR [C_FLAGS]  (C_FLAGS: e.g. the sanitizer flags of a sanitized build)
set -eu
build=$1; src=$2; flags=${3:-}
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" >/dev/null
test -x "$tmp/prefix/bin/growphase"
test -f "$tmp/prefix/include/growphase/gp_closed.h"
test -f "$tmp/prefix/share/growphase/reference/velocity.csv"
libdir=$(ls -d "$tmp"/prefix/lib*/ | head -1)
PKG_CONFIG_PATH="$libdir/pkgconfig" cmake -S "$src/tests/install/consumer" -B "$tmp/consumer" \
  -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_C_FLAGS="$flags" -DCMAKE_EXE_LINKER_FLAGS="$flags" >/dev/null
cmake --build "$tmp/consumer" >/dev/null
LD_LIBRARY_PATH="$libdir" "$tmp/consumer/consumer_cmake"
LD_LIBRARY_PATH="$libdir" "$tmp/consumer/consumer_pc"
"$tmp/prefix/bin/growphase" eval steady sigma_b=0.5 >/dev/null
echo "2 passed, 0 failed"
