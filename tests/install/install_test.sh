#!/usr/bin/env bash
# cmake --install of a build into a fresh prefix, then a small project that
# finds it with find_package(motiongen) is configured, built and run.
# usage: install_test.sh BUILD_DIR CONSUMER_SOURCE_DIR WORK_DIR [CMAKE_ARGS...]
# (a sanitizer build passes the link flags its libraries need)
set -euo pipefail
build=$1 consumer=$2 work=$3
shift 3
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
[ -f "$work/prefix/lib/cmake/motiongen/motiongenConfig.cmake" ] || { echo "FAIL: no package config installed"; exit 1; }
[ -f "$work/prefix/include/motiongen/mocap/clip.h" ] || { echo "FAIL: public headers not installed"; exit 1; }
if find "$work/prefix/include" -path '*/cli/*' | grep -q .; then echo "FAIL: CLI headers installed"; exit 1; fi
cmake -S "$consumer" -B "$work/build" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$work/prefix" "$@" \
  >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; echo "FAIL: consumer does not configure"; exit 1; }
cmake --build "$work/build" >"$work/build.log" 2>&1 || { cat "$work/build.log"; echo "FAIL: consumer does not build"; exit 1; }
"$work/build/consumer"
