#!/usr/bin/env bash
# Configures and builds motiongen (Release) in build/.
# MOTIONGEN_WERROR=ON makes warnings errors (scripts/test.sh sets it).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
cmake -S "$root" -B "$root/build" -G Ninja -DCMAKE_BUILD_TYPE=Release \
  ${MOTIONGEN_DATA_DIR:+-DMOTIONGEN_DATA_DIR="$MOTIONGEN_DATA_DIR"} \
  ${MOTIONGEN_WERROR:+-DMOTIONGEN_WERROR="$MOTIONGEN_WERROR"} >/dev/null
ninja -C "$root/build"
